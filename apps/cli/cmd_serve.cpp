// teleomap serve [INPUT] --listen --send --rate --watchdog --key --log --duration --speed ...
#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <memory>
#include <thread>

#include "cli_util.hpp"
#include "commands.hpp"
#include "import_options.hpp"
#include "live_viewer.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/suit_streams.hpp"
#include "teleomap/runtime/suit_tcp.hpp"
#include "teleomap/runtime/ur_rtde_link.hpp"
#include "teleomap/sim/report_writer.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace teleomap::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

struct ServeOptions {
  std::string input = "udp";
  std::string listen = "127.0.0.1:47001";
  std::string send = "127.0.0.1:47002";
  bool no_send = false;
  std::string alarms_to;  // "": no alarm datagrams
  double rate = 500.0;
  double max_rate = 0.0;  // 0: 4 x rate, at most 4000
  int realtime_priority = 0;
  double watchdog = 0.1;
  std::string key;
  std::string log;
  double duration = 0.0;
  double speed = 1.0;
  double frame_rate = 0.0;
  std::vector<std::string> robot;  // the slave's model and/or its link (KIND:ADDRESS)
  std::string mapping = "table";
  std::string table;
  double stature = 1.70;
  double margin = 0.35;
  double max_age = 0.05;
  int viewer = -1;
  std::string initial;
  std::string scene;
  bool no_safety = false;
  std::string rig;
  std::string robot_listen;   // "": no robot stream
  double robot_timeout = 0.1;
  std::string on_robot_loss = "hold";
  double robot_max_age = 0.05;
  ImportFlags import;  // a replayed recording, or a suit's skeleton
  std::string format = "teleomap";  // --input: the datagrams' format
  std::string skeleton;             // --skeleton FILE.bvh (Axis Neuron streams)
  std::string connect;              // --connect HOST:PORT: Axis Neuron's TCP stream
  std::string mvn_joint_zero = "npose";  // xsens joint-angle datagrams: the pose where the angles are 0
};

void printSummary(const runtime::ControlLoop& loop, double rate) {
  const runtime::ServeSummary& s = loop.summary();
  fmt::print("cycles {} at {:.0f} Hz ({} of them at once for a fresh datagram), overruns {}\n", s.stats.cycles, rate,
             s.stats.input_cycles, s.stats.overruns);
  fmt::print("cycle time [us]  p50 {:.1f}  p99 {:.1f}  max {:.1f}\n", s.stats.compute.percentile(0.5) * 1e6,
             s.stats.compute.percentile(0.99) * 1e6, s.stats.compute.max() * 1e6);
  fmt::print("wake jitter [us] p50 {:.1f}  p99 {:.1f}  max {:.1f}\n", s.stats.jitter.percentile(0.5) * 1e6,
             s.stats.jitter.percentile(0.99) * 1e6, s.stats.jitter.max() * 1e6);
  fmt::print("input: {} accepted", s.input.accepted());
  for (std::size_t v = 1; v < runtime::kVerdictCount; ++v) {
    if (s.input.by_verdict[v] > 0) {
      fmt::print(", {} {}", s.input.by_verdict[v], runtime::toString(static_cast<runtime::Verdict>(v)));
    }
  }
  fmt::print("\nalarm datagrams sent {}", s.alarms_sent);
  if (loop.hasRobotState()) {
    if (loop.robotLink().kind() == runtime::RobotLinkKind::Teleomap) {
      fmt::print("\nrobot stream: {} accepted, {} readings, {} sessions, {} losses", s.robot.accepted(), s.robot_readings,
                 s.robot_sessions, s.robot_losses);
    } else {
      fmt::print("\nrobot link {}: {} states accepted, {} connections, {} drops, {} losses",
                 runtime::toString(loop.robotLink().kind()), s.robot.accepted(), s.robot_sessions, s.robot_drops,
                 s.robot_losses);
    }
    if (s.robot_readings_ignored > 0) fmt::print(", {} readings ignored (no safety layer)", s.robot_readings_ignored);
    for (std::size_t v = 1; v < runtime::kVerdictCount; ++v) {
      if (s.robot.by_verdict[v] > 0) {
        fmt::print(", {} {}", s.robot.by_verdict[v], runtime::toString(static_cast<runtime::Verdict>(v)));
      }
    }
    // Why the link had no usable state at the end (a refusal, a failed connection), if it had none.
    const std::string_view reason = loop.robotLink().status().reason;
    if (!reason.empty()) fmt::print("\nrobot link: {}", reason);
  }
  if (s.grip_no_source > 0) fmt::print("\ngripper held for want of an aperture in {} cycles", s.grip_no_source);
  fmt::print("\ncommands sent {}, send failures {}, watchdog stops {}, log records dropped {}, "
             "limit violations {}\n",
             s.commands_sent, s.send_failures, s.watchdog_stops, s.log_dropped, s.limit_violations);
}

}  // namespace

void registerServeCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* sub = app.add_subcommand(
      "serve", "Real-time teleoperation: master angles in (UDP, or a replayed recording), mapping and "
               "safety at a fixed rate and at once for each fresh datagram, slave commands out (UDP). Protocol: docs/runtime.md.");
  sub->add_option("INPUT", o->input, "'udp' to listen for datagrams, or a recording / built-in motion to replay")
      ->capture_default_str();
  sub->add_option("--listen", o->listen, "Where master datagrams arrive, HOST:PORT")->capture_default_str();
  sub->add_option("--send", o->send, "Where slave commands go, HOST:PORT")->capture_default_str();
  sub->add_flag("--no-send", o->no_send, "Send no commands (log only)");
  sub->add_option("--alarms-to", o->alarms_to, "Where alarm events for the operator's wearable go, HOST:PORT (one "
                                               "JSON datagram per raise or clear; docs/runtime.md); default: none");
  sub->add_option("--rate", o->rate, "Control rate [Hz], 1..1000")->capture_default_str()->check(finiteIn(1, 1000, "Hz"));
  sub->add_option("--max-rate", o->max_rate, "The most cycles per second [Hz], 0..4000: a fresh operator datagram is "
                                             "mapped at once, no sooner than 1/max-rate after the last cycle; 0 = 4 x "
                                             "--rate (at most 4000); <= --rate: the fixed grid only")
      ->capture_default_str()
      ->check(finiteIn(0, 4000, "Hz"));
  sub->add_option("--realtime-priority", o->realtime_priority, "Run the loop under SCHED_FIFO at this priority, "
                                                               "1..99 (needs CAP_SYS_NICE); 0 = the normal scheduler")
      ->capture_default_str()
      ->check(CLI::Range(0, 99));
  sub->add_option("--watchdog", o->watchdog, "Stop and hold when no valid input for this long [s]")
      ->capture_default_str()
      ->check(finiteIn(1e-3, 10, "s"));
  sub->add_option("--key", o->key, "Pre-shared key file (64 hex characters): datagrams must be authenticated");
  sub->add_option("--log", o->log, "CSV log of every cycle (written beside it, moved into place when serve ends; an "
                                   "existing file is replaced only when teleomap wrote it, see --force)");
  addForceFlag(sub, o->import.force);
  sub->add_option("--duration", o->duration, "Stop after this long [s]; 0 = until Ctrl-C (or the replay ends)")
      ->capture_default_str()
      ->check(finiteIn(0, 1e7, "s"));
  sub->add_option("--speed", o->speed, "Replay speed factor")->capture_default_str()->check(finiteIn(1e-3, 100));
  sub->add_option("--frame-rate", o->frame_rate, "Override the recording's frame rate [Hz] (replay)")->check(finiteIn(0, 10000, "Hz"));
  sub->add_option("--robot", o->robot, "The slave: its URDF or built-in name (default lingxi5), and/or its link "
                                      "KIND:ADDRESS, teleomap:HOST:PORT (teleomap's robot stream and commands; "
                                      "what --send and --robot-listen say) or ur-rtde:HOST[:RTDE_PORT[:SCRIPT_PORT]] "
                                      "(a Universal Robots arm over RTDE 30004 and URScript 30002; model ur5 by "
                                      "default); give --robot once for each (docs/runtime.md, 'Robot links')")
      ->allow_extra_args(false);  // one value per --robot, so that a positional INPUT after it stays one
  sub->add_option("--mapping", o->mapping, "table or baseline")->capture_default_str();
  sub->add_option("--table", o->table, "Mapping table file or name (default: the robot's own, named in its profile data/robots/ROBOT.profile.yaml)");
  sub->add_option("--stature", o->stature, "Operator stature [m]")->capture_default_str()->check(finiteIn(1.0, 2.5, "m"));
  sub->add_option("--input", o->format,
                  "The format of the datagrams: teleomap (our angles, docs/runtime.md), xsens (MVN network "
                  "streaming: pose quaternions or joint angles), noitom-binary or noitom-ascii (Axis Neuron BVH "
                  "broadcast; needs --skeleton)")
      ->capture_default_str();
  sub->add_option("--mvn-joint-zero", o->mvn_joint_zero,
                  "xsens joint-angle datagrams: the pose in which MVN's joint angles are 0, npose (arms down, MVN's "
                  "anatomical axes) or tpose (docs/runtime.md)")
      ->capture_default_str();
  sub->add_option("--skeleton", o->skeleton,
                  "noitom-*: the BVH file of the broadcast skeleton (joint order, offsets, channels, as Axis "
                  "Neuron exports it); its frames, if any, fit the references as `convert` would");
  sub->add_option("--connect", o->connect,
                  "noitom-*: connect to Axis Neuron's BVH stream over TCP at HOST:PORT (7001 is its usual "
                  "string-stream port) instead of taking UDP datagrams; reconnects after a drop, the watchdog "
                  "stopping the slave in between (docs/runtime.md)");
  addImportOptions(sub, o->import);
  sub->add_option("--range-margin", o->margin, "Accepted excess over the master joint limits [rad]")
      ->capture_default_str()
      ->check(finiteIn(0, M_PI, "rad"));
  sub->add_option("--max-age", o->max_age, "Datagrams later than this beyond the fastest are stale [s]")
      ->capture_default_str()
      ->check(finiteIn(1e-4, 10, "s"));
  sub->add_option("--initial-slave", o->initial, "The slave's pose at start, comma-separated [rad], within its limits "
                                                 "(default: all zero); the engage ramp starts there (with "
                                                 "--robot-listen: from the pose the robot reports)");
  sub->add_option("--scene", o->scene, "Simulate the proximity sensors against this scene (file or built-in)");
  sub->add_option("--rig", o->rig, "Sensor rig file or built-in rig (designed, paper = the paper's three rings, or a rig shipped in data/rigs such as ur5; default: the robot profile's rig:, else designed)");
  sub->add_flag("--no-safety", o->no_safety, "Run without the safety layer (mapping only)");
  sub->add_option("--robot-listen", o->robot_listen, "Where the robot's state and proximity readings arrive, HOST:PORT "
                                                     "(docs/runtime.md, 'Robot stream'); default: none");
  sub->add_option("--robot-timeout", o->robot_timeout, "The robot stream is lost (and a reading void) after this long "
                                                       "without a valid robot datagram [s]")
      ->capture_default_str()
      ->check(finiteIn(1e-3, 10, "s"));
  sub->add_option("--on-robot-loss", o->on_robot_loss, "hold (the command stays) or stop (the watchdog's stop ramp)")
      ->capture_default_str();
  sub->add_option("--robot-max-age", o->robot_max_age, "Robot datagrams later than this beyond the fastest are stale [s]")
      ->capture_default_str()
      ->check(finiteIn(1e-4, 10, "s"));
  sub->add_option("--viewer", o->viewer, "Serve the live 3D view on http://127.0.0.1:PORT/index.html (0 = any free port)")
      ->check(finiteIn(0, 65535));
  sub->callback([o, sub, &runner] {
    runner = [o, sub] {
      // --robot: at most one model and one link (KIND:ADDRESS).
      std::string model;
      std::optional<runtime::RobotLinkSpec> link;
      std::string link_text;
      for (const std::string& r : o->robot) {
        if (runtime::isRobotLinkSpec(r)) {
          if (link) throw InputError("--robot: two robot links ('" + r + "'); give one");
          link = runtime::parseRobotLinkSpec(r, "--robot");
          link_text = r;
        } else {
          if (!model.empty()) throw InputError("--robot: two robot models ('" + model + "', '" + r + "'); give one");
          model = r;
        }
      }
      const bool ur = link && link->kind == runtime::RobotLinkKind::UrRtde;
      if (model.empty()) model = ur ? "ur5" : "lingxi5";
      const bool send_given = sub->get_option("--send")->count() > 0;
      if (link && link->kind == runtime::RobotLinkKind::Teleomap && send_given) {
        throw InputError("--send: the teleomap link (--robot teleomap:HOST:PORT) names where commands go; give one of them");
      }
      if (link && o->no_send) throw InputError("--no-send: a robot link (--robot KIND:ADDRESS) is there to be commanded");
      if (ur && (send_given || !o->robot_listen.empty())) {
        throw InputError(std::string(send_given ? "--send" : "--robot-listen") +
                         ": teleomap's robot stream; not used with --robot ur-rtde (RTDE carries the state, URScript the commands)");
      }
      // The log's place is checked (and staged) before anything starts.
      std::unique_ptr<OutputFile> log_out;
      if (!o->log.empty()) {
        log_out = std::make_unique<OutputFile>(outputSpec(o->log, OutputKind::File, "--log", o->import.force, "teleomap serve"));
      }
      o->import.verb = "teleomap serve";
      cycle::TeleopConfig tc;
      tc.robot = model;
      if (o->mapping == "table") {
        tc.mapping = cycle::MappingKind::Table;
      } else if (o->mapping == "baseline") {
        tc.mapping = cycle::MappingKind::Baseline;
        // A table the baseline would not read is an error, not ignored (issue 22, item 15).
        if (!o->table.empty()) throw InputError("--table: not used with --mapping baseline (the baseline maps through "
                                                "the robot's inverse kinematics); drop it");
      } else {
        throw InputError("--mapping: '" + o->mapping + "' is neither table nor baseline");
      }
      tc.table = o->table;
      tc.stature = o->stature;
      if (!o->rig.empty()) {
        try {
          const safety::RigFile rig = safety::loadRig(o->rig);
          tc.safety = cycle::parseSafetySettings("", "--rig", &rig);
        } catch (const InputError& e) {
          throw InputError(std::string("--rig: ") + e.what());
        }
      } else if (const auto own = cycle::defaultRig(tc.robot)) {
        // No --rig: the robot's own rig (its profile's rig:), else the built-in designed one.
        tc.safety = cycle::parseSafetySettings("", own->name, &own->rig);
      }
      tc.safety.enabled = !o->no_safety;
      cycle::TeleopPipeline pipeline(tc, sim::sceneSimulation(o->scene));
      printModelNotes(pipeline.slave());
      for (const auto& w : kinematics::fittedCollisionWarnings(pipeline.slave())) fmt::print(stderr, "teleomap: warning: {}\n", w);

      runtime::ServeConfig c;
      c.rate = o->rate;
      c.max_rate = o->max_rate;
      c.realtime_priority = o->realtime_priority;
      c.watchdog_timeout = o->watchdog;
      c.duration = o->duration;
      c.replay_speed = o->speed;
      c.log_path = log_out ? log_out->path().string() : std::string();
      c.listen = runtime::parseEndpoint(o->listen, "--listen");
      if (o->no_send) {
        c.send_to.reset();
      } else {
        c.send_to = runtime::parseDestination(o->send, "--send");
      }
      if (!o->alarms_to.empty()) c.alarms_to = runtime::parseDestination(o->alarms_to, "--alarms-to");
      if (!o->key.empty()) c.key = runtime::loadAuthKey(o->key);
      if (!o->robot_listen.empty()) c.robot_listen = runtime::parseEndpoint(o->robot_listen, "--robot-listen");
      std::unique_ptr<runtime::RobotLink> robot_link;
      if (link && link->kind == runtime::RobotLinkKind::Teleomap) {
        // The robot's command address; its state arrives on --robot-listen (robot-sim's --server default).
        c.send_to = runtime::Endpoint{link->host, link->port};
        if (!c.robot_listen) c.robot_listen = runtime::parseEndpoint("127.0.0.1:47003", "--robot-listen");
      } else if (ur) {
        c.send_to.reset();
        robot_link = std::make_unique<runtime::UrRtdeLink>(*link);
        c.robot_link = robot_link.get();
      }
      c.robot_timeout = o->robot_timeout;
      c.robot_max_age = o->robot_max_age;
      if (o->on_robot_loss == "hold") {
        c.on_robot_loss = runtime::RobotLossPolicy::Hold;
      } else if (o->on_robot_loss == "stop") {
        c.on_robot_loss = runtime::RobotLossPolicy::Stop;
      } else {
        throw InputError("--on-robot-loss: '" + o->on_robot_loss + "' is neither hold nor stop");
      }
      const Eigen::VectorXd lo = pipeline.master().lowerLimits(), hi = pipeline.master().upperLimits();
      c.input_limits.lower.assign(lo.data(), lo.data() + lo.size());
      c.input_limits.upper.assign(hi.data(), hi.data() + hi.size());
      c.input_limits.margin = o->margin;
      c.input_limits.max_age = o->max_age;
      if (!o->initial.empty()) {
        c.initial_slave = parseNumberList(o->initial, "--initial-slave");
        if (c.initial_slave.size() != pipeline.slaveDof()) {
          throw InputError(fmt::format("--initial-slave: {} values, the robot has {} joints",
                                       c.initial_slave.size(), pipeline.slaveDof()));
        }
        for (int j = 0; j < pipeline.slaveDof(); ++j) {
          const double q = c.initial_slave[j], qlo = pipeline.slaveLower()[j], qhi = pipeline.slaveUpper()[j];
          if (!(q >= qlo && q <= qhi)) {
            throw InputError(fmt::format("--initial-slave: joint {} ('{}') is {:.6g} rad, outside its limits [{:.6g}, {:.6g}] rad",
                                         j + 1, pipeline.slave().coordinateName(j), q, qlo, qhi));
          }
        }
      }
      // A suit's stream: the decoder (skeleton, references) is made here, before the loop runs.
      const runtime::InputFormat format = runtime::parseInputFormat(o->format);
      std::unique_ptr<runtime::SuitDecoder> suit;
      if (format != runtime::InputFormat::Teleomap) {
        if (o->input != "udp") throw InputError("--input " + o->format + ": reads a live stream (UDP, or TCP with --connect); give no recording to replay");
        io::MotionLoadOptions mo;
        mo.stature = o->stature;
        applyImportOptions(o->import, mo);
        // --calibration-pose is the posture of live calibrations ({"type":"calibrate"}), unless a
        // calibration frame of the --skeleton file is given.
        const std::string live_pose = mo.calibration_frame >= 0 ? std::string("tpose") : mo.calibration_pose;
        if (mo.calibration_frame < 0) mo.calibration_pose.clear();
        if (format == runtime::InputFormat::Xsens) {
          if (!o->skeleton.empty()) throw InputError("--skeleton: xsens streams the MVN segment model; no skeleton file");
          suit = runtime::SuitDecoder::xsens(mo, runtime::parseMvnJointZero(o->mvn_joint_zero));
        } else {
          if (o->skeleton.empty()) throw InputError("--input " + o->format + ": give the broadcast's skeleton (--skeleton FILE.bvh)");
          suit = runtime::SuitDecoder::noitom(o->skeleton, format == runtime::InputFormat::NoitomAscii, mo);
        }
        saveCalibrationIfAsked(o->import, suit->arm().report(), o->skeleton.empty() ? "xsens" : o->skeleton, mo);
        suit->enableLiveCalibration(live_pose, o->import.save_calibration);
        fmt::print("{} skeleton ({} joints):\n{}", o->format, suit->arm().joints(), describeImport(suit->arm().report()));
        // The stream has no whole clip to judge its wrist reference by (the fallback's test), so
        // only `on` watches its start.
        if (o->import.auto_calibration == "on") {
          suit->enableAutoCalibration();
          const auto& st = suit->autoCalibrationSettings();
          fmt::print("automatic calibration: watching the stream for a T- or N-pose held {:g} s within its first {:g} s\n",
                     st.hold, st.search);
        }
        fmt::print("grasp aperture: {}\n", suit->gripSource());
        c.suit = suit.get();
        if (!o->connect.empty()) {
          if (format == runtime::InputFormat::Xsens) {
            throw InputError("--connect: Axis Neuron's TCP stream; MVN streams UDP only (give no --connect with --input xsens)");
          }
          c.suit_connect = runtime::parseDestination(o->connect, "--connect");
        }
      } else if (!o->connect.empty()) {
        throw InputError("--connect: only for --input noitom-binary|noitom-ascii (Axis Neuron's TCP stream)");
      } else if (!o->skeleton.empty()) {
        throw InputError("--skeleton: only for --input noitom-binary|noitom-ascii");
      }
      human::MotionClip clip;
      if (o->input != "udp") {
        io::MotionLoadOptions mo;
        mo.frame_rate_override = o->frame_rate;
        mo.stature = o->stature;
        applyImportOptions(o->import, mo);
        io::ExtractionReport rep;
        clip = io::loadMotion(o->input, mo, &rep);
        saveCalibrationIfAsked(o->import, rep, o->input, mo);
        if (!rep.auto_calibration.empty()) fmt::print("automatic calibration: {}\n", rep.auto_calibration);
        for (const auto& w : clip.import_warnings) fmt::print(stderr, "teleomap: warning: {}\n", w);
        c.replay = &clip;
      }
      runtime::ControlLoop loop(c, pipeline);
      std::unique_ptr<viewer::LiveViewer> live;
      if (o->viewer >= 0) {
        live = std::make_unique<viewer::LiveViewer>(loop.snapshot(), pipeline.master(), pipeline.slave(), o->viewer,
                                                    sim::sceneJsonText(o->scene));
        fmt::print("live viewer: {}\n", live->url());
      }
      g_stop = false;
      std::signal(SIGINT, onSignal);
      std::signal(SIGTERM, onSignal);
      if (c.replay) {
        fmt::print("replaying {} ({} frames) at {}x, {} Hz\n", clip.source, clip.size(), o->speed, o->rate);
        if (pipeline.gripper().present() && clip.grip.size() != clip.size()) {
          fmt::print(stderr, "teleomap: warning: {} has no grasp aperture ({}): the gripper '{}' holds\n", clip.source,
                     clip.grip_source.empty() ? "the source has none" : clip.grip_source, pipeline.gripper().spec().joint);
        }
      } else {
        fmt::print("listening on {}:{} at {} Hz{}{}\n", c.listen.host, loop.listenPort(), o->rate,
                   c.key ? ", authenticated" : "", suit ? fmt::format(", {} stream", o->format) : std::string());
        if (c.suit_connect) fmt::print("connecting to Axis Neuron at {} (TCP; reconnects after a drop)\n", o->connect);
      }
      if (c.robot_listen) {
        fmt::print("robot stream on {}:{} (on loss: {})\n", c.robot_listen->host, loop.robotPort(), o->on_robot_loss);
      } else if (link) {
        fmt::print("robot link {} (on loss: {})\n", link_text, o->on_robot_loss);
      }
      std::fflush(stdout);
      // The robot link's changes on the console as they happen (a 20 ms poll of the loop's
      // seqlocked notice; the loop itself prints nothing): lost, refused, back.
      std::atomic<bool> monitor_stop{false};
      std::thread monitor;
      if (loop.hasRobotState()) {
        monitor = std::thread([&loop, &monitor_stop, kind = std::string(runtime::toString(loop.robotLink().kind()))] {
          std::uint64_t seen = 0, losses = 0;
          runtime::LinkNotice n;
          while (!monitor_stop.load()) {
            if (loop.linkNotices().read(n) && n.changes != seen) {
              seen = n.changes;
              // A loss shorter than the poll shows as one line: "lost and back".
              const bool blip = n.ok && n.losses > losses;
              losses = n.losses;
              fmt::print("robot link {}: {}{}{}\n", kind,
                         blip ? "lost and back (the slave held or stopped meanwhile)"
                         : n.ok ? "ok" : n.ever_ok ? "lost (the slave holds or stops)" : "waiting for a state",
                         n.reason_len > 0 ? ": " : "", n.reasonText());
              std::fflush(stdout);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
          }
        });
      }
      struct JoinMonitor {  // also when run() throws: a joinable thread's destructor would terminate
        std::atomic<bool>& stop;
        std::thread& thread;
        ~JoinMonitor() {
          stop = true;
          if (thread.joinable()) thread.join();
        }
      };
      {
        JoinMonitor join{monitor_stop, monitor};
        loop.run(g_stop);
      }
      printSummary(loop, o->rate);
      if (log_out) {
        if (!loop.summary().log_error.empty()) throw InputError("--log " + o->log + ": cannot write: " + loop.summary().log_error);
        log_out->commit();
      }
      if (o->realtime_priority > 0 && !loop.summary().realtime) {
        fmt::print(stderr, "teleomap: warning: --realtime-priority was refused (needs CAP_SYS_NICE); the loop ran "
                           "under the normal scheduler\n");
      }
      if (suit) {
        fmt::print("{} stream: {} frames decoded, {} live calibrations{}", o->format, suit->counters().by_reason[0],
                   suit->calibrations(),
                   o->import.save_calibration.empty() ? std::string() : " (saved to " + o->import.save_calibration + ")");
        for (std::size_t e = 1; e < runtime::kSuitErrorCount; ++e) {
          if (suit->counters().by_reason[e] > 0) {
            fmt::print(", {} {}", suit->counters().by_reason[e], runtime::toString(static_cast<runtime::SuitError>(e)));
          }
        }
        if (const runtime::SuitTcpClient* tcp = loop.suitTcp()) {
          fmt::print(", TCP {}: {} connections, {} drops, {} bytes skipped", o->connect, tcp->connections(), tcp->drops(),
                     tcp->skippedBytes());
        }
        // Finger tracking is only known once it streams: how many frames carried an aperture.
        if (suit->format() == runtime::InputFormat::Xsens) fmt::print(", {} with a grasp aperture", suit->xsensGripFrames());
        fmt::print("\n");
        if (suit->autoCalibrationEnabled()) {
          const io::HeldPosture& a = suit->autoCalibration();
          fmt::print("automatic calibration: {}{}\n",
                     a.found || a.searched_all ? io::describe(a, suit->autoCalibrationSettings())
                                               : fmt::format("still searching when the stream ended ({} frames)", a.frames),
                     suit->autoCalibrationSkipped() ? " (not applied: a requested calibration was running)" : "");
        }
      }
      // Failed sends are counted in the loop (never fatal there); the run's outcome says so. A
      // serve that delivered no command at all did not teleoperate: exit 2 (issue 22, item 15).
      const runtime::ServeSummary& sum = loop.summary();
      if (sum.send_failures > 0) {
        const std::string why = std::strerror(sum.last_send_errno);
        if (c.send_to && sum.commands_sent == 0) {
          throw InputError(fmt::format("--send {}: no command could be sent ({} sends failed; last error: {})", o->send,
                                       sum.send_failures, why));
        }
        fmt::print(stderr, "teleomap: warning: {} datagrams could not be sent (commands to --send, alarms to "
                           "--alarms-to; last error: {})\n", sum.send_failures, why);
      }
      return 0;
    };
  });
}

}  // namespace teleomap::cli
