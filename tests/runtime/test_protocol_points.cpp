// Issue 22, item 20: the protocol points clients had to settle by trial, written down in
// docs/runtime.md ("Points a client needs") and pinned here: which reason wins when a datagram
// is wrong in two ways, that a stale datagram leaves its number unused, what a key file may
// contain, that a hello may carry a `seq` (ignored), the engage ramp's duration, and the log's first
// line. (The raw 16-byte nonce and session id in the session key, the hello without `seq` and a
// status request counting as accepted are checked against a live serve with Python's own BLAKE2b
// and HMAC: python/tests/test_protocol_points.py.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_runner.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/input_validator.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/sim/serve_log.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
namespace fs = std::filesystem;

namespace {

tr::InputValidator validator() {
  tr::InputLimits lim;
  lim.lower = {-1.0, -1.0};
  lim.upper = {1.0, 1.0};
  lim.margin = 0.1;
  lim.max_age = 0.05;
  return tr::InputValidator(lim);
}

tr::InputMessage angles(std::uint64_t seq, double t, double a = 0.0) {
  tr::InputMessage m;
  m.seq = seq;
  m.has_seq = true;
  m.t = t;
  m.count = 2;
  m.q[0] = a;
  m.q[1] = 0.0;
  return m;
}

}  // namespace

TEST(ProtocolPoints, TheFirstFailedCheckNamesTheRejection) {
  // Order: count, finite, range (angle by angle, then t), duplicate, out of order, stale.
  tr::InputValidator v = validator();
  const double offset = 500.0;
  ASSERT_EQ(v.check(angles(10, 0.0), offset), tr::Verdict::Accepted);
  ASSERT_EQ(v.check(angles(11, 0.01), offset + 0.01), tr::Verdict::Accepted);
  // A replay both older in sequence and far too late: out_of_order, not stale.
  EXPECT_EQ(v.check(angles(9, 0.0), offset + 1.0), tr::Verdict::OutOfOrder);
  // The last number again and late: duplicate.
  EXPECT_EQ(v.check(angles(11, 0.01), offset + 1.0), tr::Verdict::Duplicate);
  // Not finite (or out of range) before any sequence judgement.
  EXPECT_EQ(v.check(angles(9, 0.0, std::nan("")), offset + 1.0), tr::Verdict::NotFinite);
  EXPECT_EQ(v.check(angles(9, 0.0, 5.0), offset + 1.0), tr::Verdict::OutOfRange);
  tr::InputMessage three = angles(9, 0.0, std::nan(""));
  three.count = 3;
  EXPECT_EQ(v.check(three, offset + 1.0), tr::Verdict::WrongCount);
  // In order but late: stale; its number stays unused, so the same number in time is taken.
  EXPECT_EQ(v.check(angles(12, 0.02), offset + 0.02 + 0.2), tr::Verdict::Stale);
  EXPECT_EQ(v.check(angles(12, 0.02), offset + 0.021), tr::Verdict::Accepted);
  // Control messages have no time: never stale, only numbered (checkSequence).
  tr::InputMessage status;
  status.kind = tr::MessageKind::StatusRequest;
  status.seq = 13;
  status.has_seq = true;
  EXPECT_EQ(v.checkSequence(status, true), tr::Verdict::Accepted);
  EXPECT_EQ(v.checkSequence(status, true), tr::Verdict::Duplicate);
  status.has_seq = false;
  EXPECT_EQ(v.checkSequence(status, true), tr::Verdict::Malformed);   // with a key: seq required
  EXPECT_EQ(v.checkSequence(status, false), tr::Verdict::Accepted);  // without: old senders
  // Each control message counts as accepted like angles (3 + 1 + 1 + status 2).
  EXPECT_EQ(v.counters().accepted(), 5u);
}

TEST(ProtocolPoints, AHelloNeedsNoSeqAndMayCarryOne) {
  const std::string nonce(32, 'a');
  for (const std::string& text : {R"({"type":"hello","nonce":")" + nonce + "\"}",
                                 R"({"type":"hello","seq":7,"nonce":")" + nonce + "\"}"}) {
    tr::InputMessage m;
    ASSERT_EQ(tr::decodeInput({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, m),
              tr::DecodeError::None)
        << text;
    EXPECT_EQ(m.kind, tr::MessageKind::Hello);
    EXPECT_EQ(m.nonce[0], 0xAA);  // 32 hex characters = the 16 raw bytes (upper case too)
  }
  const std::string upper = R"({"type":"hello","nonce":")" + std::string(32, 'F') + "\"}";
  tr::InputMessage m;
  ASSERT_EQ(tr::decodeInput({reinterpret_cast<const std::uint8_t*>(upper.data()), upper.size()}, m), tr::DecodeError::None);
  EXPECT_EQ(m.nonce[15], 0xFF);
  const std::string short_nonce = R"({"type":"hello","nonce":"abcd"})";
  EXPECT_EQ(tr::decodeInput({reinterpret_cast<const std::uint8_t*>(short_nonce.data()), short_nonce.size()}, m),
            tr::DecodeError::Malformed);
}

TEST(ProtocolPoints, AKeyFileIsSixtyFourHexCharactersWhitespaceAnywhereIgnored) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string hex = "00112233445566778899aabbccddeeff00112233445566778899AABBCCDDEEFF";
  const auto load = [&](const std::string& text) {
    std::ofstream(dir / "k", std::ios::binary) << text;
    return tr::loadAuthKey(dir / "k");
  };
  const tr::AuthKey plain = load(hex);
  EXPECT_EQ(plain[0], 0x00);
  EXPECT_EQ(plain[31], 0xFF);  // either case
  EXPECT_EQ(load(hex + "\n"), plain);                                   // a trailing newline
  EXPECT_EQ(load(hex + "\r\n"), plain);                                 // CRLF
  EXPECT_EQ(load("  " + hex.substr(0, 32) + "\n" + hex.substr(32) + "\n\n"), plain);  // broken lines
  for (const std::string& bad : {hex.substr(1), hex + "0", hex.substr(2) + "zz", std::string()}) {
    EXPECT_THROW(load(bad), teleomap::InputError) << bad;
  }
  fs::remove_all(dir);
}

// The engage ramp as docs/runtime.md states it: within the velocity limits, over
// max(engage_time, kEngagePeakSpeed (4/3) x the largest joint distance / its limit), ending at the
// mapped pose.
TEST(ProtocolPoints, TheEngageRampLastsTheDocumentedTimeWithinTheVelocityLimits) {
  cy::TeleopConfig config;
  config.safety.enabled = false;  // the ramp itself, not the safety filter's scaling
  cy::TeleopPipeline p(config);
  const Eigen::VectorXd vmax = p.slave().velocityLimits();
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  teleomap::human::ArmAngles far{};
  far << 1.2, 0.8, 0.5, 1.5, 0.3, 0.2, 0.1;  // a pose whose mapped target is far from zero
  const double dt = 0.002;
  int ramp = 0;
  double fastest_share = 0.0;
  Eigen::VectorXd mapped;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::VectorXd before = cmd;
    const cy::PipelineStatus s = p.step(far, dt * i, dt, cmd);
    if (i == 0) mapped = p.mapped();
    if (!s.engaging) break;
    ++ramp;
    for (Eigen::Index k = 0; k < cmd.size(); ++k) {
      const double share = std::abs(cmd[k] - before[k]) / (vmax[k] * dt);
      EXPECT_LE(share, 1.0 + 1e-9) << "joint " << k + 1 << " step " << i;
      fastest_share = std::max(fastest_share, share);
    }
  }
  double expected = config.mapper.engage_time;
  for (Eigen::Index k = 0; k < cmd.size(); ++k) expected = std::max(expected, teleomap::mapping::kEngagePeakSpeed * std::abs(mapped[k]) / vmax[k]);
  EXPECT_NEAR((ramp + 1) * dt, expected, 2 * dt);
  EXPECT_GT(fastest_share, 0.5);  // a far pose: the blend's peak speed near the limit
  EXPECT_LT((cmd - p.mapped()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ProtocolPoints, TheLogStartsWithACommentLineThatReadersSkip) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_log_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "serve.csv";
  const auto r = teleomap::test::runCli("serve still --no-send --rate 100 --duration 0.3 --log " + log.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(log);
  std::string first, header;
  std::getline(in, first);
  std::getline(in, header);
  EXPECT_EQ(first, "# teleomap serve cycle log; angles [rad], distances [m], time [s]");
  EXPECT_EQ(header.rfind("t,state,qh1,", 0), 0u) << header;
  const std::size_t rows = teleomap::sim::readServeLog(log).time.size();
  EXPECT_GT(rows, 10u);
  // '#' lines anywhere are skipped (a user's note in the middle).
  std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t mid = rest.find('\n', rest.size() / 2) + 1;
  std::ofstream(dir / "noted.csv") << first << "\n" << header << "\n" << rest.substr(0, mid) << "# a note\n" << rest.substr(mid);
  EXPECT_EQ(teleomap::sim::readServeLog(dir / "noted.csv").time.size(), rows);
  fs::remove_all(dir);
}
