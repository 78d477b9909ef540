#pragma once
// The fixed-rate teleoperation loop of `teleomap serve`: newest valid master angles in (UDP or a
// replayed recording), mapping and safety (a CyclePipeline), slave command out (UDP), a log of
// every cycle, a watchdog that stops the slave when the input goes quiet.
#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "teleomap/human/motion_clip.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/cycle_stats.hpp"
#include "teleomap/runtime/input_validator.hpp"
#include "teleomap/runtime/pipeline.hpp"
#include "teleomap/runtime/spsc_ring.hpp"
#include "teleomap/runtime/udp.hpp"

namespace teleomap::runtime {

struct ServeConfig {
  double rate = 500.0;              // [Hz] control rate, 1..1000
  double watchdog_timeout = 0.1;    // [s] no valid input for this long: stop and hold
  double stop_deceleration = 3.0;   // [rad/s^2] of the watchdog stop ramp
  Endpoint listen{"127.0.0.1", 47001};   // master angles arrive here
  std::optional<Endpoint> send_to = Endpoint{"127.0.0.1", 47002};  // slave commands go here
  std::optional<Endpoint> alarms_to;  // alarm events for the operator's wearable go here (none by default)
  std::optional<AuthKey> key;       // pre-shared key: datagrams must carry a valid tag
  int max_datagrams_per_cycle = 512;  // drained per cycle; the rest waits for the next one
  double duration = 0.0;            // [s] 0 = until stopped
  InputLimits input_limits;         // the master's joint limits (validation)
  Eigen::VectorXd initial_slave;    // [rad] slave pose when the loop starts
  std::string log_path;             // CSV of every cycle; empty = none
  const human::MotionClip* replay = nullptr;  // replay instead of UDP input (not owned)
  double replay_speed = 1.0;        // replay time scale
};

enum class LoopState : std::uint8_t { Waiting, Active, Stopping, Holding };
std::string_view toString(LoopState s);

struct ServeSummary {
  CycleStats stats;
  InputCounters input;
  std::uint64_t commands_sent = 0;
  std::uint64_t alarms_sent = 0;       // alarm datagrams to the wearable
  std::uint64_t send_failures = 0;
  std::uint64_t watchdog_stops = 0;
  std::uint64_t log_dropped = 0;
  std::uint64_t status_requests = 0;
  std::uint64_t limit_violations = 0;  // commands outside the slave limits: must stay 0
  std::uint64_t grip_no_source = 0;    // active cycles whose gripper held for want of an aperture
};

/// One cycle as logged (fixed size, so the ring between loop and logger never allocates).
struct CycleRecord {
  double t = 0.0;
  LoopState state = LoopState::Waiting;
  std::uint8_t nh = 0, ns = 0;
  std::array<double, kMaxAngles> human{};
  std::array<double, kMaxAngles> command{};
  PipelineStatus status;  // alarms span not kept
};

/// The newest state, for the live viewer; read with a seqlock (no locks in the loop).
class StateSnapshot {
 public:
  void publish(const CycleRecord& r);
  bool read(CycleRecord& r) const;  // false if nothing published yet

 private:
  std::atomic<std::uint64_t> version_{0};
  CycleRecord record_;
};

class ControlLoop {
 public:
  /// Validates the configuration and binds the socket: throws InputError on a bad setting.
  ControlLoop(ServeConfig config, CyclePipeline& pipeline);
  ~ControlLoop();
  std::uint16_t listenPort() const;
  /// Runs until `stop` is set or the duration has passed. Summary and log flushed on return.
  /// The same as start(); cycles(stop); finish().
  void run(const std::atomic<bool>& stop);
  /// The parts of run(): start() may allocate (the logger thread); cycles() is the real-time
  /// part and allocates nothing; finish() joins the logger.
  void start();
  void cycles(const std::atomic<bool>& stop);
  void finish();
  const ServeSummary& summary() const { return summary_; }
  const StateSnapshot& snapshot() const { return snapshot_; }
  /// Format the summary / status as one JSON object into `out`; returns its length.
  std::size_t formatStatus(std::span<char> out) const;

 private:
  void drainInput(double now);
  void cycle(double now, double dt);
  void sendCommand(double now);
  void sendAlarms(double now);
  void sendSigned(std::size_t len, const sockaddr_in& to, std::uint64_t& sent);
  void logCycle(double now);
  void loggerMain();

  ServeConfig config_;
  CyclePipeline& pipeline_;
  UdpSocket socket_;
  std::optional<Authenticator> auth_;
  std::optional<sockaddr_in> send_addr_;
  std::optional<sockaddr_in> alarm_addr_;
  std::uint64_t alarm_seq_ = 0;
  InputValidator validator_;
  ServeSummary summary_;
  StateSnapshot snapshot_;
  LoopState state_ = LoopState::Waiting;
  human::ArmAngles latest_ = human::ArmAngles::Zero();
  double latest_grip_ = std::numeric_limits<double>::quiet_NaN();  // operator's aperture; NaN: none
  bool fresh_ = false;
  double last_valid_time_ = -1e300;
  std::uint64_t out_seq_ = 0;
  Eigen::VectorXd command_, previous_command_, stop_velocity_, lower_, upper_;
  Eigen::VectorXd ramp_;  // the stop ramp's next pose, before the safety filter
  PipelineStatus status_;
  std::array<std::uint8_t, kMaxDatagram + kAuthTagBytes + 64> rx_{};
  std::array<char, 4096> tx_{};
  std::array<std::uint8_t, 4096 + kAuthTagBytes> signed_tx_{};  // tx_ plus its tag (with a key)
  double start_ = 0.0;
  std::size_t replay_index_ = 0;
  std::unique_ptr<SpscRing<CycleRecord, 1 << 14>> log_ring_;
  std::atomic<bool> logger_stop_{false};
  std::thread logger_;
};

double monotonicSeconds();

}  // namespace teleomap::runtime
