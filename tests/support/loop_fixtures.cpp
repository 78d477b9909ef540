#include "support/loop_fixtures.hpp"

#include "support/alloc_counter.hpp"

#include <chrono>
#include <cstdint>
#include <thread>

#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/session.hpp"

namespace teleomap::test {

FirstAnglePipeline::FirstAnglePipeline()
    : lower_(Eigen::VectorXd::Constant(1, -2.0)), upper_(Eigen::VectorXd::Constant(1, 2.0)) {}

cycle::PipelineStatus FirstAnglePipeline::step(const human::ArmAngles& q, double, double,
                                                 Eigen::Ref<Eigen::VectorXd> cmd) noexcept {
  cmd[0] = q[0];
  return {};
}

void streamSessionedRamp(const sockaddr_in& server, const std::optional<runtime::AuthKey>& key, int frames,
                         std::atomic<bool>& stop) {
  runtime::UdpSocket s;
  runtime::SessionClient client(key);
  if (!client.handshake(s, server, 2.0)) {
    stop = true;
    return;
  }
  for (int i = 0; i < frames; ++i) {
    char buf[512];
    std::uint8_t sealed[600];
    const double q[7] = {0.01 * i, 0, 0, 0, 0, 0, 0};
    const std::size_t n = runtime::encodeJsonAngles(client.nextSeq(), runtime::monotonicSeconds(), q, buf);
    s.send({sealed, client.seal({reinterpret_cast<std::uint8_t*>(buf), n}, sealed)}, server);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  stop = true;
}

std::size_t allocationsOfCycles(runtime::ControlLoop& loop, std::atomic<bool>& stop) {
  loop.start();
  std::size_t allocations = 0;
  {
    AllocationCounter counter;
    loop.cycles(stop);
    allocations = counter.count();
  }
  loop.finish();
  return allocations;
}

}  // namespace teleomap::test
