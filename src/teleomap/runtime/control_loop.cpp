// The fixed-rate control loop of `teleomap serve`: its set-up, the cycle and the schedule. Its I/O
// (datagrams in and out, the robot's states, the log) is control_loop_io.cpp.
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


ControlLoop::~ControlLoop() {
  logger_stop_ = true;
  if (logger_.joinable()) logger_.join();
}

std::uint16_t ControlLoop::listenPort() const { return socket_.boundPort(); }

std::uint16_t ControlLoop::robotPort() const { return has_robot_ ? link_->localPort() : 0; }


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
