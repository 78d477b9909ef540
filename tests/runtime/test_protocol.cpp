// Input datagrams: decoding of both forms, rejection of every kind of bad datagram,
// authentication, and the validator's sequence/staleness/range rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/cycle_stats.hpp"
#include "teleomap/runtime/input_validator.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/session.hpp"

namespace tr = teleomap::runtime;

namespace {

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

tr::DecodeError decode(const std::string& s, tr::InputMessage& m) { return tr::decodeInput(bytesOf(s), m); }

TEST(Protocol, JsonAnglesDecode) {
  tr::InputMessage m;
  ASSERT_EQ(decode(R"({"seq": 12, "t": 0.25, "q": [0, 0.1, -0.2, 1.5, 0, 0, 0.3]})", m), tr::DecodeError::None);
  EXPECT_EQ(m.kind, tr::MessageKind::Angles);
  EXPECT_EQ(m.seq, 12u);
  EXPECT_DOUBLE_EQ(m.t, 0.25);
  ASSERT_EQ(m.count, 7);
  EXPECT_DOUBLE_EQ(m.q[3], 1.5);
  ASSERT_EQ(decode(R"({"type":"angles","units":"deg","seq":1,"t":0,"q":[90,180]})", m), tr::DecodeError::None);
  EXPECT_NEAR(m.q[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(m.q[1], M_PI, 1e-15);
}

TEST(Protocol, ControlMessages) {
  tr::InputMessage m;
  ASSERT_EQ(decode(R"({"type":"status"})", m), tr::DecodeError::None);
  EXPECT_EQ(m.kind, tr::MessageKind::StatusRequest);
  ASSERT_EQ(decode(R"({"type":"clutch","seq":3})", m), tr::DecodeError::None);
  EXPECT_EQ(m.kind, tr::MessageKind::Clutch);
  EXPECT_TRUE(m.has_seq);
  EXPECT_EQ(m.seq, 3u);
  ASSERT_EQ(decode(R"({"type":"status"})", m), tr::DecodeError::None);
  EXPECT_FALSE(m.has_seq);  // the validator refuses it when a key is set
  EXPECT_EQ(decode(R"({"type":"clutch","seq":3,"q":[1]})", m), tr::DecodeError::Malformed);
}

TEST(Protocol, SessionHandshakeMessages) {
  tr::InputMessage m;
  ASSERT_EQ(decode(R"({"type":"hello","nonce":"00112233445566778899aabbccddeeFF"})", m), tr::DecodeError::None);
  EXPECT_EQ(m.kind, tr::MessageKind::Hello);
  EXPECT_EQ(m.nonce[0], 0x00);
  EXPECT_EQ(m.nonce[1], 0x11);
  EXPECT_EQ(m.nonce[15], 0xff);
  ASSERT_EQ(decode(R"({"type":"welcome","nonce":"00112233445566778899aabbccddeeff","session":"0102030405060708090a0b0c0d0e0f10"})", m),
            tr::DecodeError::None);
  EXPECT_EQ(m.kind, tr::MessageKind::Welcome);
  EXPECT_EQ(m.session[15], 0x10);
  EXPECT_EQ(decode(R"({"type":"hello"})", m), tr::DecodeError::Malformed);                       // no nonce
  EXPECT_EQ(decode(R"({"type":"hello","nonce":"0011"})", m), tr::DecodeError::Malformed);        // short
  EXPECT_EQ(decode(R"({"type":"hello","nonce":"zz112233445566778899aabbccddeeff"})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"type":"welcome","nonce":"00112233445566778899aabbccddeeff"})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"type":"status","nonce":"00112233445566778899aabbccddeeff"})", m), tr::DecodeError::Malformed);
}

TEST(Sessions, KeysDifferPerSessionAndNeedThePreSharedKey) {
  tr::AuthKey psk{}, other{};
  psk.fill(1);
  other.fill(2);
  tr::Nonce a{}, b{}, id{};
  a[0] = 1;
  b[0] = 2;
  id[3] = 9;
  EXPECT_EQ(tr::deriveSessionKey(psk, a, id), tr::deriveSessionKey(psk, a, id));
  EXPECT_NE(tr::deriveSessionKey(psk, a, id), tr::deriveSessionKey(psk, b, id));
  EXPECT_NE(tr::deriveSessionKey(psk, a, id), tr::deriveSessionKey(other, a, id));
  EXPECT_NE(tr::deriveSessionKey(psk, a, id), psk);
  // A client accepts only the welcome that answers its own hello, tagged with the key.
  tr::SessionServer server(psk);
  tr::SessionClient client(psk);
  std::uint8_t hello[256], welcome[256];
  const std::size_t nh = client.hello(hello);
  tr::InputMessage m;
  std::span<const std::uint8_t> payload;
  ASSERT_EQ(server.verify({hello, nh}, payload), tr::TagKey::Psk);
  ASSERT_EQ(tr::decodeInput(payload, m), tr::DecodeError::None);
  const std::size_t nw = server.welcome(m.nonce, welcome);
  tr::SessionClient stranger(psk);
  stranger.hello(hello);
  EXPECT_FALSE(stranger.acceptWelcome({welcome, nw}));  // another hello's
  tr::SessionClient keyless(other);
  EXPECT_FALSE(keyless.acceptWelcome({welcome, nw}));
  std::uint8_t altered[256];
  std::memcpy(altered, welcome, nw);
  altered[40] ^= 1;
  EXPECT_FALSE(client.acceptWelcome({altered, nw}));
  ASSERT_TRUE(client.acceptWelcome({welcome, nw}));
  EXPECT_FALSE(server.established());  // pending until its first datagram
  const std::string text = R"({"type":"status","seq":1})";
  std::uint8_t sealed[256];
  const std::size_t ns = client.seal(bytesOf(text), sealed);
  EXPECT_EQ(server.verify({sealed, ns}, payload), tr::TagKey::Pending);
  EXPECT_TRUE(server.established());
  EXPECT_EQ(server.verify({sealed, ns}, payload), tr::TagKey::Current);
  EXPECT_EQ(server.sessions(), 1u);
}

TEST(Protocol, BadJsonIsRejectedWithAReason) {
  tr::InputMessage m;
  EXPECT_EQ(decode("", m), tr::DecodeError::Empty);
  EXPECT_EQ(decode("hello", m), tr::DecodeError::BadMagic);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1,2)", m), tr::DecodeError::Malformed);       // truncated
  EXPECT_EQ(decode(R"({"seq":1,"t":0})", m), tr::DecodeError::Malformed);               // no q
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[]})", m), tr::DecodeError::Malformed);        // empty q
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1],"extra":2})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"seq":2,"t":0,"q":[1]})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":-1,"t":0,"q":[1]})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1]} trailing)", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":["a"]})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1],"units":"grad"})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1e999]})", m), tr::DecodeError::Malformed);
  EXPECT_EQ(decode(R"({"seq":1,"t":0,"q":[1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17]})", m),
            tr::DecodeError::TooManyAngles);
  EXPECT_EQ(decode(std::string(tr::kMaxDatagram + 1, ' '), m), tr::DecodeError::Oversized);
}

TEST(Protocol, BinaryRoundTripAndDamage) {
  const double q[7] = {0.1, -0.2, 0.3, 1.2, -0.5, 0.25, 0.05};
  std::uint8_t buf[256];
  const std::size_t n = tr::encodeBinaryAngles(77, 1.5, q, buf);
  ASSERT_EQ(n, tr::kBinaryHeaderBytes + 56);
  tr::InputMessage m;
  ASSERT_EQ(tr::decodeInput({buf, n}, m), tr::DecodeError::None);
  EXPECT_EQ(m.seq, 77u);
  EXPECT_EQ(m.t, 1.5);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(m.q[static_cast<size_t>(i)], q[i]);
  for (std::size_t cut = 4; cut < n; ++cut) EXPECT_NE(tr::decodeInput({buf, cut}, m), tr::DecodeError::None) << cut;
  std::uint8_t bad[256];
  std::memcpy(bad, buf, n);
  bad[4] = 2;
  EXPECT_EQ(tr::decodeInput({bad, n}, m), tr::DecodeError::BadVersion);
  std::memcpy(bad, buf, n);
  const double nan = std::nan("");
  std::memcpy(bad + tr::kBinaryHeaderBytes + 8, &nan, 8);
  EXPECT_EQ(tr::decodeInput({bad, n}, m), tr::DecodeError::NotFinite);
}

TEST(Protocol, JsonEncodeDecodeRoundTrip) {
  const double q[7] = {0.1, -0.2, 0.3, 1.2, -0.5, 0.25, 1.0 / 3.0};
  char buf[512];
  const std::size_t n = tr::encodeJsonAngles(5, 0.125, q, buf);
  ASSERT_GT(n, 0u);
  tr::InputMessage m;
  ASSERT_EQ(tr::decodeInput({reinterpret_cast<const std::uint8_t*>(buf), n}, m), tr::DecodeError::None);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(m.q[static_cast<size_t>(i)], q[i]);  // shortest round-trip form
  EXPECT_EQ(tr::encodeJsonAngles(5, 0.125, q, std::span<char>(buf, 10)), 0u);
}

TEST(Protocol, RandomGarbageNeverDecodesAsAngles) {
  std::mt19937_64 rng(teleomap::test::testSeed(99));
  std::uint8_t buf[tr::kMaxDatagram + 10];
  const int n = teleomap::test::testCount(100000);
  int accepted = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t len = std::uniform_int_distribution<std::size_t>(0, sizeof buf)(rng);
    for (std::size_t k = 0; k < len; ++k) buf[k] = static_cast<std::uint8_t>(rng());
    if (i % 4 == 0 && len >= 4) std::memcpy(buf, "TMA1", 4);  // get past the magic sometimes
    if (i % 4 == 1 && len >= 1) buf[0] = '{';
    tr::InputMessage m;
    if (tr::decodeInput({buf, len}, m) == tr::DecodeError::None) {
      ++accepted;
      for (std::size_t k = 0; k < m.count; ++k) EXPECT_TRUE(std::isfinite(m.q[k]));
    }
  }
  // A random binary datagram of exactly the right length could decode; it must then be finite
  // (checked above) — the validator's range and sequence checks do the rest.
  EXPECT_LT(accepted, n / 100);
}

TEST(Protocol, DecodingAllocatesNothing) {
  const std::string json = R"({"seq": 12, "t": 0.25, "q": [0, 0.1, -0.2, 1.5, 0, 0, 0.3]})";
  tr::InputMessage m;
  teleomap::test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) ASSERT_EQ(decode(json, m), tr::DecodeError::None);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(Auth, TagVerifiesAndTamperingFails) {
  tr::AuthKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(i * 7 + 1);
  const tr::Authenticator auth(key);
  const std::string payload = R"({"seq":1,"t":0,"q":[1]})";
  std::uint8_t buf[256];
  const std::size_t n = auth.sign(bytesOf(payload), buf);
  ASSERT_EQ(n, payload.size() + tr::kAuthTagBytes);
  std::span<const std::uint8_t> inner;
  ASSERT_TRUE(auth.verify({buf, n}, inner));
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(inner.data()), inner.size()), payload);
  buf[3] ^= 1;
  EXPECT_FALSE(auth.verify({buf, n}, inner));
  buf[3] ^= 1;
  tr::AuthKey other = key;
  other[0] ^= 0xff;
  EXPECT_FALSE(tr::Authenticator(other).verify({buf, n}, inner));
  EXPECT_FALSE(auth.verify(bytesOf(payload), inner));  // unauthenticated datagram
}

tr::InputValidator makeValidator() {
  tr::InputLimits lim;
  lim.lower = {-1, -1};
  lim.upper = {1, 1};
  lim.margin = 0.1;
  lim.max_age = 0.05;
  return tr::InputValidator(lim);
}

tr::InputMessage angles(std::uint64_t seq, double t, double a, double b) {
  tr::InputMessage m;
  m.seq = seq;
  m.t = t;
  m.count = 2;
  m.q[0] = a;
  m.q[1] = b;
  return m;
}

TEST(Validator, SequenceRangeAndStaleness) {
  tr::InputValidator v = makeValidator();
  const double offset = 1000.0;  // the sender's clock is far from ours: only differences matter
  EXPECT_EQ(v.check(angles(1, 0.00, 0, 0), offset + 0.001), tr::Verdict::Accepted);
  EXPECT_EQ(v.check(angles(1, 0.00, 0, 0), offset + 0.002), tr::Verdict::Duplicate);  // replay
  EXPECT_EQ(v.check(angles(3, 0.02, 0, 0), offset + 0.021), tr::Verdict::Accepted);
  EXPECT_EQ(v.check(angles(2, 0.01, 0, 0), offset + 0.022), tr::Verdict::OutOfOrder);
  EXPECT_EQ(v.check(angles(4, 0.03, 1.05, 0), offset + 0.031), tr::Verdict::Accepted);  // in margin
  EXPECT_EQ(v.check(angles(5, 0.04, 1.2, 0), offset + 0.041), tr::Verdict::OutOfRange);
  EXPECT_EQ(v.check(angles(6, 0.05, std::nan(""), 0), offset + 0.051), tr::Verdict::NotFinite);
  EXPECT_EQ(v.check(angles(7, 0.06, 0, 0), offset + 0.2), tr::Verdict::Stale);  // 140 ms late
  tr::InputMessage three = angles(8, 0.07, 0, 0);
  three.count = 3;
  EXPECT_EQ(v.check(three, offset + 0.071), tr::Verdict::WrongCount);
  EXPECT_EQ(v.counters().accepted(), 3u);
  EXPECT_EQ(v.counters().rejected(), 6u);
}

TEST(CycleStats, PercentilesFromHistogram) {
  tr::LatencyHistogram h;
  for (int i = 1; i <= 100; ++i) h.record(i * 1e-6);
  EXPECT_NEAR(h.percentile(0.5), 50e-6, 1.1e-6);
  EXPECT_NEAR(h.percentile(0.99), 99e-6, 1.1e-6);
  EXPECT_DOUBLE_EQ(h.max(), 100e-6);
  h.record(1.0);  // beyond the last bin: still counted, max exact
  EXPECT_DOUBLE_EQ(h.max(), 1.0);
  EXPECT_EQ(h.count(), 101u);
}

}  // namespace
