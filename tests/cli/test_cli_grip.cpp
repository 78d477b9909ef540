// The grasp aperture and the gripper as a user of the command line meets them: `map` carries the
// aperture of a recording or a CSV grip column to the gripper columns, warns when there is none,
// and refuses a bad --grip-range with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  auto p = fs::temp_directory_path() / ("teleomap_test_grip_cli_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(GripCli, MapCarriesACsvGripColumnToTheGripperWithinItsLimitsAndSpeed) {
  const fs::path dir = tempDir("csv");
  {
    // 2 s at 100 Hz: closed for 1 s, then open.
    std::ofstream csv(dir / "pinch.csv");
    csv << "time_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad,grip\n";
    for (int i = 0; i < 200; ++i) csv << i * 0.01 << ",0,0,0,1.2,0,0,0," << (i < 100 ? 0 : 1) << "\n";
  }
  const auto r = teleomap::test::runCli("map " + (dir / "pinch.csv").string() + " --repeat 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = readCsv(dir / "out" / "slave.csv");
  ASSERT_EQ(rows.size(), 201u);
  const auto& h = rows[0];
  ASSERT_GE(h.size(), 3u);
  EXPECT_EQ(h[h.size() - 3], "aperture");
  EXPECT_EQ(h[h.size() - 2], "grip_gripper_finger");
  EXPECT_EQ(h[h.size() - 1], "grip_mode");
  double prev = std::stod(rows[1][h.size() - 2]);
  for (size_t i = 1; i < rows.size(); ++i) {
    const double g = std::stod(rows[i][h.size() - 2]);
    ASSERT_GE(g, 0.0);
    ASSERT_LE(g, 0.04);
    ASSERT_LE(std::abs(g - prev), 0.08 * 0.01 + 1e-9) << "row " << i;  // lingxi5: 0.08 m/s
    prev = g;
  }
  EXPECT_NEAR(std::stod(rows[100][h.size() - 2]), 0.0, 1e-9);   // closed after the first second
  EXPECT_NEAR(std::stod(rows[200][h.size() - 2]), 0.04, 1e-9);  // open at the end
  std::ifstream js(dir / "out" / "metrics.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["gripper"]["joint"], "gripper_finger");
  EXPECT_EQ(j["gripper"]["frames_held_without_aperture"].get<int>(), 0);
  EXPECT_GT(j["gripper"]["frames_speed_limited"].get<int>(), 0);
}

TEST(GripCli, WithoutAnApertureTheGripperHoldsAndMapSaysSo) {
  const fs::path dir = tempDir("none");
  const std::string clip = teleomap::test::testDataDir() + "/mocap/cmu_141_16_wave_hello.bvh";
  const auto r = teleomap::test::runCli("map " + clip + " --robot ur5 --repeat 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("no grasp aperture"), std::string::npos) << r.output;
  const auto rows = readCsv(dir / "out" / "slave.csv");
  const auto& h = rows[0];
  EXPECT_EQ(h[h.size() - 2], "grip_gripper_finger");
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i][h.size() - 1], "hold_no_source") << "row " << i;
    ASSERT_EQ(std::stod(rows[i][h.size() - 2]), 0.0425) << "row " << i;  // ur5 starts open and stays
  }
}

TEST(GripCli, BadGripRangeExitsTwoNamingIt) {
  const std::string clip = teleomap::test::testDataDir() + "/mocap/cmu_13_26_direct_traffic_wave.bvh";
  const fs::path dir = tempDir("bad");
  for (const char* range : {"60,10", "-5,40", "10,nan", "10,200"}) {
    const auto r = teleomap::test::runCli("map " + clip + " --grip-range " + range + " --repeat 1 --out " + dir.string());
    EXPECT_EQ(r.code, 2) << range << ": " << r.output;
    EXPECT_NE(r.output.find("grip"), std::string::npos) << r.output;
  }
  // A narrower range opens the same clip wider: 27.6 deg is 0.35 of 10..60 and 0.76 of 20..30.
  for (const auto& [range, want] : {std::pair<const char*, double>{"10,60", 0.351}, {"20,30", 0.756}}) {
    const auto r = teleomap::test::runCli("map " + clip + " --grip-range " + range + " --repeat 1 --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto rows = readCsv(dir / "slave.csv");
    const auto& h = rows[0];
    ASSERT_EQ(h[h.size() - 3], "aperture");
    EXPECT_NEAR(std::stod(rows[100][h.size() - 3]), want, 2e-3) << range;
  }
}
