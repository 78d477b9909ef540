// Issue 13, item 4: the commands serve sends to the robot when the robot opened no session of its
// own (no --robot-listen) cannot be replayed. Each run is its own command session (the alarms'
// scheme: a random id, the run's start, a sequence from 1, a key derived per session with its own
// context); runtime::CommandReceiver takes a command once, in order, and never one of an older run
// than the newest heard (docs/runtime.md, "Command datagrams"). One test per attack: a replay
// within a run, a recording of run 1 after a restart, forged, altered, pre-shared-key tagged and
// alarm-key tagged datagrams; and the same through the real loop, whose cycle allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/server_stream.hpp"
#include "support/alloc_counter.hpp"
#include "support/loop_fixtures.hpp"

namespace tr = teleomap::runtime;
using namespace std::chrono_literals;

namespace {

tr::AuthKey commandKey() {
  tr::AuthKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(5 * i + 2);
  return k;
}

using Bytes = std::vector<std::uint8_t>;

std::string commandText(tr::StreamSender& s, double t, double q0) {
  return std::string("{\"type\":\"command\",\"session\":\"") + std::string(s.sessionHex()) + "\",\"run_start_us\":" +
         std::to_string(s.runStartMicros()) + ",\"seq\":" + std::to_string(s.nextSeq()) + ",\"t\":" + std::to_string(t) +
         ",\"state\":\"active\",\"q\":[" + std::to_string(q0) + "]}";
}

Bytes sealed(const tr::StreamSender& s, const std::string& text) {
  Bytes out(text.size() + tr::kAuthTagBytes);
  out.resize(s.seal({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, out));
  return out;
}

Bytes command(tr::CommandSender& s, double t, double q0 = 0.1) { return sealed(s, commandText(s, t, q0)); }

tr::StreamVerdict offer(tr::CommandReceiver& r, const Bytes& d) {
  tr::StreamHeader h;
  return r.accept(d, tr::unixSeconds(), h);
}

TEST(CommandStream, CommandsOfTheRunAreTakenOnceAndInOrder) {
  const tr::AuthKey key = commandKey();
  tr::CommandSender run(key);
  tr::CommandReceiver robot(key);
  const Bytes a = command(run, 0.002, 0.1), b = command(run, 0.004, 0.2), c = command(run, 0.006, 0.3);
  tr::StreamHeader h;
  EXPECT_EQ(robot.accept(a, tr::unixSeconds(), h), tr::StreamVerdict::NewSession);
  EXPECT_EQ(h.seq, 1u);
  EXPECT_EQ(h.run_start_us, run.runStartMicros());
  const auto j = nlohmann::json::parse(h.payload.begin(), h.payload.end());
  EXPECT_DOUBLE_EQ(j["q"][0].get<double>(), 0.1);  // the payload is the command, without its tag
  EXPECT_EQ(robot.accept(c, tr::unixSeconds(), h), tr::StreamVerdict::Accepted);  // b lost: a gap is fine
  EXPECT_EQ(h.seq, 3u);
  // Replays within the run: the same command again, and an older one after a newer.
  EXPECT_EQ(offer(robot, c), tr::StreamVerdict::Replayed);
  EXPECT_EQ(offer(robot, a), tr::StreamVerdict::Replayed);
  EXPECT_EQ(offer(robot, b), tr::StreamVerdict::Replayed);
  EXPECT_EQ(robot.count(tr::StreamVerdict::Replayed), 3u);
}

// The gap the issue names: a receiver that keeps no state across restarts of the server was fed
// run 1's commands again after the server restarted (both numbered from 0, tagged with K itself).
TEST(CommandStream, ARecordingOfRunOneIsRefusedAfterARestart) {
  const tr::AuthKey key = commandKey();
  tr::CommandSender run1(key);
  std::vector<Bytes> recorded;
  for (int i = 0; i < 5; ++i) recorded.push_back(command(run1, 0.002 * i));
  tr::CommandReceiver robot(key);
  for (const Bytes& d : recorded) EXPECT_NE(offer(robot, d), tr::StreamVerdict::Replayed);
  std::this_thread::sleep_for(2ms);  // the restart: a later run start (microseconds)
  tr::CommandSender run2(key);
  EXPECT_GT(run2.runStartMicros(), run1.runStartMicros());
  EXPECT_EQ(offer(robot, command(run2, 0.002)), tr::StreamVerdict::NewSession);
  for (const Bytes& d : recorded) EXPECT_EQ(offer(robot, d), tr::StreamVerdict::OldSession);
  EXPECT_EQ(offer(robot, command(run2, 0.004)), tr::StreamVerdict::Accepted);  // the live run goes on
  // Run 1's numbers cannot be pasted onto run 2's session: the tag covers the id.
  std::string forged = commandText(run1, 0.01, 1.5);
  const std::string id1(run1.sessionHex()), id2(run2.sessionHex());
  forged.replace(forged.find(id1), id1.size(), id2);
  EXPECT_EQ(offer(robot, sealed(run1, forged)), tr::StreamVerdict::BadAuth);
  // A robot that restarted too takes only fresh commands with a max age (synchronised clocks).
  tr::CommandReceiver fresh(key, 0.5);
  tr::StreamHeader h;
  EXPECT_EQ(fresh.accept(recorded[0], tr::unixSeconds() + 5.0, h), tr::StreamVerdict::Stale);
  EXPECT_EQ(offer(fresh, command(run2, tr::unixSeconds() - 1e-6 * static_cast<double>(run2.runStartMicros()))),
            tr::StreamVerdict::NewSession);
}

TEST(CommandStream, ForgedAlteredAndOtherKeysAreRefused) {
  const tr::AuthKey key = commandKey();
  tr::CommandSender run(key);
  tr::CommandReceiver robot(key);
  const std::string text = commandText(run, 0.1, 0.2);
  const Bytes good = sealed(run, text);
  Bytes altered = good;
  altered[text.find("0.2")] ^= 1;
  EXPECT_EQ(offer(robot, altered), tr::StreamVerdict::BadAuth);
  EXPECT_EQ(offer(robot, Bytes(text.begin(), text.end())), tr::StreamVerdict::BadAuth);  // no tag
  // Tagged with K itself (the old scheme) and with the alarm stream's key of the same id.
  const auto tagged = [&](const tr::AuthKey& k) {
    Bytes out(text.size() + tr::kAuthTagBytes);
    out.resize(tr::Authenticator(k).sign({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, out));
    return out;
  };
  EXPECT_EQ(offer(robot, tagged(key)), tr::StreamVerdict::BadAuth);
  EXPECT_EQ(offer(robot, tagged(tr::deriveStreamKey(key, tr::StreamKind::Alarms, run.sessionId()))),
            tr::StreamVerdict::BadAuth);
  EXPECT_EQ(offer(robot, tagged(tr::deriveStreamKey(key, tr::StreamKind::Commands, run.sessionId()))),
            tr::StreamVerdict::NewSession);  // the command session's own key: the genuine tag
  EXPECT_EQ(offer(robot, good), tr::StreamVerdict::Replayed);  // the same bytes
  // An alarm datagram (its own type) is not a command, even without a key.
  tr::CommandReceiver open_robot(std::nullopt);
  tr::StreamSender alarms(tr::StreamKind::Alarms, std::nullopt);
  std::string alarm = commandText(alarms, 0.1, 0.2);
  alarm.replace(alarm.find("command"), 7, "alarm");
  EXPECT_EQ(offer(open_robot, sealed(alarms, alarm)), tr::StreamVerdict::Malformed);
  EXPECT_EQ(robot.count(tr::StreamVerdict::BadAuth), 4u);
}

// The loop's side: each ControlLoop is a run with its own command session, numbered from 1 and
// tagged with its key; a recording of run 1 played to the robot while run 2 is live is refused,
// and so is run 2's own stream replayed; the command cycle allocates nothing.
using FollowOne = teleomap::test::FirstAnglePipeline;

std::vector<Bytes> serveOneRun(tr::UdpSocket& robot, const tr::AuthKey& key, std::size_t& allocations) {
  FollowOne pipeline;
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", robot.boundPort()};
  c.key = key;
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::vector<Bytes> got;
  std::atomic<bool> done{false};
  std::thread reader([&] {  // drain while the loop runs: the socket's buffer is finite
    std::uint8_t buf[4200];
    while (!done) {
      if (!robot.waitReadable(0.02)) continue;
      sockaddr_in from{};
      bool trunc = false;
      long n;
      while ((n = robot.receive(buf, from, trunc)) >= 0) got.emplace_back(buf, buf + n);
    }
  });
  std::thread suit([&] { teleomap::test::streamSessionedRamp(server, key, 60, stop); });
  loop.start();
  {
    teleomap::test::AllocationCounter counter;
    loop.cycles(stop);
    allocations = counter.count();
  }
  loop.finish();
  suit.join();
  std::this_thread::sleep_for(50ms);
  done = true;
  reader.join();
  EXPECT_EQ(got.size(), loop.summary().commands_sent);
  return got;
}

TEST(CommandStream, TheLoopsRunsAreSessionsAndTheirRecordingsAreRefused) {
  const tr::AuthKey key = commandKey();
  tr::UdpSocket robot;
  robot.bind({"127.0.0.1", 0});
  std::size_t alloc1 = 0, alloc2 = 0;
  const std::vector<Bytes> run1 = serveOneRun(robot, key, alloc1);
  const std::vector<Bytes> run2 = serveOneRun(robot, key, alloc2);  // the server restarted
  EXPECT_EQ(alloc1, 0u);
  EXPECT_EQ(alloc2, 0u);
  ASSERT_GT(run1.size(), 20u);
  ASSERT_GT(run2.size(), 20u);
  // The first command of each run: seq 1, the pre-shared key's tag is not on it.
  std::span<const std::uint8_t> inner;
  EXPECT_FALSE(tr::Authenticator(key).verify(run1[0], inner));
  tr::CommandReceiver checker(key);
  tr::StreamHeader h;
  EXPECT_EQ(checker.accept(run1[0], tr::unixSeconds(), h), tr::StreamVerdict::NewSession);
  EXPECT_EQ(h.seq, 1u);
  for (std::size_t i = 1; i < run1.size(); ++i) ASSERT_EQ(offer(checker, run1[i]), tr::StreamVerdict::Accepted) << i;
  EXPECT_EQ(offer(checker, run2[0]), tr::StreamVerdict::NewSession);
  for (std::size_t i = 1; i < run2.size(); ++i) ASSERT_EQ(offer(checker, run2[i]), tr::StreamVerdict::Accepted) << i;
  for (const Bytes& d : run1) EXPECT_EQ(offer(checker, d), tr::StreamVerdict::OldSession);
  for (const Bytes& d : run2) EXPECT_EQ(offer(checker, d), tr::StreamVerdict::Replayed);
  EXPECT_EQ(checker.count(tr::StreamVerdict::NewSession), 2u);
  EXPECT_EQ(checker.count(tr::StreamVerdict::BadAuth), 0u);
}

}  // namespace
