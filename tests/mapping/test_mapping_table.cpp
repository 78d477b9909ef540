// The table loader and Eq. 1 against the paper's Table 1 values, exactly.
#include <gtest/gtest.h>

#include "support/models.hpp"

#include <cmath>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

const tk::Model& slave() { return teleomap::test::builtinSlave(); }
const tk::Model& human() { return teleomap::test::builtinHuman(); }

tmap::MappingTable fromText(const std::string& rows, const std::string& extra = "") {
  return tmap::loadMappingTableFromString("name: t\n" + extra + "rows:\n" + rows, "test.yaml", slave(), &human());
}

std::string expectInputError(const std::string& rows) {
  try {
    fromText(rows);
  } catch (const teleomap::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << rows;
  return {};
}

Eigen::VectorXd hq(double q1, double q2, double q3, double q4, double q5, double q6, double q7) {
  Eigen::VectorXd q(7);
  q << q1, q2, q3, q4, q5, q6, q7;
  return q;
}

}  // namespace

TEST(MappingTable, DefaultTableIsThePapersTable1Exactly) {
  const tmap::MappingTable t = tmap::loadMappingTable("lingxi5_table1", slave());
  ASSERT_EQ(t.rows.size(), 11u);
  EXPECT_EQ(t.slave_offset, (std::vector<double>{0, 0, -M_PI / 2, 0, 0}));
  EXPECT_EQ(tmap::loadMappingTable("lingxi5_table1_no_offset", slave()).rows.size(), 11u);
  struct R { int j, i; double k, d, q0; tmap::Condition c; double lo, hi; };
  const double p4 = M_PI / 4, p2 = M_PI / 2;
  const tmap::Condition N = tmap::Condition::None, A = tmap::Condition::ElbowAboveShoulder,
                      B = tmap::Condition::ElbowBelowShoulder;
  const R expected[] = {{1, 2, 1, 0, 0, A, 0, 0},          {1, 3, -2, 0, 0, B, 0, 0},
                        {2, 1, 1, 0, 0, N, 0, 0},          {3, 1, -0.9, 0, 0, N, 0, p4},
                        {3, 2, -0.374, 1, 0, N, 0, p4},    {3, 1, -0.374, -0.707, 0.785, N, p4, p2},
                        {3, 2, -0.9, 0.707, 0.785, N, p4, p2}, {4, 3, 1, 0, 0, N, 0, 0},
                        {5, 5, 1, 0, 0, N, 0, 0},          {6, 4, 2, 0, 0, N, 0, 0},
                        {7, 1, 0.127, 0, 0, N, 0, 0}};
  for (size_t r = 0; r < 11; ++r) {
    const auto& row = t.rows[r];
    const auto& e = expected[r];
    SCOPED_TRACE(r + 1);
    EXPECT_EQ(row.master, e.j - 1);
    EXPECT_EQ(row.slave, e.i - 1);
    EXPECT_EQ(row.k, e.k);
    EXPECT_EQ(row.d, e.d);
    EXPECT_EQ(row.q0, e.q0);
    EXPECT_EQ(row.condition, e.c);
    EXPECT_EQ(row.has_range, e.hi > 0);
    if (row.has_range) {
      EXPECT_DOUBLE_EQ(row.range_lower, e.lo);
      EXPECT_DOUBLE_EQ(row.range_upper, e.hi);
    }
  }
  // The published 3-digit numbers are continuous at pi/4 only to 3e-4 / 4e-4 rad: warned.
  ASSERT_EQ(t.discontinuities.size(), 2u);
  EXPECT_NEAR(t.discontinuities[0].size, std::abs((-0.374 * (p4 - 0.785) - 0.707) - (-0.9 * p4)), 1e-12);
  EXPECT_NEAR(t.discontinuities[1].size, std::abs((-0.9 * (p4 - 0.785) + 0.707) - (-0.374 * p4 + 1)), 1e-12);
  EXPECT_LT(t.maxDiscontinuity(), 4e-4);
  EXPECT_GT(t.maxDiscontinuity(), 3e-4);
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_NE(t.warnings[0].find("lingxi5_table1.yaml"), std::string::npos) << t.warnings[0];
  EXPECT_NE(t.warnings[0].find("rows"), std::string::npos) << t.warnings[0];
}

TEST(MappingTable, EquationOneAtChosenPoses) {
  const tmap::JointGroupMapper m(tmap::loadMappingTable("lingxi5_table1", slave()), human(), slave());
  Eigen::VectorXd out(5);
  const double off = -M_PI / 2;  // the table's slave_offset on the elbow (Lingxi elbow zero)
  // First shoulder-roll segment, elbow above the shoulder.
  Eigen::VectorXd q = hq(0.3, 0.2, 0.5, 1.0, 0.4, 0.1, 0.2);
  m.evaluate(q, true, out);
  EXPECT_DOUBLE_EQ(out[0], 0.2 * 1 + (-0.9) * 0.5 + 0.127 * 0.2);
  EXPECT_DOUBLE_EQ(out[1], 0.3 + (-0.374 * 0.5 + 1));
  EXPECT_DOUBLE_EQ(out[2], 1.0 + off);
  EXPECT_DOUBLE_EQ(out[3], 2 * 0.1);
  EXPECT_DOUBLE_EQ(out[4], 0.4);
  // Elbow below: q1 drives the slave elbow with k = -2 instead of the shoulder.
  m.evaluate(q, false, out);
  EXPECT_DOUBLE_EQ(out[1], -0.374 * 0.5 + 1);
  EXPECT_DOUBLE_EQ(out[2], 1.0 - 2 * 0.3 + off);
  // Second segment.
  q = hq(-0.4, -0.1, 1.2, 0.5, -0.3, -0.2, -0.1);
  m.evaluate(q, false, out);
  EXPECT_DOUBLE_EQ(out[0], -0.1 + (-0.374 * (1.2 - 0.785) - 0.707) + 0.127 * -0.1);
  EXPECT_DOUBLE_EQ(out[1], -0.9 * (1.2 - 0.785) + 0.707);
  EXPECT_DOUBLE_EQ(out[2], 0.5 - 2 * -0.4 + off);
  EXPECT_DOUBLE_EQ(out[3], -0.4);
  EXPECT_DOUBLE_EQ(out[4], -0.3);
  // Zero pose: d = 1 on the slave shoulder.
  m.evaluate(Eigen::VectorXd::Zero(7), true, out);
  EXPECT_EQ(out, (Eigen::VectorXd(5) << 0, 1, off, 0, 0).finished());
  // The same rows without the offset: Table 1 applied literally.
  const tmap::JointGroupMapper lit(tmap::loadMappingTable("lingxi5_table1_no_offset", slave()), human(), slave());
  lit.evaluate(Eigen::VectorXd::Zero(7), true, out);
  EXPECT_EQ(out, (Eigen::VectorXd(5) << 0, 1, 0, 0, 0).finished());
}

TEST(MappingTable, ContinuousAtTheSegmentBoundaryWithinThePublishedRounding) {
  const tmap::JointGroupMapper m(tmap::loadMappingTable("lingxi5_table1", slave()), human(), slave());
  Eigen::VectorXd below(5), above(5);
  Eigen::VectorXd q = hq(0, 0, M_PI / 4 - 1e-12, M_PI / 2, 0, 0, 0);
  m.evaluate(q, true, below);
  q[2] = M_PI / 4;
  m.evaluate(q, true, above);
  EXPECT_LT((above - below).cwiseAbs().maxCoeff(), 4e-4);
  // The pieces approximate (-sin q3, cos q3) within 0.03 rad over [0, pi/2].
  for (double q3 = 0; q3 <= M_PI / 2; q3 += 0.01) {
    q[2] = q3;
    m.evaluate(q, true, above);
    EXPECT_NEAR(above[0], -std::sin(q3), 0.08) << q3;
    EXPECT_NEAR(above[1], std::cos(q3), 0.08) << q3;
  }
}

TEST(MappingTable, ValidationNamesFileAndRow) {
  std::string msg = expectInputError("  - {master: 1, slave: 9, k: 1}\n");
  EXPECT_NE(msg.find("test.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("row 1"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 1, slave: 1, k: 1}\n  - {master: elbow_pich, slave: 1, k: 1}\n");
  EXPECT_NE(msg.find("row 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("elbow_pich"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 0, slave: 1, k: 1}\n");
  EXPECT_NE(msg.find("master joint 0 does not exist"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 1, slave: 1, k: .nan}\n");
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 1, slave: 1, k: one}\n");
  EXPECT_NE(msg.find("k"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 1, slave: 1}\n");
  EXPECT_NE(msg.find("missing 'k'"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 1, slave: 1, k: 1, condition: elbow_sideways}\n");
  EXPECT_NE(msg.find("unknown condition"), std::string::npos) << msg;
  EXPECT_THROW(fromText("  - {master: 1, slave: 1, k: 1}\n", "slave_offset: {elbow: 1}\n"), teleomap::InputError);
  EXPECT_EQ(fromText("  - {master: 1, slave: 1, k: 1}\n", "slave_offset: {4: pi/2}\n").slave_offset[3], M_PI / 2);
  msg = expectInputError("  - {master: 1, slave: 1, k: 1, gain: 2}\n");
  EXPECT_NE(msg.find("unknown key 'gain'"), std::string::npos) << msg;
  // Gap and overlap between segments of one master joint.
  msg = expectInputError("  - {master: 3, slave: 1, k: 1, range: [0, 0.5]}\n"
                         "  - {master: 3, slave: 1, k: 1, range: [0.6, 1]}\n");
  EXPECT_NE(msg.find("gap"), std::string::npos) << msg;
  EXPECT_NE(msg.find("row 2"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 3, slave: 1, k: 1, range: [0, 0.7]}\n"
                         "  - {master: 3, slave: 1, k: 1, range: [0.6, 1]}\n");
  EXPECT_NE(msg.find("overlaps"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 3, slave: 1, k: 1, range: [0.7, 0.6]}\n");
  EXPECT_NE(msg.find("reversed"), std::string::npos) << msg;
  msg = expectInputError("  - {master: 3, slave: 1, k: 1, range: [0, 0.7]}\n"
                         "  - {master: 3, slave: 2, k: 1}\n");
  EXPECT_NE(msg.find("mixes"), std::string::npos) << msg;
  EXPECT_THROW(fromText("  - {master: 1, slave: 1, k: [1}\n"), teleomap::InputError);
  EXPECT_THROW(tmap::loadMappingTable("no_such_table", slave()), teleomap::InputError);
}

TEST(MappingTable, DiscontinuityIsAWarningWithItsSizeAndAJumpAnError) {
  // Below the bound (0.01 rad): a warning with its size and rows.
  const tmap::MappingTable t = fromText(
      "  - {master: upper_arm_roll, slave: base_yaw, k: 1, range: [0, 0.5]}\n"
      "  - {master: upper_arm_roll, slave: base_yaw, k: 1, d: 0.505, q0: 0.5, range: [0.5, 1]}\n");
  ASSERT_EQ(t.discontinuities.size(), 1u);
  EXPECT_NEAR(t.discontinuities[0].size, 0.005, 1e-12);
  EXPECT_NEAR(t.discontinuities[0].at, 0.5, 1e-12);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("0.005"), std::string::npos) << t.warnings[0];
  EXPECT_NE(t.warnings[0].find("rows 1, 2"), std::string::npos) << t.warnings[0];
  // Above it: an error naming the file, the joints, the place and the size.
  try {
    fromText("  - {master: upper_arm_roll, slave: base_yaw, k: 1, range: [0, 0.5]}\n"
             "  - {master: upper_arm_roll, slave: base_yaw, k: 1, d: 0.25, q0: 0.5, range: [0.5, 1]}\n");
    FAIL() << "a jump of 0.25 rad was accepted";
  } catch (const teleomap::InputError& e) {
    const std::string m = e.what();
    for (const char* part : {"test.yaml", "0.25 rad", "base_yaw", "upper_arm_roll", "0.5 rad"}) {
      EXPECT_NE(m.find(part), std::string::npos) << part << " in: " << m;
    }
  }
  EXPECT_EQ(t.coverageLower(2), 0.0);
  EXPECT_EQ(t.coverageUpper(2), 1.0);
}

TEST(MappingTable, ManyToOneSumsAndOneToManyAndAnySizes) {
  // Joints by name; a 6-joint slave (UR5) works the same way: nothing assumes 5 or 7.
  const tk::Model ur5 = tk::loadUrdfModel(tk::resolveRobot("ur5"));
  const tmap::MappingTable t = tmap::loadMappingTableFromString(
      "rows:\n"
      "  - {master: 1, slave: 6, k: 2}\n"
      "  - {master: 2, slave: 6, k: -1, d: 0.5}\n"
      "  - {master: 2, slave: 1, k: 3, q0: 0.1}\n",
      "ur5.yaml", ur5, &human());
  EXPECT_EQ(t.slaveNq(), 6);
  const tmap::JointGroupMapper m(t, human(), ur5);
  Eigen::VectorXd out(6);
  m.evaluate(hq(0.2, 0.3, 0, 0, 0, 0, 0), true, out);
  EXPECT_DOUBLE_EQ(out[5], 2 * 0.2 + (-1 * 0.3 + 0.5));
  EXPECT_DOUBLE_EQ(out[0], 3 * (0.3 - 0.1));
  EXPECT_EQ(out[1], 0.0);
}

TEST(MappingTable, ParseAngle) {
  double v = 0;
  ASSERT_TRUE(tmap::parseAngle("pi/4", v));
  EXPECT_DOUBLE_EQ(v, M_PI / 4);
  ASSERT_TRUE(tmap::parseAngle("-3*pi/4", v));
  EXPECT_DOUBLE_EQ(v, -3 * M_PI / 4);
  ASSERT_TRUE(tmap::parseAngle("0.785", v));
  EXPECT_EQ(v, 0.785);
  EXPECT_FALSE(tmap::parseAngle("pi/0", v));
  EXPECT_FALSE(tmap::parseAngle("2pi", v));
  EXPECT_FALSE(tmap::parseAngle("", v));
}

TEST(HabitualWorkspace, LoadsWithSourcesAndCalibrates) {
  const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspace("lingxi5_habitual", &human(), &slave());
  ASSERT_NE(h.masterRange("upper_arm_roll"), nullptr);
  EXPECT_DOUBLE_EQ(h.masterRange("upper_arm_roll")->upper, M_PI / 2);
  for (const auto& r : h.master) EXPECT_FALSE(r.source.empty()) << r.joint;
  for (const auto& r : h.slave) EXPECT_FALSE(r.source.empty()) << r.joint;
  // k and d from a pair of ranges: the ends map onto the ends.
  EXPECT_THROW(tmap::calibrateRow(0, 1, 2, 1), teleomap::InputError);
  const tmap::Calibration r = tmap::calibrateRow(0, 1, 0.5, 2.5, true);
  EXPECT_DOUBLE_EQ(r.k * (0 - r.q0) + r.d, 2.5);
  EXPECT_DOUBLE_EQ(r.k * (1 - r.q0) + r.d, 0.5);
  // The paper's first shoulder-roll row (slave 2) is the map of [0, pi/4] onto [1, 0.706]:
  // k = -0.374 to the published 3 digits.
  const tmap::Calibration p = tmap::calibrateRow(0, M_PI / 4, 0.7063, 1.0, true);
  EXPECT_NEAR(p.k, -0.374, 5e-4);
  EXPECT_DOUBLE_EQ(p.d, 1.0);
}

TEST(MappingTable, UnknownKeysAreErrorsNamingFileAndKey) {
  // A typo must not silently drop the elbow offset.
  try {
    fromText("  - {master: 1, slave: 1, k: 1}\n", "slave_ofset: {elbow_pitch: -pi/2}\n");
    FAIL() << "slave_ofset accepted";
  } catch (const teleomap::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("'slave_ofset'"), std::string::npos) << m;
  }
  EXPECT_THROW(fromText("  - {master: 1, slave: 1, k: 1}\n", "condition: {elbow_lnk: elbow_link}\n"), teleomap::InputError);
  EXPECT_THROW(fromText("  - {master: 1, slave: 1, k: 1}\n", "{a: 1}: 2\n"), teleomap::InputError);
}

TEST(HabitualWorkspace, RobotFilesShareTheOperatorsRanges) {
  const tmap::HabitualWorkspace op = tmap::loadHabitualWorkspace("operator_habitual", &human());
  for (const char* name : {"lingxi5_habitual", "ur5_habitual", "jaco2_habitual"}) {
    const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspace(name);
    ASSERT_EQ(h.master.size(), op.master.size()) << name;
    for (size_t i = 0; i < op.master.size(); ++i) {
      EXPECT_EQ(h.master[i].joint, op.master[i].joint);
      EXPECT_EQ(h.master[i].lower, op.master[i].lower);
      EXPECT_EQ(h.master[i].upper, op.master[i].upper);
    }
    EXPECT_FALSE(h.slave.empty()) << name;
  }
  // Forearm roll counted from thumb-up (q5 = pi/2): pronation to palm down, supination 80 deg.
  const tmap::JointRange* q5 = op.masterRange("forearm_roll");
  ASSERT_NE(q5, nullptr);
  EXPECT_NEAR(0.5 * (q5->lower + q5->upper), M_PI / 2 - 5 * M_PI / 180, 1e-3);
}

TEST(MappingTable, JumpsAcrossTheElbowConditionAreMeasuredAtLoad) {
  // Rows that agree where the elbow passes shoulder height (q1 = 0 with the upper arm in front):
  // no jump there; rows that differ by a constant: a warning with the size.
  const tmap::MappingTable same = fromText(
      "  - {master: shoulder_pitch, slave: shoulder_pitch, k: 1, condition: elbow_above_shoulder}\n"
      "  - {master: shoulder_pitch, slave: shoulder_pitch, k: 1, condition: elbow_below_shoulder}\n");
  EXPECT_LT(same.max_condition_jump, 1e-9);
  const tmap::MappingTable step = fromText(
      "  - {master: shoulder_pitch, slave: shoulder_pitch, k: 1, condition: elbow_above_shoulder}\n"
      "  - {master: shoulder_pitch, slave: shoulder_pitch, k: 1, d: 0.3, condition: elbow_below_shoulder}\n");
  EXPECT_NEAR(step.max_condition_jump, 0.3, 1e-9);
  ASSERT_FALSE(step.warnings.empty());
  EXPECT_NE(step.warnings.back().find("elbow passes shoulder height"), std::string::npos) << step.warnings.back();
  EXPECT_NE(step.warnings.back().find("0.3 rad"), std::string::npos) << step.warnings.back();
  // Table 1 jumps where the upper arm points straight sideways (the elbow stays at shoulder
  // height whatever q1): measured and reported, not hidden.
  const tmap::MappingTable t1 = tmap::loadMappingTable("lingxi5_table1", slave());
  EXPECT_GT(t1.max_condition_jump, 0.1);
  // A table without the condition has nothing to join.
  EXPECT_EQ(tmap::loadMappingTable("lingxi5_synth", slave()).max_condition_jump, 0.0);
}

TEST(HabitualWorkspace, FromTextReferencesAndRefusals) {
  const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspaceFromString(
      "master: operator_habitual\nslave:\n  base_yaw: {range: [-1, 1]}\n", "mine.yaml", &human(), &slave());
  EXPECT_EQ(h.master.size(), 7u);
  EXPECT_EQ(h.slave.size(), 1u);
  // A reference to a file that is itself a reference is refused (no chains, no cycles).
  EXPECT_THROW(tmap::loadHabitualWorkspaceFromString("master: lingxi5_habitual\n", "chain.yaml", &human()),
               teleomap::InputError);
  EXPECT_THROW(tmap::loadHabitualWorkspaceFromString("- 1\n- 2\n", "list.yaml"), teleomap::InputError);
  EXPECT_THROW(tmap::loadHabitualWorkspaceFromString("slave:\n  no_joint: {range: [0, 1]}\n", "x.yaml", &human(), &slave()),
               teleomap::InputError);
}

TEST(RobotProfile, FromTextNamesFileLineAndKey) {
  try {
    tmap::loadRobotProfileFromString("tip: tool_link\ntabel: lingxi5_synth\n", "arm.profile.yaml", slave());
    FAIL() << "unknown key accepted";
  } catch (const teleomap::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("arm.profile.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("'tabel'"), std::string::npos) << m;
  }
  EXPECT_THROW(tmap::loadRobotProfileFromString("upper_arm: [no_link, forearm_link]\n", "a.yaml", slave()), teleomap::InputError);
  EXPECT_THROW(tmap::loadRobotProfileFromString("forearm: [forearm_link]\n", "a.yaml", slave()), teleomap::InputError);
  const tmap::RobotProfile p = tmap::loadRobotProfileFromString("tip: wrist_link\n", "a.yaml", slave());
  EXPECT_EQ(p.tip_link, "wrist_link");
  EXPECT_TRUE(p.derived_counterparts);  // the counterparts not declared come from the URDF
}

// `synthesis:` in a profile: the target weights synthesize uses for that arm; checked at load.
TEST(RobotProfile, SynthesisWeightsAreReadAndChecked) {
  const tmap::RobotProfile none = tmap::loadRobotProfileFromString("tip: tool_link\n", "a.yaml", slave());
  EXPECT_EQ(none.posture_weight, 0.05);
  EXPECT_EQ(none.orientation_weight, 0.05);
  EXPECT_EQ(none.joint_weight, 0.02);
  EXPECT_EQ(none.derivative_weight, 1.0);
  const tmap::RobotProfile p = tmap::loadRobotProfileFromString(
      "synthesis: {posture_weight: 0.01, orientation_weight: 0.02, joint_weight: 0.1, derivative_weight: 0.25}\n",
      "a.yaml", slave());
  EXPECT_EQ(p.posture_weight, 0.01);
  EXPECT_EQ(p.orientation_weight, 0.02);
  EXPECT_EQ(p.joint_weight, 0.1);
  EXPECT_EQ(p.derivative_weight, 0.25);
  for (const char* bad : {"synthesis: {posture_weight: -1}\n", "synthesis: {posture_weight: .nan}\n",
                          "synthesis: {orientation_weight: heavy}\n", "synthesis: {posture_wieght: 0.1}\n",
                          "synthesis: {joint_weight: 1}\n", "synthesis: {joint_weight: 0}\n",
                          "synthesis: {derivative_weight: -0.5}\n", "synthesis: {derivative_weight: .inf}\n",
                          "synthesis: [0.1]\n"}) {
    try {
      tmap::loadRobotProfileFromString(bad, "arm.profile.yaml", slave());
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("arm.profile.yaml:1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("synthesis"), std::string::npos) << e.what();
    }
  }
  // The shipped arms: UR5 and JACO2 carry their own (docs/mapping.md), lingxi5 the default.
  EXPECT_EQ(tmap::loadRobotProfile("ur5", tk::loadUrdfModel(tk::resolveRobot("ur5"))).posture_weight, 0.01);
  EXPECT_EQ(tmap::loadRobotProfile("jaco2", tk::loadUrdfModel(tk::resolveRobot("jaco2"))).orientation_weight, 0.02);
}
