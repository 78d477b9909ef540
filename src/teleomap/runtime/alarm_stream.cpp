#include "teleomap/runtime/alarm_stream.hpp"

#include <nlohmann/json.hpp>

namespace teleomap::runtime {

AuthKey deriveAlarmKey(const AuthKey& psk, const Nonce& session_id) {
  return deriveStreamKey(psk, StreamKind::Alarms, session_id);
}

AlarmReceiver::AlarmReceiver(const std::optional<AuthKey>& psk, double max_age)
    : stream_(StreamKind::Alarms, psk, max_age) {}

AlarmVerdict AlarmReceiver::accept(std::span<const std::uint8_t> datagram, double now_unix, AlarmEvent& e) {
  // The alarm's own fields, checked before the session takes the datagram.
  const auto body = [&e](std::span<const std::uint8_t> payload) {
    const auto j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
    const auto num = [&](const char* k) { return j.contains(k) && j[k].is_number(); };
    const auto str = [&](const char* k) { return j.contains(k) && j[k].is_string(); };
    if (!str("event") || !str("level") || !str("site") || !str("link") || !j.contains("sensor") ||
        !j["sensor"].is_number_integer() || !num("distance")) {
      return false;
    }
    const std::string event = j["event"].get<std::string>();
    if (event != "raise" && event != "clear") return false;
    e.raised = event == "raise";
    e.level = j["level"].get<std::string>();
    e.site = j["site"].get<std::string>();
    e.link = j["link"].get<std::string>();
    e.sensor = j["sensor"].get<int>();
    e.distance = j["distance"].get<double>();
    return true;
  };
  StreamHeader h;
  const AlarmVerdict v = stream_.accept(datagram, now_unix, h, body);
  e.session = h.session;
  e.run_start_us = h.run_start_us;
  e.seq = h.seq;
  e.t = h.t;
  return v;
}

}  // namespace teleomap::runtime
