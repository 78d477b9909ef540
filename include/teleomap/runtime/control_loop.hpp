#pragma once
// The fixed-rate teleoperation loop of `teleomap serve`: newest valid master angles in (UDP or a
// replayed recording), mapping and safety (a cycle::CyclePipeline), slave command out (UDP), a log of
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

#include "teleomap/cycle/pipeline.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/runtime/alarm_stream.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/cycle_stats.hpp"
#include "teleomap/runtime/input_validator.hpp"
#include "teleomap/runtime/robot_link.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/runtime/session.hpp"
#include "teleomap/runtime/spsc_ring.hpp"
#include "teleomap/runtime/stop_ramp.hpp"
#include "teleomap/runtime/udp.hpp"

namespace teleomap::runtime {

/// What the loop does when the robot stream goes stale or is lost (docs/runtime.md, "Robot stream").
enum class RobotLossPolicy : std::uint8_t {
  Hold,  // the command stays where it is: the arm's own controller stops it there
  Stop,  // the command decelerates like the watchdog's stop ramp (through the safety filter)
};
class SuitDecoder;    // suit_streams.hpp
class SuitTcpClient;  // suit_tcp.hpp

// How `teleomap serve` runs its loop (docs/runtime.md; the CLI's options set these).
struct ServeConfig {
  double rate = 500.0;              // [Hz] control rate, 1..1000: a cycle at least every 1/rate
  /// [Hz] the most cycles per second: a fresh operator datagram is mapped at once (the loop polls
  /// its socket until the next grid deadline), but never sooner than 1/max_rate after the last
  /// cycle, so a flood cannot run the loop faster. 0 = min(4 x rate, 4000); <= rate: the fixed grid
  /// only (every datagram waits for the next period). docs/runtime.md, "The loop".
  double max_rate = 0.0;
  /// SCHED_FIFO priority of the loop's thread while it cycles, 1..99 (needs CAP_SYS_NICE; refused:
  /// the normal scheduler, reported as ServeSummary::realtime = false); 0 = the normal scheduler.
  int realtime_priority = 0;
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
  // The robot stream (measured pose and proximity readings in): none by default.
  std::optional<Endpoint> robot_listen;
  double robot_timeout = 0.1;       // [s] no valid robot datagram for this long: the stream is lost;
                                    //     a reading older than this is no reading
  RobotLossPolicy on_robot_loss = RobotLossPolicy::Hold;  // what a lost robot stream does
  double robot_max_age = 0.05;      // [s] robot datagrams later than this beyond the fastest are stale
  double robot_margin = 0.2;        // [rad] measured positions beyond the slave's limits by more are refused
  /// The robot link (robot_link.hpp; not owned). None: the teleomap link of `robot_listen` (the
  /// robot stream; none: no state) and `send_to` (the commands), as before links existed.
  RobotLink* robot_link = nullptr;
  /// A suit's stream (Xsens, Axis Neuron) instead of teleomap's angle datagrams (not owned; JSON
  /// control datagrams, e.g. status and clutch, still work). suit_streams.hpp.
  SuitDecoder* suit = nullptr;
  /// Axis Neuron over TCP: connect to this server for the suit's frames (suit_tcp.hpp) instead of
  /// taking them as UDP datagrams on `listen` (which still takes the JSON control datagrams).
  std::optional<Endpoint> suit_connect;
};

// The loop's state: waiting for input, teleoperating, or stopping and holding (watchdog, robot
// stream lost).
enum class LoopState : std::uint8_t { Waiting, Active, Stopping, Holding, RobotStopping, RobotHolding };
// "waiting", "active", "watchdog_stopping", "watchdog_holding", "robot_lost_stopping",
// "robot_lost_holding".
std::string_view toString(LoopState s);

// What a `serve` run did (its summary and status replies).
struct ServeSummary {
  CycleStats stats;  // cycle time and jitter
  bool realtime = false;               // the loop cycled under SCHED_FIFO (ServeConfig::realtime_priority)
  InputCounters input;  // operator datagrams by verdict
  std::uint64_t commands_sent = 0;  // slave commands sent
  std::uint64_t alarms_sent = 0;       // alarm datagrams to the wearable
  std::uint64_t send_failures = 0;     // commands and alarms the kernel refused
  int last_send_errno = 0;             // errno of the last of them
  std::uint64_t watchdog_stops = 0;  // times the input went quiet while active
  std::uint64_t log_dropped = 0;  // log records lost (the ring was full)
  std::string log_error;  // why the cycle log could not be written (a full disk); empty: written
  std::uint64_t status_requests = 0;  // status requests answered
  std::uint64_t sessions = 0;          // operator sessions opened (docs/runtime.md, "Sessions")
  std::uint64_t limit_violations = 0;  // commands outside the slave limits: must stay 0
  InputCounters robot;                 // robot datagrams by verdict
  std::uint64_t robot_losses = 0;      // times the robot stream was lost while active
  std::uint64_t robot_sessions = 0;    // robot sessions (teleomap) or connections (ur-rtde) opened
  std::uint64_t robot_drops = 0;       // robot connections that dropped (ur-rtde)
  std::uint64_t robot_readings = 0;    // proximity readings received
  std::uint64_t robot_readings_ignored = 0;  // readings received without a safety layer to use them
  std::uint64_t calibration_requests = 0;  // suit streams: {"type":"calibrate"} datagrams taken
  std::uint64_t grip_no_source = 0;    // active cycles whose gripper held for want of an aperture
};

/// One cycle as logged (fixed size, so the ring between loop and logger never allocates).
struct CycleRecord {
  double t = 0.0;  // [s] since the loop started
  LoopState state = LoopState::Waiting;  // the loop's state in the cycle
  std::uint8_t nh = 0, ns = 0;  // angles in human, joints in command
  std::array<double, kMaxAngles> human{};  // [rad] the master angles used
  std::array<double, kMaxAngles> command{};  // [rad] the slave command sent
  std::array<double, kMaxAngles> mapped{};  // [rad] the mapped target before the speed limits and safety
  cycle::PipelineStatus status;  // alarms span not kept
};

/// The newest state, for the live viewer; read with a seqlock (no locks in the loop).
class StateSnapshot {
 public:
  // Store `r` as the newest state (the loop's thread only; never blocks).
  void publish(const CycleRecord& r);
  bool read(CycleRecord& r) const;  // false if nothing published yet

 private:
  std::atomic<std::uint64_t> version_{0};
  CycleRecord record_;
};

/// The robot link's state as the loop last saw it, for a console or monitor thread (seqlock).
struct LinkNotice {
  std::uint64_t changes = 0;   // incremented with every change below
  bool ok = false;             // a usable state within the robot timeout
  bool connected = false;      // the link's transport is up
  bool ever_ok = false;        // had a usable state once (lost, not waiting)
  std::uint64_t losses = 0;    // times a usable state was lost (a short loss may fall between two reads)
  std::array<char, 256> reason{};  // why the link is down (the link's last message), not NUL-terminated
  std::size_t reason_len = 0;      // its length
  std::string_view reasonText() const { return {reason.data(), reason_len}; }  // the reason as text
};
/// One writer (the loop), any number of readers: the newest LinkNotice without locks.
class LinkNoticeBoard {
 public:
  void publish(const LinkNotice& n);  // the loop: a new notice
  bool read(LinkNotice& n) const;  // false if nothing published yet

 private:
  std::atomic<std::uint64_t> version_{0};
  LinkNotice notice_;
};

// The fixed-rate loop of `teleomap serve` (the header above) around a cycle::CyclePipeline.
class ControlLoop {
 public:
  /// Validates the configuration and binds the socket: throws InputError on a bad setting.
  ControlLoop(ServeConfig config, cycle::CyclePipeline& pipeline);
  ~ControlLoop();
  // The operator stream's bound port.
  std::uint16_t listenPort() const;
  /// The robot stream's port (0 without one, or with a link that has no local port).
  std::uint16_t robotPort() const;
  /// Whether the loop takes the robot's state (a robot stream or a link with state).
  bool hasRobotState() const { return has_robot_; }
  /// The robot link the loop talks through (ServeConfig::robot_link, or its own teleomap link).
  const RobotLink& robotLink() const { return *link_; }
  /// Axis Neuron's TCP stream (ServeConfig::suit_connect), or null.
  const SuitTcpClient* suitTcp() const { return suit_tcp_.get(); }
  /// Runs until `stop` is set or the duration has passed. Summary and log flushed on return.
  /// The same as start(); cycles(stop); finish().
  void run(const std::atomic<bool>& stop);
  /// The parts of run(): start() may allocate (the logger thread); cycles() is the real-time
  /// part and allocates nothing; finish() joins the logger.
  void start();
  // (see start())
  void cycles(const std::atomic<bool>& stop);
  // (see start())
  void finish();
  // What the run did so far (complete after finish()).
  const ServeSummary& summary() const { return summary_; }
  // The newest cycle, for the live viewer.
  const StateSnapshot& snapshot() const { return snapshot_; }
  /// The robot link's state, published by the loop whenever it changes (read from any thread).
  const LinkNoticeBoard& linkNotices() const { return link_notices_; }
  /// Format the summary / status as one JSON object into `out`; returns its length. A reply to a
  /// status request echoes the request's sequence number (`reply_to`), so that the sender can
  /// tell it from a replayed older reply.
  std::size_t formatStatus(std::span<char> out, std::optional<std::uint64_t> reply_to = std::nullopt) const;

 private:
  void drainInput(double now);
  void takeSuitFrame(std::span<const std::uint8_t> frame, double now);
  void drainRobot(double now);
  void prepareFeedback(double now);
  void cycle(double now, double dt);
  /// Wait for the next cycle: until `scheduled` (the grid; moved to `earliest` if before it), or,
  /// waking on the operator's socket from `earliest` on, until a fresh datagram is drained. True
  /// for an input-woken cycle.
  bool waitNext(double& scheduled, double earliest, double min_spacing);
  void sendCommand(double now);
  void sendAlarms(double now);
  enum class Signer : std::uint8_t { Psk, Operator, Alarm };
  void sendSigned(std::size_t len, const sockaddr_in& to, std::uint64_t& sent, Signer signer = Signer::Psk);
  void logCycle(double now);
  void loggerMain();

  ServeConfig config_;
  cycle::CyclePipeline& pipeline_;
  double max_rate_ = 0.0;  // [Hz] resolved config_.max_rate
  bool wake_on_input_ = false;
  UdpSocket socket_;
  std::optional<Authenticator> auth_;
  SessionServer session_;  // the operator's stream
  std::optional<sockaddr_in> alarm_addr_;
  std::optional<AlarmSender> alarms_;  // the alarm stream's session (one per run)
  InputValidator validator_;
  ServeSummary summary_;
  StateSnapshot snapshot_;
  LinkNoticeBoard link_notices_;
  LinkNotice link_notice_;
  LoopState state_ = LoopState::Waiting;
  human::ArmAngles latest_ = human::ArmAngles::Zero();
  double latest_grip_ = std::numeric_limits<double>::quiet_NaN();  // operator's aperture; NaN: none
  bool fresh_ = false;
  double last_valid_time_ = -1e300;
  Eigen::VectorXd command_, previous_command_, lower_, upper_;
  // The stop ramp (stop_ramp.hpp): the last active cycle's velocities, the ramp, its step and caps.
  Eigen::VectorXd last_velocity_, last_requested_, ramp_step_, ramp_max_step_;
  StopRamp ramp_;
  cycle::PipelineStatus status_;
  std::array<std::uint8_t, 8192 + kAuthTagBytes + 64> rx_{};  // 8192: kMaxSuitDatagram
  std::array<char, 4096> tx_{};
  std::array<std::uint8_t, 4096 + kAuthTagBytes> signed_tx_{};  // tx_ plus its tag (with a key)
  double start_ = 0.0;
  std::size_t replay_index_ = 0;
  std::unique_ptr<SpscRing<CycleRecord, 1 << 14>> log_ring_;
  std::atomic<bool> logger_stop_{false};
  std::thread logger_;
  // The robot link and what the loop keeps of the robot's state.
  std::unique_ptr<RobotLink> own_link_;  // the teleomap link made from robot_listen / send_to
  RobotLink* link_ = nullptr;
  bool has_robot_ = false;   // the link reports state
  bool link_down_ = false;   // the link's transport is down (lost at once, not after the timeout)
  enum class RobotAlarm : std::uint8_t { None, Raise, Clear };
  RobotAlarm robot_alarm_ = RobotAlarm::None;  // the robot_lost alarm to send this cycle
  bool robot_alarm_raised_ = false;
  std::optional<InputValidator> robot_validator_;
  RobotMessage robot_msg_;
  std::unique_ptr<SuitTcpClient> suit_tcp_;
  Eigen::VectorXd measured_;
  double measured_time_ = -1e300, robot_last_valid_ = -1e300;  // -1e300: never (no pose accepted yet)
  bool have_readings_ = false, robot_ok_ = false;
  std::vector<safety::Reading> robot_readings_, feed_readings_;
  std::vector<double> reading_time_;
};

// [s] CLOCK_MONOTONIC: the loop's clock.
double monotonicSeconds();

}  // namespace teleomap::runtime
