// Example 02: the operator's wearable. Receives the alarm datagrams of `teleomap serve
// --alarms-to` and prints what a vibration motor at that place on the operator's arm would do
// (paper section 4: "alarm devices at the places of the operator's arm that match the sensors").
//
//   02_alarm_receiver --listen 47003 [--key FILE] [--seconds S] &
//   teleomap serve kite --table lingxi5_table1 --scene fig8b_wall --alarms-to 127.0.0.1:47003
//
// One motor per place ("forearm, distal, left"): caution -> pulses at 50 % (5 Hz), stop ->
// continuous at 100 %, clear -> off. With --key, datagrams without a valid tag are refused and
// counted. Prints one line per event and, at the end, the motors still on.
#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/udp.hpp"

namespace tr = teleomap::runtime;

int main(int argc, char** argv) {
  int port = 47003;
  double seconds = 0.0;  // 0 = until killed
  std::string key_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      fmt::print(stderr, "{}: needs a value (options: --listen PORT, --key FILE, --seconds S)\n", a);
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--listen") port = std::atoi(v.c_str());
    else if (a == "--key") key_file = v;
    else if (a == "--seconds") seconds = std::atof(v.c_str());
    else {
      fmt::print(stderr, "unknown option {}\n", a);
      return 2;
    }
  }
  if (port < 0 || port > 65535 || !(seconds >= 0)) {
    fmt::print(stderr, "--listen must be a port in [0, 65535], --seconds >= 0\n");
    return 2;
  }
  try {
    tr::UdpSocket sock;
    sock.bind({"127.0.0.1", static_cast<std::uint16_t>(port)});
    fmt::print("listening on 127.0.0.1:{}\n", sock.boundPort());
    std::fflush(stdout);
    std::optional<tr::Authenticator> auth;
    if (!key_file.empty()) auth.emplace(tr::loadAuthKey(key_file));
    std::map<std::string, std::string> motors;  // place -> what its motor does now
    std::array<std::uint8_t, 2048> buf{};
    long events = 0, refused = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (seconds <= 0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
      if (!sock.waitReadable(0.1)) continue;
      sockaddr_in from{};
      bool truncated = false;
      const long n = sock.receive(buf, from, truncated);
      if (n <= 0 || truncated) continue;
      std::span<const std::uint8_t> payload(buf.data(), static_cast<std::size_t>(n));
      if (auth && !auth->verify(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)), payload)) {
        ++refused;
        continue;
      }
      const auto j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
      if (j.is_discarded() || !j.is_object() || j.value("type", "") != "alarm") {
        ++refused;
        continue;
      }
      ++events;
      const std::string place = j.value("site", "?"), level = j.value("level", "?"), event = j.value("event", "?");
      std::string action = "off";
      if (event == "raise") action = level == "stop" ? "on, continuous, 100 %" : "pulsing 5 Hz, 50 %";
      motors[place] = action;
      fmt::print("t {:7.3f} s  {:<5} {:<7}  {:<32} motor {}  ({} at {:.3f} m, sensor {})\n", j.value("t", 0.0), event,
                 level, place, action, j.value("link", "?"), j.value("distance", 0.0), j.value("sensor", -1));
      std::fflush(stdout);
    }
    fmt::print("{} alarm events, {} datagrams refused\n", events, refused);
    for (const auto& [place, action] : motors) {
      if (action != "off") fmt::print("still on: {} ({})\n", place, action);
    }
  } catch (const teleomap::InputError& e) {
    fmt::print(stderr, "02_alarm_receiver: {}\n", e.what());
    return 2;
  }
  return 0;
}
