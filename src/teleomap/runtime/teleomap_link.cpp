#include "teleomap/runtime/teleomap_link.hpp"

#include <cstring>

#include "fixed_writer.hpp"
#include "teleomap/core/error.hpp"

namespace teleomap::runtime {

TeleomapLink::TeleomapLink(std::optional<Endpoint> listen, std::optional<Endpoint> send_to)
    : listen_(std::move(listen)), send_to_(std::move(send_to)) {
  // Port 0 is where one binds, never where one sends: every sendto would fail (issue 22).
  if (send_to_ && send_to_->port == 0) throw InputError("--send: port 0 is no destination");
}

void TeleomapLink::connect(const RobotLinkSetup& setup) {
  if (send_to_) {
    send_addr_ = toSockaddr(*send_to_);
    commands_.emplace(setup.key);
  }
  if (listen_) {
    session_.emplace(setup.key);
    socket_.bind(*listen_);
  }
}

void TeleomapLink::begin() {
  if (commands_) commands_->begin();  // the commands' `t` counts from here
}

std::uint16_t TeleomapLink::localPort() const { return listen_ ? socket_.boundPort() : 0; }

RobotLinkStatus TeleomapLink::status() const {
  RobotLinkStatus s;
  s.connected = true;
  s.sessions = session_ ? session_->sessions() : 0;
  return s;
}

// The same sessions and checks as the operator's stream (docs/runtime.md, "Robot stream").
LinkEvent TeleomapLink::read(double, RobotMessage& m) {
  if (!session_) return {};
  sockaddr_in from{};
  bool truncated = false;
  const long n = socket_.receive(rx_, from, truncated);
  if (n < 0) return {};
  if (truncated || static_cast<std::size_t>(n) > kMaxRobotDatagram + (session_->keyed() ? kAuthTagBytes : 0)) {
    return {LinkEventKind::Rejected, Verdict::Malformed};
  }
  std::span<const std::uint8_t> payload(rx_.data(), static_cast<std::size_t>(n));
  const TagKey tag = session_->verify(payload, payload);
  if (tag == TagKey::None) return {LinkEventKind::Rejected, Verdict::BadAuth};
  const bool fresh = tag == TagKey::Pending;  // a new session's first datagram
  const DecodeError err = decodeRobotState(payload, m);
  if (err != DecodeError::None) {
    return {LinkEventKind::Rejected, err == DecodeError::NotFinite ? Verdict::NotFinite : Verdict::Malformed, fresh};
  }
  if (m.kind == RobotMessageKind::Hello) {
    if (tag != TagKey::Psk && tag != TagKey::Unkeyed) return {LinkEventKind::Rejected, Verdict::Malformed, fresh};
    Nonce nonce{};
    std::memcpy(nonce.data(), m.nonce.data(), nonce.size());
    const std::size_t len = session_->welcome(nonce, signed_tx_);
    if (len > 0) socket_.send({signed_tx_.data(), len}, from);
    // Without a key a hello starts the session at once.
    return {LinkEventKind::Handled, Verdict::Accepted, fresh || tag == TagKey::Unkeyed};
  }
  if (tag == TagKey::Psk) return {LinkEventKind::Rejected, Verdict::NoSession, fresh};
  return {LinkEventKind::State, Verdict::Accepted, fresh};
}

bool TeleomapLink::send(const RobotCommand& c, double) {
  if (!send_addr_ || c.status == nullptr) return true;
  const cycle::PipelineStatus& st = *c.status;
  detail::FixedWriter w(tx_);
  // In the run's command session (docs/runtime.md, "Command datagrams"), like the alarms.
  w.put("{\"type\":\"command\",\"session\":\"").put(commands_->sessionHex()).put("\",\"run_start_us\":")
      .num(commands_->runStartMicros()).put(",\"seq\":").num(commands_->nextSeq()).put(",\"t\":").num(c.t)
      .put(",\"state\":\"").put(c.state).put("\",\"q\":[");
  for (std::size_t j = 0; j < c.q.size(); ++j) {
    if (j > 0) w.put(",");
    w.num(c.q[j]);
  }
  w.put("],\"safety\":\"").put(toString(st.safety)).put("\",\"min_distance\":");
  if (st.min_distance >= 0.0) {
    w.num(st.min_distance);
  } else {
    w.put("null");
  }
  w.put(",\"engaging\":").put(st.engaging ? "true" : "false");
  w.put(",\"clamped\":").put(st.clamped ? "true" : "false");
  w.put(",\"limited\":").put(st.limited ? "true" : "false");
  if (st.grip.mode != mapping::GripMode::None) {
    w.put(",\"grip\":").num(st.grip.command).put(",\"grip_mode\":\"").put(mapping::toString(st.grip.mode)).put("\"");
  }
  w.put(",\"alarms\":[");
  // The command is sent in every cycle whatever the alarms: those that do not fit in the datagram
  // are left out and counted (a whole rig going blind raises an alarm per sensor in one cycle;
  // before, such a command did not fit and was not sent at all). The wearable gets every alarm
  // (one datagram each).
  constexpr std::size_t kTail = 48;  // room kept for `],"alarms_omitted":N}`
  std::size_t omitted = 0;
  bool first = true;
  for (const cycle::AlarmNotice& a : st.alarms) {
    detail::FixedWriter e(alarm_tx_);
    if (!first) e.put(",");
    e.put("{\"t\":").num(a.t).put(",\"level\":\"").put(toString(a.level)).put("\",\"event\":\"")
        .put(a.raised ? "raise" : "clear").put("\",\"sensor\":").num(a.sensor).put(",\"link\":\"")
        .put(a.link).put("\",\"distance\":").num(a.distance).put(",\"human_place\":\"")
        .put(a.human_place).put("\"}");
    if (e.ok() && e.size() + kTail <= w.room()) {
      w.put({alarm_tx_.data(), e.size()});
      first = false;
    } else {
      ++omitted;
    }
  }
  w.put("]");
  if (omitted > 0) w.put(",\"alarms_omitted\":").num(omitted);
  w.put("}");
  const std::size_t len = w.size();
  if (len == 0) {
    errno = EMSGSIZE;
    return false;
  }
  const std::span<const std::uint8_t> out(reinterpret_cast<const std::uint8_t*>(tx_.data()), len);
  // The robot's session key once it opened one; before, the command session's key (a copy without
  // a key), never K itself, so that no recorded run's commands verify as this run's.
  const std::size_t n = session_ && session_->established() ? session_->sign(out, signed_tx_)
                                                            : commands_->seal(out, signed_tx_);
  if (n == 0) {
    errno = EMSGSIZE;
    return false;
  }
  return socket_.send({signed_tx_.data(), n}, *send_addr_);
}

}  // namespace teleomap::runtime
