#include "teleomap/runtime/control_loop.hpp"

#include <fmt/core.h>

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <fmt/core.h>

#include "fixed_writer.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/runtime/suit_streams.hpp"
#include "teleomap/runtime/suit_tcp.hpp"
#include "teleomap/runtime/teleomap_link.hpp"

namespace teleomap::runtime {

std::string_view toString(LoopState s) {
  switch (s) {
    case LoopState::Waiting: return "waiting";
    case LoopState::Active: return "active";
    case LoopState::Stopping: return "watchdog_stopping";
    case LoopState::Holding: return "watchdog_holding";
    case LoopState::RobotStopping: return "robot_lost_stopping";
    case LoopState::RobotHolding: return "robot_lost_holding";
  }
  return "unknown";
}

double monotonicSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

namespace {

constexpr double kMaxCycleRate = 4000.0;  // [Hz] the cap of ServeConfig::max_rate

void sleepUntil(double t) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(t));
  ts.tv_nsec = static_cast<long>((t - std::floor(t)) * 1e9);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

using detail::FixedWriter;

}  // namespace

void StateSnapshot::publish(const CycleRecord& r) {
  version_.fetch_add(1, std::memory_order_acq_rel);  // odd: writing
  record_ = r;
  version_.fetch_add(1, std::memory_order_acq_rel);  // even: stable
}

bool StateSnapshot::read(CycleRecord& r) const {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::uint64_t v1 = version_.load(std::memory_order_acquire);
    if (v1 == 0) return false;
    if (v1 & 1u) continue;
    r = record_;
    std::atomic_thread_fence(std::memory_order_acquire);
    if (version_.load(std::memory_order_acquire) == v1) return true;
  }
  return false;
}

void LinkNoticeBoard::publish(const LinkNotice& n) {
  version_.fetch_add(1, std::memory_order_acq_rel);  // odd: writing
  notice_ = n;
  version_.fetch_add(1, std::memory_order_acq_rel);  // even: stable
}

bool LinkNoticeBoard::read(LinkNotice& n) const {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::uint64_t v1 = version_.load(std::memory_order_acquire);
    if (v1 == 0) return false;
    if (v1 & 1u) continue;
    n = notice_;
    std::atomic_thread_fence(std::memory_order_acquire);
    if (version_.load(std::memory_order_acquire) == v1) return true;
  }
  return false;
}

ControlLoop::ControlLoop(ServeConfig config, cycle::CyclePipeline& pipeline)
    : config_(std::move(config)), pipeline_(pipeline), session_(config_.key), validator_(config_.input_limits) {
  if (!(config_.rate >= 1.0 && config_.rate <= 1000.0)) {
    throw InputError("--rate: " + fmt::format("{}", config_.rate) + " Hz is outside [1, 1000] Hz");
  }
  if (!(config_.max_rate >= 0.0 && config_.max_rate <= kMaxCycleRate)) {
    throw InputError("--max-rate: " + fmt::format("{}", config_.max_rate) + " Hz is outside [0, 4000] Hz (0 = 4 x --rate)");
  }
  if (config_.realtime_priority < 0 || config_.realtime_priority > 99) {
    throw InputError("--realtime-priority: must be in [0, 99] (0 = the normal scheduler)");
  }
  max_rate_ = config_.max_rate > 0.0 ? config_.max_rate : std::min(4.0 * config_.rate, kMaxCycleRate);
  wake_on_input_ = config_.replay == nullptr && max_rate_ > config_.rate;
  if (!(config_.watchdog_timeout > 0.0 && config_.watchdog_timeout <= 10.0)) {
    throw InputError("--watchdog: the timeout must be in (0, 10] s");
  }
  if (!(config_.stop_deceleration > 0.0)) throw InputError("stop deceleration must be positive");
  if (!(config_.replay_speed > 0.0 && config_.replay_speed <= 100.0)) {
    throw InputError("--speed: the replay speed must be in (0, 100]");
  }
  // NaN passes every ordered comparison, so each check is written to fail on it.
  if (!(config_.duration >= 0.0 && std::isfinite(config_.duration))) {
    throw InputError("--duration: must be a finite number of seconds >= 0 (0 = until stopped)");
  }
  if (!(config_.input_limits.margin >= 0.0 && std::isfinite(config_.input_limits.margin))) {
    throw InputError("--range-margin: must be a finite angle >= 0 [rad]");
  }
  if (!(config_.input_limits.max_age > 0.0 && std::isfinite(config_.input_limits.max_age))) {
    throw InputError("--max-age: must be a finite time > 0 [s]");
  }
  const int n = pipeline_.slaveDof();
  lower_ = pipeline_.slaveLower();
  upper_ = pipeline_.slaveUpper();
  if (config_.initial_slave.size() == 0) config_.initial_slave = Eigen::VectorXd::Zero(n);
  if (config_.initial_slave.size() != n) throw InputError("initial slave pose has the wrong size");
  if (!config_.initial_slave.allFinite()) throw InputError("initial slave pose: a value is not finite");
  for (int j = 0; j < n; ++j) {
    // Never clamped silently: a pose beyond the limits is a mistake to report, not to move from.
    if (!(config_.initial_slave[j] >= lower_[j] && config_.initial_slave[j] <= upper_[j])) {
      throw InputError(fmt::format("--initial-slave: joint {} is {:.6g} rad, outside its limits [{:.6g}, {:.6g}] rad",
                                   j + 1, config_.initial_slave[j], lower_[j], upper_[j]));
    }
  }
  command_ = config_.initial_slave;
  previous_command_ = command_;
  last_velocity_ = Eigen::VectorXd::Zero(n);
  last_requested_ = Eigen::VectorXd::Zero(n);
  ramp_step_ = Eigen::VectorXd::Zero(n);
  ramp_max_step_ = Eigen::VectorXd::Zero(n);
  ramp_.resize(n);
  if (config_.suit && config_.key) {
    throw InputError("--key: suits do not sign their datagrams; authentication needs --input teleomap");
  }
  if (config_.suit && config_.replay) throw InputError("a suit stream and a replayed recording exclude each other");
  if (config_.suit_connect) {
    if (!config_.suit || (config_.suit->format() != InputFormat::NoitomAscii && config_.suit->format() != InputFormat::NoitomBinary)) {
      throw InputError("--connect: Axis Neuron's TCP stream; needs --input noitom-ascii or noitom-binary");
    }
    if (config_.suit_connect->port == 0) throw InputError("--connect: port 0 is no server");
    suit_tcp_ = std::make_unique<SuitTcpClient>(*config_.suit_connect, config_.suit->format() == InputFormat::NoitomAscii);
  }
  static_assert(kMaxSuitDatagram + 64 <= 8192 + 64, "rx_ holds a suit datagram");
  if (config_.key) auth_.emplace(*config_.key);
  // Port 0 is where one binds, never where one sends: every sendto would fail (issue 22).
  if (config_.send_to && config_.send_to->port == 0) throw InputError("--send: port 0 is no destination");
  if (config_.alarms_to && config_.alarms_to->port == 0) throw InputError("--alarms-to: port 0 is no destination");
  if (config_.robot_link != nullptr) {
    if (config_.robot_listen) throw InputError("--robot-listen: the teleomap link's; the robot link is given (--robot KIND:ADDRESS)");
    link_ = config_.robot_link;
  } else {
    own_link_ = std::make_unique<TeleomapLink>(config_.robot_listen, config_.send_to);
    link_ = own_link_.get();
  }
  has_robot_ = link_->hasState();
  if (config_.alarms_to) {
    alarm_addr_ = toSockaddr(*config_.alarms_to);
    alarms_.emplace(config_.key);
  }
  if (config_.replay == nullptr) socket_.bind(config_.listen);
  RobotLinkSetup setup;
  setup.dof = n;
  setup.lower.assign(lower_.data(), lower_.data() + n);
  setup.upper.assign(upper_.data(), upper_.data() + n);
  setup.sensors = std::max(0, pipeline_.numSensors());
  setup.rate = config_.rate;
  setup.watchdog = config_.watchdog_timeout;
  setup.stop_deceleration = config_.stop_deceleration;
  setup.key = config_.key;
  if (has_robot_) {
    if (!(config_.robot_timeout > 0.0 && config_.robot_timeout <= 10.0)) {
      throw InputError("--robot-timeout: must be in (0, 10] s");
    }
    if (!(config_.robot_max_age > 0.0 && std::isfinite(config_.robot_max_age))) {
      throw InputError("--robot-max-age: must be a finite time > 0 [s]");
    }
    if (!(config_.robot_margin >= 0.0 && std::isfinite(config_.robot_margin))) {
      throw InputError("robot margin: must be a finite angle >= 0 [rad]");
    }
    if (n > static_cast<int>(kMaxRobotJoints)) throw InputError("robot stream: the slave has more than 16 joints");
    InputLimits rl;
    rl.lower.assign(lower_.data(), lower_.data() + n);
    rl.upper.assign(upper_.data(), upper_.data() + n);
    rl.margin = config_.robot_margin;
    rl.max_age = config_.robot_max_age;
    robot_validator_.emplace(rl);
    measured_ = command_;
    const auto ns = static_cast<std::size_t>(std::max(0, pipeline_.numSensors()));
    robot_readings_.assign(ns, safety::Reading{});
    feed_readings_.assign(ns, safety::Reading{});
    reading_time_.assign(ns, -1e300);
  }
  link_->connect(setup);
  log_ring_ = std::make_unique<SpscRing<CycleRecord, 1 << 14>>();
  if (!config_.log_path.empty()) {
    std::ofstream probe(config_.log_path);
    if (!probe) throw InputError(config_.log_path + ": cannot write the cycle log");
  }
}

// One frame of the suit's TCP stream: decoded and validated as a datagram of it would be.
void ControlLoop::takeSuitFrame(std::span<const std::uint8_t> frame, double now) {
  InputMessage msg;
  const SuitError se = config_.suit->decode(frame, now, msg);
  if (se == SuitError::OtherCharacter || se == SuitError::Continuation) return;  // not faults
  if (se != SuitError::None) {
    validator_.count(se == SuitError::NotFinite ? Verdict::NotFinite
                     : se == SuitError::WrongSegmentCount ? Verdict::WrongCount : Verdict::Malformed);
    return;
  }
  if (validator_.check(msg, now) != Verdict::Accepted) return;
  for (int k = 0; k < 7 && k < msg.count; ++k) latest_[k] = msg.q[static_cast<std::size_t>(k)];
  latest_grip_ = msg.has_grip ? msg.grip : std::numeric_limits<double>::quiet_NaN();
  fresh_ = true;
  last_valid_time_ = now;
}

ControlLoop::~ControlLoop() {
  logger_stop_ = true;
  if (logger_.joinable()) logger_.join();
}

std::uint16_t ControlLoop::listenPort() const { return socket_.boundPort(); }

std::uint16_t ControlLoop::robotPort() const { return has_robot_ ? link_->localPort() : 0; }

// The robot's side (docs/runtime.md, "Robot links"): whatever the link, a state is validated
// here (count, range, sequence, staleness) before it updates the measured pose and readings.
void ControlLoop::drainRobot(double now) {
  if (!has_robot_) return;
  InputValidator& v = *robot_validator_;
  for (int i = 0; i < config_.max_datagrams_per_cycle; ++i) {
    RobotMessage& m = robot_msg_;
    const LinkEvent ev = link_->read(now, m);
    if (ev.new_session) v.resetSession();
    if (ev.kind == LinkEventKind::Empty) break;
    if (ev.kind == LinkEventKind::Handled) continue;
    if (ev.kind == LinkEventKind::Rejected) {
      v.count(ev.verdict);
      continue;
    }
    // Without a safety layer there is no rig to number the readings: they are ignored (counted),
    // and the state is taken as in every other mode. With one, an id beyond its rig is refused.
    const bool use_readings = !robot_readings_.empty();
    if (use_readings && static_cast<std::size_t>(m.first_sensor) + m.n_sensors > robot_readings_.size()) {
      v.count(Verdict::OutOfRange);  // a sensor id the rig does not have
      continue;
    }
    InputMessage im;
    im.seq = m.seq;
    im.has_seq = true;
    im.t = m.t;
    im.count = m.nq;
    std::copy(m.q.begin(), m.q.begin() + m.nq, im.q.begin());
    const Verdict verdict = m.nq > 0 ? v.check(im, now) : v.checkTimed(im, now);
    if (verdict != Verdict::Accepted) continue;
    robot_last_valid_ = now;
    if (m.nq > 0) {
      for (Eigen::Index j = 0; j < measured_.size(); ++j) measured_[j] = m.q[static_cast<std::size_t>(j)];
      measured_time_ = now;
      if (state_ == LoopState::Waiting) {
        // Teleoperation starts where the arm is, not where the configuration says it is.
        command_ = measured_.cwiseMax(lower_).cwiseMin(upper_);
        previous_command_ = command_;
      }
    }
    if (!use_readings) {
      summary_.robot_readings_ignored += m.n_sensors;
      continue;
    }
    for (std::size_t k = 0; k < m.n_sensors; ++k) {
      const std::size_t id = m.first_sensor + k;
      robot_readings_[id] = safety::Reading{m.distance[k], true};
      reading_time_[id] = now;
    }
    summary_.robot_readings += m.n_sensors;
    have_readings_ = have_readings_ || m.n_sensors > 0;
  }
}

// The feedback the pipeline sees this cycle: only what is younger than the robot timeout.
void ControlLoop::prepareFeedback(double now) {
  if (!has_robot_) return;
  const RobotLinkStatus ls = link_->status();
  summary_.robot_sessions = ls.sessions;
  summary_.robot_drops = ls.drops;
  link_down_ = !ls.connected;
  // A link whose transport is down is lost at once; else after the robot timeout without a state.
  const bool was_ok = robot_ok_;
  robot_ok_ = !link_down_ && now - robot_last_valid_ <= config_.robot_timeout;
  // The operator hears of a lost robot in the cycle it is found (an alarm datagram to the
  // wearable, level robot_lost), and again when it is back (docs/runtime.md, "Robot links").
  // For the console: published when anything changed (a memcmp of the reason, no allocation).
  LinkNotice& n = link_notice_;
  const std::size_t rl = std::min(ls.reason.size(), n.reason.size());
  if (n.ok != robot_ok_ || n.connected != !link_down_ || n.reason_len != rl ||
      std::memcmp(n.reason.data(), ls.reason.data(), rl) != 0) {
    if (n.ok && !robot_ok_) ++n.losses;
    n.ok = robot_ok_;
    n.connected = !link_down_;
    n.ever_ok = n.ever_ok || robot_ok_;
    std::memcpy(n.reason.data(), ls.reason.data(), rl);
    n.reason_len = rl;
    ++n.changes;
    link_notices_.publish(n);
  }
  if (was_ok && !robot_ok_) {
    robot_alarm_ = RobotAlarm::Raise;
    robot_alarm_raised_ = true;
  } else if (!was_ok && robot_ok_ && robot_alarm_raised_) {
    robot_alarm_ = RobotAlarm::Clear;
    robot_alarm_raised_ = false;
  }
  for (std::size_t i = 0; i < feed_readings_.size(); ++i) {
    feed_readings_[i] = now - reading_time_[i] <= config_.robot_timeout ? robot_readings_[i]
                                                                        : safety::Reading{safety::Reading::kNothing, false};
  }
  const bool pose_fresh = now - measured_time_ <= config_.robot_timeout;
  pipeline_.setFeedback(pose_fresh ? std::span<const double>(measured_.data(), static_cast<std::size_t>(measured_.size()))
                                   : std::span<const double>{},
                        have_readings_ ? std::span<const safety::Reading>(feed_readings_) : std::span<const safety::Reading>{});
}

void ControlLoop::drainInput(double now) {
  if (config_.replay != nullptr) {
    const human::MotionClip& clip = *config_.replay;
    const double tc = (now - start_) * config_.replay_speed;
    bool advanced = false;
    while (replay_index_ < clip.size() && clip.time[replay_index_] <= tc) {
      ++replay_index_;
      advanced = true;
    }
    if (advanced) {
      latest_ = clip.q[replay_index_ - 1];
      latest_grip_ = clip.grip.size() == clip.size() ? clip.grip[replay_index_ - 1]
                                                     : std::numeric_limits<double>::quiet_NaN();
      fresh_ = true;
      last_valid_time_ = now;
      validator_.count(Verdict::Accepted);
    }
    return;
  }
  for (int i = 0; i < config_.max_datagrams_per_cycle; ++i) {
    sockaddr_in from{};
    bool truncated = false;
    const long n = socket_.receive(rx_, from, truncated);
    if (n < 0) break;
    const std::size_t limit = config_.suit ? kMaxSuitDatagram : kMaxDatagram + (auth_ ? kAuthTagBytes : 0);
    if (truncated || static_cast<std::size_t>(n) > limit) {
      if (config_.suit) {  // counted by the decoder as oversized
        InputMessage ignored;
        config_.suit->decode({rx_.data(), static_cast<std::size_t>(n)}, now, ignored);
      }
      validator_.count(Verdict::Malformed);
      continue;
    }
    std::span<const std::uint8_t> payload(rx_.data(), static_cast<std::size_t>(n));
    const TagKey tag = session_.verify(payload, payload);
    if (tag == TagKey::None) {
      validator_.count(Verdict::BadAuth);
      continue;
    }
    if (tag == TagKey::Pending) validator_.resetSession();  // a new session's first datagram
    InputMessage msg;
    // A suit's datagram, unless it is one of teleomap's JSON control datagrams (status, clutch).
    if (config_.suit && !(n > 0 && payload[0] == '{')) {
      const SuitError se = config_.suit->decode(payload, now, msg);
      if (se == SuitError::OtherCharacter || se == SuitError::Continuation) continue;  // not faults
      if (se != SuitError::None) {
        validator_.count(se == SuitError::NotFinite ? Verdict::NotFinite
                         : se == SuitError::WrongSegmentCount ? Verdict::WrongCount : Verdict::Malformed);
        continue;
      }
    } else if (config_.suit && std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size())
                                       .find("\"calibrate\"") != std::string_view::npos) {
      // {"type":"calibrate"}: the operator holds the calibration pose (suit_streams.hpp).
      if (config_.suit->requestCalibration()) ++summary_.calibration_requests;
      continue;
    } else if (const DecodeError err = decodeInput(payload, msg); err != DecodeError::None ||
                                                                 (config_.suit && msg.kind == MessageKind::Angles)) {
      validator_.count(err == DecodeError::NotFinite    ? Verdict::NotFinite
                       : err == DecodeError::OutOfRange ? Verdict::OutOfRange
                                                        : Verdict::Malformed);
      continue;
    }
    if (msg.kind == MessageKind::Hello) {
      if (tag != TagKey::Psk && tag != TagKey::Unkeyed) {
        validator_.count(Verdict::Malformed);  // hellos are tagged with the pre-shared key
        continue;
      }
      const std::size_t len = session_.welcome(msg.nonce, signed_tx_);
      if (len > 0) socket_.send({signed_tx_.data(), len}, from);
      if (tag == TagKey::Unkeyed) validator_.resetSession();  // without a key a hello starts it
      summary_.sessions = session_.sessions();
      continue;
    }
    summary_.sessions = session_.sessions();
    if (tag == TagKey::Psk) {
      validator_.count(Verdict::NoSession);  // a legacy sender, or a replay of one
      continue;
    }
    const bool keyed = session_.keyed();
    switch (msg.kind) {
      case MessageKind::StatusRequest: {
        if (validator_.checkSequence(msg, keyed) != Verdict::Accepted) break;
        ++summary_.status_requests;
        summary_.input = validator_.counters();
        const std::size_t len = formatStatus(tx_, msg.has_seq ? std::optional<std::uint64_t>(msg.seq) : std::nullopt);
        std::uint64_t replies = 0;
        sendSigned(len, from, replies, Signer::Operator);
        break;
      }
      case MessageKind::Clutch:
      case MessageKind::Unclutch:
        if (validator_.checkSequence(msg, keyed) == Verdict::Accepted) {
          pipeline_.setClutch(msg.kind == MessageKind::Clutch);
        }
        break;
      case MessageKind::Hello:
      case MessageKind::Welcome:
        validator_.count(Verdict::Malformed);  // a welcome is the server's, never the sender's
        break;
      case MessageKind::Angles:
        if (validator_.check(msg, now) == Verdict::Accepted) {
          for (int k = 0; k < 7 && k < msg.count; ++k) latest_[k] = msg.q[static_cast<std::size_t>(k)];
          // A datagram without a grip: the sender has no aperture (any more), the gripper holds.
          latest_grip_ = msg.has_grip ? msg.grip : std::numeric_limits<double>::quiet_NaN();
          fresh_ = true;
          last_valid_time_ = now;
        }
        break;
    }
  }
  if (suit_tcp_) {
    std::span<const std::uint8_t> frame;
    for (int i = 0; i < config_.max_datagrams_per_cycle && suit_tcp_->next(now, frame); ++i) takeSuitFrame(frame, now);
  }
}

void ControlLoop::cycle(double now, double dt) {
  previous_command_ = command_;
  status_ = cycle::PipelineStatus{};
  const bool quiet = now - last_valid_time_ > config_.watchdog_timeout;
  const bool robot_lost = has_robot_ && !robot_ok_;
  // With a robot stream nothing starts before the robot's pose was accepted (docs/runtime.md).
  const bool pose_known = !has_robot_ || measured_time_ > -1e299;
  switch (state_) {
    case LoopState::Waiting:
    case LoopState::Holding:
      if (fresh_ && !quiet && !robot_lost && pose_known) {
        pipeline_.engage(command_);  // recovery always starts with a fresh engage ramp
        state_ = LoopState::Active;
      }
      break;
    case LoopState::RobotHolding:
    case LoopState::RobotStopping:
      // The robot is back: on as after a watchdog stop (fresh input re-engages).
      if (!robot_lost) state_ = state_ == LoopState::RobotHolding ? LoopState::Holding : LoopState::Stopping;
      break;
    case LoopState::Active:
    case LoopState::Stopping:
      break;
  }
  if (state_ == LoopState::Active && robot_lost) {
    ++summary_.robot_losses;
    state_ = config_.on_robot_loss == RobotLossPolicy::Stop ? LoopState::RobotStopping : LoopState::RobotHolding;
    if (state_ == LoopState::RobotStopping) ramp_.begin(last_velocity_, {last_requested_.data(), static_cast<std::size_t>(last_requested_.size())});
  } else if (state_ == LoopState::Active && quiet) {
    state_ = LoopState::Stopping;
    ++summary_.watchdog_stops;
    validator_.resetClock();
    ramp_.begin(last_velocity_, {last_requested_.data(), static_cast<std::size_t>(last_requested_.size())});
  } else if (state_ == LoopState::Stopping && fresh_ && !quiet && !robot_lost) {
    pipeline_.engage(command_);
    state_ = LoopState::Active;
  }
  if (state_ == LoopState::Active) {
    pipeline_.setAperture(latest_grip_);
    status_ = pipeline_.step(latest_, now - start_, dt, command_);
    if (status_.grip.mode == mapping::GripMode::HoldNoSource) ++summary_.grip_no_source;
    // What the stop ramp starts from if this was the last active cycle: the command's velocity and
    // what was asked of the safety layer (stop_ramp.hpp).
    last_velocity_ = (command_ - previous_command_) / dt;
    const std::span<const double> req = pipeline_.requestedStep();
    if (req.size() == static_cast<std::size_t>(last_requested_.size())) {
      for (Eigen::Index j = 0; j < last_requested_.size(); ++j) last_requested_[j] = req[static_cast<std::size_t>(j)] / dt;
    } else {
      last_requested_ = last_velocity_;
    }
  } else if (state_ == LoopState::Stopping || state_ == LoopState::RobotStopping) {
    // Every joint decelerates from the last command's velocity at stop_deceleration, never faster
    // than in the cycle before, and each step goes through the safety filter like any other
    // motion: coasting towards an obstacle the sensors see is slowed or stopped (docs/runtime.md).
    ramp_.next(command_, lower_, upper_, config_.stop_deceleration, dt, ramp_step_, ramp_max_step_);
    status_ = pipeline_.guard(ramp_step_, ramp_max_step_, now - start_, dt, command_);
    for (Eigen::Index j = 0; j < command_.size(); ++j) command_[j] = std::clamp(command_[j], lower_[j], upper_[j]);
    ramp_step_ = command_ - previous_command_;
    ramp_.observe(ramp_step_, dt);
    if (!ramp_.moving()) state_ = state_ == LoopState::RobotStopping ? LoopState::RobotHolding : LoopState::Holding;
  } else {
    status_.grip = pipeline_.holdGripper();
  }
  if (robot_lost && have_readings_ && state_ != LoopState::RobotStopping) {
    // The robot's readings are gone with it: the layer is blind, never free (it runs no cycle while
    // holding, so the loop says it).
    status_.safety = cycle::SafetyLevel::Blind;
    status_.blind_sensors = static_cast<int>(robot_readings_.size());
    status_.min_distance = -1.0;
  }
  for (Eigen::Index j = 0; j < command_.size(); ++j) {
    if (!(command_[j] >= lower_[j] && command_[j] <= upper_[j])) ++summary_.limit_violations;
  }
  fresh_ = false;
}

void ControlLoop::sendCommand(double now) {
  if (!link_->commanding()) return;
  // Nothing is commanded to a robot whose state has not been accepted: the command would be the
  // configured pose, not the arm's (docs/runtime.md, "Robot stream").
  if (has_robot_ && !(measured_time_ > -1e299)) return;
  RobotCommand c;
  c.t = now - start_;
  c.state = toString(state_);
  c.q = std::span<const double>(command_.data(), static_cast<std::size_t>(command_.size()));
  c.status = &status_;
  if (link_->send(c, now)) {
    ++summary_.commands_sent;
  } else {
    ++summary_.send_failures;
    summary_.last_send_errno = errno;  // for the end-of-run warning (reading errno allocates nothing)
  }
}

// One datagram per alarm event, for the buzzer or LED on the operator's arm at the place that
// matches the sensor (paper section 4; docs/runtime.md, "Alarm datagrams"). In the run's alarm
// session (its id, its start, a sequence from 1) and tagged with that session's key when a key is
// set, so that no recording of this or another run is taken again; allocation-free (the fixed tx
// buffer).
void ControlLoop::sendAlarms(double now) {
  if (!alarm_addr_) return;
  if (robot_alarm_ != RobotAlarm::None) {
    FixedWriter w(tx_);
    w.put("{\"type\":\"alarm\",\"session\":\"").put(alarms_->sessionHex()).put("\",\"run_start_us\":")
        .num(alarms_->runStartMicros()).put(",\"seq\":").num(alarms_->nextSeq()).put(",\"t\":").num(now - start_)
        .put(",\"event\":\"").put(robot_alarm_ == RobotAlarm::Raise ? "raise" : "clear")
        .put("\",\"level\":\"robot_lost\",\"site\":\"\",\"sensor\":-1,\"link\":\"").put(toString(link_->kind()))
        .put("\",\"distance\":-1}");
    robot_alarm_ = RobotAlarm::None;
    sendSigned(w.size(), *alarm_addr_, summary_.alarms_sent, Signer::Alarm);
  }
  for (const cycle::AlarmNotice& a : status_.alarms) {
    FixedWriter w(tx_);
    w.put("{\"type\":\"alarm\",\"session\":\"").put(alarms_->sessionHex()).put("\",\"run_start_us\":")
        .num(alarms_->runStartMicros()).put(",\"seq\":").num(alarms_->nextSeq()).put(",\"t\":").num(now - start_)
        .put(",\"event\":\"").put(a.raised ? "raise" : "clear").put("\",\"level\":\"").put(toString(a.level))
        .put("\",\"site\":\"").put(a.human_place).put("\",\"sensor\":").num(a.sensor).put(",\"link\":\"")
        .put(a.link).put("\",\"distance\":").num(a.distance).put("}");
    sendSigned(w.size(), *alarm_addr_, summary_.alarms_sent, Signer::Alarm);
  }
}

void ControlLoop::sendSigned(std::size_t len, const sockaddr_in& to, std::uint64_t& sent, Signer signer) {
  if (len == 0) {
    ++summary_.send_failures;
    summary_.last_send_errno = EMSGSIZE;
    return;
  }
  std::span<const std::uint8_t> out(reinterpret_cast<const std::uint8_t*>(tx_.data()), len);
  if (signer == Signer::Operator) {
    const std::size_t n = session_.sign(out, signed_tx_);
    out = std::span<const std::uint8_t>(signed_tx_.data(), n);
  } else if (signer == Signer::Alarm) {
    const std::size_t n = alarms_->seal(out, signed_tx_);  // the alarm session's key
    out = std::span<const std::uint8_t>(signed_tx_.data(), n);
  } else if (auth_) {
    const std::size_t n = auth_->sign(out, signed_tx_);
    out = std::span<const std::uint8_t>(signed_tx_.data(), n);
  }
  if (socket_.send(out, to)) {
    ++sent;
  } else {
    ++summary_.send_failures;
    summary_.last_send_errno = errno;  // for the end-of-run warning (reading errno allocates nothing)
  }
}

void ControlLoop::logCycle(double now) {
  CycleRecord r;
  r.t = now - start_;
  r.state = state_;
  r.nh = 7;
  r.ns = static_cast<std::uint8_t>(command_.size());
  for (int k = 0; k < 7; ++k) r.human[static_cast<std::size_t>(k)] = latest_[k];
  for (Eigen::Index j = 0; j < command_.size(); ++j) r.command[static_cast<std::size_t>(j)] = command_[j];
  const Eigen::VectorXd& mapped = pipeline_.mapped();
  for (Eigen::Index j = 0; j < command_.size(); ++j) {
    r.mapped[static_cast<std::size_t>(j)] = mapped.size() == command_.size() ? mapped[j] : command_[j];
  }
  r.status = status_;
  r.status.alarms = {};
  snapshot_.publish(r);
  if (!config_.log_path.empty() && !log_ring_->push(r)) ++summary_.log_dropped;
}

void ControlLoop::loggerMain() {
  std::ofstream out(config_.log_path);
  out << "# teleomap serve cycle log; angles [rad], distances [m], time [s]\n";
  out << "t,state";
  for (int k = 1; k <= 7; ++k) out << ",qh" << k;
  for (int j = 1; j <= pipeline_.slaveDof(); ++j) out << ",cmd" << j;
  out << ",safety,min_distance,engaging,clamped,limited,grip,grip_mode,aperture";
  for (int j = 1; j <= pipeline_.slaveDof(); ++j) out << ",map" << j;
  out << ",slowed\n";
  out.precision(9);
  CycleRecord r;
  auto drain = [&] {
    while (log_ring_->pop(r)) {
      out << r.t << ',' << toString(r.state);
      for (int k = 0; k < r.nh; ++k) out << ',' << r.human[static_cast<std::size_t>(k)];
      for (int j = 0; j < r.ns; ++j) out << ',' << r.command[static_cast<std::size_t>(j)];
      out << ',' << toString(r.status.safety) << ',';
      if (r.status.min_distance >= 0) out << r.status.min_distance;
      out << ',' << r.status.engaging << ',' << r.status.clamped << ',' << r.status.limited << ',';
      // grip: the gripper command (empty without a gripper); aperture: the operator's (empty: none).
      if (r.status.grip.mode != mapping::GripMode::None) out << r.status.grip.command;
      out << ',' << mapping::toString(r.status.grip.mode) << ',';
      if (r.status.grip.aperture >= 0) out << r.status.grip.aperture;
      // map: what the operator's motion maps to; cmd lags it where the speed limits act.
      for (int j = 0; j < r.ns; ++j) out << ',' << r.mapped[static_cast<std::size_t>(j)];
      // slowed: the joints (1-based, '+'-joined) the sensors slowed this cycle; empty: none.
      out << ',';
      bool first_slowed = true;
      for (int j = 0; j < std::min<int>(r.ns, 32); ++j) {
        if ((r.status.slowed_joints >> j & 1u) == 0) continue;
        if (!first_slowed) out << '+';
        out << j + 1;
        first_slowed = false;
      }
      out << '\n';
    }
  };
  while (!logger_stop_.load()) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  drain();
  // A write error (a full disk) is reported, never ignored (issue 22 item 12). The loop has
  // joined or is joining this thread; it reads the field only after the join.
  out.close();
  if (!out) summary_.log_error = errno != 0 ? std::strerror(errno) : "write failed";
}

std::size_t ControlLoop::formatStatus(std::span<char> out, std::optional<std::uint64_t> reply_to) const {
  FixedWriter w(out);
  const CycleStats& s = summary_.stats;
  w.put("{\"type\":\"status\",");
  if (reply_to) w.put("\"seq\":").num(*reply_to).put(",");
  w.put("\"state\":\"").put(toString(state_)).put("\",\"rate_hz\":").num(config_.rate)
      .put(",\"max_rate_hz\":").num(max_rate_).put(",\"cycles\":").num(s.cycles)
      .put(",\"input_cycles\":").num(s.input_cycles).put(",\"overruns\":").num(s.overruns)
      .put(",\"compute_us\":{\"p50\":").num(s.compute.percentile(0.5) * 1e6)
      .put(",\"p99\":").num(s.compute.percentile(0.99) * 1e6).put(",\"max\":").num(s.compute.max() * 1e6)
      .put("},\"jitter_us\":{\"p50\":").num(s.jitter.percentile(0.5) * 1e6)
      .put(",\"p99\":").num(s.jitter.percentile(0.99) * 1e6).put(",\"max\":").num(s.jitter.max() * 1e6)
      .put("},\"input\":{");
  for (std::size_t v = 0; v < kVerdictCount; ++v) {
    if (v > 0) w.put(",");
    w.put("\"").put(toString(static_cast<Verdict>(v))).put("\":").num(summary_.input.by_verdict[v]);
  }
  w.put("},\"commands_sent\":").num(summary_.commands_sent).put(",\"alarms_sent\":").num(summary_.alarms_sent)
      .put(",\"send_failures\":").num(summary_.send_failures)
      .put(",\"watchdog_stops\":").num(summary_.watchdog_stops)
      .put(",\"log_dropped\":").num(summary_.log_dropped).put(",\"sessions\":").num(summary_.sessions)
      .put(",\"limit_violations\":").num(summary_.limit_violations)
      .put(",\"grip_no_source\":").num(summary_.grip_no_source)
      .put(",\"safety\":\"").put(toString(status_.safety)).put("\",\"blind_sensors\":").num(status_.blind_sensors);
  if (has_robot_) {
    const RobotLinkStatus ls = link_->status();
    w.put(",\"robot\":{\"link\":\"").put(robot_ok_ ? "ok" : (robot_last_valid_ < -1e299 ? "waiting" : "lost"))
        .put("\",\"kind\":\"").put(toString(link_->kind())).put("\",\"connected\":").put(ls.connected ? "true" : "false")
        .put(",\"reason\":\"").put(ls.reason).put("\",\"drops\":").num(ls.drops)
        .put(",\"losses\":").num(summary_.robot_losses).put(",\"sessions\":").num(summary_.robot_sessions)
        .put(",\"readings\":").num(summary_.robot_readings)
        .put(",\"readings_ignored\":").num(summary_.robot_readings_ignored).put(",\"input\":{");
    for (std::size_t v = 0; v < kVerdictCount; ++v) {
      if (v > 0) w.put(",");
      w.put("\"").put(toString(static_cast<Verdict>(v))).put("\":").num(summary_.robot.by_verdict[v]);
    }
    w.put("}}");
  }
  if (config_.suit) {  // the suit decoder's outcomes by reason
    w.put(",\"suit\":{\"format\":\"").put(toString(config_.suit->format())).put("\",\"calibrations\":")
        .num(config_.suit->calibrations());
    if (config_.suit->autoCalibrationEnabled()) {  // searching, or the posture found (or none)
      const io::HeldPosture& a = config_.suit->autoCalibration();
      w.put(",\"auto_calibration\":\"").put(a.found ? io::toString(a.posture) : a.searched_all ? "none" : "searching").put("\"");
    }
    for (std::size_t e = 0; e < kSuitErrorCount; ++e) {
      w.put(",\"").put(toString(static_cast<SuitError>(e))).put("\":").num(config_.suit->counters().by_reason[e]);
    }
    if (suit_tcp_) {
      w.put(",\"tcp\":{\"connected\":").put(suit_tcp_->connected() ? "true" : "false").put(",\"connections\":")
          .num(suit_tcp_->connections()).put(",\"drops\":").num(suit_tcp_->drops()).put(",\"skipped_bytes\":")
          .num(suit_tcp_->skippedBytes()).put("}");
    }
    w.put("}");
  }
  w.put("}");
  return w.size();
}

void ControlLoop::run(const std::atomic<bool>& stop) {
  start();
  cycles(stop);
  finish();
}

void ControlLoop::start() {
  if (!config_.log_path.empty() && !logger_.joinable()) logger_ = std::thread([this] { loggerMain(); });
  start_ = monotonicSeconds();
  if (alarms_) alarms_->begin();  // the alarms' `t` counts from here, on the real-time clock from its start
  link_->begin();  // the commands' too
}

// The loop's schedule (docs/runtime.md, "The loop"): a cycle on a fixed grid every period, and,
// between grid deadlines, one at once for a fresh operator datagram (polling the operator's socket
// until the deadline) but never sooner than 1/max_rate after the last cycle; after such a cycle the
// grid restarts from it. Each cycle's dt is the real time since the last one (at most four
// periods, at least 1/max_rate), so the velocity limits hold at any cycle rate.
void ControlLoop::cycles(const std::atomic<bool>& stop) {
  const double period = 1.0 / config_.rate;
  const double min_spacing = 1.0 / max_rate_;
  // The kernel's default 50 us timer slack would add itself to every wake-up (this thread only).
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  // A shared machine's other work delays a normally scheduled thread's wake-up by milliseconds at
  // times; a real-time priority makes the loop preempt it (docs/runtime.md, "Latency").
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  pthread_getschedparam(pthread_self(), &old_policy, &old_param);
  if (config_.realtime_priority > 0) {
    sched_param sp{};
    sp.sched_priority = config_.realtime_priority;
    summary_.realtime = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  }
  double scheduled = monotonicSeconds();
  double last = scheduled - period;
  bool input_woken = false;
  while (!stop.load(std::memory_order_relaxed)) {
    const double wake = monotonicSeconds();
    if (input_woken) {
      ++summary_.stats.input_cycles;
    } else {
      summary_.stats.jitter.record(std::abs(wake - scheduled));
    }
    // Real elapsed time, so that a late cycle catches up within the velocity limits; at most four
    // periods, so that after a stall (an overrun) the command still moves by a bounded step.
    const double dt = std::clamp(wake - last, 1e-6, 4.0 * period);
    last = wake;
    drainInput(wake);
    drainRobot(wake);
    prepareFeedback(wake);
    cycle(wake, dt);
    sendCommand(wake);
    sendAlarms(wake);
    logCycle(wake);
    summary_.input = validator_.counters();
    if (robot_validator_) summary_.robot = robot_validator_->counters();
    ++summary_.stats.cycles;
    const double done = monotonicSeconds();
    summary_.stats.compute.record(done - wake);
    if (config_.duration > 0.0 && done - start_ >= config_.duration) break;
    if (config_.replay != nullptr && replay_index_ >= config_.replay->size() &&
        state_ == LoopState::Holding) {
      break;  // the recording is over and the slave has come to rest
    }
    scheduled = input_woken ? wake + period : scheduled + period;
    if (done > scheduled) {
      ++summary_.stats.overruns;
      while (scheduled < done) scheduled += period;  // skip missed periods, stay on the grid
    }
    input_woken = waitNext(scheduled, wake + min_spacing, min_spacing);
  }
  if (summary_.realtime) pthread_setschedparam(pthread_self(), old_policy, &old_param);
}

bool ControlLoop::waitNext(double& scheduled, double earliest, double min_spacing) {
  if (!wake_on_input_) {
    sleepUntil(scheduled);
    return false;
  }
  // The bound holds for the grid's cycles too: one due right after a late one waits.
  scheduled = std::max(scheduled, earliest);
  for (;;) {
    double now = monotonicSeconds();
    if (now >= scheduled) return false;
    // The operator's socket, and the suit's TCP stream when it is connected (fd -1: ignored).
    pollfd p[2] = {{socket_.fd(), POLLIN, 0}, {suit_tcp_ ? suit_tcp_->fd() : -1, POLLIN, 0}};
    const double wait = scheduled - now;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(wait);
    ts.tv_nsec = static_cast<long>((wait - static_cast<double>(ts.tv_sec)) * 1e9);
    if (ppoll(p, 2, &ts, nullptr) <= 0) continue;  // the deadline (or a signal): checked above
    // The rate bound: nothing, not even a drain, before `earliest` (a flood waits here).
    if (monotonicSeconds() < earliest) sleepUntil(std::min(earliest, scheduled));
    now = monotonicSeconds();
    if (now >= scheduled) return false;  // the grid's cycle drains it
    drainInput(now);
    if (fresh_) return true;
    // Garbage, a duplicate, a status request: answered, no cycle; drained again no sooner than
    // a cycle could run, so that a flood of them costs at most max_rate drains per second.
    earliest = now + min_spacing;
  }
}

void ControlLoop::finish() {
  link_->stop(monotonicSeconds());
  logger_stop_ = true;
  if (logger_.joinable()) logger_.join();
  summary_.input = validator_.counters();
  if (robot_validator_) summary_.robot = robot_validator_->counters();
}

}  // namespace teleomap::runtime
