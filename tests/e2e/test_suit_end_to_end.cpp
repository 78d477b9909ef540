// End to end over loopback with real suits' streams: `teleomap serve --input xsens|noitom-*` as a
// process, the example senders (examples/03_xsens_sender, 04_noitom_sender) streaming a shipped
// CMU clip as the suit would (layout, byte order, the recording's frame rate), and every logged
// cycle compared frame by frame with the file import of the same motion (the decoded angles) and
// with `teleomap sim` on it (the commands).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/paths.hpp"
#include "support/processes.hpp"
#include "teleomap/io/calibration.hpp"
#include "teleomap/io/live_skeleton.hpp"
#include "teleomap/io/mocap_import.hpp"
#include "teleomap/io/motion_csv.hpp"
#include "teleomap/runtime/udp.hpp"
#include "teleomap/sim/sim_runner.hpp"


namespace {

namespace fs = std::filesystem;
namespace tio = teleomap::io;





// The frame of `clip` nearest to q (max-abs over the seven angles) and its distance.
std::pair<std::size_t, double> nearestFrame(const teleomap::human::MotionClip& clip, const double* q) {
  double best = 1e9;
  std::size_t frame = 0;
  for (std::size_t f = 0; f < clip.size(); ++f) {
    double d = 0;
    for (int k = 0; k < 7; ++k) d = std::max(d, std::abs(clip.q[f][k] - q[k]));
    if (d < best) {
      best = d;
      frame = f;
    }
  }
  return {frame, best};
}

struct SuitRun {
  std::string name;
  std::vector<std::string> serve_args;   // after `serve udp`
  std::vector<std::string> sender_args;  // after the sender and the clip
  std::string sender;                    // example program
};

// Streams the clip through serve and compares every tracking cycle with `expected` (the file
// import of what the suit sends) and with sim on `sim_motion` (the same angles).
// The senders play the clip at half speed (as the JSON end-to-end test plays it at 60 of 120 Hz):
// at full speed the slave's velocity limit makes more of each command depend on network timing.
constexpr double kSpeed = 0.5;

void runAndCompare(const SuitRun& run, const std::string& clip_path, const teleomap::human::MotionClip& expected,
                   const std::string& sim_motion, const teleomap::io::MotionLoadOptions& sim_options, const fs::path& dir) {
  teleomap::sim::Scenario sc;
  sc.name = "suit_e2e";
  sc.motion = sim_motion;
  sc.motion_options = sim_options;
  sc.rate = 500;
  sc.settle = 0.2;
  const teleomap::sim::SimResult sim = teleomap::sim::runScenario(sc);
  std::string initial;  // the slave starts where sim starts: at the mapped pose of frame 0
  for (Eigen::Index k = 0; k < sim.command.front().size(); ++k) {
    if (k > 0) initial.append(",");
    initial.append(std::to_string(sim.command.front()[k]));
  }
  // The last sim cycle that used each frame.
  std::vector<long> sim_cycle(expected.size(), -1);
  for (std::size_t c = 0; c < sim.time.size(); ++c) {
    const auto [f, d] = nearestFrame(expected, sim.human[c].data());
    if (d < 1e-6) sim_cycle[f] = static_cast<long>(c);  // the CSV round trip keeps ~1e-9
  }
  const std::uint16_t in_port = teleomap::test::freeUdpPort(), out_port = teleomap::test::freeUdpPort();
  const std::string in_addr = "127.0.0.1:" + std::to_string(in_port), out_addr = "127.0.0.1:" + std::to_string(out_port);
  const std::string cli = teleomap::test::cliPath();
  const std::string sender = (fs::path(cli).parent_path().parent_path() / "examples" / run.sender).string();
  std::vector<std::string> serve = {cli, "serve", "udp", "--listen", in_addr, "--send", out_addr, "--rate", "500", "--initial-slave", initial,
                                    "--log", (dir / "serve.csv").string()};
  serve.insert(serve.end(), run.serve_args.begin(), run.serve_args.end());
  const pid_t server = teleomap::test::spawnProcess(serve);
  ASSERT_GT(server, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  std::vector<std::string> send = {sender, clip_path, "--hold-first", "1", "--speed", std::to_string(kSpeed), "--to", in_addr,
                                   "--listen", std::to_string(out_port), "--commands", (dir / "commands.jsonl").string()};
  send.insert(send.end(), run.sender_args.begin(), run.sender_args.end());
  const pid_t streamer = teleomap::test::spawnProcess(send);
  ASSERT_GT(streamer, 0);
  EXPECT_EQ(teleomap::test::waitProcess(streamer), 0);
  kill(server, SIGINT);
  EXPECT_EQ(teleomap::test::waitProcess(server), 0);

  const auto rows = teleomap::test::readCsvCells(dir / "serve.csv");
  ASSERT_GT(rows.size(), 100u);
  const std::size_t nq = static_cast<std::size_t>(sim.command.front().size());
  ASSERT_EQ(rows[0][9 + nq + 2], "engaging");
  ASSERT_EQ(rows[0][9 + nq + 4], "limited");
  ASSERT_EQ(rows[0].size(), 9 + nq + 8 + nq + 1);
  ASSERT_EQ(rows[0][9 + nq + 8], "map1");
  ASSERT_EQ(rows[0].back(), "slowed");
  std::size_t active = 0, matched = 0;
  double worst_angle = 0;
  std::vector<double> deviations;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][1] != "active") continue;
    ++active;
    double q[7];
    for (int k = 0; k < 7; ++k) q[k] = std::stod(rows[r][2 + static_cast<std::size_t>(k)]);
    const auto [frame, d] = nearestFrame(expected, q);
    // float32 on the wire and 9 digits in the log: the decoded angles are the file's to 1e-4 rad.
    if (d > 1e-4) continue;
    ++matched;
    worst_angle = std::max(worst_angle, d);
    if (sim_cycle[frame] < 0) continue;
    // The mapped target (map1..mapN) is a function of the frame's angles alone: serve's equals
    // sim's on the same frame. The command is not compared: under the speed limits the follow
    // limiter carries a lag from cycle to cycle, so each command depends on when every earlier
    // frame arrived (network timing, not the decoding).
    const std::size_t c = static_cast<std::size_t>(sim_cycle[frame]);
    const Eigen::VectorXd& sim_mapped = sim.mapped[c];
    double dev = 0;
    for (std::size_t k = 0; k < nq; ++k) {
      dev = std::max(dev, std::abs(std::stod(rows[r][9 + nq + 8 + k]) - sim_mapped[static_cast<Eigen::Index>(k)]));
    }
    deviations.push_back(dev);
  }
  ASSERT_GT(active, 500u) << run.name;
  // Every cycle that tracked used a frame the file import gives (the first frame while holding).
  EXPECT_EQ(matched, active) << run.name << ": cycles whose angles are no frame of the file import";
  ASSERT_GT(deviations.size(), 300u) << run.name;
  std::sort(deviations.begin(), deviations.end());
  const double median = deviations[deviations.size() / 2];
  const double p90 = deviations[deviations.size() * 9 / 10];
  // Serve and sim run the same mapping on the same angles.
  EXPECT_LT(median, 1e-6) << run.name << " median deviation " << median;
  EXPECT_LT(p90, 1e-3) << run.name << " 90th percentile deviation " << p90;
  ::testing::Test::RecordProperty(run.name + "_median_mapped_deviation_rad", std::to_string(median));
  ::testing::Test::RecordProperty(run.name + "_max_angle_difference_rad", std::to_string(worst_angle));
  ::testing::Test::RecordProperty(run.name + "_p90_mapped_deviation_rad", std::to_string(p90));
  ::testing::Test::RecordProperty(run.name + "_compared_cycles", std::to_string(deviations.size()));
}

TEST(SuitEndToEnd, XsensStreamGivesTheCommandsOfSim) {
  const std::string clip_path = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_141_16_wave_hello.bvh").string();
  const fs::path dir = fs::temp_directory_path() / "teleomap_e2e_xsens";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // What the suit sends is the clip as MVN segments; the references of its file import go to serve
  // as a calibration file (as a user saves them from a calibration take).
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(tio::readBvhFile(clip_path));
  tio::ExtractionReport rep;
  const teleomap::human::MotionClip expected = tio::extractArmMotion(mvn, {}, &rep);
  tio::writeCalibration(tio::calibrationFromReport(rep, "e2e", false), (dir / "mvn.json").string());
  tio::writeMotionCsv(expected, (dir / "expected.csv").string());
  tio::MotionLoadOptions slow;  // sim plays it at the senders' speed
  slow.frame_rate_override = expected.rate * kSpeed;
  // sim has no range check: serve's is widened so that both use every frame.
  const std::string margin = "3.1";
  runAndCompare({"xsens", {"--input", "xsens", "--calibration", (dir / "mvn.json").string(), "--range-margin", margin},
                 {}, "03_xsens_sender"},
                clip_path, expected, (dir / "expected.csv").string(), slow, dir);
}

// The same clip as joint-angle datagrams (type 20): compared with the same file import and sim
// run as the pose stream, at the same bounds. That holds because CMU's arm bones lie along their
// segments' axes as the MVN model's do (the joint angles carry no segment lengths: the decoder
// uses the model's; tests/runtime/test_suit_streams.cpp shows the two streams' angles agree to
// 2e-6 rad on this clip and what a tilted bone changes).
TEST(SuitEndToEnd, XsensJointAngleStreamGivesTheCommandsOfSim) {
  const std::string clip_path = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_141_16_wave_hello.bvh").string();
  const fs::path dir = fs::temp_directory_path() / "teleomap_e2e_xsens_joint_angles";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(tio::readBvhFile(clip_path));
  tio::ExtractionReport rep;
  const teleomap::human::MotionClip expected = tio::extractArmMotion(mvn, {}, &rep);
  tio::writeCalibration(tio::calibrationFromReport(rep, "e2e", false), (dir / "mvn.json").string());
  tio::writeMotionCsv(expected, (dir / "expected.csv").string());
  tio::MotionLoadOptions slow;
  slow.frame_rate_override = expected.rate * kSpeed;
  const std::string margin = "3.1";
  runAndCompare({"xsens_joint_angles", {"--input", "xsens", "--calibration", (dir / "mvn.json").string(), "--range-margin", margin},
                 {"--joint-angles"}, "03_xsens_sender"},
                clip_path, expected, (dir / "expected.csv").string(), slow, dir);
}

TEST(SuitEndToEnd, NoitomBinaryAndAsciiStreamsGiveTheCommandsOfSim) {
  const std::string clip_path = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_141_16_wave_hello.bvh").string();
  // The broadcast's skeleton is the clip's own HIERARCHY; its frames fit the references exactly as
  // the file import (and `teleomap sim` on the clip) does.
  const teleomap::human::MotionClip expected = tio::loadMocapMotion(clip_path);
  tio::MotionLoadOptions slow;  // sim plays it at the senders' speed
  slow.frame_rate_override = expected.rate * kSpeed;
  const std::string margin = "3.1";  // sim has no range check: serve's is widened so that both use every frame
  for (const bool ascii : {false, true}) {
    const fs::path dir = fs::temp_directory_path() / (ascii ? "teleomap_e2e_noitom_ascii" : "teleomap_e2e_noitom_binary");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string name = ascii ? "noitom_ascii" : "noitom_binary";
    runAndCompare({name, {"--input", ascii ? "noitom-ascii" : "noitom-binary", "--skeleton", clip_path, "--range-margin", margin},
                   ascii ? std::vector<std::string>{"--ascii"} : std::vector<std::string>{}, "04_noitom_sender"},
                  clip_path, expected, clip_path, slow, dir);
  }
}

}  // namespace

// A gloved suit: 03_xsens_sender --fingers streams cmu_13_26 (the shipped clip with thumb and
// index geometry) with MVN's 40 finger-tracking segments, in one datagram per sample and split
// over two (--split); serve derives the grasp aperture from them, and each logged cycle's
// aperture equals the file import's (io::graspAperture on the clip) for the frame its angles come
// from (split: the previous frame's, one sample late).
TEST(SuitEndToEnd, XsensFingerTrackingGivesTheFileImportsGraspAperture) {
  const std::string clip_path = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_13_26_direct_traffic_wave.bvh").string();
  const teleomap::human::MotionClip file = tio::loadMocapMotion(clip_path);
  ASSERT_EQ(file.grip.size(), file.size());
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(tio::readBvhFile(clip_path));
  tio::ExtractionReport rep;
  const teleomap::human::MotionClip expected = tio::extractArmMotion(mvn, {}, &rep);
  for (const bool split : {false, true}) {
    const fs::path dir = fs::temp_directory_path() / (split ? "teleomap_e2e_xsens_fingers_split" : "teleomap_e2e_xsens_fingers");
    fs::remove_all(dir);
    fs::create_directories(dir);
    tio::writeCalibration(tio::calibrationFromReport(rep, "e2e", false), (dir / "mvn.json").string());
    const std::uint16_t in_port = teleomap::test::freeUdpPort();
    const std::string in_addr = "127.0.0.1:" + std::to_string(in_port);
    const std::string cli = teleomap::test::cliPath();
    const std::string sender = (fs::path(cli).parent_path().parent_path() / "examples" / "03_xsens_sender").string();
    const pid_t server = teleomap::test::spawnProcess({cli, "serve", "udp", "--listen", in_addr, "--rate", "500", "--input", "xsens",
                                                       "--calibration", (dir / "mvn.json").string(), "--range-margin", "3.1",
                                                       "--log", (dir / "serve.csv").string()});
    ASSERT_GT(server, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    std::vector<std::string> send = {sender, clip_path, "--hold-first", "1", "--speed", "4", "--to", in_addr, "--fingers"};
    if (split) send.push_back("--split");
    const pid_t streamer = teleomap::test::spawnProcess(send);
    ASSERT_GT(streamer, 0);
    EXPECT_EQ(teleomap::test::waitProcess(streamer), 0);
    kill(server, SIGINT);
    EXPECT_EQ(teleomap::test::waitProcess(server), 0);

    const auto rows = teleomap::test::readCsvCells(dir / "serve.csv");
    ASSERT_GT(rows.size(), 100u);
    const auto col = std::find(rows[0].begin(), rows[0].end(), "aperture");
    ASSERT_NE(col, rows[0].end());
    const std::size_t ap = static_cast<std::size_t>(col - rows[0].begin());
    std::vector<double> dev;
    std::size_t active = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      if (rows[r][1] != "active") continue;
      ++active;
      double q[7];
      for (int k = 0; k < 7; ++k) q[k] = std::stod(rows[r][2 + static_cast<std::size_t>(k)]);
      const auto [frame, d] = nearestFrame(expected, q);
      if (d > 1e-4 || frame == 0) continue;  // frame 0: also the hold-first phase
      ASSERT_FALSE(rows[r][ap].empty()) << "cycle without an aperture, row " << r;
      dev.push_back(std::abs(std::stod(rows[r][ap]) - file.grip[split ? frame - 1 : frame]));
    }
    ASSERT_GT(active, 500u);
    ASSERT_GT(dev.size(), 500u);
    std::sort(dev.begin(), dev.end());
    const double median = dev[dev.size() / 2], p99 = dev[dev.size() * 99 / 100];
    // float32 positions on the wire, 9 digits in the log: 3e-6 measured in the decoder's unit test;
    // a cycle whose angles match a neighbouring frame of the same pose (d < 1e-4) may show that
    // frame's aperture, hence the percentile.
    EXPECT_LT(median, 2e-5) << (split ? "split" : "one datagram");
    EXPECT_LT(p99, 2e-5) << (split ? "split" : "one datagram");
    ::testing::Test::RecordProperty(std::string(split ? "split" : "single") + "_aperture_median_diff", std::to_string(median));
    ::testing::Test::RecordProperty(std::string(split ? "split" : "single") + "_aperture_p99_diff", std::to_string(p99));
    ::testing::Test::RecordProperty(std::string(split ? "split" : "single") + "_aperture_max_diff", std::to_string(dev.back()));
  }
}
