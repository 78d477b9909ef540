// Axis Neuron over TCP (issue 24; docs/runtime.md, "Suit streams"): frames cut out of a byte stream
// whatever its chunks, garbage skipped to the next frame; and a real ControlLoop connected as a
// TCP client to a test server sending the clip: frames taken, a dropped stream stops the slave
// (the watchdog) and is reconnected without help, frames taken again.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "support/paths.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/mocap_import.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/suit_streams.hpp"
#include "teleomap/runtime/suit_tcp.hpp"

namespace {

namespace fs = std::filesystem;
namespace tr = teleomap::runtime;
namespace cy = teleomap::cycle;
namespace tio = teleomap::io;
using namespace std::chrono_literals;

struct Clip {
  std::string path, text;
  tio::BvhLayout layout;
  std::vector<std::uint8_t> frame(std::size_t i, bool ascii) const {
    const std::size_t nv = static_cast<std::size_t>(layout.total);
    const std::span<const float> v(layout.frame_values.data() + (i % (layout.frame_values.size() / nv)) * nv, nv);
    std::vector<std::uint8_t> buf(tr::kMaxSuitDatagram);
    const std::size_t n = ascii ? tr::encodeNeuronAscii(0, "Avatar00", v, {reinterpret_cast<char*>(buf.data()), buf.size()})
                                : tr::encodeNeuronBinary(static_cast<std::uint32_t>(i), v, false, false, buf);
    buf.resize(n);
    if (ascii) buf.push_back('\n');  // Axis Neuron ends each string frame with a line break
    return buf;
  }
};

const Clip& clip() {
  static const Clip c = [] {
    Clip k;
    k.path = (fs::path(teleomap::test::testDataDir()) / "mocap" / "cmu_141_16_wave_hello.bvh").string();
    k.text = teleomap::readTextFile(k.path);
    tio::parseBvhWithLayout(k.text, k.path, k.layout);
    return k;
  }();
  return c;
}

}  // namespace

TEST(SuitTcp, FramesAreCutOutOfTheStreamWhateverItsChunks) {
  for (const bool ascii : {false, true}) {
    std::vector<std::uint8_t> stream;
    std::vector<std::vector<std::uint8_t>> sent;
    const std::string junk = ascii ? "" : "\x01\x02garbage\xFF";  // the ASCII form has no start token to find
    for (std::size_t i = 0; i < 5; ++i) {
      if (i == 2) stream.insert(stream.end(), junk.begin(), junk.end());
      sent.push_back(clip().frame(i, ascii));
      stream.insert(stream.end(), sent.back().begin(), sent.back().end());
    }
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{100000}}) {
      std::vector<std::uint8_t> buf;
      std::size_t fed = 0, skipped = 0, k = 0;
      while (true) {
        std::span<const std::uint8_t> frame;
        std::size_t consumed = 0;
        const tr::SuitFrame f = tr::nextSuitFrame(buf, ascii, frame, consumed);
        if (f == tr::SuitFrame::Frame) {
          ASSERT_LT(k, sent.size());
          const std::vector<std::uint8_t>& want = sent[k++];
          // ASCII: up to the closing "||"; what follows it (the line break) leads the next frame,
          // whose decoder skips it as white space.
          const std::size_t close = ascii ? std::string(want.begin(), want.end()).rfind("||") + 2 : want.size();
          const std::size_t lead = ascii && k > 1 ? sent[k - 2].size() - (std::string(sent[k - 2].begin(), sent[k - 2].end()).rfind("||") + 2) : 0;
          ASSERT_EQ(frame.size(), close + lead) << chunk;
          EXPECT_TRUE(std::equal(want.begin(), want.begin() + static_cast<long>(close), frame.begin() + static_cast<long>(lead)));
          buf.erase(buf.begin(), buf.begin() + static_cast<long>(consumed));
          continue;
        }
        if (f == tr::SuitFrame::Skip) {
          skipped += consumed;
          buf.erase(buf.begin(), buf.begin() + static_cast<long>(consumed));
          continue;
        }
        if (fed == stream.size()) break;
        const std::size_t n = std::min(chunk, stream.size() - fed);
        buf.insert(buf.end(), stream.begin() + static_cast<long>(fed), stream.begin() + static_cast<long>(fed + n));
        fed += n;
      }
      EXPECT_EQ(k, sent.size()) << (ascii ? "ascii" : "binary") << " chunk " << chunk;
      EXPECT_EQ(skipped, junk.size()) << chunk;
    }
  }
}

TEST(SuitTcp, TheLoopConnectsReconnectsAndTheWatchdogStopsInBetween) {
  for (const bool ascii : {false, true}) {
    auto dec = tr::SuitDecoder::noitomFromText(clip().text, clip().path, ascii, {});
    cy::TeleopPipeline pipeline(cy::TeleopConfig{});
    // The suit's server (Axis Neuron's side): loopback, any free port.
    const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(::listen(server, 2), 0);
    socklen_t len = sizeof a;
    ::getsockname(server, reinterpret_cast<sockaddr*>(&a), &len);
    tr::ServeConfig c;
    c.rate = 200;
    c.listen = {"127.0.0.1", 0};
    c.send_to.reset();
    // 0.25 s: a loaded machine's stall of the sender is no drop; each drop's gap (0.5 s until the
    // reconnection, 0.5 s at the end) is still well beyond it.
    c.watchdog_timeout = 0.25;
    c.input_limits.lower.assign(7, -6.0);
    c.input_limits.upper.assign(7, 6.0);
    c.input_limits.max_age = 10.0;  // staleness is not what this test is about
    c.suit = dec.get();
    c.suit_connect = tr::Endpoint{"127.0.0.1", ntohs(a.sin_port)};
    c.duration = 2.0;
    tr::ControlLoop loop(c, pipeline);
    std::atomic<int> sent{0};
    std::thread suit([&] {
      std::size_t i = 0;
      for (int connection = 0; connection < 2; ++connection) {
        const int client = ::accept(server, nullptr, nullptr);
        if (client < 0) return;
        // 0.5 s of frames at 100 Hz, sent in two pieces each so that no frame is one segment.
        for (int k = 0; k < 50; ++k, ++i) {
          const auto f = clip().frame(i, ascii);
          ::send(client, f.data(), f.size() / 2, MSG_NOSIGNAL);
          std::this_thread::sleep_for(1ms);
          ::send(client, f.data() + f.size() / 2, f.size() - f.size() / 2, MSG_NOSIGNAL);
          ++sent;
          std::this_thread::sleep_for(9ms);
        }
        ::close(client);  // the stream drops
        std::this_thread::sleep_for(300ms);
      }
    });
    std::atomic<bool> stop{false};
    loop.run(stop);
    suit.join();
    ::close(server);
    const tr::ServeSummary& s = loop.summary();
    ASSERT_NE(loop.suitTcp(), nullptr);
    EXPECT_EQ(loop.suitTcp()->connections(), 2u) << (ascii ? "ascii" : "binary");
    EXPECT_EQ(loop.suitTcp()->drops(), 2u);
    EXPECT_EQ(loop.suitTcp()->skippedBytes(), 0u);
    EXPECT_EQ(sent.load(), 100);
    EXPECT_GE(s.input.accepted(), 95u) << (ascii ? "ascii" : "binary");  // every frame, whatever the segments
    EXPECT_EQ(s.input.rejected(), 0u);
    EXPECT_EQ(s.watchdog_stops, 2u);  // once after each drop: nothing came in between
    char status[4096];
    const std::size_t n = loop.formatStatus(status);
    EXPECT_NE(std::string(status, n).find("\"tcp\":{\"connected\":false,\"connections\":2,\"drops\":2"), std::string::npos)
        << std::string(status, n);
  }
}
