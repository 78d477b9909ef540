// The grasp aperture in the operator datagram (JSON "grip", binary flag bit 1), and the gripper
// through the teleoperation pipeline and the control loop: command datagram and cycle log.
#include <algorithm>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>

#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/sim/serve_log.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
namespace tmg = teleomap::mapping;

namespace {

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
tr::DecodeError decode(const std::string& s, tr::InputMessage& m) { return tr::decodeInput(bytesOf(s), m); }

std::vector<std::uint8_t> binary(double grip, std::size_t drop = 0) {
  std::vector<std::uint8_t> buf(512);
  const double q[7] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  const std::size_t n = tr::encodeBinaryAngles(5, 1.5, q, buf, grip);
  buf.resize(n - drop);
  return buf;
}

}  // namespace

TEST(GripProtocol, JsonGripIsParsedAndValidated) {
  tr::InputMessage m;
  ASSERT_EQ(decode(R"({"seq":1,"t":0,"q":[0,0,0,0,0,0,0],"grip":0.25})", m), tr::DecodeError::None);
  EXPECT_TRUE(m.has_grip);
  EXPECT_DOUBLE_EQ(m.grip, 0.25);
  ASSERT_EQ(decode(R"({"seq":1,"t":0,"q":[0,0,0,0,0,0,0]})", m), tr::DecodeError::None);  // still optional
  EXPECT_FALSE(m.has_grip);
  ASSERT_EQ(decode(R"({"grip":1,"seq":1,"t":0,"q":[0],"units":"deg"})", m), tr::DecodeError::None);
  EXPECT_DOUBLE_EQ(m.grip, 1.0);  // not scaled by the angle unit
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[0],"grip":1.5})", m), tr::DecodeError::OutOfRange);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[0],"grip":-0.01})", m), tr::DecodeError::OutOfRange);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[0],"grip":NaN})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[0],"grip":"open"})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[0],"grip":0.5,"grip":0.5})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"type":"clutch","grip":0.5})", m), tr::DecodeError::Malformed);
  // The encoder writes it, the decoder reads it back.
  char buf[256];
  const double q[7] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  const std::size_t n = tr::encodeJsonAngles(3, 0.5, q, buf, 0.75);
  ASSERT_GT(n, 0u);
  ASSERT_EQ(decode(std::string(buf, n), m), tr::DecodeError::None) << std::string(buf, n);
  EXPECT_DOUBLE_EQ(m.grip, 0.75);
}

TEST(GripProtocol, BinaryGripFlagIsParsedAndValidated) {
  tr::InputMessage m;
  auto b = binary(0.4);
  EXPECT_EQ(b.size(), tr::kBinaryHeaderBytes + 7 * 8 + 8);
  ASSERT_EQ(tr::decodeInput(b, m), tr::DecodeError::None);
  EXPECT_TRUE(m.has_grip);
  EXPECT_DOUBLE_EQ(m.grip, 0.4);
  EXPECT_DOUBLE_EQ(m.q[6], 0.7);
  b = binary(-1.0);  // without: the old form, byte for byte
  EXPECT_EQ(b.size(), tr::kBinaryHeaderBytes + 7 * 8);
  ASSERT_EQ(tr::decodeInput(b, m), tr::DecodeError::None);
  EXPECT_FALSE(m.has_grip);
  EXPECT_EQ(tr::decodeInput(binary(std::numeric_limits<double>::quiet_NaN()), m), tr::DecodeError::NotFinite);
  EXPECT_EQ(tr::decodeInput(binary(std::numeric_limits<double>::infinity()), m), tr::DecodeError::NotFinite);
  EXPECT_EQ(tr::decodeInput(binary(1.0000001), m), tr::DecodeError::OutOfRange);
  EXPECT_EQ(tr::decodeInput(binary(0.5, 4), m), tr::DecodeError::Truncated);  // flag set, value cut short
  b = binary(0.5);
  b[6] = 0;  // flag cleared, the value still there: one f64 too many
  EXPECT_EQ(tr::decodeInput(b, m), tr::DecodeError::Malformed);
  b = binary(0.5);
  b[6] = 4;  // an unknown flag
  EXPECT_EQ(tr::decodeInput(b, m), tr::DecodeError::Malformed);
}

TEST(GripPipeline, FollowsTheApertureHoldsWithoutItAndWhenClutched) {
  cy::TeleopConfig c;
  c.robot = "lingxi5";
  cy::TeleopPipeline p(c);
  ASSERT_TRUE(p.gripper().present());
  const tmg::GripperSpec& s = p.gripper().spec();
  EXPECT_EQ(s.joint, "gripper_finger");
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  const teleomap::human::ArmAngles q = teleomap::human::ArmAngles::Zero();
  const double dt = 0.002;
  cy::PipelineStatus st = p.step(q, 0, dt, cmd);
  EXPECT_EQ(st.grip.mode, tmg::GripMode::HoldNoSource);  // nobody gave an aperture yet
  EXPECT_DOUBLE_EQ(st.grip.command, s.initial);
  p.setAperture(0.0);
  for (int i = 0; i < 1000; ++i) st = p.step(q, i * dt, dt, cmd);
  EXPECT_EQ(st.grip.mode, tmg::GripMode::Follow);
  EXPECT_NEAR(st.grip.command, s.closed, 1e-12);
  p.setClutch(true);
  p.setAperture(1.0);
  for (int i = 0; i < 200; ++i) st = p.step(q, i * dt, dt, cmd);
  EXPECT_EQ(st.grip.mode, tmg::GripMode::HoldClutch);
  EXPECT_NEAR(st.grip.command, s.closed, 1e-12);
  p.setClutch(false);
  for (int i = 0; i < 1000; ++i) st = p.step(q, i * dt, dt, cmd);
  EXPECT_NEAR(st.grip.command, s.open, 1e-12);
  p.setAperture(std::numeric_limits<double>::quiet_NaN());
  st = p.step(q, 0, dt, cmd);
  EXPECT_EQ(st.grip.mode, tmg::GripMode::HoldNoSource);
  EXPECT_NEAR(st.grip.command, s.open, 1e-12);
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(cmd.size());
  EXPECT_EQ(p.guard(still, still, 0, dt, cmd).grip.mode, tmg::GripMode::HoldStopped);  // the watchdog's stop ramp
}

TEST(GripLoop, ReplayedApertureReachesTheCommandAndTheLog) {
  // A 1.2 s recording whose aperture closes (0) then opens (1); the loop replays it at 200 Hz.
  teleomap::human::MotionClip clip;
  clip.name = "grip";
  clip.rate = 100;
  for (int i = 0; i < 120; ++i) {
    clip.time.push_back(i * 0.01);
    clip.q.push_back(teleomap::human::ArmAngles::Zero());
    clip.grip.push_back(i < 60 ? 0.0 : 1.0);
  }
  cy::TeleopConfig tc;
  tc.robot = "lingxi5";
  cy::TeleopPipeline p(tc);
  const auto log = std::filesystem::temp_directory_path() / "teleomap_test_grip_loop.csv";
  tr::UdpSocket robot;
  robot.bind({"127.0.0.1", 0});
  tr::ServeConfig sc;
  sc.rate = 200;
  sc.replay = &clip;
  sc.log_path = log.string();
  sc.send_to = tr::Endpoint{"127.0.0.1", robot.boundPort()};
  sc.input_limits.lower.assign(7, -3.2);
  sc.input_limits.upper.assign(7, 3.2);
  sc.duration = 3.0;
  tr::ControlLoop loop(sc, p);
  std::atomic<bool> stop{false};
  loop.run(stop);
  // The command datagrams carry the gripper.
  std::uint8_t buf[8192];
  sockaddr_in from{};
  bool trunc = false;
  long n;
  int with_grip = 0, datagrams = 0;
  while ((n = robot.receive(buf, from, trunc)) >= 0) {
    const std::string d(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
    ++datagrams;
    with_grip += d.find("\"grip\":") != std::string::npos && d.find("\"grip_mode\":\"") != std::string::npos;
  }
  EXPECT_GT(datagrams, 100);
  EXPECT_EQ(with_grip, datagrams);
  // The log: grip columns; closed at the end of the first half, open at the end.
  std::ifstream in(log);
  std::string line, header;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    header = line;
    break;
  }
  EXPECT_NE(header.find(",grip,grip_mode,aperture"), std::string::npos) << header;
  // The columns by name (the map columns follow them).
  std::vector<std::string> names;
  {
    std::stringstream hs(header);
    std::string name;
    while (std::getline(hs, name, ',')) names.push_back(name);
  }
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t grip_col = column("grip"), mode_col = column("grip_mode");
  ASSERT_LT(mode_col, names.size());
  double min_grip = 1e9, last_grip = -1;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    ASSERT_EQ(cells.size(), names.size());
    const std::string& mode = cells[mode_col];
    if (mode == "follow" || mode == "engaging") {
      const double g = std::stod(cells[grip_col]);
      ASSERT_GE(g, 0.0);
      ASSERT_LE(g, 0.04);
      min_grip = std::min(min_grip, g);
      last_grip = g;
    }
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_NEAR(min_grip, 0.0, 1e-9);   // it closed
  EXPECT_NEAR(last_grip, 0.04, 1e-9);  // and opened again
  // `teleomap report LOG` reads the columns back.
  const teleomap::sim::SimResult r = teleomap::sim::readServeLog(log, "lingxi5");
  EXPECT_EQ(r.gripper.joint, "gripper_finger");
  ASSERT_FALSE(r.status.empty());
  EXPECT_NEAR(r.status.back().grip.command, 0.04, 1e-9);
  std::filesystem::remove(log);
}
