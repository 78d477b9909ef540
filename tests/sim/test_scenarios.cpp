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
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/runtime/safety_settings.hpp"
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
  EXPECT_NE(errorOf("motion: kite\nspeed: 3\n").find("bad.yaml: speed: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("motion: no_such_clip.bvh\n").find("bad.yaml: motion:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrate: 5000\n").find("bad.yaml: rate:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrate: fast\n").find("bad.yaml: rate: has the wrong type"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nmapping: magic\n").find("bad.yaml: mapping:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nrobot: nope\n").find("bad.yaml: robot:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nscene: missing_scene\n").find("bad.yaml: scene:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\ntable: missing.yaml\n").find("bad.yaml: table:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kappa: 0.5}\n").find("bad.yaml: safety.kappa:"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {kapa: 4}\n").find("bad.yaml: safety.kapa: unknown parameter"), std::string::npos);
  EXPECT_NE(errorOf("motion: kite\nsafety: {caution_distance: 0.05, stop_distance: 0.1}\n").find("bad.yaml: safety"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("motion: [unclosed\n").find("bad.yaml: line"), std::string::npos);
  EXPECT_NE(errorOf("rate: 100\n").find("motion: missing"), std::string::npos);
}

TEST(Scenarios, SafetyFlagsAreReadAndValidated) {
  const auto s = teleomap::runtime::parseSafetySettings("cover_end: false\nenabled: true\n", "s.yaml");
  EXPECT_FALSE(s.filter.cover_end);
  EXPECT_TRUE(s.enabled);
  EXPECT_TRUE(teleomap::runtime::parseSafetySettings("kappa: 4\n", "s.yaml").filter.cover_end);
  EXPECT_NE(errorOf("motion: kite\nsafety: {cover_end: maybe}\n").find("bad.yaml: safety.cover_end: expected true or false"),
            std::string::npos);
}

TEST(Scenarios, DocsListEverySafetyParameter) {
  const std::string doc = teleomap::test::readFile(teleomap::test::testDataDir() + "/../docs/scenarios.md");
  for (const auto& p : teleomap::runtime::safetyParameters()) {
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
