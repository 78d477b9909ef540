// teleomap robot-sim: a separate process that plays the slave for `teleomap serve` (docs/runtime.md,
// "teleomap robot-sim"): commands in, a simulated arm tracking them within its limits, the
// proximity sensors of its rig simulated against a scene, state and readings streamed back on the
// robot stream; with faults to inject (lost, delayed, duplicated, garbage).
#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <deque>
#include <thread>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_util.hpp"
#include "commands.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/json_text.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/runtime/session.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/arm_tracker.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"

namespace teleomap::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onRobotSimSignal(int) { g_stop = true; }

struct RobotSimOptions {
  std::string server = "127.0.0.1:47003";  // serve's --robot-listen
  std::string listen = "127.0.0.1:47002";  // serve's --send
  std::string robot = "lingxi5";
  std::string scene;
  std::string rig;
  double rate = 500.0;
  std::string tracking = "first-order";
  double time_constant = 0.02;
  double acceleration = 20.0;
  std::string key;
  bool binary = false;
  std::string initial;
  double duration = 0.0;
  std::string summary;
  bool force = false;
  // Faults.
  double lose_at = -1.0, lose_for = 0.0;  // [s] stop sending at lose_at for lose_for
  double blind_at = -1.0, blind_for = 0.0;  // [s] states without readings at blind_at for blind_for
  double delay = 0.0;                     // [s] every datagram sent this much later ...
  double delay_at = 0.0;                  // [s] ... from this time on
  bool duplicate = false;                 // every datagram sent twice
  int garbage = 0;                        // random datagrams per cycle
};

}  // namespace

void registerRobotSimCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<RobotSimOptions>();
  CLI::App* sub = app.add_subcommand(
      "robot-sim", "Play the slave for `teleomap serve`: commands in, a simulated arm within its limits, its "
                   "proximity sensors against a scene, state and readings out (docs/runtime.md).");
  sub->add_option("--server", o->server, "serve's robot stream (its --robot-listen), HOST:PORT")->capture_default_str();
  sub->add_option("--listen", o->listen, "Where the commands arrive (serve's --send), HOST:PORT")->capture_default_str();
  sub->add_option("--robot", o->robot, "Slave URDF or built-in name (the same as serve's)")->capture_default_str();
  sub->add_option("--scene", o->scene, "Scene the sensors see (file or built-in); default: free space");
  sub->add_option("--rig", o->rig, "Sensor rig file or built-in rig (the same as serve's --rig; default: the robot profile's rig:, else designed)");
  sub->add_option("--rate", o->rate, "Simulation and state rate [Hz]")->capture_default_str()->check(finiteIn(1, 2000, "Hz"));
  sub->add_option("--tracking", o->tracking, "first-order or trapezoid")->capture_default_str();
  sub->add_option("--time-constant", o->time_constant, "First-order tracking time constant [s]")
      ->capture_default_str()->check(finiteIn(1e-4, 10, "s"));
  sub->add_option("--acceleration", o->acceleration, "Trapezoid: joint acceleration [rad/s^2]")
      ->capture_default_str()->check(finiteIn(1e-3, 1e4, "rad/s^2"));
  sub->add_option("--key", o->key, "Pre-shared key file (the same as serve's)");
  sub->add_flag("--binary", o->binary, "Send the binary form of the robot stream (default JSON)");
  sub->add_option("--initial", o->initial, "The arm's pose at start, comma-separated [rad] (default: all zero)");
  sub->add_option("--duration", o->duration, "Stop after this long [s]; 0 = until Ctrl-C")
      ->capture_default_str()->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--summary", o->summary, "Write the run's summary (JSON) here too (checked before the run; an existing "
                                           "file is replaced only when robot-sim wrote it, see --force)");
  addForceFlag(sub, o->force);
  sub->add_option("--lose-at", o->lose_at, "Fault: stop streaming at this time [s]")->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--lose-for", o->lose_for, "Fault: ... for this long [s]")->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--blind-at", o->blind_at, "Fault: the rig sends no readings from this time on, the state goes on [s]")
      ->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--blind-for", o->blind_for, "Fault: ... for this long [s]")->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--delay", o->delay, "Fault: send every datagram this much later [s]")->check(finiteIn(0, 10, "s"));
  sub->add_option("--delay-at", o->delay_at, "Fault: ... from this time on [s]")->check(finiteIn(0, 1e7, "s"));
  sub->add_flag("--duplicate", o->duplicate, "Fault: send every datagram twice");
  sub->add_option("--garbage", o->garbage, "Fault: random datagrams sent per cycle")->check(CLI::Range(0, 100));
  sub->callback([o, &runner] {
    runner = [o] {
      namespace tr = runtime;
      // The summary's place is checked (and staged) before the run, which may wait for serve.
      std::unique_ptr<OutputFile> summary_out;
      if (!o->summary.empty()) {
        OutputSpec spec = outputSpec(o->summary, OutputKind::File, "--summary", o->force, "teleomap robot-sim");
        // A previous summary: a JSON object with robot-sim's counters (it carries no "teleomap").
        spec.recognise = [](std::string_view head) { return head.find("\"states_sent\"") != std::string_view::npos; };
        summary_out = std::make_unique<OutputFile>(std::move(spec));
      }
      const kinematics::Model slave = kinematics::loadUrdfModel(kinematics::resolveRobot(o->robot));
      sim::TrackerConfig tc;
      if (o->tracking == "first-order") {
        tc.mode = sim::Tracking::FirstOrder;
      } else if (o->tracking == "trapezoid") {
        tc.mode = sim::Tracking::Trapezoid;
      } else {
        throw InputError("--tracking: '" + o->tracking + "' is neither first-order nor trapezoid");
      }
      tc.time_constant = o->time_constant;
      tc.acceleration = o->acceleration;
      Eigen::VectorXd q0 = Eigen::VectorXd::Zero(slave.nq());
      if (!o->initial.empty()) {
        q0 = parseNumberList(o->initial, "--initial");
        if (q0.size() != slave.nq()) {
          throw InputError(fmt::format("--initial: {} values, the robot has {} joints", q0.size(), slave.nq()));
        }
        for (int j = 0; j < slave.nq(); ++j) {
          // Never clamped silently: a simulated arm beyond its limits may sit inside the scene.
          const double lo = slave.lowerLimits()[j], hi = slave.upperLimits()[j];
          if (!(q0[j] >= lo && q0[j] <= hi)) {
            throw InputError(fmt::format("--initial: joint {} ('{}') is {:.6g} rad, outside its limits [{:.6g}, {:.6g}] rad",
                                         j + 1, slave.coordinateName(j), q0[j], lo, hi));
          }
        }
      }
      sim::ArmTracker arm(slave, tc, q0);
      // The rig serve builds (its --rig, else the robot's own, else the built-in designed one):
      // with the same rig the sensor ids agree.
      safety::RigConfig rig_config = cycle::SafetySettings{}.rig;
      if (!o->rig.empty()) {
        try {
          rig_config = safety::loadRig(o->rig).config;
        } catch (const InputError& e) {
          throw InputError(std::string("--rig: ") + e.what());
        }
      } else if (const auto own = cycle::defaultRig(o->robot)) {
        rig_config = own->rig.config;
      }
      printModelNotes(slave);
      for (const auto& w : kinematics::fittedCollisionWarnings(slave)) fmt::print(stderr, "teleomap: warning: {}\n", w);
      const safety::SensorRig rig = safety::makeSensorRig(slave, rig_config);
      std::optional<sim::Scene> scene;
      std::optional<sim::SceneIndex> scene_index;  // once per scene: the cycle costs what is near
      if (!o->scene.empty()) {
        scene = sim::loadScene(o->scene);
        scene_index.emplace(*scene);
      }
      sim::ProximitySimulator proximity(slave, rig);
      if (scene_index) proximity.setSceneIndex(&*scene_index);
      std::vector<int> clearance_candidates;
      kinematics::Data data(slave);
      std::vector<safety::Reading> readings(static_cast<std::size_t>(rig.numSensors()));
      if (readings.size() > tr::kMaxSensors) throw InputError("robot-sim: the rig has more than 512 sensors");
      std::optional<tr::AuthKey> key;
      if (!o->key.empty()) key = tr::loadAuthKey(o->key);
      const sockaddr_in server = tr::toSockaddr(tr::parseDestination(o->server, "--server"));
      tr::UdpSocket state_socket, command_socket;
      command_socket.bind(tr::parseEndpoint(o->listen, "--listen"));
      tr::SessionClient session(key);
      const auto writeSummary = [&](const nlohmann::json& s) {
        fmt::print("{}\n", jsonText(s));
        if (summary_out) summary_out->write(jsonText(s, 2) + "\n");
      };
      g_stop = false;
      std::signal(SIGINT, onRobotSimSignal);
      std::signal(SIGTERM, onRobotSimSignal);
      // --duration and Ctrl-C/SIGTERM hold from the start, the wait for serve's welcome included:
      // without a duration the wait ends after 10 s; with one, when it is over.
      const double run_start = tr::monotonicSeconds();
      const double wait = o->duration > 0 ? o->duration : 10.0;
      if (!session.handshake(state_socket, server, wait, &g_stop)) {
        if (g_stop) {
          fmt::print("robot-sim: stopped before {} answered (no session opened)\n", o->server);
          writeSummary({{"commands", 0}, {"rejected_commands", 0}, {"before_session", 0}, {"states_sent", 0},
                        {"alarms_raised", 0}, {"blind_alarms", 0}, {"max_tracking_error", 0.0}, {"min_clearance", nullptr},
                        {"sensors", rig.numSensors()}, {"sessions", 0}});
          return 0;
        }
        throw InputError(fmt::format("robot-sim: no welcome from {} within {:.6g} s{} (is serve running with "
                                     "--robot-listen and the same key?)",
                                     o->server, wait, o->duration > 0 ? " (--duration)" : ""));
      }
      fmt::print("robot-sim: {} with {} sensors, session open with {}, commands on {}\n", slave.name(), rig.numSensors(),
                 o->server, o->listen);
      std::fflush(stdout);

      Eigen::VectorXd command = arm.q();
      std::uint64_t before_session = 0;  // commands waiting from before the session (other key): dropped
      {
        std::array<std::uint8_t, 16384> drop{};
        sockaddr_in from{};
        bool truncated = false;
        while (command_socket.receive(drop, from, truncated) >= 0) ++before_session;
      }
      std::uint64_t commands = 0, rejected = 0, alarms_raised = 0, blind_alarms = 0, states = 0, last_seq = 0;
      bool have_seq = false;
      double min_clearance = sim::kNoHit, max_error = 0.0;
      std::deque<std::pair<double, std::vector<std::uint8_t>>> queue;  // delayed datagrams
      std::mt19937_64 rng(7);
      std::array<std::uint8_t, 16384> rx{};
      std::array<std::uint8_t, tr::kMaxRobotDatagram + tr::kAuthTagBytes> buf{}, sealed{};
      tr::RobotMessage m;
      // A restarted serve knows nothing of this session: it takes none of this robot's states, so it
      // sends no command at all (nothing is commanded to a robot whose state it has not taken), or
      // only commands tagged with another key. After 0.5 s without a command of this session,
      // once some came, the robot opens a new session.
      double last_valid_command = tr::monotonicSeconds();
      std::uint64_t rejected_since_valid = 0, sessions = 1;
      bool had_commands = false;
      const double period = 1.0 / o->rate, start = tr::monotonicSeconds();
      const double deadline = run_start + o->duration;  // --duration counts from the process's start
      double next = start;
      while (!g_stop) {
        const double now = tr::monotonicSeconds(), t = now - start;
        if (o->duration > 0 && now >= deadline) break;
        // Commands: the robot session's tag and increasing sequence numbers, else refused.
        sockaddr_in from{};
        bool truncated = false;
        long n;
        while ((n = command_socket.receive(rx, from, truncated)) >= 0) {
          std::span<const std::uint8_t> payload;
          if (truncated || !session.open({rx.data(), static_cast<std::size_t>(n)}, payload)) {
            ++rejected;
            ++rejected_since_valid;
            continue;
          }
          const auto j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
          if (j.is_discarded() || !j.contains("seq") || !j["seq"].is_number_unsigned() || !j.contains("q") ||
              !j["q"].is_array() || j["q"].size() != static_cast<std::size_t>(slave.nq())) {
            ++rejected;
            continue;
          }
          const auto seq = j["seq"].get<std::uint64_t>();
          if (have_seq && seq <= last_seq) {
            ++rejected;
            continue;
          }
          have_seq = true;
          last_seq = seq;
          last_valid_command = now;
          rejected_since_valid = 0;
          had_commands = true;
          for (int k = 0; k < slave.nq(); ++k) {
            const auto& v = j["q"][static_cast<std::size_t>(k)];
            if (v.is_number()) command[k] = v.get<double>();
          }
          if (j.contains("alarms") && j["alarms"].is_array()) {
            for (const auto& a : j["alarms"]) {
              if (!a.is_object() || a.value("event", "") != "raise") continue;
              ++alarms_raised;
              if (a.value("level", "") == "blind") ++blind_alarms;  // a sensor serve cannot see through
            }
          }
          ++commands;
        }
        if ((rejected_since_valid > 10 || had_commands) && now - last_valid_command > 0.5) {
          if (session.handshake(state_socket, server, o->duration > 0 ? std::clamp(deadline - now, 0.0, 2.0) : 2.0, &g_stop)) {
            ++sessions;
            have_seq = false;
            fmt::print("robot-sim: serve restarted? new session opened\n");
            std::fflush(stdout);
          }
          rejected_since_valid = 0;
          last_valid_command = tr::monotonicSeconds();
        }
        arm.step(command, period);
        max_error = std::max(max_error, (command - arm.q()).cwiseAbs().maxCoeff());
        kinematics::forwardKinematics(slave, data, arm.q());
        if (scene) {
          proximity.read(arm.q(), *scene, t, readings);
          min_clearance = std::min(min_clearance, sim::minimumClearance(slave, data, *scene, t, nullptr, nullptr, sim::kNoHit,
                                                                           &*scene_index, &clearance_candidates));
        }
        // The state datagram.
        m.seq = session.nextSeq();
        m.t = now;
        m.nq = static_cast<std::uint8_t>(slave.nq());
        m.has_velocity = true;
        for (int k = 0; k < slave.nq(); ++k) {
          m.q[static_cast<std::size_t>(k)] = arm.q()[k];
          m.qd[static_cast<std::size_t>(k)] = arm.qd()[k];
        }
        m.first_sensor = 0;
        // A rig fault (a bus down) while the arm goes on reporting its pose: serve's sensors go blind.
        const bool blind = o->blind_at >= 0 && t >= o->blind_at && t < o->blind_at + o->blind_for;
        m.n_sensors = blind ? 0 : static_cast<std::uint16_t>(readings.size());
        for (std::size_t i = 0; i < readings.size(); ++i) m.distance[i] = readings[i].distance;
        const std::size_t len = o->binary ? tr::encodeRobotStateBinary(m, buf)
                                          : tr::encodeRobotStateJson(m, {reinterpret_cast<char*>(buf.data()), buf.size()});
        const std::size_t sl = session.seal({buf.data(), len}, sealed);
        const bool lost = o->lose_at >= 0 && t >= o->lose_at && t < o->lose_at + o->lose_for;
        if (!lost && sl > 0) {
          for (int copy = 0; copy < (o->duplicate ? 2 : 1); ++copy) queue.emplace_back(now + (t >= o->delay_at ? o->delay : 0.0), std::vector<std::uint8_t>(sealed.begin(), sealed.begin() + static_cast<long>(sl)));
        }
        for (int g = 0; g < o->garbage; ++g) {
          std::vector<std::uint8_t> junk(rng() % 300);
          for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
          if (!junk.empty() && rng() % 2 == 0) junk[0] = '{';
          state_socket.send(junk, server);
        }
        while (!queue.empty() && queue.front().first <= now) {
          state_socket.send(queue.front().second, server);
          ++states;
          queue.pop_front();
        }
        next += period;
        const double after = tr::monotonicSeconds();
        if (after > next) {
          while (next < after) next += period;
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(next - after));
      }
      nlohmann::json s = {{"commands", commands},       {"rejected_commands", rejected}, {"before_session", before_session}, {"states_sent", states},
                          {"alarms_raised", alarms_raised}, {"blind_alarms", blind_alarms}, {"max_tracking_error", max_error},
                          {"min_clearance", scene ? nlohmann::json(min_clearance) : nlohmann::json(nullptr)},
                          {"sensors", rig.numSensors()}, {"sessions", sessions}};
      writeSummary(s);
      return 0;
    };
  });
}

}  // namespace teleomap::cli
