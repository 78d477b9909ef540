// The paper's Fig. 8(b): the operator draws the kite (Fig. 8a) while a wall, which the operator
// does not notice, stands where the unconstrained slave path would cross it. The kite motion goes
// through the Table 1 mapping (mapping::JointGroupMapper) and the safety filter with the default
// rig, the simulated sensors reading data/scenes/fig8b_wall.yaml. Checked: the unconstrained
// path does cross the wall; the filtered slave never enters it; caution/stop alarms are raised
// while near the wall and cleared after; the path away from the wall keeps the kite's shape.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/metrics/path_metrics.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
namespace tmap = teleomap::mapping;
namespace th = teleomap::human;

namespace {

struct KiteRun {
  std::vector<Eigen::VectorXd> targets;
  std::vector<Eigen::Vector3d> hand, tool_target;
};

KiteRun mapKite(const tk::Model& slave) {
  const tk::Model human = th::loadHumanArm();
  const th::MotionClip clip = th::makeSyntheticMotion("kite");
  const tmap::HabitualWorkspace hw = tmap::loadHabitualWorkspace("lingxi5_habitual");
  tmap::JointGroupMapper mapper(tmap::loadMappingTable("lingxi5_table1", slave), human, slave, &hw);
  // Start where the mapping puts the first frame (engaged beforehand), so that the run has no
  // engage ramp: a throwaway mapper ramps there first.
  const Eigen::VectorXd q0 = clip.q[0];
  Eigen::VectorXd start = Eigen::VectorXd::Zero(slave.nq());
  {
    tmap::JointGroupMapper pre(tmap::loadMappingTable("lingxi5_table1", slave), human, slave, &hw);
    pre.engage(start);
    for (int k = 0; k < 100000; ++k) {
      const tmap::MapResult r = pre.update(q0, 0.01);
      start = r.target;
      if (!r.status.has(tmap::kEngaging)) break;
    }
  }
  mapper.engage(start);
  KiteRun run;
  tk::Data hd(human), sd(slave);
  const int palm = human.linkIndex("palm");
  for (size_t i = 0; i < clip.size(); ++i) {
    const double dt = i == 0 ? 1.0 / clip.rate : clip.time[i] - clip.time[i - 1];
    const Eigen::VectorXd qh = clip.q[i];
    run.targets.push_back(mapper.update(qh, dt).target);
    tk::forwardKinematics(human, hd, qh);
    run.hand.push_back(hd.link_pose[static_cast<size_t>(palm)].p);
    tk::forwardKinematics(slave, sd, run.targets.back());
    run.tool_target.push_back(sd.link_pose.back().p);
  }
  return run;
}

}  // namespace

TEST(Fig8b, KiteAlongAWallNoPenetrationAlarmsAndTheKiteKeepsItsShape) {
  const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot("lingxi5"));
  const KiteRun run = mapKite(slave);
  const tsim::Scene scene = tsim::loadScene("fig8b_wall");
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const tsim::Obstacle& wall = scene.obstacles[0];
  tk::Data d(slave);

  // The unconstrained slave path crosses the wall: the link capsules would go deep into it.
  double unconstrained_min = 1e9;
  for (const auto& q : run.targets) {
    tk::forwardKinematics(slave, d, q);
    unconstrained_min = std::min(unconstrained_min, tsim::minimumClearance(slave, d, scene, 0.0));
  }
  std::printf("unconstrained slave: deepest %.3f m into the wall\n", -unconstrained_min);
  EXPECT_LT(unconstrained_min, -0.05);

  const ts::SensorRig rig = ts::makeSensorRig(slave);
  const ts::SafetyConfig config;  // default zones: caution 0.20 m, stop 0.06 m, kappa 4
  ts::SafetyFilter filter(slave, rig, config);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.002;
  pc.dropout_probability = 0.01;
  tsim::ProximitySimulator prox(slave, rig, pc);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  const double dt = 0.01;
  // The clip ends behind the wall (the slave waits at it); then the operator returns to the
  // kite's start in 3 s (minimum jerk), clear of the wall, and holds 2 s: the slave must follow
  // back and converge to the target.
  std::vector<Eigen::VectorXd> targets = run.targets;
  for (int k = 1; k <= 500; ++k) {
    const double u = th::minimumJerk(std::min(1.0, k / 300.0));
    targets.push_back(run.targets.back() + u * (run.targets.front() - run.targets.back()));
  }
  Eigen::VectorXd q = targets[0];
  filter.reset(q);
  std::vector<Eigen::Vector3d> tool;
  std::vector<ts::SafetyStatus> status;
  int caution_events = 0, stop_events = 0, cleared_events = 0, last_not_free = -1000;
  double min_clearance = 1e9, min_clearance_alarm = 1e9;
  std::vector<std::string> lines;
  for (size_t i = 0; i < targets.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    prox.read(q, scene, t, readings);
    const ts::SafetyResult& r = filter.update(q, targets[i], readings, dt);
    q = r.command;
    tk::forwardKinematics(slave, d, q);
    const double clr = tsim::minimumClearance(slave, d, scene, t);
    min_clearance = std::min(min_clearance, clr);
    tool.push_back(d.link_pose.back().p);
    status.push_back(r.status);
    if (r.status != ts::SafetyStatus::Free) last_not_free = static_cast<int>(i);
    for (const ts::AlarmEvent& e : r.events) {
      if (e.level == ts::Zone::Caution && e.previous == ts::Zone::Free) ++caution_events;
      if (e.level == ts::Zone::Stop) ++stop_events;
      if (e.level == ts::Zone::Free) ++cleared_events;
      if (e.level != ts::Zone::Free) {
        // Raised near the wall: the reading that raised it is inside the caution distance and
        // the arm is really that close.
        EXPECT_LT(e.distance, filter.config().zones.caution_distance);
        min_clearance_alarm = std::min(min_clearance_alarm, clr);
        EXPECT_LT(clr, filter.config().zones.caution_distance + 0.05);
      }
      lines.push_back(ts::alarmEventJson(e, rig, slave));
    }
  }
  std::printf("filtered slave: min clearance %.4f m; alarms: %d caution, %d stop, %d cleared\n", min_clearance,
              caution_events, stop_events, cleared_events);
  for (size_t k = 0; k < std::min<size_t>(3, lines.size()); ++k) std::printf("  %s\n", lines[k].c_str());
  EXPECT_GE(min_clearance, 0.0) << "a link entered the wall";
  EXPECT_GT(caution_events, 0);
  EXPECT_EQ(filter.alarmLevels().end(),
            std::find_if(filter.alarmLevels().begin(), filter.alarmLevels().end(),
                         [](ts::Zone z) { return z != ts::Zone::Free; }))
      << "alarms still raised at the end";
  for (const std::string& line : lines) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["event"], "alarm");
    EXPECT_TRUE(j["human"].contains("segment") && j["human"].contains("position") && j["human"].contains("side"));
  }
  // Converged back once free: at the end the slave is at the mapped target, free.
  EXPECT_LT((q - targets.back()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(last_not_free, static_cast<int>(targets.size()) - 100);

  // The kite keeps its shape. Against the operator's hand path (shape distance of
  // sim/metrics.hpp, Procrustes): the filtered path compared with the unconstrained one; and
  // against the unconstrained slave path itself.
  const size_t n = run.hand.size();
  const std::vector<Eigen::Vector3d> filtered(tool.begin(), tool.begin() + static_cast<long>(n));
  const teleomap::metrics::PathSimilarity free_sim = teleomap::metrics::pathSimilarity(run.hand, run.tool_target);
  const teleomap::metrics::PathSimilarity wall_sim = teleomap::metrics::pathSimilarity(run.hand, filtered);
  const teleomap::metrics::PathSimilarity to_free = teleomap::metrics::pathSimilarity(run.tool_target, filtered);
  ASSERT_TRUE(free_sim.valid && wall_sim.valid && to_free.valid);
  std::printf("shape distance to the hand path: unconstrained slave %.4f, along the wall %.4f; "
              "filtered to unconstrained slave path %.4f\n",
              free_sim.shape_distance, wall_sim.shape_distance, to_free.shape_distance);
  EXPECT_LT(to_free.shape_distance, 0.35);
  // Away from the wall the filtered path is the unconstrained one: on frames where the
  // unconstrained tool is clear of the caution zone and the filter has been free for 1 s.
  std::vector<Eigen::Vector3d> away_free, away_wall;
  double max_dev = 0.0;
  int since_busy = 1000, settled = 0;
  const double clear = filter.config().zones.caution_distance + 0.05;
  for (size_t i = 0; i < n; ++i) {
    since_busy = status[i] == ts::SafetyStatus::Free ? since_busy + 1 : 0;
    if (tsim::signedDistance(wall, run.tool_target[i]) < clear) continue;
    away_free.push_back(run.tool_target[i]);
    away_wall.push_back(filtered[i]);
    if (since_busy > 100) {
      max_dev = std::max(max_dev, (filtered[i] - run.tool_target[i]).norm());
      ++settled;
    }
  }
  const teleomap::metrics::PathSimilarity away = teleomap::metrics::pathSimilarity(away_free, away_wall);
  std::printf("away from the wall (%zu of %zu frames): shape distance to the unconstrained path %.4f; "
              "deviation on the %d frames free for 1 s: %.4f m\n",
              away_free.size(), n, away.shape_distance, settled, max_dev);
  EXPECT_GT(settled, 50);
  EXPECT_LT(max_dev, 0.005);
  EXPECT_LT(away.shape_distance, 0.10);
}
