// Issue 13's latency target, measured over loopback at 1 kHz: operator datagram in -> the command
// that carries it out, p50/p99/max printed with the loop's wake-up jitter. The loop runs on a fixed
// grid, so a datagram waits for the next cycle (up to one period, 1 ms at 1 kHz) before it is
// mapped: the bound asserted is that plus the cycle and the loopback (docs/runtime.md, "Latency").
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"

namespace tr = teleomap::runtime;
using namespace std::chrono_literals;

namespace {

// The command is the master's first angle itself, so a command names the datagram it came from.
class IdentityPipeline : public tr::CyclePipeline {
 public:
  IdentityPipeline() : lower_(Eigen::VectorXd::Constant(1, -2.0)), upper_(Eigen::VectorXd::Constant(1, 2.0)) {}
  int slaveDof() const override { return 1; }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  void engage(const Eigen::VectorXd&) override {}
  void setClutch(bool) override {}
  tr::PipelineStatus step(const teleomap::human::ArmAngles& q, double, double, Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    cmd[0] = q[0];
    return {};
  }

 private:
  Eigen::VectorXd lower_, upper_;
};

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
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::thread run([&] { loop.run(stop); });
  constexpr int kDatagrams = 1500;
  std::vector<double> sent(kDatagrams, 0.0), latency;
  std::mutex mu;
  std::atomic<bool> done{false};
  std::thread receiver([&] {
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
  std::this_thread::sleep_for(50ms);
  done = true;
  receiver.join();
  stop = true;
  run.join();
  ASSERT_GT(latency.size(), static_cast<std::size_t>(kDatagrams * 9 / 10));
  std::sort(latency.begin(), latency.end());
  auto pct = [&](double p) { return latency[static_cast<std::size_t>(p * static_cast<double>(latency.size() - 1))] * 1e6; };
  const auto& st = loop.summary().stats;
  std::printf("datagram in -> command out at 1 kHz [us]: p50 %.0f  p99 %.0f  max %.0f (%zu datagrams)\n", pct(0.5),
              pct(0.99), latency.back() * 1e6, latency.size());
  std::printf("wake-up jitter [us]: p50 %.1f  p99 %.1f  max %.1f; cycle [us] p50 %.1f p99 %.1f\n",
              st.jitter.percentile(0.5) * 1e6, st.jitter.percentile(0.99) * 1e6, st.jitter.max() * 1e6,
              st.compute.percentile(0.5) * 1e6, st.compute.percentile(0.99) * 1e6);
  RecordProperty("latency_p99_us", std::to_string(pct(0.99)));
  // At most one period of waiting for the cycle plus the cycle and the loopback; a shared test
  // machine adds scheduling delays, hence the margin (the measured values are printed).
  EXPECT_LT(pct(0.5), 1000.0);
  EXPECT_LT(pct(0.99), 3000.0);
}

}  // namespace
