// Issue 13's latency target, measured over loopback at 1 kHz: operator datagram in -> the command
// that carries it out, p50/p99/max printed with the loop's wake-up jitter. The loop wakes on the
// operator's socket and maps a fresh datagram at once (no sooner than 1/max_rate after the last
// cycle), so a datagram no longer waits for the grid (docs/runtime.md, "Latency"). Also here: the
// cycle-rate bound under a flood, and the velocity limit at the input-woken cycles' real dt.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "teleomap/runtime/control_loop.hpp"
#include "support/loop_fixtures.hpp"
#include "teleomap/runtime/protocol.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
using namespace std::chrono_literals;

namespace {

using IdentityPipeline = teleomap::test::FirstAnglePipeline;

// SCHED_FIFO for a test thread when the machine grants it (root or CAP_SYS_NICE); else unchanged.
bool realtime(int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
}

TEST(Latency, DatagramInToCommandOutAt1kHz) {
  IdentityPipeline pipeline;
  tr::UdpSocket robot;
  robot.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.rate = 1000;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", robot.boundPort()};
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  // As a robot's loop runs: under SCHED_FIFO, so that the shared machine's builds do not delay its
  // wake-ups; the suit and the robot (the test's threads) too, so that they do not delay the
  // measurement. Without the privilege everything runs normally (printed).
  c.realtime_priority = 20;
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::thread run([&] { loop.run(stop); });
  constexpr int kDatagrams = 1500;
  std::vector<double> sent(kDatagrams, 0.0), latency;
  std::mutex mu;
  std::atomic<bool> done{false};
  std::thread receiver([&] {
    realtime(10);
    std::uint8_t buf[4096];
    int next = 0;  // the first datagram whose command has not been seen yet
    while (!done) {
      if (!robot.waitReadable(0.05)) continue;
      sockaddr_in from{};
      bool trunc = false;
      long n;
      while ((n = robot.receive(buf, from, trunc)) >= 0) {
        const double now = tr::monotonicSeconds();
        const std::string s(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n));
        const auto q = s.find("\"q\":[");
        if (q == std::string::npos) continue;
        const int id = static_cast<int>(std::lround(std::stod(s.substr(q + 5)) * 1e4)) - 1;
        std::lock_guard<std::mutex> lock(mu);
        if (id >= next && id < kDatagrams && sent[static_cast<std::size_t>(id)] > 0) {
          latency.push_back(now - sent[static_cast<std::size_t>(id)]);
          next = id + 1;
        }
      }
    }
  });
  tr::UdpSocket suit;
  std::atomic<bool> sender_rt{false};
  std::thread sender([&] {
  sender_rt = realtime(10);
  for (int i = 0; i < kDatagrams; ++i) {
    char buf[512];
    const double q[7] = {1e-4 * (i + 1), 0, 0, 0, 0, 0, 0};
    const double t = tr::monotonicSeconds();
    const std::size_t n = tr::encodeJsonAngles(static_cast<std::uint64_t>(i + 1), t, q, buf);
    {
      std::lock_guard<std::mutex> lock(mu);
      sent[static_cast<std::size_t>(i)] = t;
    }
    suit.send({reinterpret_cast<std::uint8_t*>(buf), n}, server);
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + 137 * (i % 7)));  // off the loop's grid
  }
  });
  sender.join();
  std::this_thread::sleep_for(50ms);
  done = true;
  receiver.join();
  stop = true;
  run.join();
  ASSERT_GT(latency.size(), static_cast<std::size_t>(kDatagrams * 9 / 10));
  std::sort(latency.begin(), latency.end());
  auto pct = [&](double p) { return latency[static_cast<std::size_t>(p * static_cast<double>(latency.size() - 1))] * 1e6; };
  const auto& st = loop.summary().stats;
  std::printf("datagram in -> command out at 1 kHz [us]: p50 %.0f  p99 %.0f  max %.0f (%zu datagrams; loop %s, test "
              "threads %s)\n", pct(0.5), pct(0.99), latency.back() * 1e6, latency.size(),
              loop.summary().realtime ? "SCHED_FIFO" : "normal scheduler", sender_rt ? "SCHED_FIFO" : "normal scheduler");
  std::printf("wake-up jitter [us]: p50 %.1f  p99 %.1f  max %.1f; cycle [us] p50 %.1f p99 %.1f\n",
              st.jitter.percentile(0.5) * 1e6, st.jitter.percentile(0.99) * 1e6, st.jitter.max() * 1e6,
              st.compute.percentile(0.5) * 1e6, st.compute.percentile(0.99) * 1e6);
  RecordProperty("latency_p99_us", std::to_string(pct(0.99)));
  // Issue 13's target. Measured 0.28-0.30 ms p99 on the shared 2-core machine (docs/runtime.md):
  // the wait of a datagram that arrives within 1/max_rate (0.25 ms) of the last cycle, plus the
  // cycle and the loopback. p50: a loop that waited for its 1 kHz grid would show about 0.5 ms.
  EXPECT_LT(pct(0.99), 1000.0);
  EXPECT_LT(pct(0.5), 300.0);
  EXPECT_GT(st.input_cycles, static_cast<std::uint64_t>(kDatagrams / 2));
}

// The slave follows the master's first angle at 2 rad/s, with the dt the loop gives it.
class SpeedLimitedPipeline : public IdentityPipeline {
 public:
  cy::PipelineStatus step(const teleomap::human::ArmAngles& q, double, double dt, Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    cmd[0] += std::clamp(q[0] - cmd[0], -kSpeed * dt, kSpeed * dt);
    return {};
  }
  static constexpr double kSpeed = 2.0;  // [rad/s]
};

struct FloodRun {
  tr::ServeSummary summary;
  double seconds = 0.0;
  std::vector<std::pair<double, double>> commands;  // (t, q) of every command received
};

// One loop at --rate 500 (max_rate: 4 x 500 = 2000 Hz), flooded for `seconds` with 20,000
// datagrams/s in batches of 5 every 250 us (faster than the bound), valid (each a jump of 1.5 rad)
// or malformed.
FloodRun flood(double seconds, bool valid) {
  SpeedLimitedPipeline pipeline;
  tr::UdpSocket robot;
  robot.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", robot.boundPort()};
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  FloodRun r;
  std::atomic<bool> done{false};
  std::thread receiver([&] {
    std::uint8_t buf[4096];
    while (!done) {
      if (!robot.waitReadable(0.05)) continue;
      sockaddr_in from{};
      bool trunc = false;
      long n;
      while ((n = robot.receive(buf, from, trunc)) >= 0) {
        const std::string s(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n));
        const auto t = s.find("\"t\":"), q = s.find("\"q\":[");
        if (t != std::string::npos && q != std::string::npos) {
          r.commands.emplace_back(std::stod(s.substr(t + 4)), std::stod(s.substr(q + 5)));
        }
      }
    }
  });
  const double t0 = tr::monotonicSeconds();
  std::thread run([&] { loop.run(stop); });
  tr::UdpSocket suit;
  std::uint64_t seq = 0;
  while (tr::monotonicSeconds() < t0 + seconds) {
    for (int i = 0; i < 5; ++i) {
      char buf[512];
      ++seq;
      const double q[7] = {seq % 2 == 0 ? 0.75 : -0.75, 0, 0, 0, 0, 0, 0};
      std::size_t n = tr::encodeJsonAngles(seq, tr::monotonicSeconds(), q, buf);
      if (!valid) buf[0] = 'x';  // malformed
      suit.send({reinterpret_cast<std::uint8_t*>(buf), n}, server);
    }
    std::this_thread::sleep_for(250us);
  }
  stop = true;
  run.join();
  r.seconds = tr::monotonicSeconds() - t0;
  std::this_thread::sleep_for(50ms);
  done = true;
  receiver.join();
  r.summary = loop.summary();
  return r;
}

// A flood of valid datagrams runs input-woken cycles, but never more than max_rate per second,
// and every command moves within the velocity limit over the real time since the one before (each
// command's `t` is its cycle's wake-up). A flood of garbage runs no extra cycle at all.
TEST(Latency, AFloodCannotRunCyclesFasterThanMaxRate) {
  const FloodRun v = flood(1.0, true);
  const FloodRun g = flood(0.5, false);
  const auto& sv = v.summary.stats;
  const auto& sg = g.summary.stats;
  std::printf("valid flood: %llu cycles in %.2f s (%llu input-woken); garbage flood: %llu cycles in %.2f s (%llu woken)\n",
              static_cast<unsigned long long>(sv.cycles), v.seconds, static_cast<unsigned long long>(sv.input_cycles),
              static_cast<unsigned long long>(sg.cycles), g.seconds, static_cast<unsigned long long>(sg.input_cycles));
  // The bound: at most 2000 cycles per second (1 % and one cycle for the edges).
  EXPECT_LE(static_cast<double>(sv.cycles), 2000.0 * v.seconds * 1.01 + 1.0);
  EXPECT_GT(sv.input_cycles, 1000u);  // and it did wake on the datagrams, faster than the 500 Hz grid
  EXPECT_EQ(sg.input_cycles, 0u);     // garbage is drained, no cycle for it
  EXPECT_LE(static_cast<double>(sg.cycles), 500.0 * g.seconds * 1.01 + 1.0);
  EXPECT_GT(g.summary.input.by_verdict[static_cast<std::size_t>(tr::Verdict::Malformed)], 5000u);
  ASSERT_GT(v.commands.size(), 1000u);
  double min_gap = 1.0, worst_speed = 0.0;
  for (std::size_t i = 1; i < v.commands.size(); ++i) {
    const double gap = v.commands[i].first - v.commands[i - 1].first;
    min_gap = std::min(min_gap, gap);
    if (gap > 0) worst_speed = std::max(worst_speed, std::abs(v.commands[i].second - v.commands[i - 1].second) / gap);
  }
  std::printf("commands: %zu, smallest gap %.1f us (bound 500), fastest step %.4f rad/s (limit %.1f)\n", v.commands.size(),
              min_gap * 1e6, worst_speed, SpeedLimitedPipeline::kSpeed);
  EXPECT_GE(min_gap, 1.0 / 2000.0 - 1e-6);
  EXPECT_LE(worst_speed, SpeedLimitedPipeline::kSpeed * (1.0 + 1e-9));
  EXPECT_EQ(v.summary.limit_violations, 0u);
}

}  // namespace
