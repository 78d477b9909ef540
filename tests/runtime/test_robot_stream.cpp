// The robot stream (issue 13 item 1; docs/runtime.md, "Robot stream"): decoding of both forms and
// their damage, and the loop over loopback UDP: the measured pose and the real readings reach the
// safety layer, alarms follow real readings, loss of the stream holds or stops the slave, bad
// robot datagrams are counted and ignored, the cycle allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/alloc_counter.hpp"
#include "support/loop_fixtures.hpp"
#include "support/processes.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/runtime/session.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
using namespace std::chrono_literals;

namespace {

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

tr::RobotMessage sample() {
  tr::RobotMessage m;
  m.seq = 7;
  m.t = 1.25;
  m.nq = 5;
  for (std::size_t j = 0; j < 5; ++j) m.q[j] = 0.1 * static_cast<double>(j) - 0.2;
  m.has_velocity = true;
  for (std::size_t j = 0; j < 5; ++j) m.qd[j] = -0.01 * static_cast<double>(j);
  m.first_sensor = 3;
  m.n_sensors = 4;
  m.distance[0] = 0.25;
  m.distance[1] = tr::kNothingInRange;
  m.distance[2] = 0.0;
  m.distance[3] = 0.5;
  return m;
}

void expectSame(const tr::RobotMessage& a, const tr::RobotMessage& b, double tol) {
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_DOUBLE_EQ(a.t, b.t);
  ASSERT_EQ(a.nq, b.nq);
  EXPECT_EQ(a.has_velocity, b.has_velocity);
  for (std::size_t j = 0; j < a.nq; ++j) {
    EXPECT_DOUBLE_EQ(a.q[j], b.q[j]);
    if (a.has_velocity) {
      EXPECT_DOUBLE_EQ(a.qd[j], b.qd[j]);
    }
  }
  EXPECT_EQ(a.first_sensor, b.first_sensor);
  ASSERT_EQ(a.n_sensors, b.n_sensors);
  for (std::size_t i = 0; i < a.n_sensors; ++i) {
    if (std::isinf(a.distance[i])) {
      EXPECT_TRUE(std::isinf(b.distance[i]) && b.distance[i] > 0);
    } else {
      EXPECT_NEAR(a.distance[i], b.distance[i], tol);
    }
  }
}

TEST(RobotProtocol, BothFormsRoundTrip) {
  const tr::RobotMessage m = sample();
  char json[2048];
  const std::size_t nj = tr::encodeRobotStateJson(m, json);
  ASSERT_GT(nj, 0u);
  tr::RobotMessage d;
  ASSERT_EQ(tr::decodeRobotState({reinterpret_cast<std::uint8_t*>(json), nj}, d), tr::DecodeError::None)
      << std::string(json, nj);
  expectSame(m, d, 0.0);
  EXPECT_NE(std::string(json, nj).find("null"), std::string::npos);  // nothing in range
  std::uint8_t bin[2048];
  const std::size_t nb = tr::encodeRobotStateBinary(m, bin);
  ASSERT_EQ(nb, tr::kRobotHeaderBytes + 8u * 10 + 4u * 4);
  ASSERT_EQ(tr::decodeRobotState({bin, nb}, d), tr::DecodeError::None);
  expectSame(m, d, 1e-7);  // float32 distances
  // A readings-only datagram and a pose-only one.
  ASSERT_EQ(tr::decodeRobotState(bytesOf(R"({"seq":1,"t":0,"prox":[0.1,null]})"), d), tr::DecodeError::None);
  EXPECT_EQ(d.nq, 0);
  EXPECT_EQ(d.n_sensors, 2);
  ASSERT_EQ(tr::decodeRobotState(bytesOf(R"({"type":"state","seq":1,"t":0,"q":[0.1,0.2]})"), d), tr::DecodeError::None);
  EXPECT_EQ(d.nq, 2);
  EXPECT_FALSE(d.has_velocity);
  ASSERT_EQ(tr::decodeRobotState(bytesOf(R"({"type":"hello","nonce":"00112233445566778899aabbccddeeff"})"), d),
            tr::DecodeError::None);
  EXPECT_EQ(d.kind, tr::RobotMessageKind::Hello);
  EXPECT_EQ(d.nonce[15], 0xff);
}

TEST(RobotProtocol, DamageIsRejectedWithAReason) {
  tr::RobotMessage d;
  auto dec = [&](const std::string& s) { return tr::decodeRobotState(bytesOf(s), d); };
  EXPECT_EQ(dec(""), tr::DecodeError::Empty);
  EXPECT_EQ(dec("xyz"), tr::DecodeError::BadMagic);
  EXPECT_EQ(dec(R"({"seq":1,"t":0})"), tr::DecodeError::Malformed);                        // nothing in it
  EXPECT_EQ(dec(R"({"seq":3,"t":1.,"prox":[ ]})"), tr::DecodeError::Malformed);            // nor here (fuzz_robot_datagram)
  EXPECT_EQ(dec(R"({"seq":1,"q":[0]})"), tr::DecodeError::Malformed);                      // no t
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"q":[0,1],"qd":[0]})"), tr::DecodeError::Malformed);     // qd count
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"prox":[-0.1]})"), tr::DecodeError::NotFinite);          // negative distance
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"q":[NaN]})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"q":[1e999]})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"prox":[0.1],"prox_from":511})"), tr::DecodeError::None);
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"prox":[0.1,0.2],"prox_from":511})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"q":[0],"extra":1})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(R"({"type":"hello","nonce":"00112233445566778899aabbccddeeff","seq":1})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(R"({"seq":1,"t":0,"q":[0],"nonce":"00112233445566778899aabbccddeeff"})"), tr::DecodeError::Malformed);
  EXPECT_EQ(dec(std::string(5000, '{')), tr::DecodeError::Oversized);
  const tr::RobotMessage m = sample();
  std::uint8_t bin[2048];
  const std::size_t nb = tr::encodeRobotStateBinary(m, bin);
  EXPECT_EQ(tr::decodeRobotState({bin, nb - 1}, d), tr::DecodeError::Truncated);
  EXPECT_EQ(tr::decodeRobotState({bin, 20}, d), tr::DecodeError::Truncated);
  std::uint8_t longer[2048];
  std::memcpy(longer, bin, nb);
  EXPECT_EQ(tr::decodeRobotState({longer, nb + 1}, d), tr::DecodeError::Malformed);
  std::uint8_t bad[2048];
  std::memcpy(bad, bin, nb);
  bad[4] = 2;
  EXPECT_EQ(tr::decodeRobotState({bad, nb}, d), tr::DecodeError::BadVersion);
  std::memcpy(bad, bin, nb);
  bad[28] = 1;  // reserved
  EXPECT_EQ(tr::decodeRobotState({bad, nb}, d), tr::DecodeError::Malformed);
  std::memcpy(bad, bin, nb);
  const float nan = std::nanf("");
  std::memcpy(bad + nb - 4, &nan, 4);
  EXPECT_EQ(tr::decodeRobotState({bad, nb}, d), tr::DecodeError::NotFinite);
}

TEST(RobotProtocol, RandomBytesNeverCrashAndDecodingAllocatesNothing) {
  std::mt19937_64 rng(3);
  const tr::RobotMessage m = sample();
  std::uint8_t bin[2048];
  const std::size_t nb = tr::encodeRobotStateBinary(m, bin);
  tr::RobotMessage d;
  std::size_t accepted = 0;
  teleomap::test::AllocationCounter counter;
  for (int i = 0; i < 50000; ++i) {
    std::uint8_t buf[2048];
    std::memcpy(buf, bin, nb);
    const std::size_t flips = 1 + rng() % 4;
    for (std::size_t k = 0; k < flips; ++k) buf[rng() % nb] = static_cast<std::uint8_t>(rng());
    const std::size_t len = rng() % 3 == 0 ? rng() % (nb + 8) : nb;
    if (tr::decodeRobotState({buf, len}, d) == tr::DecodeError::None) {
      ++accepted;
      ASSERT_LE(d.nq, tr::kMaxRobotJoints);
      ASSERT_LE(static_cast<std::size_t>(d.first_sensor) + d.n_sensors, tr::kMaxSensors);
      for (std::size_t j = 0; j < d.nq; ++j) ASSERT_TRUE(std::isfinite(d.q[j]));
      for (std::size_t k = 0; k < d.n_sensors; ++k) ASSERT_TRUE(d.distance[k] >= 0.0);
    }
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(accepted, 0u);  // flips inside the values decode to other valid values
}

// Records what the loop hands to the pipeline; the slave follows the master's first joints.
class SpyPipeline : public cy::CyclePipeline {
 public:
  explicit SpyPipeline(int sensors = 10)
      : lower_(Eigen::VectorXd::Constant(3, -1.0)), upper_(Eigen::VectorXd::Constant(3, 1.0)), sensors_(sensors) {}
  int slaveDof() const override { return 3; }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  int numSensors() const override { return sensors_; }  // 0: no safety layer (serve --no-safety)
  void engage(const Eigen::VectorXd& q) override {
    ++engagements;
    engaged_from0 = q[0];
  }
  void setClutch(bool) override {}
  void setFeedback(std::span<const double> q, std::span<const teleomap::safety::Reading> r) override {
    measured_size = static_cast<int>(q.size());
    if (!q.empty()) measured0 = q[0];
    readings_size = static_cast<int>(r.size());
    if (r.size() > 4) {
      reading4 = r[4].valid ? r[4].distance : -1.0;
    }
  }
  cy::PipelineStatus step(const teleomap::human::ArmAngles& q, double, double dt,
                          Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    for (int j = 0; j < 3; ++j) cmd[j] += std::clamp(std::clamp(q[j], -1.0, 1.0) - cmd[j], -2.0 * dt, 2.0 * dt);
    ++steps;
    return {};
  }
  std::atomic<int> engagements{0}, steps{0}, measured_size{0}, readings_size{0};
  std::atomic<double> measured0{0.0}, reading4{-2.0}, engaged_from0{0.0};

 private:
  Eigen::VectorXd lower_, upper_;
  int sensors_ = 10;
};

struct Robot {
  tr::SessionClient client;
  tr::UdpSocket socket;
  sockaddr_in server{};
  explicit Robot(std::optional<tr::AuthKey> key, std::uint16_t port)
      : client(key), server(tr::toSockaddr({"127.0.0.1", port})) {}
  void send(tr::RobotMessage m, bool binary = false) {
    m.seq = client.nextSeq();
    m.t = tr::monotonicSeconds();
    std::uint8_t buf[4096], sealed[4200];
    const std::size_t n = binary ? tr::encodeRobotStateBinary(m, buf)
                                 : tr::encodeRobotStateJson(m, {reinterpret_cast<char*>(buf), sizeof buf});
    socket.send({sealed, client.seal({buf, n}, sealed)}, server);
  }
};

tr::RobotMessage pose3(double a, double reading4 = 0.3) {
  tr::RobotMessage m;
  m.nq = 3;
  m.q = {a, 0, 0};
  m.n_sensors = 10;
  for (std::size_t i = 0; i < 10; ++i) m.distance[i] = tr::kNothingInRange;
  m.distance[4] = reading4;
  return m;
}

struct RobotHarness {
  SpyPipeline pipeline;
  tr::UdpSocket commands;
  std::unique_ptr<tr::ControlLoop> loop;
  std::atomic<bool> stop{false};
  std::thread thread;
  tr::UdpSocket suit;
  sockaddr_in server{};
  std::uint64_t seq = 0;
  RobotHarness(std::optional<tr::AuthKey> key, tr::RobotLossPolicy policy, int sensors = 10) : pipeline(sensors) {
    commands.bind({"127.0.0.1", 0});
    tr::ServeConfig c;
    c.listen = {"127.0.0.1", 0};
    c.send_to = tr::Endpoint{"127.0.0.1", commands.boundPort()};
    c.input_limits.lower.assign(7, -2.0);
    c.input_limits.upper.assign(7, 2.0);
    c.robot_listen = tr::Endpoint{"127.0.0.1", 0};
    c.on_robot_loss = policy;
    c.key = key;
    loop = std::make_unique<tr::ControlLoop>(c, pipeline);
    server = tr::toSockaddr({"127.0.0.1", loop->listenPort()});
    thread = std::thread([this] { loop->run(stop); });
  }
  ~RobotHarness() { finish(); }
  void finish() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  void angles(double a) {  // unkeyed operator (the operator's sessions are tested elsewhere)
    char buf[512];
    const double q[7] = {a, 0, 0, 0, 0, 0, 0};
    const std::size_t n = tr::encodeJsonAngles(++seq, tr::monotonicSeconds(), q, buf);
    suit.send({reinterpret_cast<std::uint8_t*>(buf), n}, server);
  }
  std::string lastCommand() {
    std::string last;
    std::uint8_t buf[8192];
    sockaddr_in from{};
    bool trunc = false;
    long n;
    while ((n = commands.receive(buf, from, trunc)) >= 0) last.assign(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
    return last;
  }
};

// Without the robot the slave does not engage; with it, it starts from the measured pose, the
// pipeline gets the pose and the readings; when the robot goes quiet the command holds.
TEST(RobotStream, FeedbackReachesThePipelineAndLossHolds) {
  RobotHarness h(std::nullopt, tr::RobotLossPolicy::Hold);
  for (int i = 0; i < 20; ++i) {
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(h.pipeline.engagements.load(), 0) << "engaged without the robot stream";
  Robot robot(std::nullopt, h.loop->robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  for (int i = 0; i < 40; ++i) {
    robot.send(pose3(-0.4, 0.12), i % 2 == 0);
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(h.pipeline.engagements.load(), 1);
  EXPECT_NEAR(h.pipeline.engaged_from0.load(), -0.4, 1e-12);  // from where the arm is
  EXPECT_EQ(h.pipeline.measured_size.load(), 3);
  EXPECT_NEAR(h.pipeline.measured0.load(), -0.4, 1e-12);
  EXPECT_EQ(h.pipeline.readings_size.load(), 10);
  EXPECT_NEAR(h.pipeline.reading4.load(), 0.12, 1e-6);
  EXPECT_NE(h.lastCommand().find("\"state\":\"active\""), std::string::npos);
  // The robot goes quiet while the operator goes on: the command holds after the timeout.
  for (int i = 0; i < 40; ++i) {
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  const std::string held = h.lastCommand();
  EXPECT_NE(held.find("robot_lost_holding"), std::string::npos) << held;
  EXPECT_EQ(h.pipeline.readings_size.load(), 10);
  EXPECT_LT(h.pipeline.reading4.load(), 0.0) << "a reading older than the timeout was used";
  EXPECT_EQ(h.pipeline.measured_size.load(), 0);
  const int steps = h.pipeline.steps.load();
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(h.pipeline.steps.load(), steps);  // holding: no mapping
  // Back: a new engage ramp, tracking again.
  for (int i = 0; i < 40; ++i) {
    robot.send(pose3(0.0), false);
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(h.pipeline.engagements.load(), 2);
  EXPECT_NE(h.lastCommand().find("\"state\":\"active\""), std::string::npos);
  h.finish();
  EXPECT_EQ(h.loop->summary().robot_losses, 1u);
  EXPECT_GT(h.loop->summary().robot.accepted(), 60u);
  EXPECT_EQ(h.loop->summary().limit_violations, 0u);
}

// Issue 22, item 5: `serve --no-safety --robot-listen`. Without a safety layer there is no rig: the
// robot's readings are ignored (counted), never a reason to refuse its state; and nothing is
// commanded before the robot's state was accepted (before the fix every state was refused
// `out_of_range` and serve commanded --initial-slave to the robot while `waiting`).
TEST(RobotStream, WithoutASafetyLayerTheStateIsTakenAndNothingIsCommandedBeforeIt) {
  RobotHarness h(std::nullopt, tr::RobotLossPolicy::Hold, 0);
  for (int i = 0; i < 40; ++i) {
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(h.lastCommand(), "") << "a command went to a robot whose state was never accepted";
  Robot robot(std::nullopt, h.loop->robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  EXPECT_EQ(h.lastCommand(), "") << "a command before the first state";
  for (int i = 0; i < 40; ++i) {
    robot.send(pose3(-0.4, 0.12), i % 2 == 0);  // with its 10 readings
    h.angles(0.8);
    std::this_thread::sleep_for(5ms);
  }
  const std::string cmd = h.lastCommand();
  EXPECT_NE(cmd.find("\"state\":\"active\""), std::string::npos) << cmd;
  EXPECT_EQ(h.pipeline.engagements.load(), 1);
  EXPECT_NEAR(h.pipeline.engaged_from0.load(), -0.4, 1e-12);  // from where the arm is
  h.finish();
  const auto& s = h.loop->summary();
  EXPECT_GT(s.robot.accepted(), 30u);
  EXPECT_EQ(s.robot.by_verdict[static_cast<std::size_t>(tr::Verdict::OutOfRange)], 0u);
  EXPECT_EQ(s.robot_readings, 0u);
  EXPECT_EQ(s.robot_readings_ignored, 10u * s.robot.accepted());
}

TEST(RobotStream, LossStopsWithTheStopRamp) {
  RobotHarness h(std::nullopt, tr::RobotLossPolicy::Stop);
  Robot robot(std::nullopt, h.loop->robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  for (int i = 0; i < 30; ++i) {
    robot.send(pose3(0.0));
    h.angles(1.0);  // the slave moves at 2 rad/s towards 1
    std::this_thread::sleep_for(5ms);
  }
  bool saw_stopping = false;
  for (int i = 0; i < 200 && !saw_stopping; ++i) {
    h.angles(1.0);
    saw_stopping = h.lastCommand().find("robot_lost_stopping") != std::string::npos;
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_TRUE(saw_stopping);
  // 2 rad/s at 3 rad/s^2: at rest after 0.67 s of cycles (longer in wall time when cycles are
  // skipped on a loaded machine: the ramp counts periods).
  std::this_thread::sleep_for(1500ms);
  const std::string last = h.lastCommand();
  EXPECT_NE(last.find("robot_lost_holding"), std::string::npos) << last;
  h.finish();
  EXPECT_EQ(h.loop->summary().robot_losses, 1u);
}

TEST(RobotStream, BadRobotDatagramsAreCountedAndIgnored) {
  tr::AuthKey key{};
  key.fill(0x33);
  RobotHarness h(key, tr::RobotLossPolicy::Hold);
  Robot robot(key, h.loop->robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  robot.send(pose3(0.1));
  std::this_thread::sleep_for(20ms);
  tr::RobotMessage wrong = pose3(0.1);
  wrong.nq = 4;  // the slave has 3 joints
  robot.send(wrong);
  tr::RobotMessage far = pose3(3.0);  // beyond the limits by more than the margin
  robot.send(far);
  tr::RobotMessage ids = pose3(0.1);
  ids.first_sensor = 5;  // ids 5..14: the rig has 10 sensors
  robot.send(ids);
  std::uint8_t junk[64];
  for (auto& b : junk) b = 0x7b;
  robot.socket.send({junk, sizeof junk}, robot.server);  // no valid tag
  // Unsigned, and tagged with the pre-shared key only (no session).
  char json[2048];
  tr::RobotMessage plain = pose3(0.1);
  plain.seq = 1000;
  plain.t = tr::monotonicSeconds();
  const std::size_t n = tr::encodeRobotStateJson(plain, json);
  robot.socket.send({reinterpret_cast<std::uint8_t*>(json), n}, robot.server);
  std::uint8_t psk_signed[2200];
  const tr::Authenticator psk(key);
  robot.socket.send({psk_signed, psk.sign({reinterpret_cast<std::uint8_t*>(json), n}, psk_signed)}, robot.server);
  // A recorded datagram replayed.
  std::uint8_t buf[4096], sealed[4200];
  tr::RobotMessage rec = pose3(0.1);
  rec.seq = robot.client.nextSeq();
  rec.t = tr::monotonicSeconds();
  const std::size_t nr = robot.client.seal({buf, tr::encodeRobotStateBinary(rec, buf)}, sealed);
  for (int i = 0; i < 3; ++i) robot.socket.send({sealed, nr}, robot.server);
  std::this_thread::sleep_for(50ms);
  // The status reports the robot stream.
  tr::SessionClient op(key);
  tr::UdpSocket asker;
  ASSERT_TRUE(op.handshake(asker, h.server, 2.0));
  const std::string req = "{\"type\":\"status\",\"seq\":" + std::to_string(op.nextSeq()) + "}";
  asker.send({sealed, op.seal(bytesOf(req), sealed)}, h.server);
  ASSERT_TRUE(asker.waitReadable(1.0));
  sockaddr_in from{};
  bool trunc = false;
  const long got = asker.receive(buf, from, trunc);
  ASSERT_GT(got, 0);
  std::span<const std::uint8_t> payload;
  ASSERT_TRUE(op.open({buf, static_cast<std::size_t>(got)}, payload));
  const std::string status(reinterpret_cast<const char*>(payload.data()), payload.size());
  EXPECT_NE(status.find("\"robot\":{\"link\":"), std::string::npos) << status;
  h.finish();
  const auto& r = h.loop->summary().robot;
  auto at = [&](tr::Verdict v) { return r.by_verdict[static_cast<std::size_t>(v)]; };
  EXPECT_EQ(r.accepted(), 2u);  // the first, and the recorded one once
  EXPECT_EQ(at(tr::Verdict::WrongCount), 1u);
  EXPECT_EQ(at(tr::Verdict::OutOfRange), 2u);
  EXPECT_EQ(at(tr::Verdict::BadAuth), 2u);
  EXPECT_EQ(at(tr::Verdict::NoSession), 1u);
  EXPECT_EQ(at(tr::Verdict::Duplicate), 2u);
  EXPECT_EQ(h.loop->summary().robot_sessions, 1u);
}

// Issue 13's load target: 20,000 datagrams/s on each stream with garbage mixed in: the loop keeps
// cycling, no command leaves the limits, nothing is lost from the log.
TEST(RobotStream, FloodOnBothStreamsWithGarbage) {
  SpyPipeline pipeline;
  tr::UdpSocket commands;
  commands.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", commands.boundPort()};
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  c.robot_listen = tr::Endpoint{"127.0.0.1", 0};
  c.log_path = (std::filesystem::temp_directory_path() / ("teleomap_flood_" + std::to_string(::getpid()) + ".csv")).string();
  tr::ControlLoop loop(c, pipeline);
  std::atomic<bool> stop{false};
  std::thread run([&] { loop.run(stop); });
  const sockaddr_in op = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  Robot robot(std::nullopt, loop.robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  tr::UdpSocket suit;
  std::mt19937_64 rng(11);
  std::uint64_t seq = 0, sent = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < 1s) {
    for (int i = 0; i < 20; ++i) {  // 20 per millisecond on each stream
      char buf[512];
      const double q[7] = {0.9 * std::sin(static_cast<double>(seq) * 1e-3), 0, 0, 0, 0, 0, 0};
      const std::size_t n = tr::encodeJsonAngles(++seq, tr::monotonicSeconds(), q, buf);
      suit.send({reinterpret_cast<std::uint8_t*>(buf), n}, op);
      robot.send(pose3(0.1 * std::sin(static_cast<double>(seq) * 1e-3)), i % 2 == 0);
      sent += 2;
    }
    for (int g = 0; g < 2; ++g) {
      std::uint8_t junk[300];
      const std::size_t len = rng() % sizeof junk;
      for (std::size_t k = 0; k < len; ++k) junk[k] = static_cast<std::uint8_t>(rng());
      suit.send({junk, len}, g == 0 ? op : robot.server);
    }
    std::this_thread::sleep_for(1ms);
  }
  stop = true;
  run.join();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& s = loop.summary();
  EXPECT_GT(static_cast<double>(s.stats.cycles), 0.5 * 500 * elapsed);
  EXPECT_GT(s.input.accepted() + s.robot.accepted(), sent / 2);
  EXPECT_GT(s.robot.accepted(), 1000u);
  EXPECT_EQ(s.limit_violations, 0u);
  EXPECT_EQ(s.log_dropped, 0u);
  std::ifstream log(c.log_path);
  std::size_t rows = 0;
  std::string line;
  while (std::getline(log, line)) rows += !line.empty() && line[0] != '#' && line[0] != 't';
  EXPECT_EQ(rows, s.stats.cycles);  // every cycle logged
  std::filesystem::remove(c.log_path);
}

// The real pipeline: real readings raise the alarms (no scene), and the cycle, with both streams
// sessioned and a full rig's readings arriving, allocates nothing; nor when the readings stop (the
// rig blind) and then the robot is lost (the stop ramp through the safety filter).
TEST(RobotStream, RealReadingsRaiseAlarmsAndTheCycleAllocatesNothing) {
  cy::TeleopPipeline pipeline(cy::TeleopConfig{});
  const int ns = pipeline.numSensors();
  ASSERT_GT(ns, 10);
  tr::UdpSocket commands;
  commands.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", commands.boundPort()};
  c.input_limits.lower.assign(7, -3.0);
  c.input_limits.upper.assign(7, 3.0);
  c.robot_listen = tr::Endpoint{"127.0.0.1", 0};
  tr::AuthKey key{};
  key.fill(0x44);
  c.key = key;
  c.on_robot_loss = tr::RobotLossPolicy::Stop;
  tr::ControlLoop loop(c, pipeline);
  std::atomic<bool> stop{false};
  std::thread peers([&] {
    tr::SessionClient op(key), rb(key);
    tr::UdpSocket os, rs;
    const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
    const sockaddr_in robot_server = tr::toSockaddr({"127.0.0.1", loop.robotPort()});
    if (!op.handshake(os, server, 2.0) || !rb.handshake(rs, robot_server, 2.0)) {
      stop = true;
      return;
    }
    std::uint8_t buf[4096], sealed[4200];
    for (int i = 0; i < 200; ++i) {
      const double q[7] = {0.1, 0.2 + 0.002 * i, 0.3, 1.0, 0, 0, 0};
      const std::size_t n = tr::encodeJsonAngles(op.nextSeq(), tr::monotonicSeconds(), q, {reinterpret_cast<char*>(buf), 512});
      os.send({sealed, op.seal({buf, n}, sealed)}, server);
      tr::RobotMessage m;
      m.seq = rb.nextSeq();
      m.t = tr::monotonicSeconds();
      m.nq = static_cast<std::uint8_t>(pipeline.slaveDof());
      // Readings until 100, then states without them (the rig blind), from 160 nothing (lost).
      m.n_sensors = i < 100 ? static_cast<std::uint16_t>(ns) : 0;
      for (int k = 0; k < ns; ++k) m.distance[static_cast<std::size_t>(k)] = tr::kNothingInRange;
      if (i >= 50) m.distance[static_cast<std::size_t>(ns / 2)] = 0.03;  // inside the stop margin
      const std::size_t nr = i % 2 ? tr::encodeRobotStateBinary(m, buf)
                                   : tr::encodeRobotStateJson(m, {reinterpret_cast<char*>(buf), sizeof buf});
      if (i < 160) rs.send({sealed, rb.seal({buf, nr}, sealed)}, robot_server);
      std::this_thread::sleep_for(4ms);
    }
    stop = true;
  });
  const std::size_t allocations = teleomap::test::allocationsOfCycles(loop, stop);
  peers.join();
  EXPECT_EQ(allocations, 0u);
  const auto& s = loop.summary();
  EXPECT_EQ(s.sessions, 1u);
  EXPECT_EQ(s.robot_sessions, 1u);
  EXPECT_GT(s.robot.accepted(), 80u);
  EXPECT_GT(s.robot_readings, 80u * static_cast<std::uint64_t>(ns));
  // The commands carried the alarm of the real reading (nothing is simulated here).
  std::string all;
  std::uint8_t buf[8192];
  sockaddr_in from{};
  bool trunc = false;
  long n;
  while ((n = commands.receive(buf, from, trunc)) >= 0) all.append(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
  EXPECT_NE(all.find("\"event\":\"raise\",\"sensor\":" + std::to_string(ns / 2)), std::string::npos);
  EXPECT_NE(all.find("\"safety\":\"stop\""), std::string::npos);
  EXPECT_NE(all.find("\"safety\":\"blind\""), std::string::npos);
  EXPECT_NE(all.find("\"state\":\"robot_lost_stopping\""), std::string::npos);
  EXPECT_EQ(s.robot_losses, 1u);
  EXPECT_EQ(s.limit_violations, 0u);
}

}  // namespace

namespace {

// Issue 22, item 8, in the loop: the robot goes on reporting its pose, but its rig stops sending
// readings (a bus fault). After --robot-timeout the readings are void, after the drop-out hold the
// rig is blind: the moving arm slows and stops within blind_stop_time while the operator goes on,
// every command says "safety":"blind", and the wearable gets a "blind" alarm per sensor. When the
// readings come back the arm follows again.
TEST(RobotStream, ABlindRigSlowsAndStopsTheMovingArmAndTellsTheOperator) {
  cy::TeleopConfig tc;
  tc.table = "lingxi5_table1";
  cy::TeleopPipeline pipeline(tc);
  const int ns = pipeline.numSensors(), nq = pipeline.slaveDof();
  tr::UdpSocket alarms;
  alarms.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.listen = {"127.0.0.1", 0};
  tr::UdpSocket commands;
  commands.bind({"127.0.0.1", 0});
  c.send_to = tr::Endpoint{"127.0.0.1", commands.boundPort()};
  c.alarms_to = tr::Endpoint{"127.0.0.1", alarms.boundPort()};
  const Eigen::VectorXd lo = pipeline.master().lowerLimits(), hi = pipeline.master().upperLimits();
  c.input_limits.lower.assign(lo.data(), lo.data() + lo.size());
  c.input_limits.upper.assign(hi.data(), hi.data() + hi.size());
  c.robot_listen = tr::Endpoint{"127.0.0.1", 0};
  c.robot_timeout = 0.25;  // a loaded machine's scheduling gaps are no loss here
  // ... nor a watchdog stop: its re-engage resets the filter's alarm levels, and every sensor still
  // blind raises its alarm again (a second raise of each).
  c.watchdog_timeout = 0.25;
  c.log_path = (std::filesystem::temp_directory_path() / ("teleomap_blind_" + std::to_string(::getpid()) + ".csv")).string();
  tr::ControlLoop loop(c, pipeline);
  std::atomic<bool> stop{false};
  std::thread run([&] { loop.run(stop); });
  // The operator: the kite at real time, looped.
  const teleomap::human::MotionClip clip = teleomap::io::loadMotion("kite", {});
  std::thread op([&] {
    tr::UdpSocket s;
    const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
    const double t0 = tr::monotonicSeconds();
    std::uint64_t seq = 0;
    while (!stop) {
      const double t = tr::monotonicSeconds() - t0;
      std::size_t f = 0;
      while (f + 1 < clip.size() && clip.time[f + 1] <= std::fmod(t, clip.duration())) ++f;
      char buf[512];
      const std::size_t n = tr::encodeJsonAngles(++seq, tr::monotonicSeconds(), std::span<const double>(clip.q[f].data(), 7), buf);
      s.send({reinterpret_cast<std::uint8_t*>(buf), n}, server);
      std::this_thread::sleep_for(5ms);
    }
  });
  // The robot: tracks every command it takes at once; its rig sees nothing for 1 s, then sends
  // nothing from 1 s to 2.2 s (void from 1.25 s, blind 5 cycles later), then again nothing in range.
  Robot robot(std::nullopt, loop.robotPort());
  ASSERT_TRUE(robot.client.handshake(robot.socket, robot.server, 2.0));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  std::string said_blind;
  int command_alarms = 0, command_blind_raises = 0, command_alarms_omitted = 0;
  const double t0 = tr::monotonicSeconds();
  double t = 0.0;
  while ((t = tr::monotonicSeconds() - t0) < 2.8) {
    std::uint8_t buf[8192];
    sockaddr_in from{};
    bool trunc = false;
    long n;
    while ((n = commands.receive(buf, from, trunc)) >= 0) {
      std::span<const std::uint8_t> payload;
      if (!robot.client.open({buf, static_cast<std::size_t>(n)}, payload)) continue;
      const auto j = nlohmann::json::parse(payload.begin(), payload.end());
      for (int k = 0; k < nq; ++k) q[k] = j["q"][static_cast<std::size_t>(k)].get<double>();
      if (j["safety"] == "blind") said_blind = j.dump();
      for (const auto& a : j["alarms"]) {
        ++command_alarms;
        command_blind_raises += a["event"] == "raise" && a["level"] == "blind";
      }
      command_alarms_omitted += j.value("alarms_omitted", 0);
    }
    tr::RobotMessage m;
    m.nq = static_cast<std::uint8_t>(nq);
    for (int k = 0; k < nq; ++k) m.q[static_cast<std::size_t>(k)] = q[k];
    const bool rig_ok = t < 1.0 || t > 2.2;
    m.n_sensors = rig_ok ? static_cast<std::uint16_t>(ns) : 0;
    for (int k = 0; k < ns; ++k) m.distance[static_cast<std::size_t>(k)] = tr::kNothingInRange;
    robot.send(m, true);
    std::this_thread::sleep_for(2ms);
  }
  stop = true;
  op.join();
  run.join();
  EXPECT_FALSE(said_blind.empty()) << "no command said the rig was blind";
  // The wearable's alarms: a blind raise per sensor.
  int blind_alarms = 0;
  {
    std::uint8_t buf[2048];
    sockaddr_in from{};
    bool trunc = false;
    long n;
    while ((n = alarms.receive(buf, from, trunc)) >= 0) {
      const std::string a(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n));
      blind_alarms += a.find("\"event\":\"raise\",\"level\":\"blind\"") != std::string::npos;
    }
  }
  EXPECT_EQ(loop.summary().robot_losses, 0u);
  EXPECT_EQ(blind_alarms, ns) << loop.summary().watchdog_stops << " watchdog stops";
  // The commands: every one sent, whatever the alarms of its cycle (a blind raise per sensor, then
  // a clear per sensor: 2 x 189 in two cycles, more than a datagram holds; before, those two
  // commands were not sent at all, "Message too long"). What does not fit is counted.
  EXPECT_EQ(loop.summary().send_failures, 0u);
  EXPECT_GT(command_blind_raises, 0);
  EXPECT_EQ(command_alarms + command_alarms_omitted, 2 * ns)
      << command_alarms << " alarms in the commands, " << command_alarms_omitted << " omitted";
  // The log: the arm moved, went blind, slowed and stopped while the operator went on.
  const auto cells = teleomap::test::readCsvCells(c.log_path);
  std::filesystem::remove(c.log_path);
  ASSERT_GT(cells.size(), 500u);
  const std::size_t safety_col = 9 + static_cast<std::size_t>(nq);
  ASSERT_EQ(cells[0][safety_col], "safety");
  double blind_from = -1.0, blind_to = -1.0, moving_before = 0.0, moving_after = 0.0, operator_after = 0.0;
  double moving_again = 0.0;  // once the readings are back and the rig sees again
  double blind_time = 0.0;  // as the filter counts it: the loop's dt, at most four periods a cycle
  std::vector<double> prev_cmd, prev_qh;
  double prev_t = 0.0;
  for (std::size_t r = 1; r < cells.size(); ++r) {
    const double tr_ = std::stod(cells[r][0]);
    const double dt = std::min(tr_ - prev_t, 4.0 / c.rate);
    std::vector<double> cmd, qh;
    for (int k = 0; k < 4; ++k) cmd.push_back(std::stod(cells[r][9 + static_cast<std::size_t>(k)]));  // all but the roll
    for (int k = 0; k < 7; ++k) qh.push_back(std::stod(cells[r][2 + static_cast<std::size_t>(k)]));
    const bool blind = cells[r][safety_col] == "blind";
    if (blind && blind_from < 0) blind_from = tr_;
    if (blind) blind_to = tr_;
    if (blind && cells[r][1] == "active") blind_time += dt;
    if (!prev_cmd.empty() && cells[r][1] == "active") {
      double v = 0.0, w = 0.0;
      for (int k = 0; k < 4; ++k) v = std::max(v, std::abs(cmd[static_cast<std::size_t>(k)] - prev_cmd[static_cast<std::size_t>(k)]) / dt);
      for (int k = 0; k < 7; ++k) w = std::max(w, std::abs(qh[static_cast<std::size_t>(k)] - prev_qh[static_cast<std::size_t>(k)]));
      if (blind_from < 0) moving_before = std::max(moving_before, v);
      // From the end of blind_stop_time (0.4 s) on, while still blind.
      if (blind && blind_time >= 0.4 + 1e-9) {
        moving_after = std::max(moving_after, v);
        operator_after += w;
      }
      if (blind_to > 0 && !blind && cells[r][safety_col] == "free") moving_again = std::max(moving_again, v);
    }
    prev_cmd = cmd;
    prev_qh = qh;
    prev_t = tr_;
  }
  std::printf("blind rig: blind from %.3f s to %.3f s; joint speed before %.3f rad/s, after blind_stop_time %.2e rad/s "
              "(the operator moved %.3f rad meanwhile); %d blind alarms; seeing again %.3f rad/s\n",
              blind_from, blind_to, moving_before, moving_after, operator_after, blind_alarms, moving_again);
  ASSERT_GT(blind_from, 0.0);
  EXPECT_GT(blind_to - blind_from, 0.5);  // blind until the readings come back (at 2.2 s)
  EXPECT_GT(moving_before, 0.05);
  EXPECT_GT(operator_after, 0.02);  // while the operator went on
  EXPECT_LT(moving_after, 1e-6) << "the blind arm kept moving";
  EXPECT_GT(moving_again, 0.05) << "the arm did not follow again once the rig saw again";
  EXPECT_EQ(loop.summary().limit_violations, 0u);
}

}  // namespace
