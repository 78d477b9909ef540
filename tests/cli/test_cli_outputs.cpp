// Outputs, contacts, non-UTF-8 text, write errors, unknown verbs, messages and help (issue 22,
// items 1-3, 9, 9b, 12, 13, 17-19): nothing the user had is lost, a contact shows as a contact,
// every failure is exit 2 naming the place, and the help says what the program does.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "support/cli_runner.hpp"
#include "support/scratch.hpp"
#include "support/paths.hpp"
#include "support/processes.hpp"

namespace fs = std::filesystem;

namespace {

using teleomap::test::CliResult;

struct Scratch : teleomap::test::Scratch {
  Scratch() : teleomap::test::Scratch("outputs") {}
};

std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The CLI run from `cwd` (shell-quoted arguments are the caller's).
CliResult runIn(const fs::path& cwd, const std::string& args) { return teleomap::test::runCli(args, cwd.string()); }

CliResult run(const std::string& args) { return teleomap::test::runCli(args); }

bool has(const CliResult& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every entry under `dir`, with sizes: a snapshot to compare before and after.
std::string snapshot(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.push_back(e.path().lexically_relative(dir).string() +
                  (e.is_regular_file() ? " " + std::to_string(e.file_size()) : std::string(" /")));
  }
  std::sort(out.begin(), out.end());
  std::string s;
  for (const auto& l : out) s += l + "\n";
  return s;
}

const std::string kShort = "motion: still\nduration: 0.3\n";

// ------------------------------------------------------------------- item 1: --out deletes

TEST(Outputs, SimOntoAFolderItDidNotWriteKeepsTheFolder) {
  Scratch s;
  const std::string scen = s.write("short.yaml", kShort);
  fs::create_directories(s.dir / "d");
  s.write("d/thesis.txt", "years of work\n");
  CliResult r = run("sim " + scen + " --out " + s.path("d"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "thesis.txt") && has(r, "--force")) << r.output;
  EXPECT_EQ(readFile(s.dir / "d/thesis.txt"), "years of work\n");
  EXPECT_EQ(snapshot(s.dir), "d /\nd/thesis.txt 14\nshort.yaml " + std::to_string(kShort.size()) + "\n");
  // --force writes into it and keeps the file.
  r = run("sim " + scen + " --out " + s.path("d") + " --force");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(readFile(s.dir / "d/thesis.txt"), "years of work\n");
  EXPECT_TRUE(fs::exists(s.dir / "d/index.html"));
  EXPECT_TRUE(fs::exists(s.dir / "d/runs/short/metrics.json"));
}

TEST(Outputs, SimDemoReportOntoAFileKeepTheFile) {
  Scratch s;
  const std::string scen = s.write("short.yaml", kShort);
  const std::string mine = s.write("myfile.txt", "mine\n");
  const std::string log = s.path("session.csv");
  ASSERT_EQ(run("serve still --no-send --rate 100 --duration 0.3 --log " + log).code, 0);
  for (const std::string& args : std::vector<std::string>{"sim " + scen, "report " + log, "demo", "map still --quiet"}) {
    for (const char* force : {"", " --force"}) {
      const CliResult r = run(args + " --out " + mine + force);
      EXPECT_EQ(r.code, 2) << args << force << "\n" << r.output;
      EXPECT_TRUE(has(r, "is a file, not a folder")) << args << "\n" << r.output;
      EXPECT_EQ(readFile(mine), "mine\n") << args;
    }
  }
}

TEST(Outputs, OutDotIsRefusedWhenForeignAndLeavesNoPartial) {
  Scratch s;
  fs::create_directories(s.dir / "work");
  const std::string scen = s.write("work/short.yaml", kShort);
  CliResult r = runIn(s.dir / "work", "sim short.yaml --out .");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "short.yaml")) << r.output;  // names the file it would keep
  EXPECT_EQ(snapshot(s.dir), "work /\nwork/short.yaml " + std::to_string(kShort.size()) + "\n");  // no ..partial
  r = runIn(s.dir / "work", "sim short.yaml --out . --force");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(readFile(scen), kShort);
  EXPECT_TRUE(fs::exists(s.dir / "work/index.html"));
  EXPECT_EQ(std::distance(fs::directory_iterator(s.dir), fs::directory_iterator()), 1);  // nothing beside
}

TEST(Outputs, APreviousOutputIsReplacedAndMarked) {
  Scratch s;
  const std::string scen = s.write("short.yaml", kShort);
  ASSERT_EQ(run("sim " + scen + " --out " + s.path("o")).code, 0);
  const std::string marker = readFile(s.dir / "o/.teleomap-output");
  EXPECT_EQ(marker.rfind("teleomap output folder: written by teleomap sim", 0), 0u) << marker;
  EXPECT_NE(marker.find("\nruns/short/metrics.json\n"), std::string::npos) << marker;
  const CliResult r = run("sim " + scen + " --out " + s.path("o"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(s.dir / "o/runs/short/cycles.csv"));
  // Only the target and the input: no staging or .old folder beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(s.dir), fs::directory_iterator()), 2);
  // A report written before outputs were marked (no marker) is still teleomap's to replace...
  fs::remove(s.dir / "o/.teleomap-output");
  EXPECT_EQ(run("sim " + scen + " --out " + s.path("o")).code, 0);
  EXPECT_TRUE(fs::exists(s.dir / "o/.teleomap-output"));
  // ... but not with a file of the user's in it.
  fs::remove(s.dir / "o/.teleomap-output");
  s.write("o/runs/short/notes.txt", "mine\n");
  const CliResult refused = run("sim " + scen + " --out " + s.path("o"));
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_TRUE(has(refused, "runs/short/notes.txt")) << refused.output;
  EXPECT_EQ(readFile(s.dir / "o/runs/short/notes.txt"), "mine\n");
  // The same for a map folder.
  ASSERT_EQ(run("map still --quiet --out " + s.path("m")).code, 0);
  fs::remove(s.dir / "m/.teleomap-output");
  EXPECT_EQ(run("map still --quiet --out " + s.path("m")).code, 0);
}

// ------------------------------------------------------- item 3: names that leave the output

TEST(Outputs, AScenarioNameThatLeavesTheOutputIsRefusedBeforeTheRun) {
  Scratch s;
  fs::create_directories(s.dir / "a/b");
  const std::string before = snapshot(s.dir);
  for (const char* name : {"../../x", "..", "sub/dir", "/abs"}) {
    const std::string scen = s.write("a/b/n.yaml", std::string("name: '") + name + "'\n" + kShort);
    const CliResult r = runIn(s.dir / "a/b", "sim n.yaml --out out");
    EXPECT_EQ(r.code, 2) << name << "\n" << r.output;
    EXPECT_TRUE(has(r, "n.yaml") && has(r, "name")) << r.output;
    EXPECT_FALSE(fs::exists(s.dir / "x")) << name;
    EXPECT_FALSE(fs::exists(s.dir / "a/b/out")) << name;
    fs::remove(scen);
  }
  EXPECT_EQ(snapshot(s.dir), before);
}

// ---------------------------------------------------------- item 2: a contact is a contact

TEST(Outputs, AContactShowsAsAContactWithItsDepth) {
  Scratch s;
  const std::string scen =
      s.write("contact.yaml", "name: contact\nmotion: kite\nscene: fig8b_wall_left\nsafety: {enabled: false}\n");
  const CliResult r = run("sim " + scen + " --out " + s.path("o"));
  ASSERT_EQ(r.code, 0) << r.output;
  // The truth: the clearance column of cycles.csv.
  const auto cells = teleomap::test::readCsvCells(s.dir / "o/runs/contact/cycles.csv");
  ASSERT_GT(cells.size(), 2u);
  const auto col = std::find(cells[0].begin(), cells[0].end(), "clearance") - cells[0].begin();
  ASSERT_LT(static_cast<std::size_t>(col), cells[0].size());
  double min_clearance = 1e9;
  int negative = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const double c = std::stod(cells[i][static_cast<std::size_t>(col)]);
    min_clearance = std::min(min_clearance, c);
    negative += c < 0;
  }
  ASSERT_LT(min_clearance, 0.0) << "the example must touch the wall";
  const auto m = nlohmann::json::parse(readFile(s.dir / "o/runs/contact/metrics.json"));
  ASSERT_TRUE(m["min_obstacle_distance_m"].is_number()) << m.dump(2);
  EXPECT_NEAR(m["min_obstacle_distance_m"].get<double>(), min_clearance, 1e-9);
  EXPECT_EQ(m["obstacle_contact"]["frames"].get<int>(), negative);
  EXPECT_NEAR(m["obstacle_contact"]["max_depth_m"].get<double>(), -min_clearance, 1e-9);
  EXPECT_TRUE(m["obstacle_contact"]["first_t_s"].is_number());
  // The summary: the signed value marked, and a line saying it.
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.3f!", min_clearance);
  EXPECT_TRUE(has(r, shown)) << shown << "\n" << r.output;
  EXPECT_TRUE(has(r, "CONTACT in contact")) << r.output;
  EXPECT_TRUE(has(r, std::to_string(negative) + " of ")) << r.output;
  // The report's data: the summary row and the scenario's metrics.
  std::string js = readFile(s.dir / "o/data.js");
  js = js.substr(js.find('{'), js.rfind('}') - js.find('{') + 1);
  const auto doc = nlohmann::json::parse(js);
  const auto& columns = doc["summary"]["columns"];
  const auto& row = doc["summary"]["rows"][0];
  const auto at = [&](const std::string& c) {
    return row[static_cast<std::size_t>(std::find(columns.begin(), columns.end(), c) - columns.begin())];
  };
  EXPECT_NEAR(at("min obstacle distance [m]").get<double>(), min_clearance, 1e-4);
  EXPECT_NEAR(at("contact depth [m]").get<double>(), -min_clearance, 1e-4);
  EXPECT_NEAR(doc["scenarios"][0]["metrics"]["min_obstacle_distance"].get<double>(), min_clearance, 1e-4);
  EXPECT_EQ(doc["scenarios"][0]["metrics"]["contact_frames"].get<int>(), negative);
}

TEST(Outputs, NoSceneIsNullAndFreeClearanceIsPositive) {
  Scratch s;
  const std::string free = s.write("free.yaml", kShort);
  ASSERT_EQ(run("sim " + free + " --out " + s.path("a")).code, 0);
  auto m = nlohmann::json::parse(readFile(s.dir / "a/runs/free/metrics.json"));
  EXPECT_TRUE(m["min_obstacle_distance_m"].is_null());
  EXPECT_TRUE(m["obstacle_contact"].is_null());
  const std::string wall = s.write("wall.yaml", "motion: still\nduration: 0.3\nscene: fig8b_wall\n");
  const CliResult r = run("sim " + wall + " --out " + s.path("b"));
  ASSERT_EQ(r.code, 0) << r.output;
  m = nlohmann::json::parse(readFile(s.dir / "b/runs/wall/metrics.json"));
  EXPECT_GT(m["min_obstacle_distance_m"].get<double>(), 0.0);
  EXPECT_EQ(m["obstacle_contact"]["frames"].get<int>(), 0);
  EXPECT_FALSE(has(r, "CONTACT")) << r.output;
}

// --------------------------------------------------------------- item 9: non-UTF-8 text

TEST(Outputs, NonUtf8NamesAndTextNeverCrashAJsonWriter) {
  Scratch s;
  ASSERT_EQ(run("convert still --out " + s.path("still.csv")).code, 0);
  fs::copy_file(s.dir / "still.csv", s.dir / "caf\xe9.csv");
  CliResult r = runIn(s.dir, "map " + q("caf\xe9.csv") + " --quiet --out m");
  EXPECT_EQ(r.code, 0) << r.output;
  const auto metrics = nlohmann::json::parse(readFile(s.dir / "m/metrics.json"));  // valid UTF-8 JSON
  EXPECT_NE(metrics["motion"]["source"].get<std::string>().find("caf\xef\xbf\xbd"), std::string::npos);
  // A latin-1 description and name in a scenario, a latin-1 obstacle name in its scene: a loader
  // may refuse text that is not UTF-8 (exit 2 naming the file), but nothing may crash a writer.
  s.write("scene.yaml", "obstacles:\n  - {name: \"caf\xe9\", type: sphere, center: [0.5, 0, 0.3], radius: 0.05}\n");
  s.write("l1.yaml", "name: \"caf\xe9\"\ndescription: \"caf\xe9 au lait\"\nscene: scene.yaml\n" + kShort);
  r = runIn(s.dir, "sim l1.yaml --out o");
  EXPECT_TRUE(r.code == 0 || (r.code == 2 && has(r, ".yaml"))) << r.output;
  EXPECT_FALSE(has(r, "internal error")) << r.output;
  for (const auto& e : fs::directory_iterator(s.dir)) {
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  }
  if (r.code == 0) {
    std::string js = readFile(s.dir / "o/data.js");
    js = js.substr(js.find('{'), js.rfind('}') - js.find('{') + 1);
    EXPECT_TRUE(nlohmann::json::accept(js));
    EXPECT_TRUE(fs::exists(s.dir / "o/runs/caf\xe9/metrics.json"));
  }
  // A path argument that is not UTF-8 where a file is written.
  r = runIn(s.dir, "rig lingxi5 --rings 3 --per-ring 8 --static-only --out " + q("r\xe9.yaml"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(s.dir / "r\xe9.yaml"));
}

// ------------------------------------------------------------ item 9b: rig without a result

TEST(Outputs, RigWithoutAResultIsExitTwoNamingTheSmallestSizeAndWritesNothing) {
  Scratch s;
  // A small fast 4-joint arm (OpenManipulator-X-like): at 1 cm and 100 Hz no candidate rig sees
  // every probe in time (at 2 cm one does; the issue's 5 cm is covered since the candidate space
  // grew end rings and wider cones). --static-only: the probes decide, in seconds.
  const std::string urdf = s.write("omx4.urdf", R"(<?xml version="1.0"?>
<robot name="omx4">
  <link name="base_link"><collision><origin xyz="0 0 0.035"/><geometry><cylinder radius="0.03" length="0.07"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0 0 0.077"/><axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" velocity="4.8" effort="1"/></joint>
  <link name="l1"><collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.02" length="0.06"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.06"/><axis xyz="0 1 0"/><limit lower="-2" upper="1.6" velocity="4.8" effort="1"/></joint>
  <link name="l2"><collision><origin xyz="0.065 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.02" length="0.13"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.13 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" velocity="4.8" effort="1"/></joint>
  <link name="l3"><collision><origin xyz="0.062 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.02" length="0.124"/></geometry></collision></link>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.124 0 0"/><axis xyz="0 1 0"/><limit lower="-1.7" upper="2" velocity="4.8" effort="1"/></joint>
  <link name="l4"><collision><origin xyz="0.063 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.02" length="0.126"/></geometry></collision></link>
  <joint name="tool" type="fixed"><parent link="l4"/><child link="tool_link"/><origin xyz="0.126 0 0"/></joint>
  <link name="tool_link"/>
</robot>
)");
  CliResult r = run("rig " + urdf + " --obstacle-size 0.01 --static-only --out " + s.path("rig.yaml"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(s.dir / "rig.yaml"));
  EXPECT_FALSE(has(r, "wrote")) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(--obstacle-size (\d+\.\d+))"))) << r.output;
  const double smallest = std::stod(m[1]);
  EXPECT_GT(smallest, 0.01);
  // The size it names is one a rig is found for.
  r = run("rig " + urdf + " --obstacle-size " + m[1].str() + " --static-only --out " + s.path("rig.yaml"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(s.dir / "rig.yaml"));
}

// ------------------------------------------------------------------ item 12: write errors

TEST(Outputs, WriteErrorsAreExitTwoNamingThePath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  CliResult r = run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out /dev/full");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "/dev/full") && has(r, "No space left")) << r.output;
  EXPECT_FALSE(has(r, "wrote /dev/full")) << r.output;
  const std::string bvh = teleomap::test::testDataDir() + "/mocap/cmu_141_16_wave_hello.bvh";
  r = run("motion " + bvh + " --save-calibration /dev/full");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--save-calibration /dev/full")) << r.output;
  r = run("serve still --no-send --rate 100 --duration 0.2 --log /dev/full");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--log /dev/full")) << r.output;
  // A device that takes the bytes is written in place, and stays a device.
  r = run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out /dev/null");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// ---------------------------------------------------- item 13: places checked before work

TEST(Outputs, OutputPlacesAreCheckedBeforeTheWork) {
  Scratch s;
  s.write("afile", "x\n");
  const auto seconds = [](const std::function<CliResult()>& f, CliResult& r) {
    const auto t0 = std::chrono::steady_clock::now();
    r = f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  CliResult r;
  // Each would take seconds (the fit a minute, robot-sim 10 s waiting for serve) if the place
  // were checked at the end.
  EXPECT_LT(seconds([&] { return run("synthesize lingxi5 --out " + s.path("afile/sub.yaml")); }, r), 3.0);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "afile")) << r.output;
  EXPECT_LT(seconds([&] { return run("robot-sim --summary " + s.path("afile/sub")); }, r), 3.0);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--summary")) << r.output;
  EXPECT_LT(seconds([&] { return run("demo --out ''"); }, r), 2.0);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--out") && has(r, "empty")) << r.output;
  EXPECT_LT(seconds([&] { return run("serve still --no-send --duration 5 --log " + s.path("afile/log.csv")); }, r), 2.0);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_LT(seconds([&] { return run("sim kite_table --out " + s.path("no/such/dir")); }, r), 2.0);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "does not exist")) << r.output;
  EXPECT_EQ(snapshot(s.dir), "afile 2\n");
}

TEST(Outputs, FileOutputsReplaceOnlyTheirOwn) {
  Scratch s;
  const std::string notes = s.write("notes.yaml", "my notes\n");
  CliResult r = run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out " + notes);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--force")) << r.output;
  EXPECT_EQ(readFile(notes), "my notes\n");
  // Its own earlier output is replaced; so is anything with --force.
  ASSERT_EQ(run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out " + s.path("rig.yaml")).code, 0);
  EXPECT_EQ(run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out " + s.path("rig.yaml")).code, 0);
  EXPECT_EQ(run("rig lingxi5 --rings 3 --per-ring 8 --static-only --out " + notes + " --force").code, 0);
  EXPECT_NE(readFile(notes).find("teleomap sensor rig"), std::string::npos);
  // A BVH carries no comment: teleomap's is recognised by its skeleton, at any stature.
  ASSERT_EQ(run("convert kite --out " + s.path("k.bvh")).code, 0);
  EXPECT_EQ(run("convert kite --stature 1.9 --out " + s.path("k.bvh")).code, 0);
  const std::string other = s.write("other.bvh", "HIERARCHY\nROOT Pelvis\n{\n}\nMOTION\n");
  r = run("convert kite --out " + other);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(readFile(other), "HIERARCHY\nROOT Pelvis\n{\n}\nMOTION\n");
  // No staging file is left beside them.
  for (const auto& e : fs::directory_iterator(s.dir)) {
    EXPECT_EQ(e.path().filename().string().find("teleomap-partial"), std::string::npos) << e.path();
  }
}

// --------------------------------------------------------------- item 17: unknown verbs

TEST(Outputs, AnUnknownVerbIsNamedWithTheNearest) {
  CliResult r = run("sime kite_table");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "unknown verb 'sime'") && has(r, "did you mean 'sim'")) << r.output;
  r = run("bogus --help");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "unknown verb 'bogus'")) << r.output;
  EXPECT_FALSE(has(r, "Usage:")) << r.output;  // not the main help
  r = run("synthesise lingxi5");
  EXPECT_TRUE(has(r, "did you mean 'synthesize'")) << r.output;
  EXPECT_EQ(run("sim --help").code, 0);
}

// ------------------------------------------------------------------ item 18: messages

TEST(Outputs, MessagesSayWhatIsWrong) {
  Scratch s;
  // 1e300 as a number, not 301 digits.
  const std::string scen = s.write("k.yaml", kShort + "safety: {kappa: 1e300}\n");
  CliResult r = run("sim " + scen + " --out " + s.path("o"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "1e+300")) << r.output;
  EXPECT_FALSE(std::regex_search(r.output, std::regex("[0-9]{30}"))) << r.output;
  // Two options on one port: the option is named.
  const std::uint16_t port = teleomap::test::freeUdpPort();
  const std::string ep = "127.0.0.1:" + std::to_string(port);
  r = run("serve udp --no-send --duration 0.2 --listen " + ep + " --robot-listen " + ep);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--robot-listen " + ep)) << r.output;
  // A table that does not exist: the tables are listed, not the habitual workspaces.
  r = run("map still --quiet --mapping bogus --out " + s.path("m"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "lingxi5_table1")) << r.output;
  EXPECT_FALSE(has(r, "_habitual")) << r.output;
  r = run("map still --quiet --habitual bogus --out " + s.path("m"));
  EXPECT_TRUE(has(r, "lingxi5_habitual") && !has(r, "lingxi5_table1")) << r.output;
  // A folder or a device as the key file.
  r = run("serve still --no-send --duration 0.1 --key " + s.dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "is a folder")) << r.output;
  r = run("serve still --no-send --duration 0.1 --key /dev/null");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "not a regular file")) << r.output;
  EXPECT_FALSE(has(r, "no such file")) << r.output;
}

// --------------------------------------------------------------- item 19: help and docs

TEST(Outputs, HelpTellsTheTruth) {
  CliResult r = run("serve --help");
  EXPECT_FALSE(has(r, "<robot>_table1")) << r.output;
  r = run("sim --help");
  EXPECT_TRUE(std::regex_search(r.output, std::regex("Usage: teleomap sim "))) << r.output;
  r = run("--help");
  EXPECT_TRUE(has(r, "Usage: teleomap ")) << r.output;
  r = run("synthesize --help");
  EXPECT_FALSE(has(r, "{false}")) << r.output;
  EXPECT_TRUE(has(r, "--no-evaluate")) << r.output;
  r = run("fk --help");
  for (const auto& e : fs::directory_iterator(teleomap::test::testDataDir() + "/robots")) {
    if (e.path().extension() == ".urdf") {
      EXPECT_TRUE(has(r, e.path().stem().string())) << e.path() << r.output;
    }
  }
  for (const char* verb : {"sim", "demo", "report", "map", "rig", "synthesize", "convert", "evaluate", "serve",
                           "robot-sim", "motion"}) {
    EXPECT_TRUE(has(run(std::string(verb) + " --help"), "--force")) << verb;
  }
}

TEST(Outputs, SynthesisProgressEndsDone) {
  Scratch s;
  const CliResult r = run("synthesize lingxi5 --samples 100 --no-evaluate --out " + s.path("t.yaml"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch m;
  std::string last;
  const std::regex fit(R"(fit (\d+)/(\d+))");
  for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), fit);
       it != std::sregex_iterator(); ++it) {
    last = (*it)[0];
    m = *it;
  }
  ASSERT_FALSE(last.empty()) << r.output;
  EXPECT_EQ(m[1].str(), m[2].str()) << "the last progress line: " << last;
}

TEST(Outputs, DocsSayWhatTheCodeDoes) {
  const fs::path root = fs::path(teleomap::test::testDataDir()).parent_path();
  const std::string scenarios = readFile(root / "docs/scenarios.md");
  EXPECT_EQ(scenarios.find("none = free space"), std::string::npos);  // `scene: none` is refused
  EXPECT_EQ(scenarios.find("default <robot>_table1"), std::string::npos);
  EXPECT_NE(scenarios.find("min_obstacle_distance_m"), std::string::npos);
  EXPECT_EQ(readFile(root / "docs/install.md").find("`--seed` is not passed on"), std::string::npos);
  EXPECT_NE(readFile(root / "docs/conventions.md").find(".teleomap-output"), std::string::npos);
  const CliResult r = run("sim " + (root / "data/scenarios/kite_table.yaml").string() + " --out /nonexistent/x");
  EXPECT_EQ(r.code, 2);
}

// The class fixes stay in force: every JSON text goes through jsonText (no json::dump, which throws
// on a latin-1 byte), and every file is written through the output writer (no std::ofstream that
// nobody checks; the serve log's stream is checked at its close).
TEST(Outputs, SourcesWriteOnlyThroughTheWriters) {
  const fs::path root = fs::path(teleomap::test::testDataDir()).parent_path();
  for (const char* sub : {"src", "apps"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / sub)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string text = readFile(e.path());
      const std::string name = e.path().filename().string();
      if (name != "json_text.hpp") {
        EXPECT_EQ(text.find(".dump("), std::string::npos) << e.path();
      }
      // The serve log (control_loop_io.cpp) and its start-up probe (control_loop.cpp).
      if (name != "control_loop.cpp" && name != "control_loop_io.cpp") {
        EXPECT_EQ(text.find("std::ofstream"), std::string::npos) << e.path();
      }
    }
  }
}

}  // namespace
