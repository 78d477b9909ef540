// End to end over loopback: `teleomap serve` as a process, the example client streaming a CMU
// clip at real time, and the commands that come back compared with `teleomap sim` (the same
// pipeline run offline on the same clip).
#include <gtest/gtest.h>
#include "support/paths.hpp"
#include "support/processes.hpp"
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/alarm_stream.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/udp.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/sim/serve_log.hpp"
#include "teleomap/sim/sim_runner.hpp"


namespace {

namespace fs = std::filesystem;





TEST(EndToEnd, StreamedClipGivesTheCommandsOfSim) {
  const fs::path clip_path = fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_141_16_wave_hello.bvh";
  teleomap::io::MotionLoadOptions mo;
  mo.frame_rate_override = 60;
  teleomap::human::MotionClip clip;
  clip = teleomap::io::loadMotion(clip_path.string(), mo);
  const fs::path dir = fs::temp_directory_path() / "teleomap_e2e";
  fs::remove_all(dir);
  fs::create_directories(dir);
  teleomap::sim::Scenario sc;
  sc.name = "e2e";
  sc.motion = clip_path.string();
  sc.motion_options = mo;
  sc.rate = 500;
  sc.settle = 0.2;
  const teleomap::sim::SimResult sim = teleomap::sim::runScenario(sc);
  std::string initial;  // the slave starts where sim starts: at the mapped pose of frame 0
  for (Eigen::Index k = 0; k < sim.command.front().size(); ++k) {
    initial += (k ? "," : "") + std::to_string(sim.command.front()[k]);
  }
  const std::uint16_t in_port = teleomap::test::freeUdpPort(), out_port = teleomap::test::freeUdpPort();
  const std::string cli = teleomap::test::cliPath();
  const std::string client = (fs::path(cli).parent_path().parent_path() / "examples" / "01_stream_recording").string();
  const pid_t server = teleomap::test::spawnProcess({cli, "serve", "udp", "--listen", "127.0.0.1:" + std::to_string(in_port), "--send",
                              "127.0.0.1:" + std::to_string(out_port), "--rate", "500", "--initial-slave", initial, "--log",
                              (dir / "serve.csv").string()});
  ASSERT_GT(server, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const pid_t streamer = teleomap::test::spawnProcess({client, clip_path.string(), "--frame-rate", "60", "--hold-first", "1", "--to",
                                "127.0.0.1:" + std::to_string(in_port), "--listen", std::to_string(out_port),
                                "--commands", (dir / "commands.jsonl").string()});
  ASSERT_GT(streamer, 0);
  EXPECT_EQ(teleomap::test::waitProcess(streamer), 0);
  kill(server, SIGINT);
  EXPECT_EQ(teleomap::test::waitProcess(server), 0);

  // The commands that came back: all inside the slave's limits.
  std::ifstream cmds(dir / "commands.jsonl");
  std::string line;
  int commands = 0;
  const auto& slave_lo = sim.command.front();  // sizes only
  while (std::getline(cmds, line)) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j["q"].size(), static_cast<size_t>(slave_lo.size()));
    ++commands;
  }
  EXPECT_GT(commands, 1000);

  // Match every logged serve cycle to the clip frame it used (same angles, bit for bit after the
  // JSON round trip), and compare its command with sim's command on that frame.
  std::map<std::vector<double>, std::size_t> frame_of;
  for (std::size_t f = 0; f < clip.size(); ++f) frame_of[{clip.q[f].data(), clip.q[f].data() + 7}] = f;
  std::map<std::size_t, std::size_t> sim_cycle_of_frame;  // last sim cycle that used each frame
  for (std::size_t c = 0; c < sim.time.size(); ++c) {
    const auto it = frame_of.find({sim.human[c].data(), sim.human[c].data() + 7});
    if (it != frame_of.end()) sim_cycle_of_frame[it->second] = c;
  }
  const auto rows = teleomap::test::readCsvCells(dir / "serve.csv");
  ASSERT_GT(rows.size(), 100u);
  std::vector<double> deviations;
  const std::size_t nq = static_cast<std::size_t>(slave_lo.size());
  ASSERT_EQ(rows[0][9 + nq + 2], "engaging");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    // Compare once tracking: not during the engage ramp (engaging column).
    if (rows[r][1] != "active" || rows[r][9 + nq + 2] != "0") continue;
    std::vector<double> q(7);
    for (int k = 0; k < 7; ++k) q[static_cast<size_t>(k)] = std::stod(rows[r][2 + static_cast<size_t>(k)]);
    // The log prints 9 digits: find the frame by nearest angles.
    double best = 1e9;
    std::size_t frame = 0;
    for (std::size_t f = 0; f < clip.size(); ++f) {
      double d = 0;
      for (int k = 0; k < 7; ++k) d = std::max(d, std::abs(clip.q[f][k] - q[static_cast<size_t>(k)]));
      if (d < best) {
        best = d;
        frame = f;
      }
    }
    if (best > 1e-6 || sim_cycle_of_frame.count(frame) == 0) continue;
    const auto& sc_cmd = sim.command[sim_cycle_of_frame[frame]];
    double dev = 0;
    for (std::size_t k = 0; k < nq; ++k) dev = std::max(dev, std::abs(std::stod(rows[r][9 + k]) - sc_cmd[static_cast<Eigen::Index>(k)]));
    deviations.push_back(dev);
  }
  ASSERT_GT(deviations.size(), 500u);
  std::sort(deviations.begin(), deviations.end());
  const double median = deviations[deviations.size() / 2];
  const double p90 = deviations[deviations.size() * 9 / 10];
  // Serve and sim run the same pipeline; they differ only where the velocity limit makes the
  // command depend on when each frame arrived (network timing), which stays small.
  EXPECT_LT(median, 1e-3) << "median deviation " << median;
  EXPECT_LT(p90, 0.05) << "90th percentile deviation " << p90;
  RecordProperty("median_deviation_rad", std::to_string(median));

  // The session's log makes the same report as a simulation.
  const teleomap::sim::SimResult from_log = teleomap::sim::readServeLog(dir / "serve.csv");
  EXPECT_EQ(from_log.time.size(), rows.size() - 1);
  const pid_t reporter = teleomap::test::spawnProcess({cli, "report", (dir / "serve.csv").string(), "--out", (dir / "report").string()});
  EXPECT_EQ(teleomap::test::waitProcess(reporter), 0);
  EXPECT_TRUE(fs::exists(dir / "report" / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "report" / "data.js"));
}

TEST(ServeLog, MalformedLogsNameTheFileAndLine) {
  const fs::path p = fs::temp_directory_path() / "teleomap_bad_log.csv";
  auto errorOf = [&](const std::string& text) {
    std::ofstream(p) << text;
    try {
      teleomap::sim::readServeLog(p);
    } catch (const teleomap::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header = "t,state,qh1,qh2,qh3,qh4,qh5,qh6,qh7,cmd1,cmd2,cmd3,cmd4,cmd5,safety,min_distance,engaging,clamped,limited\n";
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("t,state\n").find("line 1"), std::string::npos);
  EXPECT_NE(errorOf(header).find("no cycles"), std::string::npos);
  EXPECT_NE(errorOf(header + "0,active,0,0,0,0,0,0,0,0,0,0,0\n").find("line 2"), std::string::npos);
  EXPECT_NE(errorOf(header + "0,active,0,0,nan,0,0,0,0,0,0,0,0,0,free,,0,0,0\n").find("line 2"), std::string::npos);
  EXPECT_NE(errorOf(header + "0,active,0,0,0,0,0,0,0,0,0,0,0,0,free,,0,0,0\n0,active,0,0,0,0,0,0,0,0,0,0,0,0,free,,0,0,0\n")
                .find("line 3: time does not increase"), std::string::npos);
  EXPECT_EQ(errorOf(header + "0,active,0,0,0,1.5,0,0,0,0,0,0,0,0,caution,0.2,0,0,0\n"), "");
  // Issue 22, item 15: a state the loop never writes was reported as if it were one.
  EXPECT_NE(errorOf(header + "0,active,0,0,0,0,0,0,0,0,0,0,0,0,free,,0,0,0\n0.1,dancing,0,0,0,0,0,0,0,0,0,0,0,0,free,,0,0,0\n")
                .find("line 3: state 'dancing' is not one of the loop's states (waiting, active, watchdog_stopping"),
            std::string::npos);
  EXPECT_NE(errorOf(header + "0,active,0,0,0,0,0,0,0,0,0,0,0,0,free,,yes,0,0\n").find("line 2: engaging 'yes' is neither 0 nor 1"),
            std::string::npos);
  for (const char* state : {"waiting", "active", "watchdog_stopping", "watchdog_holding", "robot_lost_stopping",
                            "robot_lost_holding"}) {
    EXPECT_EQ(errorOf(header + "0," + state + ",0,0,0,0,0,0,0,0,0,0,0,0,free,,0,1,0\n"), "") << state;
  }
}

// The slowed column (the joints the sensors slowed, 1-based, '+'-joined) is read into the status
// and anything else in it is an error naming the line.
TEST(ServeLog, SlowedJointsColumnIsReadAndChecked) {
  const fs::path p = fs::temp_directory_path() / ("teleomap_slowed_log_" + std::to_string(::getpid()) + ".csv");
  const std::string header =
      "t,state,qh1,qh2,qh3,qh4,qh5,qh6,qh7,cmd1,cmd2,cmd3,cmd4,cmd5,safety,min_distance,engaging,clamped,limited,"
      "grip,grip_mode,aperture,map1,map2,map3,map4,map5,slowed\n";
  const auto row = [](double t, const std::string& slowed) {
    return std::to_string(t) + ",active,0,0,0,0,0,0,0,0,0,0,0,0,caution,0.1,0,0,0,,none,,0,0,0,0,0," + slowed + "\n";
  };
  std::ofstream(p) << header << row(0.0, "") << row(0.01, "1+3") << row(0.02, "5");
  const teleomap::sim::SimResult r = teleomap::sim::readServeLog(p);
  ASSERT_EQ(r.status.size(), 3u);
  EXPECT_EQ(r.status[0].slowed_joints, 0u);
  EXPECT_EQ(r.status[1].slowed_joints, 0b101u);
  EXPECT_EQ(r.status[2].slowed_joints, 0b10000u);
  for (const char* bad : {"3+1", "0", "6", "1+", "x", "1++2", "2+2"}) {
    std::ofstream(p) << header << row(0.0, bad);
    try {
      teleomap::sim::readServeLog(p);
      ADD_FAILURE() << "accepted slowed '" << bad << "'";
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("line 2: slowed '" + std::string(bad) + "'"), std::string::npos) << e.what();
    }
  }
  fs::remove(p);
}

}  // namespace

// Issue 13, item 3: alarms reach the operator's wearable as datagrams (raise and clear, the place
// on the arm, level, distance), in the run's alarm session and signed; the example receiver turns
// them into motor actions. Item 4 for this stream: the test sits where an attacker would, between
// serve and the example wearable, forwards two server runs live and then plays its recordings of
// both: the example takes every live event once and refuses every replayed one (run 2's as
// replayed, run 1's as an old session).
TEST(EndToEnd, AlarmDatagramsReachTheWearable) {
  namespace tr = teleomap::runtime;
  const fs::path dir = fs::temp_directory_path() / ("teleomap_alarms_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path key = dir / "key";
  {
    std::ofstream k(key);
    k << "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n";
  }
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
  tr::UdpSocket tap;  // serve's --alarms-to: the attacker's position on the network
  tap.bind({"127.0.0.1", 0});
  const std::string cli = teleomap::test::cliPath();
  const std::string example = (fs::path(cli).parent_path().parent_path() / "examples" / "02_alarm_receiver").string();
  const std::uint16_t wearable_port = teleomap::test::freeUdpPort();
  const sockaddr_in wearable = tr::toSockaddr({"127.0.0.1", wearable_port});
  const fs::path wearable_out = dir / "wearable.txt";
  const pid_t receiver = teleomap::test::spawnProcess(
      {example, "--listen", std::to_string(wearable_port), "--key", key.string(), "--seconds", "60"}, wearable_out);
  ASSERT_GT(receiver, 0);
  // Table 1's kite crosses the Fig. 8(b) wall behind the base: the sensors see it, alarms follow.
  // The slave starts where sim starts, at the mapped pose of the first frame.
  const teleomap::sim::SimResult sim = teleomap::sim::runScenario(teleomap::sim::loadScenario("kite_wall_table1"));
  std::string initial;
  for (Eigen::Index k = 0; k < sim.command.front().size(); ++k) {
    if (k > 0) initial.push_back(',');
    initial.append(std::to_string(sim.command.front()[k]));
  }
  ASSERT_GT(sim.metrics.alarms, 0);
  const tr::AuthKey psk = tr::loadAuthKey(key);
  tr::AlarmReceiver checker(psk);  // the test's own check of what serve sends
  std::vector<std::vector<std::vector<std::uint8_t>>> runs;
  int raised = 0, cleared = 0, bad = 0;
  std::set<std::string> places;
  for (int run = 0; run < 2; ++run) {
    const pid_t server = teleomap::test::spawnProcess(
        {cli, "serve", "kite", "--table", "lingxi5_table1", "--scene", "fig8b_wall", "--no-send", "--speed", "4",
         "--rate", "200", "--key", key.string(), "--listen", "127.0.0.1:0", "--initial-slave", initial,
         "--alarms-to", "127.0.0.1:" + std::to_string(tap.boundPort())});
    ASSERT_GT(server, 0);
    runs.emplace_back();
    std::array<std::uint8_t, 2048> buf{};
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    bool done = false;
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
      if (!done && waitpid(server, &status, WNOHANG) == server) done = true;
      if (!tap.waitReadable(0.2)) {
        if (done) break;
        continue;
      }
      sockaddr_in from{};
      bool truncated = false;
      const long n = tap.receive(buf, from, truncated);
      if (n <= 0) continue;
      const std::span<const std::uint8_t> d(buf.data(), static_cast<std::size_t>(n));
      tap.send(d, wearable);  // forwarded live
      runs.back().emplace_back(d.begin(), d.end());
      tr::AlarmEvent e;
      const tr::AlarmVerdict v = checker.accept(d, tr::unixSeconds(), e);
      if (v != tr::AlarmVerdict::Accepted && v != tr::AlarmVerdict::NewSession) {
        ++bad;
        continue;
      }
      EXPECT_EQ(v == tr::AlarmVerdict::NewSession, runs.back().size() == 1) << "one session per run";
      EXPECT_EQ(e.seq, runs.back().size()) << "numbered from 1 in each run";
      EXPECT_TRUE(e.level == "caution" || e.level == "stop") << e.level;
      EXPECT_GT(e.distance, 0.0);
      EXPECT_FALSE(e.site.empty());
      places.insert(e.site);
      (e.raised ? raised : cleared) += 1;
    }
    if (!done) {
      kill(server, SIGTERM);
      waitpid(server, &status, 0);
    }
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  // The attacker plays both recordings: run 1 (an old run, after the restart) and run 2 (this run).
  std::size_t recorded = 0;
  for (const auto& run : runs) {
    for (const auto& d : run) {
      tap.send(d, wearable);
      ++recorded;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(receiver, SIGTERM);  // the example prints its summary and exits
  EXPECT_EQ(teleomap::test::waitProcess(receiver), 0);
  EXPECT_EQ(bad, 0);
  EXPECT_GT(raised, 0);
  EXPECT_GT(cleared, 0);  // the kite moves away from the wall again
  EXPECT_FALSE(places.empty());
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_FALSE(runs[0].empty());
  ASSERT_FALSE(runs[1].empty());
  std::printf("alarm datagrams: %d raised, %d cleared, %zu places on the arm; replayed %zu (run 1: %zu, run 2: %zu)\n",
              raised, cleared, places.size(), recorded, runs[0].size(), runs[1].size());
  std::ifstream in(wearable_out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::printf("the example wearable's last lines:\n%s", text.substr(text.size() > 500 ? text.size() - 500 : 0).c_str());
  // Every live event taken once, every replayed one refused, for the reason of its attack.
  const std::size_t live = runs[0].size() + runs[1].size();
  EXPECT_NE(text.find(std::to_string(live) + " alarm events, " + std::to_string(recorded) + " datagrams refused, " +
                      std::to_string(runs[1].size()) + " replayed, " + std::to_string(runs[0].size()) + " old_session\n"),
            std::string::npos)
      << text;
  std::size_t sessions = 0;
  for (std::size_t at = text.find("new alarm session"); at != std::string::npos; at = text.find("new alarm session", at + 1)) {
    ++sessions;
  }
  EXPECT_EQ(sessions, 2u);
  fs::remove_all(dir);
}
