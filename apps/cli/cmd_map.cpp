// teleomap map INPUT [--out DIR] [--mapping table|baseline|FILE.yaml] [--robot ROBOT] ...
// Runs a motion through the joint-group mapping (paper Table 1 by default) or the Cartesian
// forward-inverse baseline, and writes the slave's joint angles and end-effector path (CSV) and
// the similarity, smoothness and timing metrics (JSON), with a one-screen summary.
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/motion_source.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/sim/metrics.hpp"

namespace teleomap::cli {

namespace {

struct MapOptions {
  std::string input;
  std::string out;
  std::string mapping = "table";
  std::string table = "lingxi5_table1";
  std::string robot = "lingxi5";
  std::string habitual = "lingxi5_habitual";
  std::string ik = "nrjl";
  std::string start = "mapped";
  std::string tip = "tool_link";
  double stature = human::kDefaultStature;
  double scale = 0.0;
  int repeat = 20;
  bool quiet = false;
};

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::json orNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

int runMap(const MapOptions& o) {
  if (o.input.empty()) throw InputError("map: no motion given (a built-in name, .bvh/.fbx or .csv file)");
  human::MotionLoadOptions mlo;
  mlo.stature = o.stature;
  const human::MotionClip clip = human::loadMotion(o.input, mlo);
  if (clip.size() < 2) throw InputError(fmt::format("map: {} has {} frame(s); need at least 2", o.input, clip.size()));
  const kinematics::Model master = human::loadHumanArm(o.stature);
  const auto slave_path = kinematics::resolveRobot(o.robot);
  const kinematics::Model slave = kinematics::loadUrdfModel(slave_path);
  const int tip = slave.linkIndex(o.tip);
  if (tip < 0) throw InputError(fmt::format("map: {} has no link '{}' (--tip)", slave_path.string(), o.tip));
  const int palm = master.linkIndex("palm");

  const bool baseline = o.mapping == "baseline";
  const std::string table_name = (o.mapping == "table" || baseline) ? o.table : o.mapping;
  const size_t n = clip.size();
  std::vector<Eigen::VectorXd> q_slave(n), q_goal(n);
  std::vector<std::uint32_t> flags(n, 0);
  std::vector<double> frame_time(n, 0.0);
  long ik_failures = 0, clamped = 0, at_limit = 0, vel_limited = 0, rejected = 0, engaging = 0;
  std::vector<std::string> warnings;
  nlohmann::json config;
  std::string method;
  double mean_cycle = 0.0;

  if (!baseline) {
    mapping::MappingTable table = mapping::loadMappingTable(table_name, slave);
    warnings = table.warnings;
    std::unique_ptr<mapping::HabitualWorkspace> hab;
    if (o.habitual != "none") {
      hab = std::make_unique<mapping::HabitualWorkspace>(mapping::loadHabitualWorkspace(o.habitual, &master, &slave));
    }
    const std::string table_source = table.source;
    const auto make = [&] { return mapping::JointGroupMapper(table, master, slave, hab.get()); };
    const auto engageAtStart = [&](mapping::JointGroupMapper& m) {
      if (o.start == "mapped") {
        const Eigen::VectorXd start = m.update(clip.q[0], 1.0 / std::max(clip.rate, 1.0)).mapped;
        m.engage(start);
      } else {
        m.engage(Eigen::VectorXd::Zero(slave.nq()));
      }
    };
    mapping::JointGroupMapper m = make();
    engageAtStart(m);
    for (size_t i = 0; i < n; ++i) {
      const double dt = i == 0 ? 1.0 / std::max(clip.rate, 1.0) : clip.time[i] - clip.time[i - 1];
      const double t0 = nowSeconds();
      const mapping::MapResult r = m.update(clip.q[i], dt);
      frame_time[i] = nowSeconds() - t0;
      q_slave[i] = r.target;
      q_goal[i] = r.mapped;
      flags[i] = r.status.flags;
      clamped += r.status.has(mapping::kOutsideHabitual);
      at_limit += r.status.has(mapping::kAtPositionLimit);
      vel_limited += r.status.has(mapping::kVelocityLimited);
      rejected += r.status.has(mapping::kInputRejected);
      engaging += r.status.has(mapping::kEngaging);
    }
    // Mean cycle time without the clock calls: the whole clip, repeated.
    mapping::JointGroupMapper timing = make();
    engageAtStart(timing);
    const double t0 = nowSeconds();
    double sink = 0.0;
    for (int rep = 0; rep < o.repeat; ++rep) {
      for (size_t i = 1; i < n; ++i) sink += timing.update(clip.q[i], clip.time[i] - clip.time[i - 1]).target[0];
    }
    mean_cycle = (nowSeconds() - t0) / static_cast<double>(o.repeat * static_cast<int>(n - 1));
    if (!std::isfinite(sink)) fmt::print(stderr, "teleomap: warning: non-finite target in the timing pass\n");
    method = "joint-group table";
    config = {{"table", table_source}, {"habitual", hab ? hab->source : std::string("none")},
              {"start", o.start}, {"discontinuity_max_rad", table.maxDiscontinuity()}};
  } else {
    mapping::BaselineOptions bo;
    if (o.ik == "nrjl") bo.solver = mapping::IkSolver::NrJl;
    else if (o.ik == "lma") bo.solver = mapping::IkSolver::Lma;
    else throw InputError("map: --ik must be nrjl or lma, got '" + o.ik + "'");
    bo.scale = o.scale;
    bo.slave_tip = o.tip;
    const auto make = [&] {
      mapping::CartesianBaseline b(master, slave, bo);
      if (o.start == "zero") b.reset(Eigen::VectorXd::Zero(slave.nq()));
      if (o.start == "mapped" && !b.initialize(clip.q[0])) {
        fmt::print(stderr, "teleomap: warning: the baseline's IK found no solution for the first frame\n");
      }
      return b;
    };
    mapping::CartesianBaseline b = make();
    for (size_t i = 0; i < n; ++i) {
      const double dt = i == 0 ? 1.0 / std::max(clip.rate, 1.0) : clip.time[i] - clip.time[i - 1];
      const double t0 = nowSeconds();
      const mapping::BaselineResult r = b.update(clip.q[i], dt);
      frame_time[i] = nowSeconds() - t0;
      q_slave[i] = r.target;
      q_goal[i] = r.solution;
      flags[i] = r.flags;
      vel_limited += (r.flags & mapping::kBaselineVelocityLimited) != 0;
      rejected += (r.flags & mapping::kBaselineInputRejected) != 0;
    }
    ik_failures = b.failures();
    mapping::CartesianBaseline timing = make();
    const int reps = std::max(1, o.repeat / 10);
    const double t0 = nowSeconds();
    for (int rep = 0; rep < reps; ++rep) {
      for (size_t i = 1; i < n; ++i) timing.update(clip.q[i], clip.time[i] - clip.time[i - 1]);
    }
    mean_cycle = (nowSeconds() - t0) / static_cast<double>(reps * static_cast<int>(n - 1));
    method = fmt::format("Cartesian baseline (KDL {})", o.ik == "nrjl" ? "ChainIkSolverPos_NR_JL" : "ChainIkSolverPos_LMA");
    config = {{"ik", o.ik}, {"scale", b.scale()}, {"start", o.start}};
  }

  // Paths: the hand (master FK, palm) and the end effector (slave FK).
  kinematics::Data md(master), sd(slave);
  std::vector<Eigen::Vector3d> hand(n), ee(n), ee_goal(n);
  for (size_t i = 0; i < n; ++i) {
    kinematics::forwardKinematics(master, md, clip.q[i]);
    hand[i] = md.link_pose[static_cast<size_t>(palm)].p;
    kinematics::forwardKinematics(slave, sd, q_slave[i]);
    ee[i] = sd.link_pose[static_cast<size_t>(tip)].p;
    kinematics::forwardKinematics(slave, sd, q_goal[i]);
    ee_goal[i] = sd.link_pose[static_cast<size_t>(tip)].p;
  }
  const sim::PathSimilarity sim = sim::pathSimilarity(hand, ee);
  // The same for the goal poses before the velocity limits: the geometry of the mapping alone,
  // apart from how fast this slave can follow.
  const sim::PathSimilarity sim_goal = sim::pathSimilarity(hand, ee_goal);
  const sim::JointSmoothness smooth = sim::jointSmoothness(q_slave, clip.time);
  const sim::TimingStats timing = sim::timingStats(frame_time);

  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("map_" + clip.name + (baseline ? "_baseline" : "")) : std::filesystem::path(o.out);
  std::filesystem::create_directories(out);
  {
    std::ofstream csv(out / "slave.csv");
    if (!csv) throw InputError((out / "slave.csv").string() + ": cannot write");
    csv << "time_s";
    for (int k = 0; k < slave.nq(); ++k) csv << "," << slave.coordinateName(k) << "_rad";
    csv << ",ee_x_m,ee_y_m,ee_z_m,hand_x_m,hand_y_m,hand_z_m,flags";
    for (int k = 0; k < master.nq(); ++k) csv << ",human_" << master.coordinateName(k) << "_rad";
    csv << "\n";
    for (size_t i = 0; i < n; ++i) {
      csv << fmt::format("{:.6f}", clip.time[i]);
      for (int k = 0; k < slave.nq(); ++k) csv << fmt::format(",{:.9g}", q_slave[i][k]);
      csv << fmt::format(",{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}", ee[i].x(), ee[i].y(), ee[i].z(),
                         hand[i].x(), hand[i].y(), hand[i].z(), flags[i]);
      for (int k = 0; k < master.nq(); ++k) csv << fmt::format(",{:.9g}", clip.q[i][k]);
      csv << "\n";
    }
  }
  nlohmann::json j;
  j["motion"] = {{"name", clip.name}, {"source", clip.source}, {"frames", n}, {"duration_s", clip.duration()},
                 {"rate_hz", clip.rate}};
  j["mapping"] = method;
  j["robot"] = slave_path.string();
  j["config"] = config;
  j["similarity"] = {{"shape_distance", orNull(sim.shape_distance)},
                     {"intuitive_distance", orNull(sim.intuitive_distance)},
                     {"valid", sim.valid},
                     {"shape_scale", sim.shape_scale},
                     {"intuitive_scale", sim.intuitive_scale},
                     {"procrustes_rotation_rad", sim.rotation_angle},
                     {"hand_rms_size_m", sim.hand_rms_size},
                     {"robot_rms_size_m", sim.robot_rms_size},
                     {"definition", "dimensionless in [0,1]; see include/teleomap/sim/metrics.hpp"}};
  j["similarity_goal"] = {{"shape_distance", orNull(sim_goal.shape_distance)},
                          {"intuitive_distance", orNull(sim_goal.intuitive_distance)},
                          {"valid", sim_goal.valid},
                          {"note", "goal poses (mapped / IK solution) before the velocity limits"}};
  j["smoothness"] = {{"peak_joint_speed_rad_s", smooth.peak_speed}, {"peak_joint_speed_joint", smooth.peak_speed_joint},
                     {"peak_joint_accel_rad_s2", smooth.peak_accel},
                     {"peak_joint_jerk_rad_s3", smooth.peak_jerk}, {"rms_joint_jerk_rad_s3", smooth.rms_jerk}};
  j["timing"] = {{"mean_cycle_s", mean_cycle}, {"per_frame_p50_s", timing.p50}, {"per_frame_p99_s", timing.p99},
                 {"per_frame_max_s", timing.max}};
  j["counts"] = {{"ik_failures", ik_failures},       {"outside_habitual", clamped}, {"at_position_limit", at_limit},
                 {"velocity_limited", vel_limited},  {"input_rejected", rejected},  {"engaging", engaging}};
  j["warnings"] = warnings;
  {
    std::ofstream js(out / "metrics.json");
    if (!js) throw InputError((out / "metrics.json").string() + ": cannot write");
    js << j.dump(2) << "\n";
  }
  if (!o.quiet) {
    for (const auto& w : warnings) fmt::print(stderr, "teleomap: warning: {}\n", w);
    fmt::print("{} -> {} via {}\n", clip.name, slave.name(), method);
    fmt::print("  frames {} over {:.2f} s ({:.0f} Hz)\n", n, clip.duration(), clip.rate);
    fmt::print("  shape distance      {:.4f}   (Procrustes: rotation {:.1f} deg, scale {:.3f}; 0 = same shape)\n",
               sim.shape_distance, sim.rotation_angle * 180 / M_PI, sim.shape_scale);
    fmt::print("  intuitive distance  {:.4f}   (scale and translation only)\n", sim.intuitive_distance);
    fmt::print("  before vel. limits  shape {:.4f}, intuitive {:.4f} (the mapping's geometry alone)\n",
               sim_goal.shape_distance, sim_goal.intuitive_distance);
    fmt::print("  path RMS size       hand {:.3f} m, end effector {:.3f} m\n", sim.hand_rms_size, sim.robot_rms_size);
    fmt::print("  peak joint speed    {:.3f} rad/s (joint {}), peak jerk {:.1f} rad/s^3\n", smooth.peak_speed,
               smooth.peak_speed_joint + 1, smooth.peak_jerk);
    fmt::print("  time per frame      mean {:.3f} us, p99 {:.3f} us, max {:.3f} us\n", mean_cycle * 1e6,
               timing.p99 * 1e6, timing.max * 1e6);
    fmt::print("  frames: IK failures {}, outside habitual {}, at position limit {}, velocity limited {}, "
               "rejected {}, engaging {}\n", ik_failures, clamped, at_limit, vel_limited, rejected, engaging);
    fmt::print("  wrote {} and {}\n", (out / "slave.csv").string(), (out / "metrics.json").string());
  }
  return 0;
}

}  // namespace

void registerMapCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* sub = app.add_subcommand(
      "map", "Run a motion through the joint-group mapping (paper Table 1) or the Cartesian "
             "forward-inverse baseline; write slave joint angles and end-effector path (slave.csv) "
             "and similarity/smoothness/timing metrics (metrics.json).");
  sub->add_option("INPUT", o->input, "Motion: built-in name (wrist_wrestling, lucky_cat, kite, ...), "
                                     ".bvh/.fbx recording or .csv angle table")->required();
  sub->add_option("--out", o->out, "Output directory (default: ./map_<motion>[_baseline])");
  sub->add_option("--mapping", o->mapping, "table (the --table), baseline, or a table FILE.yaml")
      ->capture_default_str();
  sub->add_option("--table", o->table, "Mapping table for --mapping table: file or built-in name")
      ->capture_default_str();
  sub->add_option("--robot", o->robot, "Slave robot: URDF file or built-in name")->capture_default_str();
  sub->add_option("--tip", o->tip, "End-effector link of the slave")->capture_default_str();
  sub->add_option("--habitual", o->habitual, "Habitual workspace file or built-in name; 'none' to "
                                             "clamp only to the table's ranges")->capture_default_str();
  sub->add_option("--stature", o->stature, "Operator stature [m] (segment lengths)")->capture_default_str();
  sub->add_option("--ik", o->ik, "Baseline IK solver: nrjl (KDL NR_JL) or lma (KDL LMA)")->capture_default_str();
  sub->add_option("--scale", o->scale, "Baseline: slave metres per hand metre (0 = 0.9 x reach ratio)")
      ->capture_default_str();
  sub->add_option("--start", o->start, "Slave start pose: mapped (the first frame's target, no ramp) "
                                       "or zero (engage ramp from the zero pose)")->capture_default_str();
  sub->add_option("--repeat", o->repeat, "Passes over the clip for the mean time per frame")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No summary on stdout");
  sub->callback([o, &runner] {
    runner = [o] {
      if (o->start != "mapped" && o->start != "zero") throw InputError("map: --start must be mapped or zero");
      if (o->repeat < 1) throw InputError("map: --repeat must be >= 1");
      return runMap(*o);
    };
  });
}

}  // namespace teleomap::cli
