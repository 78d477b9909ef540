// Issue 13: alarm datagrams (server -> the operator's wearable) that cannot be replayed. Each run
// of the server is its own alarm session (a random id, its start time, a sequence from 1, a key
// derived per session); the receiver takes a datagram once, in order, and only from the newest run
// (docs/runtime.md, "Alarm datagrams"). One test per attack: a replay within a run, a recording of
// an old run after a restart (to a receiver that saw the new run, and to one that restarted too),
// forged, altered and pre-shared-key tagged datagrams; and the same through the real loop.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "teleomap/runtime/alarm_stream.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "support/alloc_counter.hpp"
#include "support/loop_fixtures.hpp"
#include "support/kdl_oracle.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
using namespace std::chrono_literals;

namespace {

tr::AuthKey alarmKey() {
  tr::AuthKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(3 * i + 1);
  return k;
}

using Bytes = std::vector<std::uint8_t>;

// One alarm datagram of `s`, as ControlLoop::sendAlarms writes it.
Bytes alarmDatagram(tr::AlarmSender& s, double t, bool raised = true) {
  const std::string text = std::string("{\"type\":\"alarm\",\"session\":\"") + std::string(s.sessionHex()) +
                           "\",\"run_start_us\":" + std::to_string(s.runStartMicros()) + ",\"seq\":" +
                           std::to_string(s.nextSeq()) + ",\"t\":" + std::to_string(t) + ",\"event\":\"" +
                           (raised ? "raise" : "clear") +
                           "\",\"level\":\"caution\",\"site\":\"forearm, distal, left\",\"sensor\":14,"
                           "\"link\":\"forearm_link\",\"distance\":0.19}";
  Bytes out(text.size() + tr::kAuthTagBytes);
  out.resize(s.seal({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, out));
  return out;
}

tr::AlarmVerdict offer(tr::AlarmReceiver& r, const Bytes& d, double now = tr::unixSeconds()) {
  tr::AlarmEvent e;
  return r.accept(d, now, e);
}

TEST(AlarmStream, EventsOfTheRunAreTakenOnceAndInOrder) {
  const tr::AuthKey key = alarmKey();
  tr::AlarmSender run(key);
  tr::AlarmReceiver wearable(key);
  const Bytes a = alarmDatagram(run, 0.1), b = alarmDatagram(run, 0.2, false), c = alarmDatagram(run, 0.3);
  tr::AlarmEvent e;
  EXPECT_EQ(wearable.accept(a, tr::unixSeconds(), e), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(e.seq, 1u);
  EXPECT_EQ(e.site, "forearm, distal, left");
  EXPECT_EQ(e.level, "caution");
  EXPECT_TRUE(e.raised);
  EXPECT_DOUBLE_EQ(e.distance, 0.19);
  EXPECT_EQ(wearable.accept(c, tr::unixSeconds(), e), tr::AlarmVerdict::Accepted);  // b lost: a gap is fine
  EXPECT_EQ(e.seq, 3u);
  // Replays within the run: the same datagram again, and an older one after a newer.
  EXPECT_EQ(offer(wearable, c), tr::AlarmVerdict::Replayed);
  EXPECT_EQ(offer(wearable, a), tr::AlarmVerdict::Replayed);
  EXPECT_EQ(offer(wearable, b), tr::AlarmVerdict::Replayed);
  EXPECT_EQ(wearable.count(tr::AlarmVerdict::Replayed), 3u);
}

TEST(AlarmStream, ForgedAlteredAndPreSharedKeyTaggedDatagramsAreRefused) {
  const tr::AuthKey key = alarmKey();
  tr::AlarmSender run(key);
  tr::AlarmReceiver wearable(key);
  const Bytes good = alarmDatagram(run, 0.1);
  ASSERT_GT(good.size(), 2 * tr::kAuthTagBytes);
  // Altered: one byte of the payload (the distance) and one of the tag.
  Bytes altered = good;
  altered[altered.size() - tr::kAuthTagBytes - 3] ^= 1;
  EXPECT_EQ(offer(wearable, altered), tr::AlarmVerdict::BadAuth);
  Bytes bad_tag = good;
  bad_tag.at(good.size() - 5) ^= 0x80;
  EXPECT_EQ(offer(wearable, bad_tag), tr::AlarmVerdict::BadAuth);
  // The bare JSON (a forger without the key), and the old format: tagged with the pre-shared key.
  const Bytes bare(good.begin(), good.end() - tr::kAuthTagBytes);
  EXPECT_EQ(offer(wearable, bare), tr::AlarmVerdict::BadAuth);
  const tr::Authenticator psk(key);
  Bytes psk_tagged(bare.size() + tr::kAuthTagBytes);
  psk_tagged.resize(psk.sign(bare, psk_tagged));
  EXPECT_EQ(offer(wearable, psk_tagged), tr::AlarmVerdict::BadAuth);
  // A run of a server with another key.
  tr::AuthKey other = key;
  other[0] ^= 1;
  tr::AlarmSender stranger(other);
  EXPECT_EQ(offer(wearable, alarmDatagram(stranger, 0.1)), tr::AlarmVerdict::BadAuth);
  // Another session's id pasted into a genuine datagram: the tag is checked under that id's key.
  tr::AlarmSender later(key);
  Bytes swapped = good;
  std::memcpy(swapped.data() + std::string_view("{\"type\":\"alarm\",\"session\":\"").size(), later.sessionHex().data(), 32);
  EXPECT_EQ(offer(wearable, swapped), tr::AlarmVerdict::BadAuth);
  EXPECT_FALSE(wearable.following());
  EXPECT_EQ(offer(wearable, good), tr::AlarmVerdict::NewSession);  // the genuine one still works
  EXPECT_EQ(offer(wearable, {1, 2, 3}), tr::AlarmVerdict::BadAuth);
}

// The attack of issue 13: record a run, restart the server, play the recording to the wearable.
TEST(AlarmStream, ARecordingOfAnOldRunIsRefusedAfterARestart) {
  const tr::AuthKey key = alarmKey();
  tr::AlarmSender run1(key);
  std::vector<Bytes> recording;
  for (int i = 0; i < 5; ++i) recording.push_back(alarmDatagram(run1, 0.1 * i, i % 2 == 0));
  tr::AlarmReceiver wearable(key);
  for (const Bytes& d : recording) EXPECT_NE(offer(wearable, d), tr::AlarmVerdict::BadAuth);
  std::this_thread::sleep_for(2ms);  // the restart: a later start, a new session, seq from 1 again
  tr::AlarmSender run2(key);
  EXPECT_GT(run2.runStartMicros(), run1.runStartMicros());
  EXPECT_NE(run2.sessionHex(), run1.sessionHex());
  EXPECT_EQ(offer(wearable, alarmDatagram(run2, 0.05)), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(offer(wearable, alarmDatagram(run2, 0.06)), tr::AlarmVerdict::Accepted);
  for (const Bytes& d : recording) EXPECT_EQ(offer(wearable, d), tr::AlarmVerdict::OldSession);
  EXPECT_EQ(offer(wearable, alarmDatagram(run2, 0.07)), tr::AlarmVerdict::Accepted);  // run 2 goes on
  EXPECT_EQ(wearable.count(tr::AlarmVerdict::OldSession), recording.size());

  // A wearable that restarted too knows no run: with --max-age it refuses the recording by its
  // send time (run start + t, far older than 0.5 s here) and takes the live run.
  tr::AlarmReceiver fresh(key, 0.5);
  const double later = tr::unixSeconds() + 2.0;  // the recording is replayed 2 s after it was made
  for (const Bytes& d : recording) EXPECT_EQ(offer(fresh, d, later), tr::AlarmVerdict::Stale);
  EXPECT_FALSE(fresh.following());
  tr::AlarmSender run3(key);
  tr::AlarmEvent e;
  EXPECT_EQ(fresh.accept(alarmDatagram(run3, 0.0), tr::unixSeconds(), e), tr::AlarmVerdict::NewSession);
  // Without a clock check a restarted wearable takes the first run it hears, until a newer one
  // speaks; then never the older again (documented).
  tr::AlarmReceiver trusting(key);
  EXPECT_EQ(offer(trusting, recording[0]), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(offer(trusting, alarmDatagram(run3, 0.1)), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(offer(trusting, recording[1]), tr::AlarmVerdict::OldSession);
}

TEST(AlarmStream, WithoutAKeySessionAndSequenceAreStillChecked) {
  tr::AlarmSender run1(std::nullopt);
  tr::AlarmReceiver wearable(std::nullopt);
  const Bytes a = alarmDatagram(run1, 0.1);
  EXPECT_EQ(a.back(), '}');  // no tag
  EXPECT_EQ(offer(wearable, a), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(offer(wearable, a), tr::AlarmVerdict::Replayed);
  std::this_thread::sleep_for(2ms);
  tr::AlarmSender run2(std::nullopt);
  EXPECT_EQ(offer(wearable, alarmDatagram(run2, 0.1)), tr::AlarmVerdict::NewSession);
  EXPECT_EQ(offer(wearable, alarmDatagram(run1, 0.2)), tr::AlarmVerdict::OldSession);
  const std::string junk = "{\"type\":\"alarm\",\"seq\":1}";
  EXPECT_EQ(offer(wearable, Bytes(junk.begin(), junk.end())), tr::AlarmVerdict::Malformed);
}

// Damaged and random datagrams (a byte flipped, cut short, random bytes, with the genuine session
// id in front): never taken, never a crash; the genuine run still is afterwards.
TEST(AlarmStream, DamagedAndRandomDatagramsAreNeverTaken) {
  const tr::AuthKey key = alarmKey();
  tr::AlarmSender run(key);
  tr::AlarmReceiver wearable(key);
  const Bytes good = alarmDatagram(run, 0.5);
  std::mt19937_64 rng(teleomap::test::testSeed(13));
  const int n = teleomap::test::testCount(20000);
  const std::string prefix = std::string("{\"type\":\"alarm\",\"session\":\"") + std::string(run.sessionHex()) + "\"";
  for (int i = 0; i < n; ++i) {
    Bytes d;
    switch (i % 3) {
      case 0:  // one byte of the genuine datagram changed
        d = good;
        d[rng() % d.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
        break;
      case 1:  // cut short
        d.assign(good.begin(), good.begin() + static_cast<long>(rng() % good.size()));
        break;
      default:  // random bytes after a genuine session id
        d.assign(prefix.begin(), prefix.end());
        for (std::size_t k = 0, len = rng() % 300; k < len; ++k) d.push_back(static_cast<std::uint8_t>(rng()));
        break;
    }
    const tr::AlarmVerdict v = offer(wearable, d);
    ASSERT_TRUE(v == tr::AlarmVerdict::BadAuth || v == tr::AlarmVerdict::Malformed) << "case " << i << ": " << tr::toString(v);
  }
  EXPECT_FALSE(wearable.following());
  EXPECT_EQ(offer(wearable, good), tr::AlarmVerdict::NewSession);
}

// The loop's side: each ControlLoop is a run with its own alarm session; a recording of run 1
// played to the wearable while run 2 is live is refused, and so is run 2's own stream replayed;
// the alarm cycle allocates nothing.
class AlarmingPipeline : public cy::CyclePipeline {
 public:
  AlarmingPipeline() : lower_(Eigen::VectorXd::Constant(1, -2.0)), upper_(Eigen::VectorXd::Constant(1, 2.0)) {}
  int slaveDof() const override { return 1; }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  void engage(const Eigen::VectorXd&) override {}
  void setClutch(bool) override {}
  cy::PipelineStatus step(const teleomap::human::ArmAngles& q, double t, double, Eigen::Ref<Eigen::VectorXd> cmd) noexcept override {
    cmd[0] = q[0];
    cy::PipelineStatus s;
    if (++steps_ % 10 == 0) {  // raise and clear in turn
      notice_ = cy::AlarmNotice{t, cy::SafetyLevel::Caution, (steps_ / 10) % 2 == 1, 3, 0.15, "forearm_link",
                                "forearm, distal, left"};
      s.alarms = {&notice_, 1};
    }
    return s;
  }

 private:
  Eigen::VectorXd lower_, upper_;
  cy::AlarmNotice notice_;
  int steps_ = 0;
};

std::vector<Bytes> serveOneRun(tr::UdpSocket& wearable, const tr::AuthKey& key, std::size_t& allocations) {
  AlarmingPipeline pipeline;
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to.reset();
  c.alarms_to = tr::Endpoint{"127.0.0.1", wearable.boundPort()};
  c.key = key;
  c.input_limits.lower.assign(7, -2.0);
  c.input_limits.upper.assign(7, 2.0);
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::thread suit([&] { teleomap::test::streamSessionedRamp(server, key, 100, stop); });
  loop.start();
  {
    teleomap::test::AllocationCounter counter;
    loop.cycles(stop);
    allocations = counter.count();
  }
  loop.finish();
  suit.join();
  std::vector<Bytes> got;
  std::uint8_t buf[2048];
  while (wearable.waitReadable(0.05)) {
    sockaddr_in from{};
    bool trunc = false;
    long n;
    while ((n = wearable.receive(buf, from, trunc)) >= 0) got.emplace_back(buf, buf + n);
  }
  EXPECT_EQ(got.size(), loop.summary().alarms_sent);
  return got;
}

TEST(AlarmStream, TheLoopsRunsAreSessionsAndTheirRecordingsAreRefused) {
  const tr::AuthKey key = alarmKey();
  tr::UdpSocket wearable;
  wearable.bind({"127.0.0.1", 0});
  std::size_t alloc1 = 0, alloc2 = 0;
  const std::vector<Bytes> run1 = serveOneRun(wearable, key, alloc1);
  const std::vector<Bytes> run2 = serveOneRun(wearable, key, alloc2);  // the server restarted
  EXPECT_EQ(alloc1, 0u);
  EXPECT_EQ(alloc2, 0u);
  ASSERT_GT(run1.size(), 3u);
  ASSERT_GT(run2.size(), 3u);
  tr::AlarmReceiver wearer(key);
  // Run 1 live, then run 2 live, then the attacker's recordings of both.
  std::size_t taken = 0;
  for (const Bytes& d : run1) taken += offer(wearer, d) == tr::AlarmVerdict::Accepted ? 1 : 0;
  EXPECT_EQ(taken, run1.size() - 1);  // and one new session
  EXPECT_EQ(offer(wearer, run2[0]), tr::AlarmVerdict::NewSession);
  for (std::size_t i = 1; i < run2.size(); ++i) EXPECT_EQ(offer(wearer, run2[i]), tr::AlarmVerdict::Accepted);
  for (const Bytes& d : run1) EXPECT_EQ(offer(wearer, d), tr::AlarmVerdict::OldSession);
  for (const Bytes& d : run2) EXPECT_EQ(offer(wearer, d), tr::AlarmVerdict::Replayed);
  EXPECT_EQ(wearer.count(tr::AlarmVerdict::NewSession), 2u);
  EXPECT_EQ(wearer.count(tr::AlarmVerdict::BadAuth), 0u);
}

}  // namespace
