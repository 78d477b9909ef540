#include "teleomap/mapping/clip_runner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::mapping {

namespace {
double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ClipRun runClip(const human::MotionClip& clip, const kinematics::Model& master,
                const kinematics::Model& slave, const ClipRunOptions& options) {
  ClipRunOptions o = options;
  // The robot's profile: the one named, else the built-in of the model's name, else derived.
  const RobotProfile profile = [&] {
    if (!o.robot.empty()) return loadRobotProfile(o.robot, slave);
    std::error_code ec;
    if (std::filesystem::is_regular_file(dataDir() / "robots" / (slave.name() + ".urdf"), ec)) {
      return loadRobotProfile(slave.name(), slave);
    }
    return deriveRobotProfile(slave, o.tip_link);
  }();
  if (o.tip_link.empty()) o.tip_link = profile.tip_link;
  if (o.habitual.empty()) o.habitual = profile.habitual;
  if (o.table.empty() && !o.baseline) {
    if (profile.table.empty()) {
      throw InputError(fmt::format("{}: no default mapping table; write one with `teleomap synthesize {}`", slave.name(),
                                   o.robot.empty() ? slave.name() : o.robot));
    }
    o.table = profile.table;
  }
  const size_t n = clip.size();
  if (n < 2 || clip.time.size() != n) {
    throw InputError(fmt::format("{}: {} frame(s); need at least 2", clip.source, n));
  }
  if (o.mapper.tool_link.empty()) o.mapper.tool_link = o.tip_link;  // the tool whose direction the command keeps
  const int tip = slave.linkIndex(o.tip_link);
  if (tip < 0) throw InputError(fmt::format("{}: no link '{}'", slave.name(), o.tip_link));
  const int hand = master.linkIndex(o.hand_link);
  if (hand < 0) throw InputError(fmt::format("{}: no link '{}'", master.name(), o.hand_link));
  const int repeat = std::max(1, o.timing_repeat);
  const double dt0 = 1.0 / std::max(clip.rate, 1.0);

  ClipRun run;
  run.target.resize(n);
  run.goal.resize(n);
  run.flags.assign(n, 0);
  run.frame_time.assign(n, 0.0);
  ClipRunCounts& c = run.counts;
  // What the recording's import could not tell (e.g. a wrist reference that puts q5..q7 outside
  // the human limits) travels with the run into metrics.json.
  run.warnings = clip.import_warnings;

  if (!o.baseline) {
    const MappingTable table = loadMappingTable(o.table, slave);
    run.warnings.insert(run.warnings.end(), table.warnings.begin(), table.warnings.end());
    run.table_source = table.source;
    run.max_discontinuity = table.maxDiscontinuity();
    std::unique_ptr<HabitualWorkspace> hab;
    if (!o.habitual.empty() && o.habitual != "none") {
      hab = std::make_unique<HabitualWorkspace>(loadHabitualWorkspace(o.habitual, &master, &slave));
      run.habitual_source = hab->source;
    }
    const auto make = [&] {
      JointGroupMapper m(table, master, slave, hab.get(), o.mapper);
      if (o.start_at_mapped) {
        const Eigen::VectorXd start = m.update(clip.q[0], dt0).mapped;
        m.engage(start);
      } else if (o.start_pose.size() == slave.nq()) {
        m.engage(o.start_pose);
      } else if (o.start_home) {
        const Eigen::VectorXd home = m.update(m.masterCentre(), dt0).mapped;
        m.engage(home);
      } else {
        m.engage(Eigen::VectorXd::Zero(slave.nq()));
      }
      return m;
    };
    JointGroupMapper m = make();
    run.tool_goal = m.usesToolGoal();
    c.master_clamped.assign(static_cast<size_t>(master.nq()), 0);
    c.slave_at_limit.assign(static_cast<size_t>(slave.nq()), 0);
    for (size_t i = 0; i < n; ++i) {
      const double dt = i == 0 ? dt0 : clip.time[i] - clip.time[i - 1];
      const double t0 = nowSeconds();
      const MapResult r = m.update(clip.q[i], dt);
      run.frame_time[i] = nowSeconds() - t0;
      run.target[i] = r.target;
      run.goal[i] = r.mapped;
      run.flags[i] = r.status.flags;
      c.outside_habitual += r.status.has(kOutsideHabitual);
      c.at_position_limit += r.status.has(kAtPositionLimit);
      c.velocity_limited += r.status.has(kVelocityLimited);
      c.input_rejected += r.status.has(kInputRejected);
      c.engaging += r.status.has(kEngaging);
      if (!r.status.has(kEngaging) && !run.engage_time) run.engage_time = clip.time[i] - clip.time[0];
      for (int j = 0; j < master.nq(); ++j) c.master_clamped[static_cast<size_t>(j)] += (r.status.master_clamped & jointBit(j)) != 0;
      for (int j = 0; j < slave.nq(); ++j) c.slave_at_limit[static_cast<size_t>(j)] += (r.status.position_limited & jointBit(j)) != 0;
    }
    // A slave joint parked at a limit does not move with the operator (issue 21: at most 10 % of
    // frames); the run says which joint, how often, and what has helped on arms synthesized from
    // their URDF alone (docs/mapping.md, "Held-out evaluation").
    if (static_cast<double>(c.at_position_limit) > 0.1 * static_cast<double>(n)) {
      std::string joints;
      for (int j = 0; j < slave.nq(); ++j) {
        const long k = c.slave_at_limit[static_cast<size_t>(j)];
        if (static_cast<double>(k) <= 0.1 * static_cast<double>(n)) continue;
        joints += fmt::format("{}{} {:.0f} % (limits {:.3g}..{:.3g})", joints.empty() ? "" : ", ", slave.coordinateName(j),
                              100.0 * static_cast<double>(k) / static_cast<double>(n), slave.lowerLimits()[j], slave.upperLimits()[j]);
      }
      run.warnings.push_back(fmt::format(
          "the mapped pose is at a position limit on {:.0f} % of frames{}{}: the table asks for more than the joint's range "
          "there, so that joint does not move with the operator; for a table synthesized from the URDF alone, a smaller "
          "scale (teleomap synthesize ROBOT --auto-scale 0.65) parked less on the arms tried (docs/mapping.md)",
          100.0 * static_cast<double>(c.at_position_limit) / static_cast<double>(n), joints.empty() ? "" : ": ", joints));
    }
    // Past its habitual workspace the operator gets a compressed slave motion; a run spending
    // much of its time there is told so, naming the joints and their habitual ranges.
    const long clamped_frames = c.outside_habitual;
    if (static_cast<double>(clamped_frames) > 0.2 * static_cast<double>(n)) {
      std::vector<int> order;
      for (int j = 0; j < master.nq(); ++j) {
        if (c.master_clamped[static_cast<size_t>(j)] > 0) order.push_back(j);
      }
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return c.master_clamped[static_cast<size_t>(a)] > c.master_clamped[static_cast<size_t>(b)];
      });
      std::string joints;
      for (const int j : order) {
        joints += fmt::format("{}{} {:.0f} % (range {:.2f}..{:.2f} rad)", joints.empty() ? "" : ", ",
                              master.coordinateName(j), 100.0 * static_cast<double>(c.master_clamped[static_cast<size_t>(j)]) / static_cast<double>(n),
                              m.masterLower()[j], m.masterUpper()[j]);
      }
      run.warnings.push_back(fmt::format(
          "the operator is outside the habitual workspace{} on {:.0f} % of frames: {}; the mapping is least faithful "
          "there (a recording with a wrong forearm-roll or wrist reference shows as forearm_roll / wrist_*: "
          "see --calibration-frame)", hab ? fmt::format(" ({})", hab->source) : std::string(),
          100.0 * static_cast<double>(clamped_frames) / static_cast<double>(n), joints));
    }
    JointGroupMapper timing = make();
    double sink = 0.0;
    const double t0 = nowSeconds();
    for (int rep = 0; rep < repeat; ++rep) {
      for (size_t i = 1; i < n; ++i) sink += timing.update(clip.q[i], clip.time[i] - clip.time[i - 1]).target[0];
    }
    run.mean_cycle = (nowSeconds() - t0) / static_cast<double>(repeat * static_cast<long>(n - 1));
    if (!std::isfinite(sink)) run.warnings.push_back("non-finite target in the timing pass");
    run.method = "joint-group table";
  } else {
    BaselineOptions bo = o.baseline_options;
    bo.slave_tip = o.tip_link;
    bo.master_tip = o.hand_link;
    bool first_ok = true;
    const auto make = [&] {
      CartesianBaseline b(master, slave, bo);
      if (!o.start_at_mapped) b.reset(o.start_pose.size() == slave.nq() ? o.start_pose : Eigen::VectorXd::Zero(slave.nq()));
      if (o.start_at_mapped && !b.initialize(clip.q[0])) first_ok = false;
      return b;
    };
    CartesianBaseline b = make();
    if (!first_ok) run.warnings.push_back("the baseline's IK found no solution for the first frame");
    for (size_t i = 0; i < n; ++i) {
      const double dt = i == 0 ? dt0 : clip.time[i] - clip.time[i - 1];
      const double t0 = nowSeconds();
      const BaselineResult r = b.update(clip.q[i], dt);
      run.frame_time[i] = nowSeconds() - t0;
      run.target[i] = r.target;
      run.goal[i] = r.solution;
      run.flags[i] = r.flags;
      c.velocity_limited += (r.flags & kBaselineVelocityLimited) != 0;
      c.input_rejected += (r.flags & kBaselineInputRejected) != 0;
    }
    c.ik_failures = b.failures();
    c.ik_position_only = b.positionOnly();
    run.engage_time = 0.0;  // the baseline has no engage ramp: it starts at its first solution
    run.baseline_scale = b.scale();
    CartesianBaseline timing = make();
    const int reps = std::max(1, repeat / 10);  // the IK is ~100x slower
    const double t0 = nowSeconds();
    for (int rep = 0; rep < reps; ++rep) {
      for (size_t i = 1; i < n; ++i) timing.update(clip.q[i], clip.time[i] - clip.time[i - 1]);
    }
    run.mean_cycle = (nowSeconds() - t0) / static_cast<double>(reps * static_cast<long>(n - 1));
    run.method = fmt::format("Cartesian baseline (KDL {})", bo.solver == IkSolver::NrJl ? "ChainIkSolverPos_NR_JL"
                                                                                       : "ChainIkSolverPos_LMA");
  }

  // One pass of forward kinematics: the palm and tool paths and every link origin, for the
  // operator-felt metrics on the goal (mapped) and the command (target).
  kinematics::Data md(master), sd(slave);
  run.hand.resize(n);
  run.ee.resize(n);
  run.ee_goal.resize(n);
  std::vector<std::vector<Eigen::Vector3d>> hp(n), tp(n), gp(n);
  const auto origins = [](const kinematics::Data& d, std::vector<Eigen::Vector3d>& out) {
    out.reserve(d.link_pose.size());
    for (const auto& pose : d.link_pose) out.push_back(pose.p);
  };
  for (size_t i = 0; i < n; ++i) {
    kinematics::forwardKinematics(master, md, clip.q[i]);
    origins(md, hp[i]);
    run.hand[i] = hp[i][static_cast<size_t>(hand)];
    kinematics::forwardKinematics(slave, sd, run.target[i]);
    origins(sd, tp[i]);
    run.ee[i] = tp[i][static_cast<size_t>(tip)];
    kinematics::forwardKinematics(slave, sd, run.goal[i]);
    origins(sd, gp[i]);
    run.ee_goal[i] = gp[i][static_cast<size_t>(tip)];
  }
  run.profile = profile;
  if (profile.gripper.present()) {
    // Like the arm: at the first frame's aperture when the run starts at the mapped pose, else
    // ramping from where the gripper starts.
    Gripper g(profile.gripper);
    const bool have = clip.grip.size() == n;
    if (have && o.start_at_mapped) g.reset(g.positionFor(clip.grip[0]));
    g.engage();
    run.grip.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const double dt = i == 0 ? dt0 : clip.time[i] - clip.time[i - 1];
      run.grip.push_back(g.step(have ? clip.grip[i] : std::numeric_limits<double>::quiet_NaN(), dt));
    }
    if (!have) {
      run.warnings.push_back(fmt::format("no grasp aperture in {} ({}): the gripper '{}' holds", clip.source,
                                         clip.grip_source.empty() ? "the source has none" : clip.grip_source,
                                         profile.gripper.joint));
    }
  }
  const metrics::Counterparts cs = counterpartLinks(profile, slave);
  const std::array<int, human::kDrawPoints> draw = human::drawLinkIndices(master);  // shoulder, elbow, wrist, palm
  const metrics::Counterparts ch{draw[0], draw[1], draw[1], draw[2]};
  const metrics::ArmDirections human_dirs = metrics::armDirections(hp, ch);
  metrics::RunMetrics& m = run.metrics;
  m.frames = static_cast<int>(n);
  m.mapped = metrics::pathFeel(run.hand, run.ee_goal, clip.time, human_dirs, metrics::armDirections(gp, cs));
  m.commanded = metrics::pathFeel(run.hand, run.ee, clip.time, human_dirs, metrics::armDirections(tp, cs));
  m.clamped_share = metrics::share(c.outside_habitual, m.frames);
  m.position_limited_share = metrics::share(c.at_position_limit, m.frames);
  m.velocity_limited_share = metrics::share(c.velocity_limited, m.frames);
  m.smoothness = metrics::jointSmoothness(run.target, clip.time);
  m.joint_error = metrics::jointError(run.goal, run.target);
  m.timing = metrics::timingStats(run.frame_time);
  // The older fields are the same numbers, kept for the map CLI's JSON.
  run.similarity = m.commanded.similarity;
  run.similarity_goal = m.mapped.similarity;
  run.smoothness = m.smoothness;
  run.timing = m.timing;
  return run;
}

}  // namespace teleomap::mapping
