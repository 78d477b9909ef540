#include "teleomap/runtime/alarm_stream.hpp"

#include <sodium.h>
#include <time.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace teleomap::runtime {

namespace {

constexpr std::string_view kContext = "teleomap alarms v1";

bool hexNonce(std::string_view s, Nonce& out) {
  if (s.size() != 2 * kNonceBytes) return false;
  auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < kNonceBytes; ++i) {
    const int hi = digit(s[2 * i]), lo = digit(s[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return true;
}

}  // namespace

AuthKey deriveAlarmKey(const AuthKey& psk, const Nonce& session_id) {
  std::array<std::uint8_t, kContext.size() + kNonceBytes> msg{};
  std::memcpy(msg.data(), kContext.data(), kContext.size());
  std::memcpy(msg.data() + kContext.size(), session_id.data(), kNonceBytes);
  AuthKey k{};
  crypto_generichash(k.data(), k.size(), msg.data(), msg.size(), psk.data(), psk.size());
  return k;
}

double unixSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

AlarmSender::AlarmSender(const std::optional<AuthKey>& psk) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  randombytes_buf(id_.data(), id_.size());
  nonceToHex(id_, hex_);
  if (psk) auth_.emplace(deriveAlarmKey(*psk, id_));
  begin();
}

void AlarmSender::begin() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  start_us_ = static_cast<std::int64_t>(ts.tv_sec) * 1000000 + static_cast<std::int64_t>(ts.tv_nsec / 1000);
}

std::size_t AlarmSender::seal(std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) const {
  if (auth_) return auth_->sign(payload, out);
  if (out.size() < payload.size()) return 0;
  std::memmove(out.data(), payload.data(), payload.size());
  return payload.size();
}

std::string_view toString(AlarmVerdict v) {
  switch (v) {
    case AlarmVerdict::Accepted: return "accepted";
    case AlarmVerdict::NewSession: return "new_session";
    case AlarmVerdict::BadAuth: return "bad_auth";
    case AlarmVerdict::Malformed: return "malformed";
    case AlarmVerdict::Replayed: return "replayed";
    case AlarmVerdict::OldSession: return "old_session";
    case AlarmVerdict::Stale: return "stale";
  }
  return "unknown";
}

AlarmReceiver::AlarmReceiver(const std::optional<AuthKey>& psk, double max_age) : psk_(psk), max_age_(max_age) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  if (!(max_age >= 0.0 && std::isfinite(max_age))) throw std::invalid_argument("alarm receiver: max_age must be >= 0");
}

AlarmVerdict AlarmReceiver::accept(std::span<const std::uint8_t> datagram, double now_unix, AlarmEvent& event) {
  const AlarmVerdict v = judge(datagram, now_unix, event);
  ++counts_[static_cast<std::size_t>(v)];
  return v;
}

AlarmVerdict AlarmReceiver::judge(std::span<const std::uint8_t> datagram, double now_unix, AlarmEvent& e) {
  std::span<const std::uint8_t> payload = datagram;
  if (psk_) {
    if (datagram.size() <= kAuthTagBytes) return AlarmVerdict::BadAuth;
    payload = datagram.first(datagram.size() - kAuthTagBytes);
  }
  // The session id is read before the tag is checked: the key to check it with depends on it.
  const auto j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return psk_ ? AlarmVerdict::BadAuth : AlarmVerdict::Malformed;
  const auto session = j.find("session");
  Nonce id{};
  if (session == j.end() || !session->is_string() || !hexNonce(session->get<std::string>(), id)) {
    return psk_ ? AlarmVerdict::BadAuth : AlarmVerdict::Malformed;  // e.g. an old-style datagram
  }
  if (psk_) {
    const Authenticator a(deriveAlarmKey(*psk_, id));
    std::span<const std::uint8_t> checked;
    if (!a.verify(datagram, checked)) return AlarmVerdict::BadAuth;
  }
  // Authentic (with a key): the fields are the server's.
  const auto num = [&](const char* k) { return j.contains(k) && j[k].is_number(); };
  const auto str = [&](const char* k) { return j.contains(k) && j[k].is_string(); };
  if (j.value("type", "") != "alarm" || !j.contains("run_start_us") || !j["run_start_us"].is_number_integer() ||
      !j.contains("seq") || !j["seq"].is_number_unsigned() || !num("t") || !str("event") || !str("level") ||
      !str("site") || !str("link") || !j.contains("sensor") || !j["sensor"].is_number_integer() || !num("distance")) {
    return AlarmVerdict::Malformed;
  }
  e.session = id;
  e.run_start_us = j["run_start_us"].get<std::int64_t>();
  e.seq = j["seq"].get<std::uint64_t>();
  e.t = j["t"].get<double>();
  const std::string event = j["event"].get<std::string>();
  if (event != "raise" && event != "clear") return AlarmVerdict::Malformed;
  e.raised = event == "raise";
  e.level = j["level"].get<std::string>();
  e.site = j["site"].get<std::string>();
  e.link = j["link"].get<std::string>();
  e.sensor = j["sensor"].get<int>();
  e.distance = j["distance"].get<double>();
  if (max_age_ > 0.0) {
    const double sent = 1e-6 * static_cast<double>(e.run_start_us) + e.t;
    if (!(std::abs(now_unix - sent) <= max_age_)) return AlarmVerdict::Stale;
  }
  const bool same = following_ && sodium_memcmp(id.data(), session_.data(), kNonceBytes) == 0;
  if (same) {
    if (e.seq <= last_seq_) return AlarmVerdict::Replayed;
    last_seq_ = e.seq;
    return AlarmVerdict::Accepted;
  }
  // Another session: a newer run replaces the one followed, an older (or as old) one is a recording.
  if (following_ && e.run_start_us <= start_us_) return AlarmVerdict::OldSession;
  following_ = true;
  session_ = id;
  start_us_ = e.run_start_us;
  last_seq_ = e.seq;
  return AlarmVerdict::NewSession;
}

}  // namespace teleomap::runtime
