// The control loop over real loopback UDP: tracking, watchdog stop and recovery, rejection of bad
// datagrams, authentication, a flood, a stream of garbage. Bounded in time, 127.0.0.1 only.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>

#include "teleomap/core/error.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/session.hpp"
#include "support/loop_fixtures.hpp"
#include <filesystem>

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
using namespace std::chrono_literals;

namespace {

// A stand-in for mapping + safety: the slave follows the first joints of the master at a bounded
// speed. The loop's own behaviour (watchdog, counting, limits) is what these tests check.
class FollowPipeline : public cy::CyclePipeline {
 public:
  FollowPipeline() : lower_(Eigen::VectorXd::Constant(3, -1.0)), upper_(Eigen::VectorXd::Constant(3, 1.0)) {}
  int slaveDof() const override { return 3; }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  void engage(const Eigen::VectorXd&) override { ++engagements; }
  void setClutch(bool on) override { clutched = on; }
  cy::PipelineStatus step(const teleomap::human::ArmAngles& q, double, double dt,
                          Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    for (int j = 0; j < 3; ++j) {
      const double target = std::clamp(q[j], -1.0, 1.0);
      cmd[j] += std::clamp(target - cmd[j], -2.0 * dt, 2.0 * dt);
    }
    ++steps;
    return {};
  }
  // A "wall" the safety layer sees at joint 0 = guard_limit: the stop ramp may not pass it.
  cy::PipelineStatus guard(const Eigen::VectorXd& step, const Eigen::VectorXd& max_step, double, double,
                          Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    for (int j = 0; j < 3; ++j) cmd[j] += std::clamp(step[j], -max_step[j], max_step[j]);
    cmd[0] = std::min(cmd[0], guard_limit.load());
    ++guards;
    return {};
  }
  std::atomic<double> guard_limit{10.0};
  std::atomic<int> guards{0};
  std::atomic<int> engagements{0};
  std::atomic<int> steps{0};
  std::atomic<bool> clutched{false};

 private:
  Eigen::VectorXd lower_, upper_;
};

tr::ServeConfig baseConfig(std::uint16_t send_port) {
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", send_port};
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  return c;
}

struct Harness {
  FollowPipeline pipeline;
  tr::UdpSocket receiver;  // plays the robot
  tr::UdpSocket sender;    // plays the suit
  std::unique_ptr<tr::ControlLoop> loop;
  std::atomic<bool> stop{false};
  std::thread thread;
  sockaddr_in server{};

  explicit Harness(std::optional<tr::AuthKey> key = std::nullopt) {
    receiver.bind({"127.0.0.1", 0});
    tr::ServeConfig c = baseConfig(receiver.boundPort());
    c.key = key;
    loop = std::make_unique<tr::ControlLoop>(c, pipeline);
    server = tr::toSockaddr({"127.0.0.1", loop->listenPort()});
    thread = std::thread([this] { loop->run(stop); });
  }
  ~Harness() { finish(); }
  void finish() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  void send(const std::string& s) {
    sender.send({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}, server);
  }
  void sendAngles(std::uint64_t seq, double t, double a) {
    char buf[512];
    const double q[7] = {a, -a, 0.5 * a, 0, 0, 0, 0};
    const std::size_t n = tr::encodeJsonAngles(seq, t, q, buf);
    send(std::string(buf, n));
  }
  // Stream valid angles at `hz` for `seconds`, starting at seq/t.
  void stream(std::uint64_t& seq, double& t, double seconds, double hz = 100, double a = 0.5) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      t = tr::monotonicSeconds() + 1000.0;  // the suit's own clock: same rate, other origin
      sendAngles(++seq, t, a);
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / hz));
    }
  }
  // Newest command the robot side has received (drains the socket).
  std::string lastCommand() {
    std::string last;
    std::uint8_t buf[8192];
    sockaddr_in from{};
    bool trunc = false;
    long n;
    while ((n = receiver.receive(buf, from, trunc)) >= 0) last.assign(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
    return last;
  }
};

TEST(ControlLoop, TracksInputAndStopsOnWatchdogThenReEngages) {
  Harness h;
  std::uint64_t seq = 0;
  double t = 100.0;
  h.stream(seq, t, 0.4);
  std::string cmd = h.lastCommand();
  EXPECT_NE(cmd.find("\"state\":\"active\""), std::string::npos) << cmd;
  EXPECT_EQ(h.pipeline.engagements.load(), 1);
  // The suit goes quiet: after the 100 ms watchdog the slave decelerates and holds.
  std::this_thread::sleep_for(400ms);
  cmd = h.lastCommand();
  EXPECT_NE(cmd.find("watchdog_holding"), std::string::npos) << cmd;
  EXPECT_EQ(h.loop->summary().watchdog_stops, 1u);
  // Fresh input: a new engage ramp, then tracking again.
  h.stream(seq, t, 0.2);
  EXPECT_EQ(h.pipeline.engagements.load(), 2);
  EXPECT_NE(h.lastCommand().find("\"state\":\"active\""), std::string::npos);
  h.finish();
  EXPECT_EQ(h.loop->summary().limit_violations, 0u);
  EXPECT_GT(h.loop->summary().commands_sent, 400u);
}

TEST(ControlLoop, RejectsAndCountsBadDatagramsAndAnswersStatus) {
  Harness h;
  std::uint64_t seq = 0;
  double t = 0.0;
  h.stream(seq, t, 0.1);
  h.send(R"({"seq":1,"t":0,"q":[0,0,0,0,0,0,0]})");                 // replayed sequence number
  h.send(R"({"seq":100000,"t":0.2,"q":[0,0,0,NaN]})");              // not JSON
  h.send(R"({"seq":100001,"t":0.2,"q":[9,0,0,0,0,0,0]})");          // out of range
  h.send(R"({"seq":100002,"t":0.2,"q":[0,0,0]})");                  // wrong count
  h.send(std::string(3000, 'x'));                                   // oversized
  h.send("TMA1");                                                   // truncated binary
  std::this_thread::sleep_for(50ms);
  tr::UdpSocket asker;
  const std::string req = R"({"type":"status"})";
  asker.send({reinterpret_cast<const std::uint8_t*>(req.data()), req.size()}, h.server);
  ASSERT_TRUE(asker.waitReadable(1.0));
  std::uint8_t buf[4096];
  sockaddr_in from{};
  bool trunc = false;
  const long n = asker.receive(buf, from, trunc);
  ASSERT_GT(n, 0);
  const std::string status(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
  EXPECT_NE(status.find("\"compute_us\""), std::string::npos) << status;
  EXPECT_NE(status.find("\"p99\""), std::string::npos) << status;
  h.finish();
  const auto& in = h.loop->summary().input;
  EXPECT_GE(in.by_verdict[static_cast<size_t>(tr::Verdict::OutOfOrder)] +
                in.by_verdict[static_cast<size_t>(tr::Verdict::Duplicate)], 1u);
  EXPECT_EQ(in.by_verdict[static_cast<size_t>(tr::Verdict::OutOfRange)], 1u);
  EXPECT_EQ(in.by_verdict[static_cast<size_t>(tr::Verdict::WrongCount)], 1u);
  EXPECT_EQ(in.by_verdict[static_cast<size_t>(tr::Verdict::Malformed)], 3u);
  EXPECT_EQ(h.loop->summary().limit_violations, 0u);
}

// A suit with a session (docs/runtime.md, "Sessions and replay"): every datagram it sends is
// kept, as an eavesdropper on the network would record it.
struct SessionSender {
  tr::SessionClient client;
  tr::UdpSocket socket;
  std::vector<std::vector<std::uint8_t>> recorded;
  explicit SessionSender(std::optional<tr::AuthKey> key) : client(key) {}
  bool open(const sockaddr_in& server) {
    // The hello as sent is recorded too (handshake() sends it; rebuild one the same way).
    std::uint8_t hello[256];
    const std::size_t n = client.hello(hello);
    recorded.emplace_back(hello, hello + n);
    socket.send({hello, n}, server);
    if (socket.waitReadable(1.0)) {
      std::uint8_t rx[2048];
      sockaddr_in from{};
      bool trunc = false;
      const long got = socket.receive(rx, from, trunc);
      if (got > 0 && client.acceptWelcome({rx, static_cast<std::size_t>(got)})) return true;
    }
    return client.handshake(socket, server, 2.0);
  }
  void sendText(const std::string& text, const sockaddr_in& server) {
    std::uint8_t buf[2048];
    const std::size_t n = client.seal({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, buf);
    recorded.emplace_back(buf, buf + n);
    socket.send({buf, n}, server);
  }
  void sendAngles(double a, const sockaddr_in& server) {
    char json[512];
    const double q[7] = {a, 0, 0, 0, 0, 0, 0};
    const std::size_t n = tr::encodeJsonAngles(client.nextSeq(), tr::monotonicSeconds(), q, json);
    sendText(std::string(json, n), server);
  }
  void sendControl(const std::string& type, const sockaddr_in& server) {
    sendText("{\"type\":\"" + type + "\",\"seq\":" + std::to_string(client.nextSeq()) + "}", server);
  }
  // Replies waiting on the socket, as received (tags included).
  std::vector<std::string> replies(double wait = 0.2) {
    std::vector<std::string> out;
    std::uint8_t rx[8192];
    sockaddr_in from{};
    bool trunc = false;
    const double until = tr::monotonicSeconds() + wait;
    while (tr::monotonicSeconds() < until) {
      if (!socket.waitReadable(until - tr::monotonicSeconds())) break;
      long n;
      while ((n = socket.receive(rx, from, trunc)) >= 0) out.emplace_back(reinterpret_cast<char*>(rx), static_cast<size_t>(n));
    }
    return out;
  }
};

std::uint64_t verdicts(const tr::ServeSummary& s, tr::Verdict v) { return s.input.by_verdict[static_cast<size_t>(v)]; }

tr::AuthKey testKey() {
  tr::AuthKey key{};
  key.fill(0x5a);
  return key;
}

TEST(Sessions, OnlyDatagramsOfTheSessionCount) {
  const tr::AuthKey key = testKey();
  Harness h(key);
  SessionSender suit(key);
  ASSERT_TRUE(suit.open(h.server));
  for (int i = 1; i <= 20; ++i) {
    suit.sendAngles(0.2, h.server);
    std::this_thread::sleep_for(5ms);
  }
  h.sender.send(suit.recorded[5], h.server);     // replayed: valid tag, old sequence number
  h.sendAngles(21, tr::monotonicSeconds(), 0.2);  // no tag
  // A legacy sender: tagged with the pre-shared key itself, not the session's key.
  const tr::Authenticator psk(key);
  char json[512];
  const double q[7] = {0.2, 0, 0, 0, 0, 0, 0};
  const std::size_t n = tr::encodeJsonAngles(1000, tr::monotonicSeconds(), q, json);
  std::uint8_t legacy[600];
  const std::size_t m = psk.sign({reinterpret_cast<const std::uint8_t*>(json), n}, legacy);
  h.sender.send({legacy, m}, h.server);
  std::this_thread::sleep_for(50ms);
  h.finish();
  const auto& s = h.loop->summary();
  EXPECT_EQ(s.input.accepted(), 20u);
  EXPECT_EQ(verdicts(s, tr::Verdict::BadAuth), 1u);
  EXPECT_EQ(verdicts(s, tr::Verdict::OutOfOrder), 1u);
  EXPECT_EQ(verdicts(s, tr::Verdict::NoSession), 1u);
  EXPECT_EQ(s.sessions, 1u);
}

// Issue 13: "a captured signed clutch can be replayed at will (tried: three replays, three
// answers)". Control messages carry the session's sequence numbers now.
TEST(Sessions, ReplayedSignedControlMessagesAreRefused) {
  const tr::AuthKey key = testKey();
  Harness h(key);
  SessionSender suit(key);
  ASSERT_TRUE(suit.open(h.server));
  suit.sendAngles(0.1, h.server);
  suit.sendControl("status", h.server);
  const std::vector<std::uint8_t> status_request = suit.recorded.back();
  EXPECT_EQ(suit.replies().size(), 1u);
  for (int i = 0; i < 3; ++i) h.sender.send(status_request, h.server);  // from anywhere
  for (int i = 0; i < 3; ++i) suit.socket.send(status_request, h.server);  // or from the suit's port
  EXPECT_EQ(suit.replies().size(), 0u) << "a replayed status request was answered";
  suit.sendControl("clutch", h.server);
  const std::vector<std::uint8_t> clutch = suit.recorded.back();
  std::this_thread::sleep_for(30ms);
  EXPECT_TRUE(h.pipeline.clutched.load());
  suit.sendControl("unclutch", h.server);
  std::this_thread::sleep_for(30ms);
  EXPECT_FALSE(h.pipeline.clutched.load());
  for (int i = 0; i < 3; ++i) h.sender.send(clutch, h.server);
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(h.pipeline.clutched.load()) << "a replayed clutch was obeyed";
  // Without a sequence number a control message is refused when a key is set.
  suit.sendText(R"({"type":"clutch"})", h.server);
  std::this_thread::sleep_for(30ms);
  EXPECT_FALSE(h.pipeline.clutched.load());
  h.finish();
  const auto& s = h.loop->summary();
  EXPECT_EQ(s.status_requests, 1u);
  EXPECT_EQ(verdicts(s, tr::Verdict::Duplicate) + verdicts(s, tr::Verdict::OutOfOrder), 9u);
  EXPECT_EQ(verdicts(s, tr::Verdict::Malformed), 1u);
}

// Issue 13: "a recorded session is accepted again after a server restart".
TEST(Sessions, RecordedSessionIsRefusedAfterServerRestart) {
  const tr::AuthKey key = testKey();
  SessionSender suit(key);
  {
    Harness first(key);
    ASSERT_TRUE(suit.open(first.server));
    for (int i = 0; i < 30; ++i) {
      suit.sendAngles(0.3, first.server);
      std::this_thread::sleep_for(3ms);
    }
    suit.sendControl("clutch", first.server);
    std::this_thread::sleep_for(30ms);
    first.finish();
    EXPECT_EQ(first.loop->summary().input.accepted(), 31u);
  }
  Harness second(key);  // the server restarted
  tr::UdpSocket attacker;
  for (const auto& d : suit.recorded) {
    attacker.send(d, second.server);  // the recorded hello too: its welcome names a new session
    std::this_thread::sleep_for(2ms);
  }
  std::this_thread::sleep_for(50ms);
  second.finish();
  const auto& s = second.loop->summary();
  EXPECT_EQ(s.input.accepted(), 0u);
  EXPECT_EQ(verdicts(s, tr::Verdict::BadAuth), suit.recorded.size() - 1);  // all but the hello
  EXPECT_EQ(second.pipeline.steps.load(), 0);
  EXPECT_FALSE(second.pipeline.clutched.load());
  EXPECT_EQ(s.sessions, 0u);  // the replayed hello's session never verified anything
}

// Issue 13: "a sender that restarts from seq 1 is locked out for good".
TEST(Sessions, RestartedSenderStartsANewSessionFromSeqOne) {
  const tr::AuthKey key = testKey();
  Harness h(key);
  SessionSender before(key);
  ASSERT_TRUE(before.open(h.server));
  for (int i = 0; i < 30; ++i) {
    before.sendAngles(0.2, h.server);
    std::this_thread::sleep_for(3ms);
  }
  SessionSender after(key);  // the suit's program restarted: sequence numbers from 1 again
  ASSERT_TRUE(after.open(h.server));
  for (int i = 0; i < 30; ++i) {
    after.sendAngles(0.2, h.server);
    std::this_thread::sleep_for(3ms);
  }
  before.sendAngles(0.2, h.server);  // the old session is over
  std::this_thread::sleep_for(50ms);
  h.finish();
  const auto& s = h.loop->summary();
  EXPECT_EQ(s.input.accepted(), 60u);
  EXPECT_EQ(verdicts(s, tr::Verdict::OutOfOrder), 0u);
  EXPECT_EQ(verdicts(s, tr::Verdict::BadAuth), 1u);
  EXPECT_EQ(s.sessions, 2u);
}

// A replayed hello opens only a pending session: the operator's session goes on.
TEST(Sessions, ReplayedHelloDoesNotCutOffTheOperator) {
  const tr::AuthKey key = testKey();
  Harness h(key);
  SessionSender suit(key);
  ASSERT_TRUE(suit.open(h.server));
  tr::UdpSocket attacker;
  for (int i = 0; i < 30; ++i) {
    suit.sendAngles(0.2, h.server);
    if (i % 5 == 0) attacker.send(suit.recorded.front(), h.server);
    std::this_thread::sleep_for(3ms);
  }
  std::this_thread::sleep_for(50ms);
  h.finish();
  EXPECT_EQ(h.loop->summary().input.accepted(), 30u);
  EXPECT_EQ(h.loop->summary().sessions, 1u);
}

// Issue 13: "status replies are not signed". The reply is tagged with the session key and echoes
// the request's sequence number; an unsigned or altered reply, or one from another session, is
// refused by the sender.
TEST(Sessions, StatusRepliesAreSignedAndEchoTheRequest) {
  const tr::AuthKey key = testKey();
  Harness h(key);
  SessionSender suit(key);
  ASSERT_TRUE(suit.open(h.server));
  suit.sendControl("status", h.server);
  const std::uint64_t asked = suit.client.nextSeq() - 1;  // the request's number
  const auto replies = suit.replies();
  ASSERT_EQ(replies.size(), 1u);
  const std::string& reply = replies[0];
  std::span<const std::uint8_t> payload;
  const auto bytes = [](const std::string& s) {
    return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  ASSERT_TRUE(suit.client.open(bytes(reply), payload));
  const std::string text(reinterpret_cast<const char*>(payload.data()), payload.size());
  EXPECT_NE(text.find("\"seq\":" + std::to_string(asked) + ","), std::string::npos) << text;
  // Unsigned: the bare JSON a forger would send.
  EXPECT_FALSE(suit.client.open(bytes(text), payload));
  std::string altered = reply;
  altered[10] ^= 1;
  EXPECT_FALSE(suit.client.open(bytes(altered), payload));
  SessionSender other(key);  // a reply from another session (e.g. recorded earlier)
  ASSERT_TRUE(other.open(h.server));
  EXPECT_FALSE(other.client.open(bytes(reply), payload));
  // Signed with the pre-shared key instead of the session key: refused as well.
  const tr::Authenticator psk(key);
  std::uint8_t psk_signed[4200];
  const std::size_t n = psk.sign(bytes(text), psk_signed);
  EXPECT_FALSE(suit.client.open({psk_signed, n}, payload));
}

TEST(ControlLoop, FloodAndGarbageDoNotStopTheLoop) {
  Harness h;
  std::mt19937_64 rng(1);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t seq = 0;
  double t = 0.0;
  int sent = 0;
  // 20,000 valid datagrams per second for one second, with random bytes mixed in.
  while (std::chrono::steady_clock::now() - start < 1s) {
    for (int i = 0; i < 20; ++i) {
      t = tr::monotonicSeconds();
      h.sendAngles(++seq, t, 0.3);
      ++sent;
    }
    std::uint8_t junk[200];
    const std::size_t len = rng() % sizeof junk;
    for (std::size_t k = 0; k < len; ++k) junk[k] = static_cast<std::uint8_t>(rng());
    h.sender.send({junk, len}, h.server);
    std::this_thread::sleep_for(1ms);
  }
  h.finish();
  const auto& s = h.loop->summary();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The loop kept cycling (generous bound: the test machine is shared) and never left the limits.
  EXPECT_GT(static_cast<double>(s.stats.cycles), 0.5 * 500 * elapsed);
  EXPECT_GT(s.input.accepted(), static_cast<std::uint64_t>(sent / 2));
  EXPECT_EQ(s.limit_violations, 0u);
}

TEST(ControlLoop, BadSettingsFailUpFront) {
  FollowPipeline p;
  tr::ServeConfig c = baseConfig(1);
  c.rate = 5000;
  EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError);
  c = baseConfig(1);
  c.watchdog_timeout = 0;
  EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError);
  // NaN passes ordered comparisons: each setting is checked so that it fails on NaN too.
  for (const double bad : {std::nan(""), -1.0, std::numeric_limits<double>::infinity()}) {
    c = baseConfig(1);
    c.duration = bad;
    EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError) << "duration " << bad;
    c = baseConfig(1);
    c.input_limits.margin = bad;
    EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError) << "margin " << bad;
    c = baseConfig(1);
    c.input_limits.max_age = bad;
    EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError) << "max_age " << bad;
  }
  c = baseConfig(1);
  c.initial_slave = Eigen::VectorXd::Zero(p.slaveDof());
  c.initial_slave[0] = std::nan("");
  EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError);
  for (const double bad : {std::nan(""), -1.0, 4001.0}) {  // the cycle-rate bound
    c = baseConfig(1);
    c.max_rate = bad;
    EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError) << "max_rate " << bad;
  }
  for (const int bad : {-1, 100}) {
    c = baseConfig(1);
    c.realtime_priority = bad;
    EXPECT_THROW(tr::ControlLoop(c, p), teleomap::InputError) << "realtime_priority " << bad;
  }
}

}  // namespace

namespace {

// The real-time part of the loop, with the real pipeline (mapping and safety), input arriving,
// commands and the log going out: no heap allocation in the loop's thread.
TEST(ControlLoop, CyclesAllocateNothing) {
  teleomap::cycle::TeleopPipeline pipeline(teleomap::cycle::TeleopConfig{});
  tr::UdpSocket receiver;
  receiver.bind({"127.0.0.1", 0});
  tr::ServeConfig c = baseConfig(receiver.boundPort());
  c.input_limits.lower.assign(7, -3.0);
  c.input_limits.upper.assign(7, 3.0);
  c.log_path = (std::filesystem::temp_directory_path() / "teleomap_alloc_log.csv").string();
  c.key = testKey();  // the session's handshake and tags run in the cycle too
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::atomic<bool> handshaken{false};
  std::thread sender([&] {
    tr::UdpSocket s;
    tr::SessionClient client(testKey());
    handshaken = client.handshake(s, server, 2.0);
    char buf[512];
    std::uint8_t sealed[600];
    auto sendSealed = [&](std::size_t n) {
      const std::size_t m = client.seal({reinterpret_cast<const std::uint8_t*>(buf), n}, sealed);
      s.send({sealed, m}, server);
    };
    for (std::uint64_t i = 1; i <= 60; ++i) {
      const double q[7] = {0.1, 0.2, 0.3, 1.0 + 0.001 * static_cast<double>(i), 0, 0, 0};
      sendSealed(tr::encodeJsonAngles(client.nextSeq(), tr::monotonicSeconds(), q, buf));
      if (i == 30) {
        const std::string req = "{\"type\":\"status\",\"seq\":" + std::to_string(client.nextSeq()) + "}";
        std::memcpy(buf, req.data(), req.size());
        sendSealed(req.size());
      }
      std::this_thread::sleep_for(5ms);
    }
    std::this_thread::sleep_for(200ms);  // and a watchdog stop
    stop = true;
  });
  const std::size_t allocations = teleomap::test::allocationsOfCycles(loop, stop);
  sender.join();
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(handshaken.load());
  EXPECT_EQ(loop.summary().sessions, 1u);
  EXPECT_GT(loop.summary().input.accepted(), 40u);
  EXPECT_EQ(loop.summary().watchdog_stops, 1u);
  EXPECT_EQ(loop.summary().status_requests, 1u);
  EXPECT_GT(loop.summary().commands_sent, 100u);
}

}  // namespace

// Issue 13, item 5: the watchdog's stop ramp goes through the safety layer. The slave moves at
// 2 rad/s when the suit goes quiet; coasting at the 3 rad/s^2 stop deceleration would carry joint 0
// 0.67 rad further, past the "wall" at 0.3 rad that the pipeline's guard enforces.
TEST(ControlLoop, StopRampGoesThroughTheSafetyLayer) {
  Harness h;
  h.pipeline.guard_limit = 0.3;
  std::uint64_t seq = 0;
  double t = 100.0;
  h.stream(seq, t, 0.08, 100, 0.9);  // joint 0 heads for 0.9 at 2 rad/s
  std::this_thread::sleep_for(1200ms);  // watchdog (100 ms), then the stop ramp (2 / 3 s)
  const std::string cmd = h.lastCommand();
  EXPECT_NE(cmd.find("watchdog_holding"), std::string::npos) << cmd;
  EXPECT_GT(h.pipeline.guards.load(), 0);
  h.finish();
  const auto q0 = cmd.find("\"q\":[");
  ASSERT_NE(q0, std::string::npos) << cmd;
  const double joint0 = std::stod(cmd.substr(q0 + 5));
  EXPECT_LE(joint0, 0.3 + 1e-9) << cmd;
  EXPECT_EQ(h.loop->summary().limit_violations, 0u);
}
