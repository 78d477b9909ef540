// Scenario files: every shipped one loads; bad ones fail before running, naming file and key;
// a sim run writes a complete report or nothing that looks complete.
#include <gtest/gtest.h>
#include "support/paths.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/kdl_oracle.hpp"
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
