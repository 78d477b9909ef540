// The control loop's I/O (control_loop.cpp is the loop itself): the operator's datagrams and the
// suit's frames in, the robot's states in and the feedback the pipeline sees, the command and the
// alarm datagrams out, the cycle log and the status reply.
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

using detail::FixedWriter;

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

}  // namespace teleomap::runtime
