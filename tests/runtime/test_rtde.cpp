// The Universal Robots link (issue 24; docs/runtime.md, "Universal Robots (ur-rtde)"): the RTDE
// codec against bytes written by hand from UR's RTDE guide (big-endian, uint16 size + uint8 type),
// the stream framing, the servo program, `--robot KIND:ADDRESS`, and the link against the repo's
// emulator in-process: handshake, state, commands into the registers, the program, refusals,
// a dropped connection and its reconnection, and a cycle that allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "support/alloc_counter.hpp"
#include "support/loop_fixtures.hpp"
#include "support/paths.hpp"
#include "support/ur_emulator.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/robot_link.hpp"
#include "teleomap/runtime/rtde.hpp"
#include "teleomap/runtime/ur_rtde_link.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
namespace rtde = teleomap::runtime::rtde;
using namespace std::chrono_literals;

namespace {

void putBe64(std::vector<std::uint8_t>& v, double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, 8);
  for (int i = 7; i >= 0; --i) v.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}
void putBe32(std::vector<std::uint8_t>& v, std::uint32_t u) {
  for (int i = 3; i >= 0; --i) v.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

// A state package as the guide describes it, byte by byte.
std::vector<std::uint8_t> handMadeState(std::uint8_t recipe) {
  std::vector<std::uint8_t> v{0x00, 0x78, 'U', recipe};  // 120 bytes
  putBe64(v, 1234.5);                                     // timestamp
  for (int j = 0; j < 6; ++j) putBe64(v, 0.1 * (j + 1));   // actual_q
  for (int j = 0; j < 6; ++j) putBe64(v, -0.01 * (j + 1)); // actual_qd
  putBe32(v, 7);                                          // robot_mode RUNNING
  putBe32(v, 3);                                          // safety_mode PROTECTIVE_STOP
  putBe32(v, 2);                                          // runtime_state PLAYING
  return v;
}

}  // namespace

TEST(Rtde, StateDecodesFromTheGuidesLayout) {
  const auto bytes = handMadeState(1);
  ASSERT_EQ(bytes.size(), rtde::kStateBytes);
  rtde::UrState s;
  ASSERT_EQ(rtde::decodeState(bytes, 1, s), rtde::RtdeError::None);
  EXPECT_EQ(s.timestamp, 1234.5);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_DOUBLE_EQ(s.q[j], 0.1 * static_cast<double>(j + 1));
    EXPECT_DOUBLE_EQ(s.qd[j], -0.01 * static_cast<double>(j + 1));
  }
  EXPECT_EQ(s.robot_mode, 7);
  EXPECT_EQ(s.safety_mode, 3);
  EXPECT_EQ(s.runtime_state, 2u);
  // Our encoder writes the same bytes.
  std::array<std::uint8_t, 256> out{};
  ASSERT_EQ(rtde::encodeState(s, 1, out), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), out.begin()));
}

TEST(Rtde, DamagedStatesAreRefusedByReason) {
  rtde::UrState s;
  auto bytes = handMadeState(1);
  EXPECT_EQ(rtde::decodeState(bytes, 2, s), rtde::RtdeError::WrongRecipe);
  auto wrong_type = bytes;
  wrong_type[2] = 'M';
  EXPECT_EQ(rtde::decodeState(wrong_type, 1, s), rtde::RtdeError::WrongType);
  auto shorter = bytes;
  shorter.pop_back();
  EXPECT_EQ(rtde::decodeState(shorter, 1, s), rtde::RtdeError::WrongSize);  // the header says 120
  shorter[1] = 0x77;
  EXPECT_EQ(rtde::decodeState(shorter, 1, s), rtde::RtdeError::WrongSize);  // a recipe of other fields
  EXPECT_EQ(rtde::decodeState(std::span<const std::uint8_t>(bytes.data(), 3), 1, s), rtde::RtdeError::Truncated);
  auto nan = bytes;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::uint8_t> nb;
  putBe64(nb, q);
  std::copy(nb.begin(), nb.end(), nan.begin() + 12);  // actual_q[0]
  EXPECT_EQ(rtde::decodeState(nan, 1, s), rtde::RtdeError::NotFinite);
}

TEST(Rtde, CommandEncodesTheInputRecipe) {
  rtde::UrCommand c;
  c.counter = 258;
  c.mode = rtde::CommandMode::Servo;
  for (std::size_t j = 0; j < 6; ++j) c.q[j] = -1.5 + 0.25 * static_cast<double>(j);
  std::array<std::uint8_t, 128> out{};
  ASSERT_EQ(rtde::encodeCommand(c, 2, out), rtde::kCommandBytes);
  std::vector<std::uint8_t> want{0x00, 0x3C, 'U', 2};
  putBe32(want, 258);
  putBe32(want, 1);
  for (double v : c.q) putBe64(want, v);
  ASSERT_EQ(want.size(), rtde::kCommandBytes);
  EXPECT_TRUE(std::equal(want.begin(), want.end(), out.begin()));
  rtde::UrCommand back;
  ASSERT_EQ(rtde::decodeCommand({out.data(), rtde::kCommandBytes}, 2, back), rtde::RtdeError::None);
  EXPECT_EQ(back.counter, 258);
  EXPECT_EQ(back.mode, rtde::CommandMode::Servo);
  EXPECT_EQ(back.q, c.q);
  // Never a NaN into a servo target; never a buffer overrun.
  c.q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rtde::encodeCommand(c, 2, out), 0u);
  c.q[3] = 0.0;
  EXPECT_EQ(rtde::encodeCommand(c, 2, std::span<std::uint8_t>(out.data(), 59)), 0u);
}

TEST(Rtde, ControlPackagesFollowTheGuide) {
  std::array<std::uint8_t, 512> out{};
  ASSERT_EQ(rtde::encodeRequestProtocolVersion(2, out), 5u);
  EXPECT_EQ((std::vector<std::uint8_t>(out.begin(), out.begin() + 5)), (std::vector<std::uint8_t>{0, 5, 'V', 0, 2}));
  ASSERT_EQ(rtde::encodeEmpty('v', out), 3u);
  EXPECT_EQ(out[1], 3);
  const std::size_t n = rtde::encodeSetupOutputs(500.0, rtde::kOutputRecipe, out);
  ASSERT_EQ(n, 3 + 8 + rtde::kOutputRecipe.size());
  std::vector<std::uint8_t> f;
  putBe64(f, 500.0);
  EXPECT_TRUE(std::equal(f.begin(), f.end(), out.begin() + 3));  // v2: the frequency first
  double freq = 0;
  std::string_view names;
  ASSERT_TRUE(rtde::decodeSetupOutputs({out.data(), n}, freq, names));
  EXPECT_EQ(freq, 500.0);
  EXPECT_EQ(names, rtde::kOutputRecipe);
  const std::size_t m = rtde::encodeTextMessage("hello", "teleomap", 3, out);
  std::string_view msg, src;
  std::uint8_t level = 0;
  ASSERT_TRUE(rtde::decodeTextMessage({out.data(), m}, msg, src, level));
  EXPECT_EQ(msg, "hello");
  EXPECT_EQ(src, "teleomap");
  EXPECT_EQ(level, 3);
  EXPECT_FALSE(rtde::decodeTextMessage({out.data(), m - 1}, msg, src, level));
  std::array<std::uint32_t, 4> v{}, w{5, 11, 2, 1234};
  ASSERT_TRUE(rtde::decodeControllerVersion({out.data(), rtde::encodeControllerVersion(w, out)}, v));
  EXPECT_EQ(v, w);
}

TEST(Rtde, TheStreamIsFramedByTheSizeField) {
  std::vector<std::uint8_t> stream = handMadeState(1);
  std::array<std::uint8_t, 64> extra{};
  const std::size_t n = rtde::encodeAccepted('S', true, extra);
  stream.insert(stream.end(), extra.begin(), extra.begin() + static_cast<long>(n));
  std::span<const std::uint8_t> pkg;
  for (std::size_t k = 0; k < rtde::kStateBytes; ++k) {
    EXPECT_EQ(rtde::nextPackage({stream.data(), k}, pkg), rtde::Frame::Incomplete) << k;
  }
  ASSERT_EQ(rtde::nextPackage(stream, pkg), rtde::Frame::Package);
  EXPECT_EQ(pkg.size(), rtde::kStateBytes);
  ASSERT_EQ(rtde::nextPackage(std::span<const std::uint8_t>(stream).subspan(pkg.size()), pkg), rtde::Frame::Package);
  EXPECT_EQ(pkg.size(), 4u);
  const std::vector<std::uint8_t> tiny{0, 2, 'U'}, huge{0x10, 0x01, 'U'};
  EXPECT_EQ(rtde::nextPackage(tiny, pkg), rtde::Frame::Bad);
  EXPECT_EQ(rtde::nextPackage(huge, pkg), rtde::Frame::Bad);
}

TEST(Rtde, DecodeAndEncodeAllocateNothing) {
  const auto bytes = handMadeState(1);
  rtde::UrState s;
  rtde::UrCommand c;
  std::array<std::uint8_t, 128> out{};
  std::size_t total = 0;
  teleomap::test::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    std::span<const std::uint8_t> pkg;
    if (rtde::nextPackage(bytes, pkg) == rtde::Frame::Package && rtde::decodeState(pkg, 1, s) == rtde::RtdeError::None) {
      c.counter = i;
      c.q = s.q;
      total += rtde::encodeCommand(c, 2, out);
    }
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(total, 1000 * rtde::kCommandBytes);
}

TEST(Rtde, TheServoProgramReadsTheRecipesRegistersAndHasAWatchdog) {
  tr::UrScriptSettings s;
  s.period = 0.002;
  s.watchdog = 0.1;
  const std::string p = tr::urServoScript(s);
  EXPECT_NE(p.find("teleomap_dt = 0.002000"), std::string::npos) << p;
  EXPECT_NE(p.find("teleomap_quiet_limit = 50\n"), std::string::npos) << p;
  EXPECT_NE(p.find("counter = read_input_integer_register(0)"), std::string::npos);
  EXPECT_NE(p.find("mode = read_input_integer_register(1)"), std::string::npos);
  EXPECT_NE(p.find("read_input_float_register(5)]"), std::string::npos);
  EXPECT_NE(p.find("servoj(q, 0, 0, teleomap_dt, teleomap_lookahead, teleomap_gain)"), std::string::npos);
  EXPECT_NE(p.find("stopj(teleomap_deceleration)"), std::string::npos);
  EXPECT_EQ(p.substr(0, 22), "def teleomap_servo():\n");
  EXPECT_EQ(p.substr(p.size() - 5), "\nend\n");  // one def block, nothing after it (a second program)
  s.period = 0.008;
  EXPECT_NE(tr::urServoScript(s).find("teleomap_quiet_limit = 13\n"), std::string::npos);  // ceil(0.1 / 0.008)
}

TEST(Rtde, RobotLinkSpecsAreCheckedUpFront) {
  EXPECT_TRUE(tr::isRobotLinkSpec("ur-rtde:192.168.1.10"));
  EXPECT_FALSE(tr::isRobotLinkSpec("ur5"));
  const tr::RobotLinkSpec u = tr::parseRobotLinkSpec("ur-rtde:192.168.1.10", "--robot");
  EXPECT_EQ(u.kind, tr::RobotLinkKind::UrRtde);
  EXPECT_EQ(u.host, "192.168.1.10");
  EXPECT_EQ(u.port, 30004);
  EXPECT_EQ(u.script_port, 30002);
  const tr::RobotLinkSpec o = tr::parseRobotLinkSpec("ur-rtde:127.0.0.1:40004:40002", "--robot");
  EXPECT_EQ(o.port, 40004);
  EXPECT_EQ(o.script_port, 40002);
  const tr::RobotLinkSpec t = tr::parseRobotLinkSpec("teleomap:127.0.0.1:9000", "--robot");
  EXPECT_EQ(t.kind, tr::RobotLinkKind::Teleomap);
  EXPECT_EQ(t.port, 9000);
  for (const char* bad : {"teleomap:127.0.0.1", "teleomap:127.0.0.1:0", "ur-rtde:", "ur-rtde:robot.local",
                          "ur-rtde:1.2.3.4:70000", "ur-rtde:1.2.3.4:1:2:3", "kuka:1.2.3.4", "ur-rtde:1.2.3.4:+5"}) {
    try {
      tr::parseRobotLinkSpec(bad, "--robot");
      ADD_FAILURE() << bad << " was taken";
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--robot"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

namespace {

teleomap::test::UrEmulatorConfig emulatorConfig() {
  teleomap::test::UrEmulatorConfig c;
  c.q0 = {0.1, -1.2, 1.0, -1.4, -1.57, 0.3};
  c.lower.fill(-6.2832);
  c.upper.fill(6.2832);
  return c;
}

tr::RobotLinkSetup ur5Setup() {
  tr::RobotLinkSetup s;
  s.dof = 6;
  s.lower.assign(6, -6.2832);
  s.upper.assign(6, 6.2832);
  s.rate = 500;
  s.watchdog = 0.1;
  return s;
}

// Reads until a state arrives or `timeout` [s] passes; the last event's kind.
tr::LinkEvent readUntilState(tr::UrRtdeLink& link, tr::RobotMessage& m, double timeout) {
  const double end = tr::monotonicSeconds() + timeout;
  tr::LinkEvent last;
  while (tr::monotonicSeconds() < end) {
    for (int i = 0; i < 64; ++i) {
      const tr::LinkEvent e = link.read(tr::monotonicSeconds(), m);
      if (e.kind == tr::LinkEventKind::Empty) break;
      last = e;
      if (e.kind == tr::LinkEventKind::State || e.kind == tr::LinkEventKind::Rejected) return e;
    }
    std::this_thread::sleep_for(1ms);
  }
  return last;
}

}  // namespace

TEST(UrRtdeLink, HandshakeStateCommandsProgramAndStop) {
  teleomap::test::UrEmulator emu(emulatorConfig());
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  const tr::LinkEvent first = readUntilState(link, m, 3.0);
  ASSERT_EQ(first.kind, tr::LinkEventKind::State) << link.status().reason;
  EXPECT_TRUE(first.new_session);
  EXPECT_TRUE(link.status().connected);
  EXPECT_EQ(link.frequency(), 500.0);  // e-Series
  ASSERT_EQ(m.nq, 6);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(m.q[j], emulatorConfig().q0[j]);
  const auto r0 = emu.report();
  EXPECT_EQ(r0.protocol_version, 2);
  EXPECT_EQ(r0.frequency, 500.0);
  EXPECT_EQ(r0.output_recipe, rtde::kOutputRecipe);
  EXPECT_EQ(r0.input_recipe, rtde::kInputRecipe);
  // Commands: a small move from where the arm is; the program goes once a target is set.
  std::array<double, 6> target = emulatorConfig().q0;
  const double start = tr::monotonicSeconds();
  cy::PipelineStatus st;
  while (tr::monotonicSeconds() - start < 1.5) {
    const double t = tr::monotonicSeconds() - start;
    target[0] = emulatorConfig().q0[0] + 0.2 * std::min(1.0, t);
    tr::RobotCommand c;
    c.q = target;
    c.status = &st;
    EXPECT_TRUE(link.send(c, tr::monotonicSeconds()));
    readUntilState(link, m, 0.01);
    std::this_thread::sleep_for(2ms);
  }
  const auto r1 = emu.report();
  EXPECT_TRUE(r1.script_errors.empty()) << r1.script_errors.front();
  EXPECT_EQ(r1.program_starts, 1);
  EXPECT_TRUE(r1.program_running);
  EXPECT_GT(r1.command_packages, 150);  // one per loop pass (about 4 ms each; fewer on a loaded machine)
  EXPECT_NEAR(emu.q()[0], emulatorConfig().q0[0] + 0.2, 0.02);  // the arm followed
  EXPECT_NEAR(r1.script_dt, 0.002, 1e-9);
  EXPECT_EQ(r1.quiet_limit, 50);
  // The end of the run: the program's stop mode.
  link.stop(tr::monotonicSeconds());
  std::this_thread::sleep_for(100ms);
  const auto r2 = emu.report();
  EXPECT_EQ(r2.stop_reason, "stop");
  EXPECT_FALSE(r2.program_running);
}

TEST(UrRtdeLink, QuietTeleomapIsStoppedByTheProgramsWatchdog) {
  teleomap::test::UrEmulator emu(emulatorConfig());
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  ASSERT_EQ(readUntilState(link, m, 3.0).kind, tr::LinkEventKind::State);
  std::array<double, 6> target = emulatorConfig().q0;
  cy::PipelineStatus st;
  const double start = tr::monotonicSeconds();
  while (!emu.report().program_running && tr::monotonicSeconds() - start < 3.0) {
    tr::RobotCommand c;
    c.q = target;
    c.status = &st;
    link.send(c, tr::monotonicSeconds());
    readUntilState(link, m, 0.002);
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(emu.report().program_running);
  // teleomap goes quiet (no more sends, no stop): the counter stands still.
  const double quiet_from = tr::monotonicSeconds();
  while (emu.report().program_running && tr::monotonicSeconds() - quiet_from < 1.0) std::this_thread::sleep_for(1ms);
  const auto r = emu.report();
  EXPECT_EQ(r.stop_reason, "watchdog");
  EXPECT_LE(r.stop_time - r.last_counter_time, 0.1 + 3 * emu.period());
  // Not much sooner either: the program counts 50 controller periods; the emulator's periods run
  // on a sleeping thread, and after a late wake-up it catches up a few at once (a loaded machine).
  EXPECT_GE(r.stop_time - r.last_counter_time, 0.1 - 10 * emu.period());
}

TEST(UrRtdeLink, ProtectiveStopAndNotRunningAreRefusedWithTheReason) {
  auto cfg = emulatorConfig();
  cfg.safety_mode = 3;
  teleomap::test::UrEmulator emu(cfg);
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  tr::LinkEvent e = readUntilState(link, m, 3.0);
  ASSERT_EQ(e.kind, tr::LinkEventKind::Rejected);
  EXPECT_EQ(e.verdict, tr::Verdict::NotReady);
  EXPECT_NE(std::string(link.status().reason).find("PROTECTIVE_STOP"), std::string::npos) << link.status().reason;
  emu.setSafetyMode(1);
  emu.setRobotMode(3);  // POWER_OFF
  std::this_thread::sleep_for(20ms);
  for (int i = 0; i < 20; ++i) e = readUntilState(link, m, 0.05);
  ASSERT_EQ(e.kind, tr::LinkEventKind::Rejected);
  EXPECT_NE(std::string(link.status().reason).find("not RUNNING (robot mode POWER_OFF)"), std::string::npos)
      << link.status().reason;
  emu.setRobotMode(7);
  std::this_thread::sleep_for(20ms);
  for (int i = 0; i < 20 && e.kind != tr::LinkEventKind::State; ++i) e = readUntilState(link, m, 0.05);
  EXPECT_EQ(e.kind, tr::LinkEventKind::State);
  EXPECT_EQ(link.status().reason, "");
}

TEST(UrRtdeLink, ADroppedConnectionIsSeenAtOnceAndReconnected) {
  teleomap::test::UrEmulator emu(emulatorConfig());
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  ASSERT_EQ(readUntilState(link, m, 3.0).kind, tr::LinkEventKind::State);
  emu.dropRtde();
  const double dropped = tr::monotonicSeconds();
  while (link.status().connected && tr::monotonicSeconds() - dropped < 1.0) {
    link.read(tr::monotonicSeconds(), m);
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_FALSE(link.status().connected);
  EXPECT_LT(tr::monotonicSeconds() - dropped, 0.05);  // the link knows within a few cycles
  EXPECT_EQ(link.status().drops, 1u);
  const tr::LinkEvent again = readUntilState(link, m, 2.0);
  ASSERT_EQ(again.kind, tr::LinkEventKind::State) << link.status().reason;
  EXPECT_TRUE(again.new_session);  // sequence and clock start afresh
  EXPECT_EQ(link.status().sessions, 2u);
  EXPECT_EQ(emu.report().rtde_connections, 2);
}

TEST(UrRtdeLink, TheStreamingCycleAllocatesNothing) {
  teleomap::test::UrEmulator emu(emulatorConfig());
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  ASSERT_EQ(readUntilState(link, m, 3.0).kind, tr::LinkEventKind::State);
  std::array<double, 6> target = emulatorConfig().q0;
  cy::PipelineStatus st;
  tr::RobotCommand c;
  c.q = target;
  c.status = &st;
  std::size_t states = 0, heap = 0;
  const double start = tr::monotonicSeconds();
  while (tr::monotonicSeconds() - start < 0.5) {
    {
      teleomap::test::AllocationCounter counter;
      for (int i = 0; i < 16; ++i) {
        const tr::LinkEvent e = link.read(tr::monotonicSeconds(), m);
        if (e.kind == tr::LinkEventKind::Empty) break;
        states += e.kind == tr::LinkEventKind::State;
      }
      link.send(c, tr::monotonicSeconds());
      heap += counter.count();
    }
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_EQ(heap, 0u);
  EXPECT_GT(states, 100u);
}

TEST(UrRtdeLink, TheDocsPythonClientReadsTheEmulatorsStates) {
  // docs/runtime.md's minimal RTDE client, written from the guide, run as it is printed (host,
  // port and the endless loop replaced): the emulator and teleomap agree on the packages with it.
  if (std::system("python3 -c pass > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const std::filesystem::path docs = std::filesystem::path(teleomap::test::testDataDir()).parent_path() / "docs" / "runtime.md";
  std::ifstream in(docs);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t at = text.find("A minimal RTDE state client");
  ASSERT_NE(at, std::string::npos);
  const std::size_t begin = text.find("```python\n", at) + 10, end = text.find("```", begin);
  std::string script = text.substr(begin, end - begin);
  teleomap::test::UrEmulator emu(emulatorConfig());
  const auto replace = [&](const std::string& a, const std::string& b) {
    const std::size_t k = script.find(a);
    ASSERT_NE(k, std::string::npos) << a;
    script.replace(k, a.size(), b);
  };
  replace("(\"192.168.1.10\", 30004)", "(\"127.0.0.1\", " + std::to_string(emu.rtdePort()) + ")");
  replace("while True:", "for _ in range(50):");
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("teleomap_rtde_client_" + std::to_string(::getpid()) + ".py");
  std::ofstream(file) << script;
  FILE* p = popen(("timeout 20 python3 " + file.string() + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  EXPECT_EQ(pclose(p), 0) << out;
  std::filesystem::remove(file);
  EXPECT_NE(out.find("robot_mode 7 safety_mode 1"), std::string::npos) << out;
  EXPECT_NE(out.find("[0.1, -1.2, 1.0, -1.4, -1.57, 0.3]"), std::string::npos) << out;  // actual_q as the emulator holds it
  EXPECT_EQ(emu.report().frequency, 500.0);
}

TEST(UrRtdeLink, AControlLoopOnTheLinkTakesStatesCommandsAndAllocatesNothing) {
  // The whole cycle on the UR link, the handshake and the program's sending included: a real
  // ControlLoop with the ur5 pipeline, no operator input (it waits, holding the arm where it is).
  teleomap::test::UrEmulator emu(emulatorConfig());
  cy::TeleopConfig tc;
  tc.robot = "ur5";
  cy::TeleopPipeline pipeline(tc);
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to.reset();
  c.robot_link = &link;
  c.duration = 1.5;
  const Eigen::VectorXd lo = pipeline.master().lowerLimits(), hi = pipeline.master().upperLimits();
  c.input_limits.lower.assign(lo.data(), lo.data() + lo.size());
  c.input_limits.upper.assign(hi.data(), hi.data() + hi.size());
  tr::ControlLoop loop(c, pipeline);
  std::atomic<bool> stop{false};
  const std::size_t allocations = teleomap::test::allocationsOfCycles(loop, stop);
  EXPECT_EQ(allocations, 0u);
  const tr::ServeSummary& s = loop.summary();
  EXPECT_GT(s.robot.accepted(), 300u);  // 500 Hz for most of 1.5 s
  EXPECT_EQ(s.robot.rejected(), 0u);
  EXPECT_GT(s.commands_sent, 300u);
  EXPECT_EQ(s.robot_sessions, 1u);
  EXPECT_EQ(s.limit_violations, 0u);
  // finish(): the program's stop mode (the emulator takes it within a period or two).
  for (int i = 0; i < 500 && emu.report().program_running; ++i) std::this_thread::sleep_for(1ms);
  const auto r = emu.report();
  EXPECT_EQ(r.program_starts, 1);
  EXPECT_TRUE(r.script_errors.empty());
  EXPECT_EQ(r.stop_reason, "stop");
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(emu.q()[j], emulatorConfig().q0[j], 1e-9);  // held where it was
}

TEST(UrRtdeLink, ACb3ControllerStreamsAt125HzAndGetsAn8MsServoProgram) {
  auto cfg = emulatorConfig();
  cfg.version = {3, 15, 7, 0};
  teleomap::test::UrEmulator emu(cfg);
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
  link.connect(ur5Setup());
  tr::RobotMessage m;
  ASSERT_EQ(readUntilState(link, m, 3.0).kind, tr::LinkEventKind::State) << link.status().reason;
  EXPECT_EQ(link.frequency(), 125.0);
  EXPECT_EQ(emu.report().frequency, 125.0);
  std::array<double, 6> target = cfg.q0;
  cy::PipelineStatus st;
  tr::RobotCommand c;
  c.q = target;
  c.status = &st;
  const double start = tr::monotonicSeconds();
  while (!emu.report().program_running && tr::monotonicSeconds() - start < 3.0) {
    link.send(c, tr::monotonicSeconds());
    readUntilState(link, m, 0.008);
  }
  const auto r = emu.report();
  EXPECT_TRUE(r.program_running);
  EXPECT_TRUE(r.script_errors.empty()) << r.script_errors.front();
  EXPECT_NEAR(r.script_dt, 0.008, 1e-9);
  EXPECT_EQ(r.quiet_limit, 13);
}

TEST(UrRtdeLink, HandshakeRefusalsNameTheCauseAndAreRetried) {
  {
    auto cfg = emulatorConfig();
    cfg.max_protocol = 1;
    teleomap::test::UrEmulator emu(cfg);
    tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
    link.connect(ur5Setup());
    tr::RobotMessage m;
    EXPECT_NE(readUntilState(link, m, 0.6).kind, tr::LinkEventKind::State);
    EXPECT_NE(std::string(link.status().reason).find("protocol version 2"), std::string::npos) << link.status().reason;
    EXPECT_FALSE(link.status().connected);
    EXPECT_GE(emu.report().rtde_connections, 2);  // tried again every 0.2 s
  }
  {
    auto cfg = emulatorConfig();
    cfg.registers_in_use = true;
    teleomap::test::UrEmulator emu(cfg);
    tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", emu.rtdePort(), emu.scriptPort()});
    link.connect(ur5Setup());
    tr::RobotMessage m;
    EXPECT_NE(readUntilState(link, m, 0.5).kind, tr::LinkEventKind::State);
    EXPECT_NE(std::string(link.status().reason).find("IN_USE"), std::string::npos) << link.status().reason;
  }
  {
    // Nothing listens: the connection is refused, named, and tried again.
    std::uint16_t port = 0;
    {
      teleomap::test::UrEmulator gone(emulatorConfig());
      port = gone.rtdePort();
    }
    tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", port, 9});
    link.connect(ur5Setup());
    tr::RobotMessage m;
    EXPECT_EQ(readUntilState(link, m, 0.3).kind, tr::LinkEventKind::Empty);
    EXPECT_NE(std::string(link.status().reason).find("RTDE: cannot connect"), std::string::npos) << link.status().reason;
  }
  // A 5-joint slave is refused at set-up.
  tr::UrRtdeLink link({tr::RobotLinkKind::UrRtde, "127.0.0.1", 30004, 30002});
  tr::RobotLinkSetup five = ur5Setup();
  five.dof = 5;
  EXPECT_THROW(link.connect(five), teleomap::InputError);
}
