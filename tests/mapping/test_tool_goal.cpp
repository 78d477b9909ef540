// The table's tool goal (issue 21, mapping_table.hpp ToolGoal, docs/mapping.md "The tool goal"):
// the mapper moves the rows' output towards goal = offset + scale (palm - shoulder) in a few damped
// least-squares steps. Checked with Orocos KDL's forward kinematics (not the code's own) on the
// shipped arms at random operator poses (seeded, --count N): the tool ends nearer the goal than
// the rows put it, the map stays a function of the posture alone, continuous, inside the limits,
// allocation-free; the paper's Table 1 has no goal and is untouched; the file's block is validated.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "support/models.hpp"
#include "support/paths.hpp"
#include "support/synthesis_fixtures.hpp"
#include "support/urdf_kdl.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"
#include "teleomap/mapping/tool_goal.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

const char* const kRobots[] = {"lingxi5", "ur5", "jaco2"};

const tk::Model& human() { return teleomap::test::builtinHuman(); }

struct Arm {
  explicit Arm(const std::string& name)
      : slave(tk::loadUrdfModel(tk::resolveRobot(name))),
        habitual(tmap::loadHabitualWorkspace(name + "_habitual")),
        table(tmap::loadMappingTable(name + "_synth", slave)) {}
  tk::Model slave;
  tmap::HabitualWorkspace habitual;
  tmap::MappingTable table;
  tmap::JointGroupMapper mapper(int iterations = tmap::MapperOptions{}.tool_goal_iterations) const {
    tmap::MapperOptions o;
    o.tool_goal_iterations = iterations;
    return tmap::JointGroupMapper(table, human(), slave, &habitual, o);
  }
};

// A random operator pose around the middle of the habitual workspace (the mapper's own bounds).
Eigen::VectorXd randomPose(const tmap::JointGroupMapper& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(m.master().nq());
  for (int j = 0; j < q.size(); ++j) {
    const double lo = m.masterLower()[j], hi = m.masterUpper()[j];
    q[j] = lo + (hi - lo) * (0.1 + 0.8 * u(rng));
  }
  return q;
}

// The tool link's origin by KDL, on the chain read from the URDF text.
struct KdlTool {
  KdlTool(const tk::Model& model, const std::string& robot, const std::string& tip)
      : chain(teleomap::test::kdlChainFromUrdf(teleomap::test::readFile(tk::resolveRobot(robot)), model.link(0).name, tip)),
        solver(chain) {}
  Eigen::Vector3d at(const Eigen::VectorXd& q) {
    KDL::JntArray j(chain.getNrOfJoints());
    for (unsigned k = 0; k < chain.getNrOfJoints(); ++k) j(k) = q[k];
    KDL::Frame f;
    solver.JntToCart(j, f);
    return {f.p.x(), f.p.y(), f.p.z()};
  }
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive solver;
};

// The mapped pose of one posture from a freshly engaged mapper.
Eigen::VectorXd mappedOf(tmap::JointGroupMapper& m, const Eigen::VectorXd& q_h) {
  m.engage(m.limits().lower.cwiseMax(Eigen::VectorXd::Zero(m.limits().lower.size())).cwiseMin(m.limits().upper));
  return m.update(q_h, 0.01).mapped;
}

}  // namespace

// The shipped synthesized tables carry a goal; the paper's Table 1 does not, and the mapper gives
// its rows exactly as they are (Table 1 kept exactly).
TEST(ToolGoal, ShippedTablesCarryOneAndTable1DoesNot) {
  for (const char* robot : kRobots) {
    const Arm arm(robot);
    EXPECT_TRUE(arm.table.tool_goal.enabled) << robot;
    EXPECT_GT(arm.table.tool_goal.scale, 0.3) << robot;
    EXPECT_TRUE(arm.mapper().usesToolGoal()) << robot;
    EXPECT_FALSE(arm.mapper(0).usesToolGoal()) << robot;
  }
  const tk::Model& l5 = teleomap::test::builtinSlave();
  const tmap::MappingTable t1 = tmap::loadMappingTable("lingxi5_table1", l5);
  EXPECT_FALSE(t1.tool_goal.enabled);
  tmap::MapperOptions o;
  o.beyond_habitual = tmap::BeyondHabitual::Clamp;
  tmap::JointGroupMapper m(t1, human(), l5, nullptr, o);
  EXPECT_FALSE(m.usesToolGoal());
  Eigen::VectorXd q(7);
  q << -0.3, 0.2, 0.1, 1.0, 0.2, 0.1, -0.1;
  Eigen::VectorXd rows(5);
  m.evaluate(q, m.elbowHeight(q) >= 0.0, rows);
  const Eigen::VectorXd mapped = mappedOf(m, q);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(mapped[i], std::clamp(rows[i], m.limits().lower[i], m.limits().upper[i])) << i;
  }
}

// At random operator poses the tool (by KDL) ends nearer the goal than the rows alone put it,
// never farther, and inside the joint limits; on the median pose the distance left is a small
// share of the rows' (measured: 0.6-1.3 %).
TEST(ToolGoal, TheToolEndsNearerTheGoalThanTheRowsPutIt) {
  const int n = teleomap::test::testCount(300);
  std::mt19937_64 rng(teleomap::test::testSeed(2212));
  for (const char* robot : kRobots) {
    const Arm arm(robot);
    tmap::JointGroupMapper with = arm.mapper(), rows = arm.mapper(0);
    KdlTool kdl(arm.slave, robot, arm.table.tool_goal.link);
    std::vector<double> share;
    for (int c = 0; c < n; ++c) {
      const Eigen::VectorXd q = randomPose(with, rng);
      const Eigen::Vector3d goal = with.toolGoal(q);
      const Eigen::VectorXd a = mappedOf(with, q), b = mappedOf(rows, q);
      for (int i = 0; i < a.size(); ++i) {
        ASSERT_GE(a[i], with.limits().lower[i]) << robot;
        ASSERT_LE(a[i], with.limits().upper[i]) << robot;
      }
      const double e_with = (kdl.at(a) - goal).norm(), e_rows = (kdl.at(b) - goal).norm();
      EXPECT_LE(e_with, e_rows + 1e-3) << robot << " case " << c;
      if (e_rows > 0.01) share.push_back(e_with / e_rows);
    }
    ASSERT_GT(share.size(), static_cast<std::size_t>(n / 2)) << robot;
    std::nth_element(share.begin(), share.begin() + static_cast<long>(share.size() / 2), share.end());
    EXPECT_LT(share[share.size() / 2], 0.05) << robot;
    std::printf("%-8s median remaining share %.3f\n", robot, share[share.size() / 2]);
  }
}

// Static: the same posture gives the same slave posture whatever came before (no warm start
// from the last cycle), bit for bit; and continuous: a small change of the posture moves the
// mapped pose by a bounded amount (no branch switch inside the steps).
TEST(ToolGoal, TheMapIsAFunctionOfThePostureAloneAndContinuous) {
  const int n = teleomap::test::testCount(200);
  std::mt19937_64 rng(teleomap::test::testSeed(2213));
  std::normal_distribution<double> g(0.0, 1.0);
  for (const char* robot : kRobots) {
    const Arm arm(robot);
    tmap::JointGroupMapper a = arm.mapper(), b = arm.mapper();
    a.engage(Eigen::VectorXd::Zero(arm.slave.nq()).cwiseMax(a.limits().lower).cwiseMin(a.limits().upper));
    b.engage(Eigen::VectorXd::Zero(arm.slave.nq()).cwiseMax(b.limits().lower).cwiseMin(b.limits().upper));
    double worst_gain = 0.0;
    for (int c = 0; c < n; ++c) {
      const Eigen::VectorXd q = randomPose(a, rng), other = randomPose(a, rng);
      b.update(other, 0.01);  // b comes from elsewhere
      const Eigen::VectorXd pa = a.update(q, 0.01).mapped;
      const Eigen::VectorXd pb = b.update(q, 0.01).mapped;
      for (int i = 0; i < pa.size(); ++i) ASSERT_EQ(pa[i], pb[i]) << robot << " case " << c;
      Eigen::VectorXd dq(q.size());
      for (int j = 0; j < dq.size(); ++j) dq[j] = 1e-4 * g(rng);
      const Eigen::VectorXd moved = a.update(q + dq, 0.01).mapped;
      worst_gain = std::max(worst_gain, (moved - pa).cwiseAbs().maxCoeff() / dq.cwiseAbs().maxCoeff());
    }
    // A slave joint moves at most a few times the operator's largest joint change (measured: 2-7
    // over 3000 cases).
    EXPECT_LT(worst_gain, 30.0) << robot;
    std::printf("%-8s worst gain %.2f\n", robot, worst_gain);
  }
}

// The hand-edited layer still acts on top: an offset on one joint shifts that joint of the mapped
// pose by exactly the offset (where no limit intervenes), with the goal's steps taken first.
TEST(ToolGoal, TheHandEditedLayerStillChangesWhatTheSlaveDoes) {
  Arm arm("ur5");
  tmap::JointGroupMapper plain = arm.mapper();
  arm.table.adjust[0].offset = 0.1;
  tmap::JointGroupMapper edited = arm.mapper();
  Eigen::VectorXd q(7);
  q << -0.5, 0.3, 0.2, 1.2, 0.5, 0.1, 0.0;
  const Eigen::VectorXd a = mappedOf(plain, q), b = mappedOf(edited, q);
  EXPECT_NEAR(b[0] - a[0], 0.1, 1e-9);
  for (int i = 1; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i], 1e-9) << i;
}

// fitToolGoal: the share scales the fitted scale, and the goal of the mean palm does not move.
TEST(ToolGoal, TheFitsShareShrinksTheCopyAboutItsCentre) {
  const Arm arm("jaco2");
  tmap::ToolGoalFitOptions o;
  o.share = 1.0;
  const tmap::ToolGoal full = tmap::fitToolGoal(arm.table, human(), arm.slave, &arm.habitual, "tool_link", o);
  o.share = 0.5;
  const tmap::ToolGoal half = tmap::fitToolGoal(arm.table, human(), arm.slave, &arm.habitual, "tool_link", o);
  EXPECT_NEAR(half.scale, 0.5 * full.scale, 1e-12);
  // Same samples (same seed): the centre c with full(c) = half(c) is the mean palm, c = (half.offset
  // - full.offset) / (full.scale - half.scale); its goal is the mean tool, inside the slave's reach.
  const Eigen::Vector3d c = (half.offset - full.offset) / (full.scale - half.scale);
  EXPECT_LT(c.norm(), 0.8);
  EXPECT_LT((full.offset + full.scale * c).norm(), 1.2);
  // The shipped table's goal was written with the default share from the same fit.
  const tmap::ToolGoal shipped = tmap::fitToolGoal(arm.table, human(), arm.slave, &arm.habitual, "tool_link");
  EXPECT_NEAR(shipped.scale, arm.table.tool_goal.scale, 1e-5);
  EXPECT_NEAR((shipped.offset - arm.table.tool_goal.offset).norm(), 0.0, 1e-5);
  EXPECT_THROW(tmap::fitToolGoal(arm.table, human(), arm.slave, &arm.habitual, "no_such_link"), teleomap::InputError);
  o.share = std::nan("");
  EXPECT_THROW(tmap::fitToolGoal(arm.table, human(), arm.slave, &arm.habitual, "tool_link", o), teleomap::InputError);
}

// One cycle with the goal allocates nothing (the counter sees malloc as well as new).
TEST(ToolGoal, UpdateAllocatesNothing) {
  const Arm arm("jaco2");
  tmap::JointGroupMapper m = arm.mapper();
  ASSERT_TRUE(m.usesToolGoal());
  m.engage(Eigen::VectorXd::Zero(6).cwiseMax(m.limits().lower).cwiseMin(m.limits().upper));
  Eigen::VectorXd q = m.masterCentre();
  std::size_t count = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int i = 0; i < 500; ++i) {
      q[0] = m.masterCentre()[0] + 0.5 * std::sin(0.02 * i);
      q[3] = m.masterCentre()[3] + 0.4 * std::cos(0.03 * i);
      const tmap::MapResult r = m.update(q, 0.01);
      (void)r;
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
}

// The file's block: each bad entry is refused with the file, line and key.
TEST(ToolGoal, BadBlocksAreRefusedByFileLineAndKey) {
  const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot("jaco2"));
  const std::string rows = "rows:\n  - {master: elbow_pitch, slave: joint_3, k: 1, d: 0, q0: 0}\n";
  const auto load = [&](const std::string& goal) {
    return tmap::loadMappingTableFromString("name: t\n" + goal + rows, "t.yaml", slave, &human());
  };
  const tmap::MappingTable ok = load("tool_goal: {link: tool_link, scale: 0.8, offset: [0.1, 0, 0.3]}\n");
  EXPECT_TRUE(ok.tool_goal.enabled);
  EXPECT_DOUBLE_EQ(ok.tool_goal.scale, 0.8);
  EXPECT_DOUBLE_EQ(ok.tool_goal.offset.z(), 0.3);
  EXPECT_EQ(ok.tool_goal.palm, "palm");
  const struct {
    const char* goal;
    const char* says;
  } bad[] = {
      {"tool_goal: {link: tool_link, scale: 0, offset: [0, 0, 0]}\n", "tool_goal.scale"},
      {"tool_goal: {link: tool_link, scale: .nan, offset: [0, 0, 0]}\n", "tool_goal.scale"},
      {"tool_goal: {link: tool_link, scale: 1, offset: [0, 0]}\n", "tool_goal.offset"},
      {"tool_goal: {link: tool_link, scale: 1, offset: [0, 0, x]}\n", "tool_goal.offset[2]"},
      {"tool_goal: {link: nowhere, scale: 1, offset: [0, 0, 0]}\n", "nowhere"},
      {"tool_goal: {link: tool_link, scale: 1, palm: hand_x}\n", "hand_x"},
      {"tool_goal: {scale: 1}\n", "needs a link"},
      {"tool_goal: {link: tool_link, scales: 1}\n", "tool_goal.scales"},
      {"tool_goal: [1, 2]\n", "tool_goal"},
  };
  for (const auto& b : bad) {
    try {
      load(b.goal);
      ADD_FAILURE() << "accepted: " << b.goal;
    } catch (const teleomap::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("t.yaml:2"), std::string::npos) << what;
      EXPECT_NE(what.find(b.says), std::string::npos) << what;
    }
  }
}

// Synthesis writes the goal for any arm (here a 4-joint arm not in the repository, from its URDF
// alone), fitted to its own rows at the default share; tool_goal_share 0 writes none, and the
// same rows.
TEST(ToolGoal, SynthesisWritesOneForAnyArmAndNoneWhenAskedNot) {
  const tk::Model slave = tk::loadUrdfModel(teleomap::test::testArmPath("arm4.urdf"));
  const tmap::RobotProfile profile = tmap::deriveRobotProfile(slave);
  tmap::SynthesisOptions o = teleomap::test::quickSynthesis();
  const tmap::SynthesisResult with = tmap::synthesizeTable(human(), slave, profile, teleomap::test::operatorHabitual(), o);
  o.tool_goal_share = 0.0;
  const tmap::SynthesisResult without = tmap::synthesizeTable(human(), slave, profile, teleomap::test::operatorHabitual(), o);
  const tmap::MappingTable a = tmap::loadMappingTableFromString(with.yaml, "with.yaml", slave, &human());
  const tmap::MappingTable b = tmap::loadMappingTableFromString(without.yaml, "without.yaml", slave, &human());
  ASSERT_TRUE(a.tool_goal.enabled);
  EXPECT_FALSE(b.tool_goal.enabled);
  EXPECT_EQ(a.tool_goal.link, profile.tip_link);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.rows[i].k, b.rows[i].k) << i;
  const tmap::ToolGoal refit =
      tmap::fitToolGoal(b, human(), slave, &teleomap::test::operatorHabitual(), profile.tip_link);
  EXPECT_NEAR(refit.scale, a.tool_goal.scale, 1e-5);
  EXPECT_LT((refit.offset - a.tool_goal.offset).cwiseAbs().maxCoeff(), 1e-5);
  o.tool_goal_share = std::nan("");
  EXPECT_THROW(tmap::synthesizeTable(human(), slave, profile, teleomap::test::operatorHabitual(), o), teleomap::InputError);
}
