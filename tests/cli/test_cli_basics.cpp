// The command line as a user meets it: exit codes, help, errors naming the file.
#include <gtest/gtest.h>

#include "support/cli_runner.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using Result = teleomap::test::CliResult;
Result run(const std::string& args) { return teleomap::test::runCli(args); }

TEST(Cli, HelpExitsZeroAndListsVerbs) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("fk"), std::string::npos);
  EXPECT_NE(r.output.find("demo"), std::string::npos);
}

TEST(Cli, NoVerbOrUnknownVerbIsAUsageError) {
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("fk --no-such-option").code, 2);
}

TEST(Cli, FkOfBuiltinRobotPrintsEveryLink) {
  const Result r = run("fk lingxi5 --q 0,0.5,0.5,0,0");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* link : {"base_link", "turret_link", "upper_arm_link", "forearm_link",
                           "wrist_link", "gripper_link", "tool_link"}) {
    EXPECT_NE(r.output.find(link), std::string::npos) << link;
  }
  EXPECT_EQ(run("fk --robot ur5 --q 0,-90,0,0,0,0 --deg --json").code, 0);
}

TEST(Cli, FkBadInputExitsTwoAndNamesTheProblem) {
  Result r = run("fk /nonexistent/robot.urdf");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/robot.urdf"), std::string::npos) << r.output;
  r = run("fk lingxi5 --q 1,2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("5 moving joints"), std::string::npos) << r.output;
  r = run("fk lingxi5 --q 1,x,0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("item 2"), std::string::npos) << r.output;
  r = run("fk lingxi5 --q nan,0,0,0,0");
  EXPECT_EQ(r.code, 2);
  r = run("fk lingxi5 --tip no_such_link");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no_such_link"), std::string::npos) << r.output;
  const auto bad = std::filesystem::temp_directory_path() / "teleomap_cli_bad.urdf";
  std::ofstream(bad) << "<robot><link";
  r = run("fk " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(bad.string()), std::string::npos) << r.output;
}

TEST(Cli, DemoRunsOnBuiltinDefaults) {
  // Into a temporary folder: the test must not leave a report wherever it is run from.
  const auto out = std::filesystem::temp_directory_path() / "teleomap_cli_demo";
  std::filesystem::remove_all(out);
  const Result r = run("demo --out " + out.string());
  EXPECT_TRUE(std::filesystem::exists(out / "index.html")) << r.output;
  EXPECT_EQ(r.code, 0) << r.output;
}

}  // namespace
