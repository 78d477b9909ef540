#pragma once
// The alarm stream's sessions (server -> the operator's wearable; docs/runtime.md, "Alarm
// datagrams"). The stream is one-way, so the server alone opens its session: a fresh random id per
// run and the run's start time (the server's real-time clock, microseconds since the Unix epoch),
// in every datagram next to a sequence number from 1. With a pre-shared key K each datagram is
// tagged with the session's key
//     Ka = BLAKE2b-256(key = K, "teleomap alarms v1" || session id)
// (libsodium crypto_generichash; a key no other stream uses). The receiver verifies the tag under
// the key of the id the datagram names, takes a datagram once and only after the older ones of its
// session (seq strictly increasing), and follows only the newest session: one that started no later
// than the session it follows is an old run (a recording) and refused. Optionally (max_age) it also
// refuses datagrams older than its own clock by more than max_age, which covers a receiver that
// restarted and follows nothing yet.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/session.hpp"

namespace teleomap::runtime {

/// The key of one alarm session.
AuthKey deriveAlarmKey(const AuthKey& psk, const Nonce& session_id);

/// The real-time clock (CLOCK_REALTIME) [s since the Unix epoch]: alarm sessions are ordered by it.
double unixSeconds();

/// The server's side: a fresh session per object (one per run). Allocation-free after construction.
class AlarmSender {
 public:
  /// A fresh random session id; the run's start is taken now (begin() takes it again).
  explicit AlarmSender(const std::optional<AuthKey>& psk);
  /// The run starts now: its start time (the one the datagrams' `t` counts from).
  void begin();
  const Nonce& sessionId() const { return id_; }
  /// The session id as 32 hex characters.
  std::string_view sessionHex() const { return {hex_.data(), hex_.size()}; }
  std::int64_t runStartMicros() const { return start_us_; }
  /// The next datagram's sequence number: 1, 2, ...
  std::uint64_t nextSeq() { return ++seq_; }
  /// payload || tag (the session's key) into `out`, a copy without a key; 0 if `out` is too small.
  std::size_t seal(std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) const;

 private:
  std::optional<Authenticator> auth_;
  Nonce id_{};
  std::array<char, 2 * kNonceBytes> hex_{};
  std::int64_t start_us_ = 0;
  std::uint64_t seq_ = 0;
};

enum class AlarmVerdict : std::uint8_t {
  Accepted,    // the next datagram of the session followed
  NewSession,  // accepted, the first one followed of its session (the first heard, or newer: a server restart)
  BadAuth,     // no valid tag under the key of the session it names
  Malformed,   // not an alarm datagram of this protocol
  Replayed,    // seq not above the session's last: a duplicate or an older datagram
  OldSession,  // a session that started no later than the one followed: a recording of an old run
  Stale,       // older (or newer) by the receiver's clock than max_age allows
};
inline constexpr std::size_t kAlarmVerdictCount = 7;
std::string_view toString(AlarmVerdict v);

/// One alarm event as received.
struct AlarmEvent {
  Nonce session{};
  std::int64_t run_start_us = 0;
  std::uint64_t seq = 0;
  double t = 0.0;          // [s] since the run's start
  bool raised = true;      // false: cleared
  std::string level;       // "caution" | "stop"
  std::string site;        // the place on the operator's arm
  std::string link;
  int sensor = -1;
  double distance = 0.0;   // [m]
};

/// The wearable's side (not real-time: it parses with nlohmann-json).
class AlarmReceiver {
 public:
  /// max_age [s]: 0 = no clock check (the clocks of server and wearable need not agree); > 0:
  /// refuse datagrams whose send time (run start + t) differs from `now` by more than that.
  explicit AlarmReceiver(const std::optional<AuthKey>& psk, double max_age = 0.0);
  /// Check one datagram at `now_unix` (unixSeconds()); the event is filled when accepted.
  AlarmVerdict accept(std::span<const std::uint8_t> datagram, double now_unix, AlarmEvent& event);
  bool following() const { return following_; }
  const Nonce& session() const { return session_; }
  std::uint64_t count(AlarmVerdict v) const { return counts_[static_cast<std::size_t>(v)]; }

 private:
  AlarmVerdict judge(std::span<const std::uint8_t> datagram, double now_unix, AlarmEvent& event);
  std::optional<AuthKey> psk_;
  double max_age_ = 0.0;
  bool following_ = false;
  Nonce session_{};
  std::int64_t start_us_ = 0;
  std::uint64_t last_seq_ = 0;
  std::array<std::uint64_t, kAlarmVerdictCount> counts_{};
};

}  // namespace teleomap::runtime
