// Scenario files: every shipped one loads; bad ones fail before running, naming file and key;
// a sim run writes a complete report or nothing that looks complete.
#include <gtest/gtest.h>
#include "support/paths.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/sensor_rig.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/report_writer.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/sim_runner.hpp"

namespace ts = teleomap::sim;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& yaml) {
  try {
    ts::loadScenarioFromString(yaml, "bad.yaml", fs::path(teleomap::test::testDataDir()) / "scenarios");
  } catch (const teleomap::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenarios, EveryShippedScenarioLoads) {
  const auto names = ts::builtinScenarioNames();
  EXPECT_GE(names.size(), 12u);
  for (const auto& n : names) EXPECT_NO_THROW(ts::loadScenario(n)) << n;
}

TEST(Scenarios, BadFilesFailBeforeRunningNamingFileAndKey) {
  // Every error names the file, the line of the value and the key.
  EXPECT_NE(errorOf("motion: kite\nspeed: 3\n").find("bad.yaml:2: speed: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("motion: no_such_clip.bvh\n").find("bad.yaml:1: motion:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrate: 5000\n").find("bad.yaml:2: rate:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrate: fast\n").find("bad.yaml:2: rate: 'fast' is not a number"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nmapping: magic\n").find("bad.yaml:2: mapping:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrobot: nope\n").find("bad.yaml:2: robot:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nscene: missing_scene\n").find("bad.yaml:2: scene:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\ntable: missing.yaml\n").find("bad.yaml:2: table:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kappa: 0.5}\n").find("bad.yaml:2: safety.kappa:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kapa: 4}\n").find("bad.yaml:2: safety.kapa: unknown parameter"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety:\n  enabled: true\n  kappa: x\n").find("bad.yaml:4: safety.kappa: 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {caution_distance: 0.05, stop_distance: 0.1}\n").find("bad.yaml: safety"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("motion: [unclosed\n").find("bad.yaml:2: malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf("rate: 100\n").find("motion: missing"), std::string::npos);
}

// Issue 22, items 14 and 18: yaml-cpp keeps both pairs of a duplicated key (rate: 100 then 200
// used 100, safety: {kappa: 4, kappa: 8} used 8), and a list or a mapping where a value belongs
// gave "has the wrong type" without a line.
TEST(Scenarios, DuplicateKeysAtAnyDepthAreRefusedNamingBothLines) {
  EXPECT_NE(errorOf("motion: kite\nrate: 100\nrate: 200\n").find("bad.yaml:3: key 'rate' given twice (first on line 2)"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kappa: 4, kappa: 8}\n").find("bad.yaml:2: key 'kappa' given twice (first on line 2)"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety:\n  kappa: 4\n  law: ramp\n  kappa: 8\n")
                .find("bad.yaml:5: key 'kappa' given twice (first on line 3)"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nmotion_options:\n  units: cm\n  units: m\n").find("bad.yaml:4: key 'units' given twice"),
            std::string::npos);
  // The same text twice in different maps is no duplicate.
  EXPECT_EQ(errorOf("motion: kite\nsafety: {range: 0.5}\nmotion_options: {frame_rate: 100}\nrate: 100\n"), "");
}

TEST(Scenarios, NestedValuesWhereAValueBelongsNameTheKeyAndLine) {
  EXPECT_NE(errorOf("motion: kite\nname: {a: 1}\n").find("bad.yaml:2: name: expected a single value, not a mapping"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrate: [100]\n").find("bad.yaml:2: rate: expected a single value, not a list"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: [kite]\n").find("bad.yaml:1: motion: expected a single value, not a list"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kappa: [4]}\n").find("bad.yaml:2: safety.kappa: expected a single value, not a list"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {law: {a: b}}\n").find("bad.yaml:2: safety.law: expected a single value"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nmotion_options: {units: [cm]}\n")
                .find("bad.yaml:2: motion_options.units: expected a single value, not a list"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\ninitial_slave: [0, [1], 0, 0, 0]\n")
                .find("bad.yaml:2: initial_slave[1]: expected a single value, not a list"),
            std::string::npos);
  // A scalar where a mapping belongs.
  EXPECT_NE(errorOf("motion: kite\nsafety: 3\n").find("bad.yaml:2: safety: expected a mapping of keys"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nmotion_options: cm\n").find("bad.yaml:2: motion_options: expected a mapping of keys"),
            std::string::npos);
  EXPECT_NE(errorOf("- motion: kite\n").find("bad.yaml:1: (top level): expected a mapping of keys"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\n[a]: 1\n").find("bad.yaml:2: a key must be a plain name"), std::string::npos);
}

// Issue 22, item 9: `description: caf\xe9` (latin-1) gave exit 1, "internal error:
// [json.exception.type_error.316]", from the report's JSON writer after the run.
TEST(Scenarios, TextThatIsNotUtf8IsRefusedNamingLineAndByte) {
  EXPECT_NE(errorOf("motion: kite\ndescription: caf\xe9\n").find("bad.yaml:2: byte 17 of the line (0xE9) is not UTF-8 text"),
            std::string::npos);
  EXPECT_NE(errorOf("motion: kite\n# caf\xe9 in a comment\n").find("bad.yaml:2: byte 6 of the line (0xE9)"), std::string::npos);
  EXPECT_EQ(errorOf("motion: kite\ndescription: caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\n"), "");  // UTF-8: fine
  // Each malformed form: a lone continuation byte, an overlong '/', a UTF-16 surrogate, beyond
  // U+10FFFF, a sequence cut short by the end of the text.
  for (const char* bad : {"\x80", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    const std::string msg = errorOf(std::string("motion: kite\nname: x") + bad);
    EXPECT_NE(msg.find("bad.yaml:2: byte 8 of the line"), std::string::npos) << msg;
  }
}

TEST(Scenarios, SafetyFlagsAreReadAndValidated) {
  const auto s = teleomap::cycle::parseSafetySettings("cover_end: false\nenabled: true\n", "s.yaml");
  EXPECT_FALSE(s.filter.cover_end);
  EXPECT_TRUE(s.enabled);
  EXPECT_TRUE(teleomap::cycle::parseSafetySettings("kappa: 4\n", "s.yaml").filter.cover_end);
  EXPECT_NE(errorOf("motion: kite\nsafety: {cover_end: maybe}\n").find("bad.yaml:2: safety.cover_end: 'maybe' is neither true nor false"),
            std::string::npos);
  // The text form (Python's safety_yaml) refuses duplicates too.
  try {
    (void)teleomap::cycle::parseSafetySettings("kappa: 4\nkappa: 8\n", "s.yaml");
    ADD_FAILURE() << "duplicate accepted";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2: key 'kappa' given twice (first on line 1)"), std::string::npos) << e.what();
  }
}

TEST(Scenarios, DocsListEverySafetyParameter) {
  const std::string doc = teleomap::test::readFile(teleomap::test::testDataDir() + "/../docs/scenarios.md");
  for (const auto& p : teleomap::cycle::safetyParameters()) {
    EXPECT_NE(doc.find("| " + p.key + " |"), std::string::npos) << p.key << " is not documented";
  }
}

// Distance from p to the segment ab.
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double u = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

TEST(Scenarios, SimReportCarriesTheRigsBlindRegionsOnTheMovingArm) {
  // The paper's layout is blind (docs/safety.md, "Sensor coverage"): the report gets, per link, the
  // largest blind probe and every surface point where it is blind, in the link frame, and the
  // links' orientations per frame; placed with them, every point lies on that link's capsule at
  // that frame (checked here against forward kinematics of the command).
  ts::Scenario s = ts::loadScenario("kite_wall_table");
  ts::setScenarioRig(s, "paper");
  const ts::SimResult r = ts::runScenario(s);
  ASSERT_TRUE(r.coverage.has_value());
  EXPECT_EQ(r.coverage_rig, "paper");
  EXPECT_DOUBLE_EQ(r.coverage_size, 0.05);
  EXPECT_FALSE(r.coverage->seesAll());
  const fs::path out = fs::temp_directory_path() / "teleomap_sim_report_coverage";
  fs::remove_all(out);
  ts::writeReport({r}, out);
  std::string text = teleomap::test::readFile((out / "data.js").string());
  text = text.substr(text.find('=') + 1);
  text = text.substr(0, text.rfind(';'));
  const nlohmann::json doc = nlohmann::json::parse(text);
  const nlohmann::json& sc = doc["scenarios"][0];
  const nlohmann::json& cov = sc["coverage"];
  ASSERT_TRUE(cov.is_object());
  EXPECT_EQ(cov["rig"], "paper");
  EXPECT_FALSE(cov["sees_all"].get<bool>());
  const size_t frames = sc["time"].size();
  ASSERT_EQ(cov["rotations"].size(), frames);
  const teleomap::kinematics::Model m =
      teleomap::kinematics::loadUrdfModel(teleomap::test::testDataDir() + "/robots/lingxi5.urdf");
  teleomap::kinematics::Data d(m);
  int drawn = 0, blind_links = 0;
  for (size_t f : {size_t{0}, frames / 2, frames - 1}) {
    teleomap::kinematics::forwardKinematics(m, d, r.command[f]);
    for (size_t i = 0; i < cov["links"].size(); ++i) {
      const nlohmann::json& l = cov["links"][i];
      const int li = l["index"].get<int>();
      ASSERT_EQ(m.link(li).name, l["link"].get<std::string>());
      const double largest = l["largest"].get<double>();
      EXPECT_EQ(l["spots"].empty(), largest == 0.0) << l["link"];
      if (f == 0 && l["blind"].get<int>() > 0) {
        ++blind_links;
        EXPECT_GE(largest, 0.05) << l["link"];  // blind at S, so the largest blind is at least S
      }
      Eigen::Vector3d a, b;
      double radius = 0.0;
      ASSERT_TRUE(ts::linkCapsule(m, d, li, a, b, radius));
      const auto& q = cov["rotations"][f][i];
      const Eigen::Quaterniond rot(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      const auto& o = sc["slave"]["frames"][f][static_cast<size_t>(li)];
      const Eigen::Vector3d origin(o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
      for (const auto& sp : l["spots"]) {
        const Eigen::Vector3d local(sp[0].get<double>(), sp[1].get<double>(), sp[2].get<double>());
        const Eigen::Vector3d n(sp[3].get<double>(), sp[4].get<double>(), sp[5].get<double>());
        EXPECT_NEAR(n.norm(), 1.0, 1e-3);
        const Eigen::Vector3d world = origin + rot * local;
        // Rounded to 0.1 mm in data.js (positions and quaternion components).
        EXPECT_NEAR(segmentDistance(world, a, b), radius, 2e-3) << l["link"] << " frame " << f;
        // The normal points out of the capsule.
        EXPECT_GT(segmentDistance(world + 0.01 * (rot * n), a, b), radius + 0.005) << l["link"];
        ++drawn;
      }
    }
  }
  EXPECT_GE(blind_links, 3);  // upper arm, forearm, gripper
  EXPECT_GT(drawn, 0);
  // The designed rig (the default) sees every probe of its declared size on every link.
  const ts::SimResult rd = ts::runScenario(ts::loadScenario("kite_wall_table"));
  ASSERT_TRUE(rd.coverage.has_value());
  EXPECT_EQ(rd.coverage_rig, "designed");
  EXPECT_TRUE(rd.coverage->seesAll());
  for (const auto& l : rd.coverage->links) EXPECT_LT(l.largest_blind, 0.05) << l.link;
}

TEST(Scenarios, SimRunWritesACompleteReport) {
  ts::Scenario s = ts::loadScenario("wrist_wrestling_table");
  const ts::SimResult r = ts::runScenario(s);
  EXPECT_EQ(r.time.size(), r.command.size());
  EXPECT_TRUE(r.metrics.run.commanded.similarity.valid);
  EXPECT_TRUE(r.metrics.run.mapped.direction.mean_cosine.has_value());
  const fs::path out = fs::temp_directory_path() / "teleomap_sim_report";
  fs::remove_all(out);
  ts::writeReport({r}, out);
  EXPECT_TRUE(fs::exists(out / "index.html"));
  EXPECT_TRUE(fs::exists(out / "runs" / s.name / "cycles.csv"));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  const std::string data = teleomap::test::readFile((out / "data.js").string());
  EXPECT_NE(data.find("\"complete\":true"), std::string::npos);
  // Writing again replaces the folder whole.
  ts::writeReport({r}, out);
  EXPECT_TRUE(fs::exists(out / "data.js"));
}

}  // namespace

namespace {

// Issue 22, item 9a: `start: engaged` with an obstacle within the caution distance of the start
// pose. The arm starts at the mapped pose of frame 0 (before the fix sim ramped it there through
// the safety filter, unlogged; the filter held the ramp short, and the mapper re-engaged at 25 %
// speed for the whole clip: "engaging" in every cycle, while the target-vs-command error in the
// log read 0.0001 rad). And the error is measured against the operator's mapped target.
TEST(Scenarios, StartEngagedPlacesTheArmAndMeasuresTheLagAgainstTheMappedTarget) {
  const std::string motion = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_13_26_direct_traffic_wave.bvh").string();
  const fs::path dir = fs::temp_directory_path() / ("teleomap_start_engaged_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string head = "motion: " + motion + "\nrobot: lingxi5\nmapping: table\nrate: 100\nduration: 6\n";
  // Where the arm starts and where it goes without an obstacle.
  const ts::SimResult free_run = ts::runScenario(ts::loadScenarioFromString(head, "free.yaml", dir));
  const teleomap::kinematics::Model slave = teleomap::kinematics::loadUrdfModel(teleomap::kinematics::resolveRobot("lingxi5"));
  teleomap::kinematics::Data d(slave);
  const auto clearance = [&](const ts::Scene& scene, const Eigen::VectorXd& q) {
    teleomap::kinematics::forwardKinematics(slave, d, q);
    return ts::minimumClearance(slave, d, scene, 0.0);
  };
  const int tool = slave.linkIndex("tool_link");
  ASSERT_GE(tool, 0);
  teleomap::kinematics::forwardKinematics(slave, d, free_run.command.front());
  const Eigen::Vector3d p1 = d.link_pose[static_cast<std::size_t>(tool)].p;
  // A ball 0.15 m beside the start pose (inside the caution distance, seen by the rig there) that
  // the unconstrained path never comes closer to than 0.10 m, on the side the arm comes from on a
  // ramp from the zero pose (a ramp towards it is slowed by the filter): of 26 directions from the
  // tool, the one the ramp approaches most.
  const double radius = 0.05;
  const teleomap::safety::SensorRig rig = teleomap::safety::makeSensorRig(slave, teleomap::cycle::SafetySettings{}.rig);
  ts::ProximitySimulator prox(slave, rig);
  std::vector<teleomap::safety::Reading> readings(static_cast<std::size_t>(rig.numSensors()));
  const Eigen::VectorXd q1 = free_run.command.front();
  ts::Scene best;
  double best_path = -1.0, best_approach = 0.0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Eigen::Vector3d u = Eigen::Vector3d(dx, dy, dz).normalized();
        ts::Scene scene;
        double offset = 0.15 + radius;
        for (int it = 0; it < 20; ++it) {  // move the ball until the start clearance is 0.15 m
          scene.obstacles = {ts::Obstacle::sphere("ball", p1 + offset * u, radius)};
          const double c = clearance(scene, q1);
          if (std::abs(c - 0.15) < 1e-4) break;
          offset += 0.15 - c;
        }
        if (!(std::abs(clearance(scene, q1) - 0.15) < 1e-3)) continue;
        double path = 1e9;
        for (const auto& q : free_run.command) path = std::min(path, clearance(scene, q));
        prox.read(q1, scene, 0.0, readings);
        double seen = 1e9;
        for (const auto& rd : readings) seen = std::min(seen, rd.distance);
        const double approach = clearance(scene, 0.8 * q1) - 0.15;  // coming closer on the ramp's last fifth
        if (path >= 0.10 && seen < 0.2 && approach > best_approach) {
          best_approach = approach;
          best_path = path;
          best = scene;
        }
      }
    }
  }
  ASSERT_GE(best_path, 0.10) << "no ball 0.15 m beside the start, seen there, approached by a ramp, keeps 0.10 m off the path";
  const Eigen::Vector3d centre = best.obstacles.front().position;
  const fs::path scene = dir / "ball.yaml";
  std::ofstream(scene) << "obstacles:\n  - {type: sphere, center: [" << centre.x() << ", " << centre.y() << ", "
                       << centre.z() << "], radius: " << radius << "}\n";
  const ts::SimResult r = ts::runScenario(ts::loadScenarioFromString(head + "scene: " + scene.string() + "\n", "ball.yaml", dir));
  ASSERT_EQ(r.time.size(), free_run.time.size());
  ASSERT_FALSE(r.clearance.empty());
  EXPECT_LT(r.clearance.front(), 0.2) << "the obstacle is not within the caution distance at the start";
  EXPECT_GT(*std::min_element(r.clearance.begin(), r.clearance.end()), 0.0);
  // The first logged cycle is where the arm starts: the mapped pose of frame 0, nothing before it.
  EXPECT_DOUBLE_EQ(r.time.front(), 0.0);
  EXPECT_LT((r.command.front() - r.mapped.front()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r.command.front() - free_run.command.front()).cwiseAbs().maxCoeff(), 1e-9);
  long engaging = 0;
  for (const auto& st : r.status) engaging += st.engaging;
  EXPECT_LE(engaging, 1) << "engaging in " << engaging << " of " << r.status.size() << " cycles";
  // The lag against the operator's mapped target: the metric, and the cycles.csv columns.
  double sum = 0.0, worst = 0.0;
  for (std::size_t f = 0; f < r.time.size(); ++f) {
    const double e = (r.mapped[f] - r.command[f]).norm();
    sum += e;
    worst = std::max(worst, e);
  }
  ASSERT_TRUE(r.metrics.run.joint_error.mean && r.metrics.run.joint_error.max);
  EXPECT_NEAR(*r.metrics.run.joint_error.mean, sum / static_cast<double>(r.time.size()), 1e-12);
  EXPECT_NEAR(*r.metrics.run.joint_error.max, worst, 1e-12);
  std::printf("ball at (%.4f, %.4f, %.4f) r %.2f\n", centre.x(), centre.y(), centre.z(), radius);
  std::printf("start engaged beside a ball (clearance %.3f m at the start, %.3f m from the free path): engaging in %ld "
              "of %zu cycles, joint error mean %.4f rad, max %.4f rad (without the ball %.4f, %.4f)\n", r.clearance.front(),
              best_path, engaging, r.time.size(), *r.metrics.run.joint_error.mean, *r.metrics.run.joint_error.max,
              free_run.metrics.run.joint_error.mean.value_or(-1.0), free_run.metrics.run.joint_error.max.value_or(-1.0));
  // The arm lags as much as it does without the ball (this clip is faster than the Lingxi's
  // velocity limits allow in 97 % of its frames: the lag is theirs), not the 25 % engage speed's.
  ASSERT_TRUE(free_run.metrics.run.joint_error.mean);
  EXPECT_LT(*r.metrics.run.joint_error.mean, 1.1 * *free_run.metrics.run.joint_error.mean)
      << "without the ball: " << *free_run.metrics.run.joint_error.mean;
  ts::writeSimOutputs(r, dir / "out");
  std::ifstream csv(dir / "out" / "cycles.csv");
  std::string comment, header;
  std::getline(csv, comment);
  std::getline(csv, header);
  EXPECT_NE(header.find(",mapped_base_yaw,"), std::string::npos) << header;
  const auto metrics = nlohmann::json::parse(std::ifstream(dir / "out" / "metrics.json"));
  EXPECT_NEAR(metrics["joint_error_rad"]["mean"].get<double>(), *r.metrics.run.joint_error.mean, 1e-12);
  fs::remove_all(dir);
}

TEST(Scenarios, AnInitialSlavePoseIsOnlyForARampAndWithinTheLimits) {
  EXPECT_NE(errorOf("motion: still\ninitial_slave: [0.1, 0, 0, 0, 0]\n").find("start: ramp"), std::string::npos);
  const ts::Scenario s = ts::loadScenarioFromString("motion: still\nstart: ramp\n\ninitial_slave: [100, 0, 0, 0, 0]\n",
                                                    "far.yaml", fs::temp_directory_path());
  try {
    ts::runScenario(s);
    FAIL() << "a start pose 100 rad beyond base_yaw's limit was taken";
  } catch (const teleomap::InputError& e) {
    const std::string m = e.what();
    for (const char* part : {"far.yaml:4", "initial_slave[0]", "base_yaw", "-2.967", "2.967"}) {
      EXPECT_NE(m.find(part), std::string::npos) << part << " not in: " << m;
    }
  }
  // Within the limits: the ramp starts exactly there (no clamping anywhere).
  const ts::SimResult r = ts::runScenario(ts::loadScenarioFromString(
      "motion: still\nstart: ramp\nduration: 0.05\ninitial_slave: [2.9, 0, 0, 0, 0]\n", "near.yaml", fs::temp_directory_path()));
  EXPECT_TRUE(r.status.front().engaging);
  EXPECT_NEAR(r.command.front()[0], 2.9, 0.02);  // one cycle of the engage ramp from 2.9
}

}  // namespace
