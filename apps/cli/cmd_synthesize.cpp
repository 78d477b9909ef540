// teleomap synthesize ROBOT [--tip LINK] [--habitual FILE] [--out TABLE.yaml] [options]
// Writes a joint-group mapping table (Eq. 1 rows, piecewise segments) for any serial arm given by
// its URDF, fitted over the operator's habitual workspace so that the slave follows the operator
// (docs/mapping.md, "Table synthesis"). Prints the fit residual per slave joint, then the
// operator-felt metrics of the new table on random held-out paths and on the shipped motions, none
// of which is used in the fit.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli_util.hpp"
#include "commands.hpp"
#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/mapping/heldout_paths.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"

namespace teleomap::cli {

namespace {

struct SynthesizeCliOptions {
  std::string robot;
  std::string tip;
  std::string habitual;
  std::string out;
  mapping::SynthesisOptions synth;
  long long seed = 1;
  bool no_evaluate = false;  // a plain flag: "!--no-evaluate" showed as "--no-evaluate{false}" in the help
  int heldout_paths = 100;
  bool force = false;
};

// The shipped motions the table is judged on (never used in the fit).
const char* const kJudgedMotions[] = {"wrist_wrestling", "lucky_cat", "kite"};

int runSynthesize(const SynthesizeCliOptions& o) {
  if (o.seed < 0) throw InputError(fmt::format("synthesize: --seed {} must be >= 0", o.seed));
  if (o.heldout_paths < 0 || o.heldout_paths > 10000) {
    throw InputError(fmt::format("synthesize: --heldout-paths {} is outside [0, 10000]", o.heldout_paths));
  }
  const auto urdf = kinematics::resolveRobot(o.robot);
  const kinematics::Model slave = loadRobotChain(o.robot, o.tip);
  mapping::RobotProfile profile = mapping::loadRobotProfile(o.robot, slave);
  if (!o.tip.empty()) {
    if (profile.tip_link != o.tip) profile = mapping::deriveRobotProfile(slave, o.tip);
  }
  const kinematics::Model master = human::loadHumanArm();
  const std::string hab_name = !o.habitual.empty() ? o.habitual : (!profile.habitual.empty() ? profile.habitual : "operator_habitual");
  const mapping::HabitualWorkspace habitual = mapping::loadHabitualWorkspace(hab_name, &master, &slave);
  if (profile.derived_counterparts) {
    fmt::print(stderr, "teleomap: {}: upper arm {} -> {}, forearm {} -> {}, tip {} (derived from the URDF; declare "
                       "them in {} to choose)\n", slave.name(), profile.upper_arm_from, profile.upper_arm_to,
               profile.forearm_from, profile.forearm_to, profile.tip_link,
               std::filesystem::path(urdf).replace_extension(".profile.yaml").string());
  }
  // The output place is checked (and staged) before the fit, which takes a minute.
  const std::string out_path = o.out.empty() ? slave.name() + "_synth.yaml" : o.out;
  if (o.out.empty()) checkOutputName(out_path, "the default --out (from the robot's name)");
  OutputFile out_file(outputSpec(out_path, OutputKind::File, "--out", o.force, "teleomap synthesize"));
  mapping::SynthesisOptions so = o.synth;
  so.seed = static_cast<std::uint64_t>(o.seed);
  const auto t0 = std::chrono::steady_clock::now();
  so.progress = [t0](const std::string& stage, int done, int total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print(stderr, "\rteleomap: synthesize: {} {}/{} ({:.1f} s)   ", stage, done, total, s);
    if (done == total) fmt::print(stderr, "\n");
  };
  const mapping::SynthesisResult res = mapping::synthesizeTable(master, slave, profile, habitual, so);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The table must load back exactly as the mapper reads it.
  const std::filesystem::path out(out_path);
  const mapping::MappingTable table = mapping::loadMappingTableFromString(res.yaml, out.string(), slave, &master);
  out_file.write(res.yaml);
  fmt::print("{}: {} rows, {} samples, scale {:.3f}, {:.1f} s; wrote {}\n", slave.name(), res.rows, res.samples,
             res.scale, secs, out.string());
  fmt::print("  fit residual on {} held-out samples (table vs posture-consistent target):\n", o.synth.test_samples);
  for (size_t i = 0; i < res.slave_joints.size(); ++i) {
    const char* unit = slave.joint(slave.jointOfCoordinate(static_cast<int>(i))).type == kinematics::JointType::Prismatic ? "m" : "rad";
    fmt::print("    {:<20} rms {:.4f} {}, max {:.4f} {}\n", res.slave_joints[i], res.residual_rms[i], unit, res.residual_max[i], unit);
  }
  fmt::print("  tool: table vs target rms {:.3f} m; target vs scaled palm rms {:.3f} m\n", res.tool_error_rms,
             res.target_tool_error_rms);
  for (const auto& w : table.warnings) fmt::print(stderr, "teleomap: warning: {}\n", w);
  if (o.no_evaluate) return 0;
  mapping::ClipRunOptions ro;
  ro.robot = o.robot;
  ro.table = out.string();
  ro.habitual = hab_name;
  ro.tip_link = profile.tip_link;
  ro.timing_repeat = 1;
  if (o.heldout_paths > 0) {
    // What the operator would feel on motions no fit or choice has seen (docs/mapping.md,
    // "Choosing the synthesis settings"): compare settings of a new arm by this line.
    mapping::HeldoutPathOptions hp;
    hp.paths = o.heldout_paths;
    double cos_sum = 0, rev_sum = 0, dist_sum = 0;
    int defined = 0, meet = 0;
    std::vector<double> dists;
    for (const human::MotionClip& clip : mapping::makeHeldoutPaths(master, habitual, hp)) {
      const mapping::ClipRun run = mapping::runClip(clip, master, slave, ro);
      const auto& m = run.metrics.mapped;
      if (!m.direction.mean_cosine || !m.direction.reversed_share || !m.similarity.valid) continue;
      ++defined;
      cos_sum += *m.direction.mean_cosine;
      rev_sum += *m.direction.reversed_share;
      dist_sum += m.similarity.intuitive_distance;
      dists.push_back(m.similarity.intuitive_distance);
      meet += *m.direction.mean_cosine >= 0.8 && *m.direction.reversed_share <= 0.05 && m.similarity.intuitive_distance <= 0.35;
    }
    if (defined == 0) {
      fmt::print("  on {} held-out random paths (seed {}): every metric undefined (n/a)\n", hp.paths, hp.seed);
    } else {
      std::sort(dists.begin(), dists.end());
      const double median = dists.size() % 2 ? dists[dists.size() / 2]
                                             : 0.5 * (dists[dists.size() / 2 - 1] + dists[dists.size() / 2]);
      fmt::print("  on {} held-out random paths (seed {}, mapped target): dir. cos {:.3f}, reversed {:.1f} %, intuitive "
                 "mean {:.3f} median {:.3f}; {} of {} meet cos >= 0.8, reversed <= 5 %, intuitive <= 0.35\n",
                 hp.paths, hp.seed, cos_sum / defined, 100 * rev_sum / defined, dist_sum / defined, median, meet, defined);
    }
  }
  fmt::print("  on the shipped motions (mapped target / command):\n");
  fmt::print("    {:<34} {:>9} {:>9} {:>9} {:>9}\n", "motion", "dir. cos", "rev. [%]", "intuit.", "cmd cos");
  std::vector<std::string> motions(std::begin(kJudgedMotions), std::end(kJudgedMotions));
  for (const auto& n : builtinNames("mocap", {".bvh"})) motions.push_back((dataDir() / "mocap" / (n + ".bvh")).string());
  for (const auto& name : motions) {
    const human::MotionClip clip = io::loadMotion(name);
    const mapping::ClipRun run = mapping::runClip(clip, master, slave, ro);
    const auto& m = run.metrics;
    fmt::print("    {:<34} {:>9} {:>9} {:>9} {:>9}\n", clip.name, metrics::formatMaybe(m.mapped.direction.mean_cosine),
               metrics::formatMaybe(m.mapped.direction.reversed_share, 1, 100),
               m.mapped.similarity.valid ? fmt::format("{:.3f}", m.mapped.similarity.intuitive_distance) : "n/a",
               metrics::formatMaybe(m.commanded.direction.mean_cosine));
  }
  return 0;
}

}  // namespace

void registerSynthesizeCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<SynthesizeCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "synthesize", "Write a mapping table (Eq. 1 rows, piecewise segments, rows weighted by a second operator joint) for any serial arm from its URDF, "
                    "fitted over the operator's habitual workspace so that the slave follows the operator; "
                    "prints the fit residual per joint and the metrics on the shipped motions.");
  sub->add_option("ROBOT", o->robot, "Slave robot: URDF file or built-in name")->required();
  sub->add_option("--tip", o->tip, "End-effector link (default: the robot profile's, else the chain's last link)");
  sub->add_option("--habitual", o->habitual, "Habitual workspace (operator ranges, optional slave ranges); default: "
                                             "the robot's own, else operator_habitual");
  sub->add_option("--out", o->out, "Table file to write (default: ./<robot>_synth.yaml); an existing file is replaced "
                                   "only when teleomap wrote it (see --force)");
  addForceFlag(sub, o->force);
  sub->add_option("--samples", o->synth.samples, "Fit samples of the habitual workspace")
      ->capture_default_str()->check(CLI::Range(50, 200000));
  sub->add_option("--segments", o->synth.segments, "Piecewise segments per master joint")
      ->capture_default_str()->check(CLI::Range(1, 8));
  sub->add_option("--pair-segments", o->synth.pair_segments,
                  "Grid per joint of the pairwise terms (rows of one master joint weighted by another's angle); "
                  "0 = an additive table")
      ->capture_default_str()->check(CLI::Range(0, 4));
  sub->add_option("--pair-min-contribution", o->synth.pair_min_contribution,
                  "Drop a pairwise term whose values stay within this [rad]")->capture_default_str();
  sub->add_option("--pair-ridge", o->synth.pair_ridge, "Penalty on the pairwise terms' values (per sample)")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Sampling seed (the result is deterministic for a seed)")->capture_default_str();
  sub->add_option("--scale", o->synth.scale, "Palm -> tool scale (0 = automatic: --auto-scale x the spread of the slave's tool over its ranges / the spread of the operator's palm)")
      ->capture_default_str();
  sub->add_option("--margin", o->synth.limit_margin, "Targets kept this far inside a revolute joint's position limits [rad]")
      ->capture_default_str();
  sub->add_option("--prismatic-margin", o->synth.prismatic_margin,
                  "Targets kept this far inside a prismatic joint's position limits [m]")->capture_default_str();
  sub->add_option("--min-contribution", o->synth.min_contribution,
                  "Drop a master joint's effect on a slave joint smaller than this [rad]")->capture_default_str();
  sub->add_option("--natural", o->synth.natural_share, "Share of samples drawn around the middle of the habitual "
                                                     "ranges (normal, sd = range / 4); the rest uniform")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  sub->add_option("--auto-scale", o->synth.auto_scale, "Share of the slave's tool spread the automatic scale uses")
      ->capture_default_str();
  sub->add_option("--tool-goal-share", o->synth.tool_goal_share,
                  "The table's tool goal (the scaled palm the mapper pulls the tool onto) at this share of the rows' "
                  "own palm -> tool scale; 0 = no tool goal, the rows alone (docs/mapping.md, \"The tool goal\")")
      ->capture_default_str()->check(finiteIn(0.0, 2.0));
  sub->add_option("--posture-weight", o->synth.posture_weight,
                  "Weight of upper-arm and forearm alignment with the operator's in the targets (default: the "
                  "robot profile's synthesis: value, else 0.05)");
  sub->add_option("--orientation-weight", o->synth.orientation_weight,
                  "Weight of the tool pointing and rolling as the hand does in the targets (default: the robot "
                  "profile's synthesis: value, else 0.05)");
  sub->add_option("--joint-weight", o->synth.joint_weight,
                  "Joint-space share of the fit, in (0, 1); the rest is tool position (default: the robot "
                  "profile's synthesis: value, else 0.02)");
  sub->add_option("--derivative-weight", o->synth.derivative_weight,
                  "Weight of the tool's response to each operator joint (its direction of motion) in the fit "
                  "(default: the robot profile's synthesis: value, else 1)");
  sub->add_flag("--condition", o->synth.use_condition,
                "Two sets of rows, elbow above / below the shoulder (the paper's condition), joined where the "
                "elbow passes shoulder height by a penalty (the jump left is reported when the table loads)");
  sub->add_option("--heldout-paths", o->heldout_paths,
                  "Random smooth operator paths (5 s each, none from a recording) the new table is judged on "
                  "before the shipped motions; 0 = none")
      ->capture_default_str();
  sub->add_flag("--no-evaluate", o->no_evaluate, "Skip the metrics on the held-out paths and the shipped motions");
  sub->callback([o, &runner] { runner = [o] { return runSynthesize(*o); }; });
}

}  // namespace teleomap::cli
