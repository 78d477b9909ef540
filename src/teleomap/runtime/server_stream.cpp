#include "teleomap/runtime/server_stream.hpp"

#include <sodium.h>
#include <time.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "json_cursor.hpp"

namespace teleomap::runtime {

std::string_view contextOf(StreamKind kind) {
  return kind == StreamKind::Alarms ? "teleomap alarms v1" : "teleomap commands v1";
}

std::string_view datagramType(StreamKind kind) { return kind == StreamKind::Alarms ? "alarm" : "command"; }

AuthKey deriveStreamKey(const AuthKey& psk, StreamKind kind, const Nonce& session_id) {
  const std::string_view context = contextOf(kind);
  std::array<std::uint8_t, 64> msg{};
  static_assert(sizeof "teleomap commands v1" - 1 + kNonceBytes <= 64);
  std::memcpy(msg.data(), context.data(), context.size());
  std::memcpy(msg.data() + context.size(), session_id.data(), kNonceBytes);
  AuthKey k{};
  crypto_generichash(k.data(), k.size(), msg.data(), context.size() + kNonceBytes, psk.data(), psk.size());
  return k;
}

double unixSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

StreamSender::StreamSender(StreamKind kind, const std::optional<AuthKey>& psk) : kind_(kind) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  randombytes_buf(id_.data(), id_.size());
  nonceToHex(id_, hex_);
  if (psk) auth_.emplace(deriveStreamKey(*psk, kind, id_));
  begin();
}

void StreamSender::begin() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  start_us_ = static_cast<std::int64_t>(ts.tv_sec) * 1000000 + static_cast<std::int64_t>(ts.tv_nsec / 1000);
}

std::size_t StreamSender::seal(std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) const {
  if (auth_) return auth_->sign(payload, out);
  if (out.size() < payload.size()) return 0;
  std::memmove(out.data(), payload.data(), payload.size());
  return payload.size();
}

std::string_view toString(StreamVerdict v) {
  switch (v) {
    case StreamVerdict::Accepted: return "accepted";
    case StreamVerdict::NewSession: return "new_session";
    case StreamVerdict::BadAuth: return "bad_auth";
    case StreamVerdict::Malformed: return "malformed";
    case StreamVerdict::Replayed: return "replayed";
    case StreamVerdict::OldSession: return "old_session";
    case StreamVerdict::Stale: return "stale";
  }
  return "unknown";
}

StreamReceiver::StreamReceiver(StreamKind kind, const std::optional<AuthKey>& psk, double max_age)
    : kind_(kind), psk_(psk), max_age_(max_age) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  if (!(max_age >= 0.0 && std::isfinite(max_age))) throw std::invalid_argument("stream receiver: max_age must be >= 0");
}

StreamVerdict StreamReceiver::accept(std::span<const std::uint8_t> datagram, double now_unix, StreamHeader& header,
                                     const std::function<bool(std::span<const std::uint8_t>)>& body) {
  const StreamVerdict v = judge(datagram, now_unix, header, body);
  ++counts_[static_cast<std::size_t>(v)];
  return v;
}

StreamVerdict StreamReceiver::judge(std::span<const std::uint8_t> datagram, double now_unix, StreamHeader& h,
                                    const std::function<bool(std::span<const std::uint8_t>)>& body) {
  std::span<const std::uint8_t> payload = datagram;
  if (psk_) {
    if (datagram.size() <= kAuthTagBytes) return StreamVerdict::BadAuth;
    payload = datagram.first(datagram.size() - kAuthTagBytes);
  }
  // The session id is read before the tag is checked: the key to check it with depends on it.
  const auto j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return psk_ ? StreamVerdict::BadAuth : StreamVerdict::Malformed;
  const auto session = j.find("session");
  Nonce id{};
  if (session == j.end() || !session->is_string() || !detail::hexBytes(session->get<std::string>(), id)) {
    return psk_ ? StreamVerdict::BadAuth : StreamVerdict::Malformed;  // e.g. an old-style datagram
  }
  if (psk_) {
    const Authenticator a(deriveStreamKey(*psk_, kind_, id));
    std::span<const std::uint8_t> checked;
    if (!a.verify(datagram, checked)) return StreamVerdict::BadAuth;
  }
  // Authentic (with a key): the fields are the server's.
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string() || type->get<std::string>() != datagramType(kind_) ||
      !j.contains("run_start_us") || !j["run_start_us"].is_number_integer() || !j.contains("seq") ||
      !j["seq"].is_number_unsigned() || !j.contains("t") || !j["t"].is_number()) {
    return StreamVerdict::Malformed;
  }
  h.session = id;
  h.run_start_us = j["run_start_us"].get<std::int64_t>();
  h.seq = j["seq"].get<std::uint64_t>();
  h.t = j["t"].get<double>();
  h.payload = payload;
  if (body && !body(payload)) return StreamVerdict::Malformed;
  if (max_age_ > 0.0) {
    const double sent = 1e-6 * static_cast<double>(h.run_start_us) + h.t;
    if (!(std::abs(now_unix - sent) <= max_age_)) return StreamVerdict::Stale;
  }
  const bool same = following_ && sodium_memcmp(id.data(), session_.data(), kNonceBytes) == 0;
  if (same) {
    if (h.seq <= last_seq_) return StreamVerdict::Replayed;
    last_seq_ = h.seq;
    return StreamVerdict::Accepted;
  }
  // Another session: a newer run replaces the one followed, an older (or as old) one is a recording.
  if (following_ && h.run_start_us <= start_us_) return StreamVerdict::OldSession;
  following_ = true;
  session_ = id;
  start_us_ = h.run_start_us;
  last_seq_ = h.seq;
  return StreamVerdict::NewSession;
}

}  // namespace teleomap::runtime
