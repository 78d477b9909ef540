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

#include "support/cli_runner.hpp"
#include "support/paths.hpp"
#include "support/processes.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/udp.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/serve_log.hpp"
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

// Issue 22, item 4: `--on-robot-loss stop` while the filter holds the arm at the Fig. 8(b) wall
// (robot-sim's readings only; serve simulates nothing). The robot goes quiet for 1 s in the middle
// of the hold: the stop ramp decelerates from the arm's speed within 3 rad/s^2 and never speeds a
// joint up (before the fix: the velocity limits for 12-30 ms, then 0 in one cycle, ~500 rad/s^2),
// and the readings that expired with the robot are never free space (before: "free"). Safety stays
// last: a joint the sensors slow in a cycle (the log's `slowed` column) may stop faster than the
// ramp, as it does while active; the bound is on the joints the ramp alone moves.
TEST(RobotSim, RobotLossStopWhileHeldAtTheWallDeceleratesWithinTheLimit) {
  const ThreeRun run = runThree("loss_stop", {"--lose-at", "6", "--lose-for", "1"}, {"--on-robot-loss", "stop"});
  ASSERT_EQ(run.serve_rc, 0) << run.serve_out;
  ASSERT_EQ(run.robot_rc, 0);
  EXPECT_EQ(run.serve_out.find(" 0 losses"), std::string::npos) << run.serve_out;
  const std::size_t nq = 5, safety = 9 + nq;
  // The 1 s the robot was quiet: the longest run of lost rows (a loaded machine may add short ones).
  std::size_t first = 0, rest = 0, longest = 0;
  for (std::size_t r = 1; r < run.log.size();) {
    if (run.log[r][1] != "robot_lost_stopping") {
      ++r;
      continue;
    }
    std::size_t e = r, holding = 0;
    while (e < run.log.size() && run.log[e][1].rfind("robot_lost", 0) == 0) {
      if (holding == 0 && run.log[e][1] == "robot_lost_holding") holding = e;
      ++e;
    }
    if (e - r > longest) {
      longest = e - r;
      first = r;
      rest = holding;
    }
    r = e;
  }
  ASSERT_GT(first, 2u);
  ASSERT_GT(rest, first) << "the stop ramp did not end";
  EXPECT_EQ(run.log[first - 1][safety], "stop") << "the filter was not holding the arm when the robot went quiet";
  const auto t = [&](std::size_t r) { return std::stod(run.log[r][0]); };
  const auto dt = [&](std::size_t r) { return std::min(t(r) - t(r - 1), 4.0 / 200.0); };  // the loop's dt at 200 Hz
  const auto v = [&](std::size_t r, std::size_t j) {
    return (std::stod(run.log[r][9 + j]) - std::stod(run.log[r - 1][9 + j])) / dt(r);
  };
  // The joints the sensors slowed, as teleomap report reads the log's slowed column (row r of the
  // cells is cycle r - 1: the header comes first).
  const teleomap::sim::SimResult read = teleomap::sim::readServeLog(run.dir / "serve.csv", "lingxi5");
  ASSERT_EQ(read.status.size() + 1, run.log.size());
  const auto slowed = [&](std::size_t r, std::size_t j) { return (read.status[r - 1].slowed_joints >> j & 1u) != 0; };
  double worst_deceleration = 0.0, worst_speedup = 0.0, from = 0.0;
  std::size_t sensor_slowed = 0, ramp_only = 0;
  for (std::size_t j = 0; j < nq; ++j) from = std::max(from, std::abs(v(first - 1, j)));
  for (std::size_t r = first; r <= rest; ++r) {
    for (std::size_t j = 0; j < nq; ++j) {
      worst_speedup = std::max(worst_speedup, std::abs(v(r, j)) - std::abs(v(r - 1, j)));
      if (slowed(r, j)) {
        ++sensor_slowed;
        continue;
      }
      ++ramp_only;
      worst_deceleration = std::max(worst_deceleration, (std::abs(v(r - 1, j)) - std::abs(v(r, j))) / dt(r));
    }
  }
  EXPECT_GT(ramp_only, 10 * nq) << "too few joint-cycles moved by the ramp alone to measure it";
  // Lost and holding: the readings are gone with the robot, never "free".
  std::size_t lost_rows = 0;
  for (std::size_t r = first; r < run.log.size() && run.log[r][1].rfind("robot_lost", 0) == 0; ++r) {
    ++lost_rows;
    EXPECT_NE(run.log[r][safety], "free") << "t " << t(r) << " " << run.log[r][1];
  }
  std::printf("robot lost at the wall: ramp of %zu cycles from %.4f rad/s, worst deceleration %.3f rad/s^2 over %zu "
              "joint-cycles the ramp alone moved (%zu slowed by the sensors), worst speed-up %.2e rad/s; %zu lost rows, "
              "none free\n", rest - first, from, worst_deceleration, ramp_only, sensor_slowed, worst_speedup, lost_rows);
  EXPECT_LE(worst_speedup, 2e-5);
  EXPECT_LE(worst_deceleration, 3.0 + 0.05);
  EXPECT_GT(lost_rows, 100u);
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0);
  if (!::testing::Test::HasFailure()) fs::remove_all(run.dir);  // a failure keeps its logs
}

// Issue 22, item 8, end to end: robot-sim's rig sends no readings for 1.5 s while the arm goes on
// reporting its pose (`--blind-at/--blind-for`), the operator moving on. Serve's filter goes blind
// (never free space): the log says `blind`, the moving arm is at rest once it has been blind for
// blind_stop_time (0.4 s), robot-sim sees "blind" alarms in the commands, no loss is counted, the
// arm never touches the wall, and it follows again when the readings are back. Before the fix the
// void readings were free space and the arm went on blind.
TEST(RobotSim, ABlindRigStopsTheMovingArmAndFollowsAgainWhenItSees) {
  const ThreeRun run = runThree("blind", {"--blind-at", "2.5", "--blind-for", "1.5"});
  ASSERT_EQ(run.serve_rc, 0) << run.serve_out;
  ASSERT_EQ(run.robot_rc, 0);
  ASSERT_TRUE(run.robot.is_object());
  EXPECT_NE(run.serve_out.find(" 0 losses"), std::string::npos) << run.serve_out;
  EXPECT_GT(run.robot["min_clearance"].get<double>(), 0.0) << run.robot.dump();
  const std::size_t nq = 5, safety = 9 + nq;
  ASSERT_GT(run.log.size(), 500u);
  ASSERT_EQ(run.log[0][safety], "safety");
  const auto t = [&](std::size_t r) { return std::stod(run.log[r][0]); };
  const auto dt = [&](std::size_t r) { return std::min(t(r) - t(r - 1), 4.0 / 200.0); };  // the loop's dt at 200 Hz
  double blind_from = -1.0, blind_to = -1.0, blind_time = 0.0, before = 0.0, after = 0.0, again = 0.0, operator_after = 0.0;
  std::size_t blind_rows = 0;
  for (std::size_t r = 2; r < run.log.size(); ++r) {
    const bool blind = run.log[r][safety] == "blind";
    const bool active = run.log[r][1] == "active" && run.log[r - 1][1] == "active";
    if (blind) {
      ++blind_rows;
      if (blind_from < 0) blind_from = t(r);
      blind_to = t(r);
      if (run.log[r][1] == "active") blind_time += dt(r);
    }
    if (!active) continue;
    double v = 0.0, w = 0.0;
    for (std::size_t j = 0; j < 4; ++j) {  // all but the roll (a capsule rolled about its axis moves no sensor outward)
      v = std::max(v, std::abs(std::stod(run.log[r][9 + j]) - std::stod(run.log[r - 1][9 + j])) / dt(r));
    }
    for (std::size_t k = 0; k < 7; ++k) w = std::max(w, std::abs(std::stod(run.log[r][2 + k]) - std::stod(run.log[r - 1][2 + k])));
    if (blind_from < 0) before = std::max(before, v);
    if (blind && blind_time >= 0.4 + 1e-9) {
      after = std::max(after, v);
      operator_after += w;
    }
    if (blind_to > 0 && !blind && t(r) > blind_to + 0.1) again = std::max(again, v);
  }
  std::printf("blind rig end to end: blind from %.3f s to %.3f s (%zu rows); joint speed before %.3f rad/s, after "
              "blind_stop_time %.2e rad/s (the operator moved %.3f rad meanwhile), seeing again %.3f rad/s; robot-sim saw %d blind alarms\n",
              blind_from, blind_to, blind_rows, before, after, operator_after, again, run.robot["blind_alarms"].get<int>());
  ASSERT_GT(blind_from, 0.0) << "serve's log never said blind";
  EXPECT_NEAR(blind_to - blind_from, 1.5 - 0.1, 0.2);  // the readings' gap less --robot-timeout and the hold
  EXPECT_GT(before, 0.05);
  EXPECT_GT(operator_after, 0.02);
  EXPECT_LT(after, 1e-6) << "the blind arm kept moving";
  EXPECT_GT(again, 0.05) << "the arm did not follow again once the rig saw again";
  // Blind raises in the commands (as many as fit in the datagram: the others are counted as
  // omitted), and every command sent.
  EXPECT_GT(run.robot["blind_alarms"].get<int>(), 0) << run.robot.dump();
  EXPECT_NE(run.serve_out.find("send failures 0"), std::string::npos) << run.serve_out;
  fs::remove_all(run.dir);
}

// Issue 22, item 5: `serve --no-safety --robot-listen` with robot-sim at a pose away from zero and
// its 189 readings. Every state is taken (the readings ignored: no rig without a safety layer),
// and serve, waiting for an operator, commands where the arm is, so robot-sim does not move
// (before: every state refused `out_of_range`, and robot-sim driven 1.9 rad towards zero).
TEST(RobotSim, WithoutSafetyTheRobotsStateIsTakenAndTheArmStaysWhereItIs) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_robot_sim_no_safety_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cli = teleomap::test::cliPath();
  const std::string in = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()),
                    rp = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort()),
                    cmd = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort());
  const pid_t server = teleomap::test::spawnProcess({cli, "serve", "udp", "--listen", in, "--send", cmd, "--robot-listen", rp,
                                                     "--no-safety", "--rate", "200", "--duration", "2.5"},
                                                    dir / "serve.out");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const pid_t robot = teleomap::test::spawnProcess({cli, "robot-sim", "--server", rp, "--listen", cmd, "--initial",
                                                    "0.9,0.5,-0.5,0,0", "--duration", "2", "--summary", (dir / "robot.json").string()},
                                                   dir / "robot.out");
  ASSERT_GT(server, 0);
  ASSERT_GT(robot, 0);
  EXPECT_EQ(teleomap::test::waitProcess(robot), 0);
  EXPECT_EQ(teleomap::test::waitProcess(server), 0);
  const std::string out = slurp(dir / "serve.out");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("robot stream: (\\d+) accepted"))) << out;
  EXPECT_GT(std::stol(m[1].str()), 300);
  EXPECT_EQ(out.find("out_of_range"), std::string::npos) << out;
  EXPECT_NE(out.find("readings ignored (no safety layer)"), std::string::npos) << out;
  const auto summary = nlohmann::json::parse(slurp(dir / "robot.json"));
  EXPECT_GT(summary["commands"].get<int>(), 100) << summary.dump();
  EXPECT_LT(summary["max_tracking_error"].get<double>(), 1e-3) << "the arm was driven away from where it is: " << summary.dump();
  fs::remove_all(dir);
}

// Issue 22, item 7: robot-sim honours a signal and --duration while it still waits for serve's
// welcome (before: it ignored both and gave up after 10 s).
TEST(RobotSim, StopsOnASignalOrItsDurationBeforeServeAnswers) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_robot_sim_no_server_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cli = teleomap::test::cliPath();
  const std::string nobody = "127.0.0.1:" + std::to_string(teleomap::test::freeUdpPort());
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t robot = teleomap::test::spawnProcess({cli, "robot-sim", "--server", nobody, "--listen", "127.0.0.1:0"}, dir / "robot.out");
    ASSERT_GT(robot, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // loading the model, then the hellos
    kill(robot, sig);
    const int rc = teleomap::test::waitProcess(robot);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(rc, 0) << sig;
    EXPECT_LT(took, 2.5) << "robot-sim ignored signal " << sig << " while waiting for serve";
    EXPECT_NE(slurp(dir / "robot.out").find("stopped before"), std::string::npos) << slurp(dir / "robot.out");
  }
  const auto start = std::chrono::steady_clock::now();
  const teleomap::test::CliResult r = teleomap::test::runCli("robot-sim --server " + nobody + " --listen 127.0.0.1:0 --duration 1");
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--duration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(nobody), std::string::npos) << r.output;
  EXPECT_LT(took, 3.0) << "robot-sim ignored --duration while waiting for serve";
  fs::remove_all(dir);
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
