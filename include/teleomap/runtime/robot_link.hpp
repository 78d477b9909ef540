#pragma once
// The robot link of `teleomap serve` (docs/runtime.md, "Robot links"): how the loop talks to the
// slave's controller. One small interface (connect, read state, send command, stop, status); each
// controller is one implementation in a file of its own: teleomap's own robot stream and command
// datagrams (teleomap_link.hpp, which `teleomap robot-sim` speaks), Universal Robots RTDE plus a
// URScript servo program (ur_rtde_link.hpp). The safety rules stay in the loop and so hold for
// every link: a state is validated (count, range, sequence, staleness) before the loop takes it,
// nothing is commanded before a state was taken, a link that is down or silent for the robot
// timeout is lost (hold or stop), a reading older than the timeout is no reading.
// Everything a link does in the cycle (read, send, stop, status) never blocks, allocates or throws.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "teleomap/cycle/pipeline.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/input_validator.hpp"
#include "teleomap/runtime/robot_protocol.hpp"

namespace teleomap::runtime {

/// Which controller a link talks to: teleomap's robot stream and command datagrams, or UR's RTDE.
enum class RobotLinkKind : std::uint8_t { Teleomap, UrRtde };
/// "teleomap" or "ur-rtde": the `--robot` prefix, and the name status replies and alarms give.
std::string_view toString(RobotLinkKind k);

inline constexpr std::uint16_t kUrRtdePort = 30004;    // RTDE (Universal Robots' RTDE guide)
inline constexpr std::uint16_t kUrScriptPort = 30002;  // the secondary client interface (URScript in)

/// `serve --robot KIND:ADDRESS`.
struct RobotLinkSpec {
  RobotLinkKind kind = RobotLinkKind::Teleomap;  // the text before the first ':'
  std::string host = "127.0.0.1";  // numeric IPv4
  std::uint16_t port = 0;          // teleomap: where commands go; ur-rtde: the RTDE port (30004)
  std::uint16_t script_port = 0;   // ur-rtde: the URScript port (30002)
};

/// True if `text` names a link ("teleomap:..." or "ur-rtde:..."), not a robot model.
bool isRobotLinkSpec(std::string_view text);
/// "teleomap:HOST:PORT" or "ur-rtde:HOST[:RTDE_PORT[:SCRIPT_PORT]]" (ports 1..65535; the ur-rtde
/// ports default to 30004 and 30002). Throws InputError naming `what` and the expected forms.
RobotLinkSpec parseRobotLinkSpec(const std::string& text, const std::string& what);

/// What the loop tells a link before it runs (the slave's joints, limits and rig, the loop's rate
/// and watchdog).
struct RobotLinkSetup {
  int dof = 0;                       // the slave's joints (the ur-rtde link needs 6)
  std::vector<double> lower, upper;  // [rad] the slave's position limits
  int sensors = 0;                   // the rig's sensors (readings a link may report)
  double rate = 500.0;               // [Hz] the loop's rate
  double watchdog = 0.1;             // [s] the loop's watchdog (a controller-side watchdog uses it)
  double stop_deceleration = 3.0;    // [rad/s^2] a controller-side stop's deceleration
  std::optional<AuthKey> key;        // --key
};

/// What one read() found.
enum class LinkEventKind : std::uint8_t {
  Empty,     // nothing (more) waiting: the loop stops reading for this cycle
  Handled,   // something the link dealt with itself (a hello, a reply, a text message)
  State,     // a decoded state in `out`, for the loop to validate
  Rejected,  // something refused before decoding a state (`verdict`)
};
/// What one read() found, for the loop.
struct LinkEvent {
  LinkEventKind kind = LinkEventKind::Empty;  // what it is (Empty: nothing waiting)
  Verdict verdict = Verdict::Accepted;  // Rejected: why
  bool new_session = false;             // the robot's sequence numbers and clock start afresh
};

/// One command, in the slave's joint order and units.
struct RobotCommand {
  double t = 0.0;                          // [s] since the run's start
  std::string_view state;                  // the loop's state (toString(LoopState))
  std::span<const double> q;               // [rad] within the slave's limits
  const cycle::PipelineStatus* status = nullptr;  // safety level, alarms, grip (the teleomap link sends them)
};

/// The link's state, for the loop's robot-loss check, the status reply and the summary.
struct RobotLinkStatus {
  bool connected = false;       // the transport is up (a datagram link: always)
  std::uint64_t sessions = 0;   // sessions (teleomap) or connections (ur-rtde) opened
  std::uint64_t drops = 0;      // connections lost
  std::string_view reason;      // why the link has no usable state now ("" when it has); link-owned
};

/// How the loop talks to the slave's controller (the header above); one implementation per controller.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// Which link this is (named in the status reply, the robot_lost alarm and the summary).
  virtual RobotLinkKind kind() const = 0;
  /// Set-up: sockets, buffers, the first connection attempt. May allocate; throws InputError on a
  /// bad setting. Called once, before the loop runs.
  virtual void connect(const RobotLinkSetup& setup) = 0;
  /// The run starts now (the loop's start(): command sessions take their start time here).
  virtual void begin() {}
  /// Whether the link reports the robot's state (the teleomap link without a robot stream does not:
  /// it commands open loop, as serve did before robot streams).
  virtual bool hasState() const = 0;
  /// Whether the link sends commands at all (`--no-send`: none).
  virtual bool commanding() const { return true; }
  /// The next thing the robot sent (and the link's own housekeeping: reconnecting, handshakes).
  virtual LinkEvent read(double now, RobotMessage& out) = 0;
  /// Send one command; false if it could not be sent (errno set; counted by the loop).
  virtual bool send(const RobotCommand& command, double now) = 0;
  /// The run ends: tell the controller to stop (best effort).
  virtual void stop(double now) = 0;
  /// The link's state now; the loop asks every cycle (a link that is not connected is lost at once).
  virtual RobotLinkStatus status() const = 0;
  /// The local port states arrive on (datagram links), 0 otherwise.
  virtual std::uint16_t localPort() const { return 0; }
};

}  // namespace teleomap::runtime
