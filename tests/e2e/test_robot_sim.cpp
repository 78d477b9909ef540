// Issue 13 item 2: three processes on loopback (the operator's client, `teleomap serve` with the
// robot stream, `teleomap robot-sim` playing the slave against the Fig. 8(b) wall), all sessioned
// with one key: no penetration of the wall the sensors see, alarms raised, the commands within a
// stated tolerance of the in-process `sim` on the same clip; and the robot stream's faults (lost,
// delayed, duplicated, garbage) handled fail-safe and counted.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/paths.hpp"
#include "support/processes.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/udp.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/sim_runner.hpp"


namespace {

namespace fs = std::filesystem;




std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


struct ThreeRun {
  fs::path dir;
  nlohmann::json robot;    // robot-sim's summary
  std::string serve_out;   // serve's printed summary
  std::vector<std::vector<std::string>> log;
  int serve_rc = -1, robot_rc = -1, client_rc = -1;
};

// The Fig. 8(b) scenario as sim runs it with serve's defaults (safety settings, rig).
const teleomap::sim::SimResult& fig8b() {
  static const teleomap::sim::SimResult r = [] {
    teleomap::sim::Scenario sc = teleomap::sim::loadScenarioFromString(
        "name: fig8b_robot_sim\nmotion: kite\nrobot: lingxi5\nmapping: table\ntable: lingxi5_table1\n"
        "scene: fig8b_wall\nrate: 200\nsettle: 0.2\n",
        "fig8b_robot_sim", fs::temp_directory_path());
    return teleomap::sim::runScenario(sc);
  }();
  return r;
}

std::string initialPose() {
  std::string s;
  for (Eigen::Index k = 0; k < fig8b().command.front().size(); ++k) {
    if (k > 0) s.push_back(',');
    s += std::to_string(fig8b().command.front()[k]);
  }
  return s;
}

ThreeRun runThree(const std::string& name, const std::vector<std::string>& robot_faults, const std::vector<std::string>& serve_extra = {}) {
  ThreeRun run;
  run.dir = fs::temp_directory_path() / ("teleomap_robot_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(run.dir);
  fs::create_directories(run.dir);
  const fs::path key = run.dir / "key";
  std::ofstream(key) << "a0a1a2a3a4a5a6a7a8a9aaabacadaeafb0b1b2b3b4b5b6b7b8b9babbbcbdbebf\n";
  const std::string cli = teleomap::test::cliPath();
  const std::string client = (fs::path(cli).parent_path().parent_path() / "examples" / "01_stream_recording").string();
  const std::string in = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()), rp = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()),
                    cmd = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort());
  const std::string initial = initialPose();
  std::vector<std::string> serve = {cli, "serve", "udp", "--listen", in, "--send", cmd, "--robot-listen", rp,
                                    "--table", "lingxi5_table1", "--rate", "200", "--key", key.string(),
                                    "--initial-slave", initial, "--log", (run.dir / "serve.csv").string()};
  serve.insert(serve.end(), serve_extra.begin(), serve_extra.end());
  const pid_t server = teleomap::test::spawnProcess(serve, run.dir / "serve.out");
  std::vector<std::string> robot = {cli, "robot-sim", "--server", rp, "--listen", cmd, "--scene", "fig8b_wall",
                                    "--rate", "500", "--time-constant", "0.01", "--key", key.string(), "--initial", initial,
                                    "--summary", (run.dir / "robot.json").string()};
  robot.insert(robot.end(), robot_faults.begin(), robot_faults.end());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const pid_t sim = teleomap::test::spawnProcess(robot, run.dir / "robot.out");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const pid_t streamer = teleomap::test::spawnProcess({client, "kite", "--hold-first", "1", "--to", in, "--key", key.string()}, run.dir / "client.out");
  if (server <= 0 || sim <= 0 || streamer <= 0) return run;
  run.client_rc = teleomap::test::waitProcess(streamer);
  kill(server, SIGINT);
  run.serve_rc = teleomap::test::waitProcess(server);
  kill(sim, SIGINT);
  run.robot_rc = teleomap::test::waitProcess(sim);
  run.serve_out = slurp(run.dir / "serve.out");
  if (fs::exists(run.dir / "robot.json")) run.robot = nlohmann::json::parse(slurp(run.dir / "robot.json"));
  run.log = teleomap::test::readCsvCells(run.dir / "serve.csv");
  return run;
}

std::size_t rowsIn(const ThreeRun& r, const std::string& state) {
  return static_cast<std::size_t>(std::count_if(r.log.begin(), r.log.end(), [&](const auto& row) { return row.size() > 1 && row[1] == state; }));
}

TEST(RobotSim, ThreeProcessesKeepOffTheWallAndFollowSim) {
  const auto& sim = fig8b();
  ASSERT_GT(sim.metrics.alarms, 0);
  const ThreeRun run = runThree("nominal", {});
  ASSERT_EQ(run.client_rc, 0);
  ASSERT_EQ(run.serve_rc, 0) << run.serve_out;
  ASSERT_EQ(run.robot_rc, 0);
  ASSERT_TRUE(run.robot.is_object()) << slurp(run.dir / "robot.out");
  // No penetration of the wall the sensors see; alarms raised from the robot's readings.
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0) << run.robot.dump();
  EXPECT_GT(run.robot["alarms_raised"].get<int>(), 0) << run.robot.dump();
  EXPECT_GT(run.robot["commands"].get<int>(), 1000);
  EXPECT_EQ(run.robot["rejected_commands"].get<int>(), 0);  // every command in the robot's session
  EXPECT_NE(run.serve_out.find("limit violations 0"), std::string::npos) << run.serve_out;
  EXPECT_NE(run.serve_out.find("1 sessions, 0 losses"), std::string::npos) << run.serve_out;
  EXPECT_EQ(rowsIn(run, "robot_lost_holding"), 0u);

  // Commands against sim's on the same frames (the frame found by the logged master angles).
  const teleomap::human::MotionClip clip = teleomap::io::loadMotion("kite", {});
  std::map<std::size_t, std::size_t> sim_cycle_of_frame;
  for (std::size_t c = 0; c < sim.time.size(); ++c) {
    for (std::size_t f = 0; f < clip.size(); ++f) {
      if ((clip.q[f] - sim.human[c]).cwiseAbs().maxCoeff() < 1e-12) sim_cycle_of_frame[f] = c;
    }
  }
  const std::size_t nq = static_cast<std::size_t>(sim.command.front().size());
  std::vector<double> deviations;
  for (std::size_t r = 1; r < run.log.size(); ++r) {
    const auto& row = run.log[r];
    if (row[1] != "active" || row[9 + nq + 2] != "0") continue;
    double best = 1e9;
    std::size_t frame = 0;
    for (std::size_t f = 0; f < clip.size(); ++f) {
      double d = 0;
      for (int k = 0; k < 7; ++k) d = std::max(d, std::abs(clip.q[f][k] - std::stod(row[2 + static_cast<std::size_t>(k)])));
      if (d < best) {
        best = d;
        frame = f;
      }
    }
    if (best > 1e-6 || sim_cycle_of_frame.count(frame) == 0) continue;
    const auto& sc = sim.command[sim_cycle_of_frame[frame]];
    double dev = 0;
    for (std::size_t k = 0; k < nq; ++k) dev = std::max(dev, std::abs(std::stod(row[9 + k]) - sc[static_cast<Eigen::Index>(k)]));
    deviations.push_back(dev);
  }
  ASSERT_GT(deviations.size(), 300u);
  std::sort(deviations.begin(), deviations.end());
  const double median = deviations[deviations.size() / 2], p90 = deviations[deviations.size() * 9 / 10];
  std::printf("robot-sim in the loop vs sim: %zu cycles, deviation median %.4f rad, p90 %.4f rad, max %.4f rad\n",
              deviations.size(), median, p90, deviations.back());
  // The stated tolerance (docs/runtime.md): the safety layer senses at the robot's measured pose
  // (10 ms behind the command) with the robot's readings, sim at the command with its own.
  // Measured: median 0.0001 rad, p90 0.0024 rad, max 0.0096 rad (2026-12-17, 2 shared cores).
  EXPECT_LT(median, 0.005);
  EXPECT_LT(p90, 0.02);
  fs::remove_all(run.dir);
}

TEST(RobotSim, ARigFileGivenToServeAndRobotSimIsTheOneBothUse) {
  // The paper's layout on both sides (serve --rig, robot-sim --rig): robot-sim reads 125 sensors
  // (the designed default has 189), serve takes its readings, and alarms come from them.
  const ThreeRun run = runThree("paper_rig", {"--rig", "paper"}, {"--rig", "paper"});
  ASSERT_EQ(run.serve_rc, 0) << run.serve_out;
  ASSERT_EQ(run.robot_rc, 0);
  ASSERT_TRUE(run.robot.is_object()) << slurp(run.dir / "robot.out");
  EXPECT_EQ(run.robot["sensors"].get<int>(), 125) << run.robot.dump();
  EXPECT_GT(run.robot["alarms_raised"].get<int>(), 0) << run.robot.dump();
  EXPECT_EQ(run.robot["rejected_commands"].get<int>(), 0);
  EXPECT_NE(run.serve_out.find("limit violations 0"), std::string::npos) << run.serve_out;
}

TEST(RobotSim, LostRobotStreamHoldsTheSlave) {
  const ThreeRun run = runThree("lost", {"--lose-at", "3", "--lose-for", "0.6"});
  ASSERT_EQ(run.serve_rc, 0);
  EXPECT_GT(rowsIn(run, "robot_lost_holding"), 50u);  // 0.6 s at 200 Hz, less the 0.1 s timeout
  EXPECT_NE(run.serve_out.find("1 losses"), std::string::npos) << run.serve_out;
  EXPECT_NE(run.serve_out.find("limit violations 0"), std::string::npos);
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0);
  // The command does not move while lost.
  const std::size_t nq = 5;
  std::vector<std::string> held;
  bool moved = false;
  for (const auto& row : run.log) {
    if (row.size() < 9 + nq || row[1] != "robot_lost_holding") continue;
    std::vector<std::string> q(row.begin() + 9, row.begin() + 9 + static_cast<long>(nq));
    if (!held.empty() && q != held) moved = true;
    held = q;
  }
  EXPECT_FALSE(moved);
  EXPECT_GT(rowsIn(run, "active"), 200u);  // and tracking resumed
  fs::remove_all(run.dir);
}

TEST(RobotSim, DelayedRobotStreamIsStaleAndStops) {
  const ThreeRun run = runThree("delayed", {"--delay", "0.3", "--delay-at", "3"}, {"--on-robot-loss", "stop"});
  ASSERT_EQ(run.serve_rc, 0);
  EXPECT_NE(run.serve_out.find("stale"), std::string::npos) << run.serve_out;
  EXPECT_GT(rowsIn(run, "robot_lost_stopping") + rowsIn(run, "robot_lost_holding"), 20u) << run.serve_out;
  EXPECT_NE(run.serve_out.find("limit violations 0"), std::string::npos);
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0);
  fs::remove_all(run.dir);
}

TEST(RobotSim, DuplicatedAndGarbageRobotDatagramsAreCountedAndHarmless) {
  const ThreeRun run = runThree("dup_garbage", {"--duplicate", "--garbage", "3"});
  ASSERT_EQ(run.serve_rc, 0);
  EXPECT_NE(run.serve_out.find("duplicate"), std::string::npos) << run.serve_out;
  EXPECT_NE(run.serve_out.find("bad_auth"), std::string::npos) << run.serve_out;
  EXPECT_NE(run.serve_out.find("0 losses"), std::string::npos) << run.serve_out;
  EXPECT_NE(run.serve_out.find("limit violations 0"), std::string::npos);
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0);
  EXPECT_GT(run.robot["alarms_raised"].get<int>(), 0);
  fs::remove_all(run.dir);
}

// A restarted serve: robot-sim notices the commands of another session and opens a new one; the
// new serve takes its state again.
TEST(RobotSim, RobotReopensItsSessionWhenServeRestarts) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_robot_sim_restart_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path key = dir / "key";
  std::ofstream(key) << "0f0e0d0c0b0a09080706050403020100f0e0d0c0b0a090807060504030201000\n";
  const std::string cli = teleomap::test::cliPath();
  const std::string in = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()), rp = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()),
                    cmd = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort());
  auto serveFor = [&](const std::string& name, const std::string& seconds) {
    return teleomap::test::spawnProcess({cli, "serve", "udp", "--listen", in, "--send", cmd, "--robot-listen", rp, "--rate", "200", "--key",
                    key.string(), "--duration", seconds},
                   dir / name);
  };
  const pid_t first = serveFor("serve1.out", "2");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const pid_t robot = teleomap::test::spawnProcess({cli, "robot-sim", "--server", rp, "--listen", cmd, "--key", key.string(), "--summary",
                               (dir / "robot.json").string()},
                              dir / "robot.out");
  ASSERT_GT(first, 0);
  ASSERT_GT(robot, 0);
  EXPECT_EQ(teleomap::test::waitProcess(first), 0);
  const pid_t second = serveFor("serve2.out", "3");
  ASSERT_GT(second, 0);
  EXPECT_EQ(teleomap::test::waitProcess(second), 0);
  kill(robot, SIGINT);
  EXPECT_EQ(teleomap::test::waitProcess(robot), 0);
  const std::string out1 = slurp(dir / "serve1.out"), out2 = slurp(dir / "serve2.out");
  EXPECT_NE(out1.find("1 sessions"), std::string::npos) << out1;
  EXPECT_NE(out2.find("1 sessions"), std::string::npos) << out2 << slurp(dir / "robot.out");
  const auto summary = nlohmann::json::parse(slurp(dir / "robot.json"));
  EXPECT_EQ(summary["sessions"].get<int>(), 2) << summary.dump();
  // The second serve accepted the robot's state of the new session.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out2, m, std::regex("robot stream: (\\d+) accepted"))) << out2;
  EXPECT_GT(std::stol(m[1].str()), 100);
  fs::remove_all(dir);
}

}  // namespace
