// The grasp aperture end to end over loopback: the example client streams a recording with a grip
// column (binary datagrams, flag bit 1) into `teleomap serve`, and the gripper commands that come
// back equal those of `teleomap sim` on the same frames.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/paths.hpp"
#include "support/processes.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/udp.hpp"
#include "teleomap/sim/sim_runner.hpp"


namespace {

namespace fs = std::filesystem;




}  // namespace

TEST(EndToEnd, StreamedApertureDrivesTheGripperAsInSim) {
  const fs::path dir = fs::temp_directory_path() / "teleomap_e2e_grip";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path motion = dir / "pinch.csv";
  {
    // 3 s at 100 Hz: the elbow bends a little (every frame distinct), the hand opens and closes
    // once (aperture 0.5 - 0.5 cos: at most 0.042 m/s, below the gripper's 0.08 m/s).
    std::ofstream csv(motion);
    csv.precision(17);
    csv << "time_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad,grip\n";
    for (int i = 0; i < 300; ++i) {
      const double t = i * 0.01;
      csv << t << ",0.2,0.1,0," << 1.0 + 0.001 * i << ",0,0,0," << 0.5 - 0.5 * std::cos(2 * M_PI * t / 3.0) << "\n";
    }
  }
  const teleomap::human::MotionClip clip = teleomap::io::loadMotion(motion.string());
  ASSERT_EQ(clip.grip.size(), clip.size());
  teleomap::sim::Scenario sc;
  sc.name = "e2e_grip";
  sc.motion = motion.string();
  sc.rate = 500;
  sc.settle = 0.2;
  const teleomap::sim::SimResult sim = teleomap::sim::runScenario(sc);
  ASSERT_TRUE(sim.gripper.present());
  std::string initial;
  for (Eigen::Index k = 0; k < sim.command.front().size(); ++k) {
    initial += (k ? "," : "") + std::to_string(sim.command.front()[k]);
  }
  const std::uint16_t in_port = teleomap::test::freeUdpPort(), out_port = teleomap::test::freeUdpPort();
  const std::string cli = teleomap::test::cliPath();
  const std::string client = (fs::path(cli).parent_path().parent_path() / "examples" / "01_stream_recording").string();
  const pid_t server = teleomap::test::spawnProcess({cli, "serve", "udp", "--listen", "127.0.0.1:" + std::to_string(in_port), "--send",
                                     "127.0.0.1:" + std::to_string(out_port), "--rate", "500", "--initial-slave", initial,
                                     "--log", (dir / "serve.csv").string()});
  ASSERT_GT(server, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const pid_t streamer = teleomap::test::spawnProcess({client, motion.string(), "--binary", "--hold-first", "1", "--to",
                                       "127.0.0.1:" + std::to_string(in_port), "--listen", std::to_string(out_port),
                                       "--commands", (dir / "commands.jsonl").string()});
  ASSERT_GT(streamer, 0);
  EXPECT_EQ(teleomap::test::waitProcess(streamer), 0);
  kill(server, SIGINT);
  EXPECT_EQ(teleomap::test::waitProcess(server), 0);

  // Every command datagram carries the gripper, inside its limits.
  std::ifstream cmds(dir / "commands.jsonl");
  std::string line;
  int commands = 0;
  while (std::getline(cmds, line)) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("grip")) << line;
    const double g = j["grip"].get<double>();
    ASSERT_GE(g, sim.gripper.lower);
    ASSERT_LE(g, sim.gripper.upper);
    ++commands;
  }
  EXPECT_GT(commands, 1000);

  // The log's cycles matched to clip frames by their angles; their gripper command against sim's
  // on the same frame (the last cycle using it, on both sides).
  std::map<double, std::size_t> frame_of;  // q4 tells the frames apart
  for (std::size_t f = 0; f < clip.size(); ++f) frame_of[clip.q[f][3]] = f;
  std::map<std::size_t, double> sim_grip;
  for (std::size_t c = 0; c < sim.time.size(); ++c) {
    const auto it = frame_of.find(sim.human[c][3]);
    if (it != frame_of.end()) sim_grip[it->second] = sim.status[c].grip.command;
  }
  std::ifstream log(dir / "serve.csv");
  std::map<std::size_t, double> serve_grip;
  std::map<std::size_t, std::string> serve_mode;
  bool header = false;
  std::size_t grip_col = 0;
  while (std::getline(log, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!header) {
      header = true;
      grip_col = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), "grip") - cells.begin());
      ASSERT_LT(grip_col, cells.size()) << line;
      continue;
    }
    if (cells[1] != "active") continue;
    const auto it = frame_of.find(std::stod(cells[5]));  // qh4
    if (it == frame_of.end()) continue;
    serve_grip[it->second] = std::stod(cells[grip_col]);
    serve_mode[it->second] = cells[grip_col + 1];
  }
  std::vector<double> dev;
  int followed = 0;
  for (const auto& [f, g] : serve_grip) {
    if (f == 0 || !sim_grip.count(f)) continue;  // frame 0: the hold-first phase with its engage ramp
    dev.push_back(std::abs(g - sim_grip[f]));
    followed += serve_mode[f] == "follow";
  }
  ASSERT_GT(dev.size(), 250u);
  EXPECT_GT(followed, 250);
  std::sort(dev.begin(), dev.end());
  EXPECT_LT(dev[dev.size() / 2], 1e-9) << "median";
  EXPECT_LT(dev[dev.size() * 9 / 10], 1e-6) << "90th percentile";
  // It did open and close.
  double lo = 1, hi = -1;
  for (const auto& [f, g] : serve_grip) lo = std::min(lo, g), hi = std::max(hi, g);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.039);
}
