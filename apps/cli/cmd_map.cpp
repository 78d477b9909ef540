// teleomap map INPUT [--out DIR] [--mapping table|baseline|FILE.yaml] [--robot ROBOT] ...
// Runs a motion through the joint-group mapping (paper Table 1 by default) or the Cartesian
// forward-inverse baseline, and writes the slave's joint angles and end-effector path (CSV) and
// the similarity, smoothness and timing metrics (JSON), with a one-screen summary.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "import_options.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/json_text.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/metrics/metrics_json.hpp"

namespace teleomap::cli {

namespace {

struct MapOptions {
  std::string input;
  std::string out;
  std::string mapping = "table";
  std::string table;  // "": the robot profile's default
  std::string robot = "lingxi5";
  std::string habitual;  // "": the robot profile's default
  std::string ik = "nrjl";
  std::string start = "mapped";
  std::string tip;  // "": the robot profile's tool link
  double stature = human::kDefaultStature;
  double scale = 0.0;
  int repeat = 20;
  bool quiet = false;
  ImportFlags import;  // how a recording is read (--units, --up-axis, calibration; docs/motion-sources.md)
};

nlohmann::json orNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

int runMap(const MapOptions& o) {
  if (o.input.empty()) throw InputError("map: no motion given (a built-in name, .bvh/.fbx or .csv file)");
  ImportFlags flags = o.import;
  flags.verb = "teleomap map";
  const auto calibration = calibrationOutput(flags);  // checked (and staged) before the import
  io::MotionLoadOptions mlo;
  applyImportOptions(o.import, mlo);
  mlo.stature = o.stature;
  io::ExtractionReport rep;
  const human::MotionClip clip = io::loadMotion(o.input, mlo, &rep);
  saveCalibration(calibration.get(), flags, rep, o.input, mlo);
  if (clip.size() < 2) throw InputError(fmt::format("map: {} has {} frame(s); need at least 2", o.input, clip.size()));
  // The output place is checked (and staged) before the mapping runs.
  const bool baseline = o.mapping == "baseline";
  const std::string out_path = o.out.empty() ? "map_" + clip.name + (baseline ? "_baseline" : "") : o.out;
  if (o.out.empty()) checkOutputName(out_path, "the default --out (from the motion's name)");
  OutputSpec spec = outputSpec(out_path, OutputKind::Folder, "--out", o.import.force, "teleomap map");
  // A map folder written before outputs were marked: slave.csv (header "time_s,...") and metrics.json.
  spec.adopt = [](const std::filesystem::path& dir) -> std::optional<std::vector<std::string>> {
    std::ifstream csv(dir / "slave.csv");
    std::string header;
    if (!std::getline(csv, header) || header.rfind("time_s,", 0) != 0) return std::nullopt;
    std::vector<std::string> files = {"slave.csv"};
    if (std::filesystem::is_regular_file(dir / "metrics.json")) files.emplace_back("metrics.json");
    return files;
  };
  OutputFolder out(std::move(spec));
  const kinematics::Model master = human::loadHumanArm(o.stature);
  const auto slave_path = kinematics::resolveRobot(o.robot);
  // The chain to --tip, as synthesize and fk select it: a branching URDF works with --tip.
  const kinematics::Model slave = loadRobotChain(o.robot, o.tip);

  mapping::ClipRunOptions ro;
  ro.robot = o.robot;
  ro.baseline = o.mapping == "baseline";
  ro.table = (o.mapping == "table" || ro.baseline) ? o.table : o.mapping;
  ro.habitual = o.habitual;
  ro.start_at_mapped = o.start == "mapped";
  ro.timing_repeat = o.repeat;
  ro.tip_link = o.tip;
  if (o.ik == "nrjl") ro.baseline_options.solver = mapping::IkSolver::NrJl;
  else if (o.ik == "lma") ro.baseline_options.solver = mapping::IkSolver::Lma;
  else throw InputError("map: --ik must be nrjl or lma, got '" + o.ik + "'");
  ro.baseline_options.scale = o.scale;
  const mapping::ClipRun run = mapping::runClip(clip, master, slave, ro);
  const size_t n = clip.size();
  if (ro.baseline && static_cast<double>(run.counts.ik_failures) > mapping::kBaselineMaxFailureShare * static_cast<double>(n)) {
    // The slave held its last good pose on most frames: any metric would describe that pose, not
    // the baseline (a cosine of 0.00 with exit 0 reads as a result).
    throw InputError(fmt::format(
        "map: the baseline's IK failed on {} of {} frames ({:.0f} %, more than {:.0f} %): the scaled hand (scale {:.3f}) "
        "lies outside what {} reaches from its last solution; nothing written. Try a smaller --scale, --ik lma, or "
        "the table mapping", run.counts.ik_failures, n, 100.0 * static_cast<double>(run.counts.ik_failures) / static_cast<double>(n),
        100.0 * mapping::kBaselineMaxFailureShare, run.baseline_scale, slave.name()));
  }
  const auto& sim = run.similarity;
  const auto& sim_goal = run.similarity_goal;
  const auto& smooth = run.smoothness;
  const auto& c = run.counts;
  nlohmann::json config;
  if (ro.baseline) {
    config = {{"ik", o.ik}, {"scale", run.baseline_scale}, {"start", o.start}};
  } else {
    config = {{"table", run.table_source}, {"habitual", run.habitual_source.empty() ? std::string("none") : run.habitual_source},
              {"start", o.start}, {"discontinuity_max_rad", run.max_discontinuity},
              {"tool_goal_steps", run.tool_goal ? ro.mapper.tool_goal_iterations : 0}};
  }

  {
    std::ostringstream csv;
    csv << "time_s";
    for (int k = 0; k < slave.nq(); ++k) csv << "," << slave.coordinateName(k) << "_rad";
    csv << ",ee_x_m,ee_y_m,ee_z_m,hand_x_m,hand_y_m,hand_z_m,flags";
    for (int k = 0; k < master.nq(); ++k) csv << ",human_" << master.coordinateName(k) << "_rad";
    const bool grip = !run.grip.empty();
    if (grip) csv << ",aperture,grip_" << run.profile.gripper.joint << ",grip_mode";
    csv << "\n";
    for (size_t i = 0; i < n; ++i) {
      csv << fmt::format("{:.6f}", clip.time[i]);
      for (int k = 0; k < slave.nq(); ++k) csv << fmt::format(",{:.9g}", run.target[i][k]);
      csv << fmt::format(",{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}", run.ee[i].x(), run.ee[i].y(), run.ee[i].z(),
                         run.hand[i].x(), run.hand[i].y(), run.hand[i].z(), run.flags[i]);
      for (int k = 0; k < master.nq(); ++k) csv << fmt::format(",{:.9g}", clip.q[i][k]);
      if (grip) {
        const mapping::GripStep& g = run.grip[i];
        csv << (g.aperture >= 0 ? fmt::format(",{:.6g}", g.aperture) : std::string(",")) << fmt::format(",{:.9g},", g.command)
            << mapping::toString(g.mode);
      }
      csv << "\n";
    }
    out.write("slave.csv", csv.str());
  }
  nlohmann::json j;
  j["motion"] = {{"name", clip.name}, {"source", clip.source}, {"frames", n}, {"duration_s", clip.duration()},
                 {"rate_hz", clip.rate}};
  j["mapping"] = run.method;
  j["robot"] = slave_path.string();
  j["config"] = config;
  j["metrics"] = metrics::toJson(run.metrics);
  j["similarity"] = {{"shape_distance", orNull(sim.shape_distance)},
                     {"intuitive_distance", orNull(sim.intuitive_distance)},
                     {"valid", sim.valid},
                     {"shape_scale", sim.shape_scale},
                     {"intuitive_scale", sim.intuitive_scale},
                     {"procrustes_rotation_rad", sim.rotation_angle},
                     {"hand_rms_size_m", sim.hand_rms_size},
                     {"robot_rms_size_m", sim.robot_rms_size},
                     {"definition", "dimensionless in [0,1]; see include/teleomap/metrics/path_metrics.hpp"}};
  j["similarity_goal"] = {{"shape_distance", orNull(sim_goal.shape_distance)},
                          {"intuitive_distance", orNull(sim_goal.intuitive_distance)},
                          {"valid", sim_goal.valid},
                          {"note", "goal poses (mapped / IK solution) before the velocity limits"}};
  j["smoothness"] = {{"peak_joint_speed_rad_s", smooth.peak_speed}, {"peak_joint_speed_joint", smooth.peak_speed_joint},
                     {"peak_joint_accel_rad_s2", smooth.peak_accel},
                     {"peak_joint_jerk_rad_s3", smooth.peak_jerk}, {"rms_joint_jerk_rad_s3", smooth.rms_jerk}};
  j["timing"] = {{"mean_cycle_s", run.mean_cycle}, {"per_frame_p50_s", run.timing.p50}, {"per_frame_p99_s", run.timing.p99},
                 {"per_frame_max_s", run.timing.max}};
  j["counts"] = {{"ik_failures", c.ik_failures},           {"ik_position_only", c.ik_position_only},
                 {"outside_habitual", c.outside_habitual},
                 {"at_position_limit", c.at_position_limit}, {"velocity_limited", c.velocity_limited},
                 {"input_rejected", c.input_rejected},       {"engaging", c.engaging}};
  if (!run.grip.empty()) {
    const auto& gs = run.profile.gripper;
    long held = 0, limited = 0;
    for (const auto& g : run.grip) held += g.mode == mapping::GripMode::HoldNoSource, limited += g.speed_limited;
    j["gripper"] = {{"joint", gs.joint}, {"type", gs.type}, {"closed", gs.closed}, {"open", gs.open},
                    {"speed", gs.speed}, {"aperture_source", clip.grip_source}, {"frames_held_without_aperture", held},
                    {"frames_speed_limited", limited}};
  }
  j["warnings"] = run.warnings;
  out.write("metrics.json", jsonText(j, 2) + "\n");
  out.commit();
  const std::filesystem::path shown(out_path);
  if (!o.quiet) {
    for (const auto& w : run.warnings) fmt::print(stderr, "teleomap: warning: {}\n", w);
    fmt::print("{} -> {} via {}{}\n", clip.name, slave.name(), run.method,
               run.tool_goal ? fmt::format(" {} with its tool goal ({} steps)", run.table_source, ro.mapper.tool_goal_iterations)
                             : (run.table_source.empty() ? std::string() : " " + run.table_source));
    fmt::print("  frames {} over {:.2f} s ({:.0f} Hz)\n", n, clip.duration(), clip.rate);
    const auto& mm = run.metrics;
    const auto intuitive = [](const metrics::PathFeel& f) {
      return f.similarity.valid ? fmt::format("{:.3f}", f.similarity.intuitive_distance) : std::string("n/a");
    };
    fmt::print("  what the operator feels      mapped target   command\n");
    fmt::print("  direction cosine             {:>13}   {:>7}   (palm vs tool over 50 ms windows; 1 = same way)\n",
               metrics::formatMaybe(mm.mapped.direction.mean_cosine), metrics::formatMaybe(mm.commanded.direction.mean_cosine));
    fmt::print("  reversed windows [%]         {:>13}   {:>7}\n", metrics::formatMaybe(mm.mapped.direction.reversed_share, 1, 100),
               metrics::formatMaybe(mm.commanded.direction.reversed_share, 1, 100));
    fmt::print("  intuitive distance           {:>13}   {:>7}   (scale and translation only; 0 = same path)\n",
               intuitive(mm.mapped), intuitive(mm.commanded));
    fmt::print("  upper arm / forearm [deg]    {:>6} / {:<6}   {:>3} / {:<3}   (angle to the slave's counterparts)\n",
               metrics::formatMaybe(mm.mapped.posture.upper_arm.mean, 1, 180 / M_PI),
               metrics::formatMaybe(mm.mapped.posture.forearm.mean, 1, 180 / M_PI),
               metrics::formatMaybe(mm.commanded.posture.upper_arm.mean, 0, 180 / M_PI),
               metrics::formatMaybe(mm.commanded.posture.forearm.mean, 0, 180 / M_PI));
    fmt::print("  longest freeze [s], lag [s]  {:>6} / {:<6}   {:>3} / {:<3}\n", metrics::formatMaybe(mm.mapped.longest_freeze, 2),
               metrics::formatMaybe(mm.mapped.lag, 2), metrics::formatMaybe(mm.commanded.longest_freeze, 2),
               metrics::formatMaybe(mm.commanded.lag, 2));
    fmt::print("  shape distance      {:.4f}   (Procrustes: rotation {:.1f} deg, scale {:.3f}; 0 = same shape)\n",
               sim.shape_distance, sim.rotation_angle * 180 / M_PI, sim.shape_scale);
    fmt::print("  intuitive distance  {:.4f}   (scale and translation only)\n", sim.intuitive_distance);
    fmt::print("  before vel. limits  shape {:.4f}, intuitive {:.4f} (the mapping's geometry alone)\n",
               sim_goal.shape_distance, sim_goal.intuitive_distance);
    fmt::print("  path RMS size       hand {:.3f} m, end effector {:.3f} m\n", sim.hand_rms_size, sim.robot_rms_size);
    fmt::print("  peak joint speed    {:.3f} rad/s (joint {}), peak jerk {:.1f} rad/s^3\n", smooth.peak_speed,
               smooth.peak_speed_joint + 1, smooth.peak_jerk);
    fmt::print("  time per frame      mean {:.3f} us, p99 {:.3f} us, max {:.3f} us\n", run.mean_cycle * 1e6,
               run.timing.p99 * 1e6, run.timing.max * 1e6);
    fmt::print("  frames: IK failures {}, outside habitual {}, at position limit {}, velocity limited {}, "
               "rejected {}, engaging {}\n", c.ik_failures, c.outside_habitual, c.at_position_limit,
               c.velocity_limited, c.input_rejected, c.engaging);
    if (c.ik_position_only > 0) {
      fmt::print("  frames solved on position alone (the orientation dropped: {} has {} joints) {}\n", slave.name(),
                 slave.nq(), c.ik_position_only);
    }
    fmt::print("  wrote {} and {}\n", (shown / "slave.csv").string(), (shown / "metrics.json").string());
  }
  return 0;
}

}  // namespace

void registerMapCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* sub = app.add_subcommand(
      "map", "Run a motion through the joint-group mapping (the robot's table: its profile's synthesized default, or the paper's Table 1 with --table lingxi5_table1) or the Cartesian "
             "forward-inverse baseline; write slave joint angles and end-effector path (slave.csv) "
             "and similarity/smoothness/timing metrics (metrics.json).");
  sub->add_option("INPUT", o->input, "Motion: built-in name (wrist_wrestling, lucky_cat, kite, ...), "
                                     ".bvh/.fbx recording or .csv angle table")->required();
  sub->add_option("--out", o->out, "Output folder (default: ./map_<motion>[_baseline]); an existing one is replaced "
                                   "only when teleomap wrote it (see --force)");
  addForceFlag(sub, o->import.force);
  sub->add_option("--mapping", o->mapping, "table (the --table, default the robot's own), baseline, or a "
                                         "table FILE.yaml or built-in table name")->capture_default_str();
  sub->add_option("--table", o->table, "Mapping table for --mapping table: file or built-in name "
                                       "(default: the robot's own, from its profile)");
  sub->add_option("--robot", o->robot, "Slave robot: URDF file or built-in name")->capture_default_str();
  sub->add_option("--tip", o->tip, "End-effector link of the slave and the tip of its chain, as synthesize takes it (default: the robot profile's; a branching URDF needs it)");
  sub->add_option("--habitual", o->habitual, "Habitual workspace file or built-in name (default: the robot's "
                                             "own); 'none' to clamp only to the table's ranges");
  sub->add_option("--stature", o->stature, "Operator stature [m] (segment lengths)")->capture_default_str();
  sub->add_option("--ik", o->ik, "Baseline IK solver: nrjl (KDL NR_JL) or lma (KDL LMA)")->capture_default_str();
  sub->add_option("--scale", o->scale, "Baseline: slave metres per hand metre (0 = 0.9 x reach ratio)")
      ->capture_default_str();
  sub->add_option("--start", o->start, "Slave start pose: mapped (the first frame's target, no ramp) "
                                       "or zero (engage ramp from the zero pose)")->capture_default_str();
  sub->add_option("--repeat", o->repeat, "Passes over the clip for the mean time per frame")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No summary on stdout");
  addImportOptions(sub, o->import);
  sub->callback([o, sub, &runner] {
    runner = [o, sub] {
      // An option that the chosen mapping does not use is an error, not silently ignored (issue 22,
      // item 15: `--mapping baseline --table broken.yaml` exited 0 without reading the table).
      const auto given = [sub](const char* name) { return sub->get_option(name)->count() > 0; };
      const bool baseline = o->mapping == "baseline";
      if (baseline) {
        for (const char* unused : {"--table", "--habitual"}) {
          if (given(unused)) {
            throw InputError(fmt::format("map: {} is not used with --mapping baseline (the baseline maps the hand "
                                         "through the robot's inverse kinematics, without a table); drop it",
                                         unused));
          }
        }
      } else {
        for (const char* unused : {"--ik", "--scale"}) {
          if (given(unused)) {
            throw InputError(fmt::format("map: {} is an option of the Cartesian baseline; give --mapping baseline or "
                                         "drop it", unused));
          }
        }
        if (o->mapping != "table" && given("--table")) {
          throw InputError(fmt::format("map: --mapping {} and --table {} both name the table; give one of them",
                                       o->mapping, o->table));
        }
      }
      if (o->start != "mapped" && o->start != "zero") throw InputError("map: --start must be mapped or zero");
      if (o->repeat < 1) throw InputError("map: --repeat must be >= 1");
      if (!std::isfinite(o->scale) || o->scale < 0) {
        throw InputError(fmt::format("map: --scale {} must be a finite number >= 0 (0 = automatic)", o->scale));
      }
      if (!std::isfinite(o->stature)) throw InputError("map: --stature must be a finite number [m]");
      return runMap(*o);
    };
  });
}

}  // namespace teleomap::cli
