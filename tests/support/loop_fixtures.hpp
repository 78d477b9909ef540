#pragma once
// Pieces the runtime tests share around a real ControlLoop: a one-joint pipeline whose command is
// the operator's first angle (so a command names the datagram it came from), and a sessioned
// operator that streams a ramp of that angle.
#include <Eigen/Core>

#include <atomic>
#include <optional>

#include "teleomap/cycle/pipeline.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/udp.hpp"

namespace teleomap::test {

class FirstAnglePipeline : public cycle::CyclePipeline {
 public:
  FirstAnglePipeline();
  int slaveDof() const override { return 1; }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  void engage(const Eigen::VectorXd&) override {}
  void setClutch(bool) override {}
  cycle::PipelineStatus step(const human::ArmAngles& q, double, double, Eigen::Ref<Eigen::VectorXd> cmd) noexcept override;

 private:
  Eigen::VectorXd lower_, upper_;  // [rad] +-2
};

/// Handshake with the server, then `frames` JSON angle datagrams sealed with the session, the
/// first angle 0.01 * i, 3 ms apart; sets `stop` when done (or when the handshake fails).
void streamSessionedRamp(const sockaddr_in& server, const std::optional<runtime::AuthKey>& key, int frames,
                         std::atomic<bool>& stop);

/// Runs `loop` (start, its cycles until `stop`, finish) and returns the heap allocations of the
/// cycles alone: start-up and shutdown may allocate, the real-time cycles may not.
std::size_t allocationsOfCycles(runtime::ControlLoop& loop, std::atomic<bool>& stop);

}  // namespace teleomap::test
