// Live suit streams: one datagram decoded into the seven angles (header checks, values, the
// skeleton's pose, the importer's per-frame decomposition), against the file importer's cost per
// frame of the same motion in the same run (parse, where there is a file, plus extraction, divided
// by the frames). Target: under 5 us per live frame.
#include <benchmark/benchmark.h>

#include <chrono>

#include "teleomap/core/file_io.hpp"
#include "teleomap/io/live_skeleton.hpp"
#include "teleomap/runtime/suit_streams.hpp"

namespace {

namespace tr = teleomap::runtime;
namespace tio = teleomap::io;

const std::string kClip = std::string(TELEOMAP_BENCH_DATA_DIR) + "/mocap/cmu_141_16_wave_hello.bvh";

const tio::SkeletonAnimation& mvnClip() {
  static const tio::SkeletonAnimation a = tio::asMvnSegments(tio::readBvhFile(kClip));
  return a;
}

void xsensLive(benchmark::State& state) {
  const auto& mvn = mvnClip();
  auto dec = tr::SuitDecoder::xsens({});
  std::vector<std::vector<std::uint8_t>> datagrams;
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  for (int i = 0; i < mvn.frames(); ++i) {
    tr::mvnSegmentPoses(mvn, i, seg);
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    std::vector<std::uint8_t> b(2048);
    b.resize(tr::encodeMvnPose(h, seg, b));
    datagrams.push_back(std::move(b));
  }
  tr::InputMessage m;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto e = dec->decode(datagrams[i], 0.0, m);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(m.q.data());
    i = (i + 1) % datagrams.size();
  }
}
BENCHMARK(xsensLive)->Name("suit/xsens_frame/teleomap")->Unit(benchmark::kMicrosecond);

// The file importer on the same motion (as MVN segments), per frame.
void xsensFileImport(benchmark::State& state) {
  const auto& mvn = mvnClip();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto clip = tio::extractArmMotion(mvn, {});
    benchmark::DoNotOptimize(clip.q.data());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                           static_cast<double>(mvn.frames()));
  }
}
BENCHMARK(xsensFileImport)->Name("suit/xsens_frame/file_import")->UseManualTime()->Unit(benchmark::kMicrosecond);

void noitomLive(benchmark::State& state) {
  const std::string text = teleomap::readTextFile(kClip);
  tio::BvhLayout layout;
  tio::parseBvhWithLayout(text, kClip, layout);
  auto dec = tr::SuitDecoder::noitomFromText(text, kClip, false, {});
  const std::size_t nv = static_cast<std::size_t>(layout.total), frames = layout.frame_values.size() / nv;
  std::vector<std::vector<std::uint8_t>> datagrams;
  for (std::size_t f = 0; f < frames; ++f) {
    std::vector<std::uint8_t> b(tr::kMaxSuitDatagram);
    b.resize(tr::encodeNeuronBinary(static_cast<std::uint32_t>(f), {layout.frame_values.data() + f * nv, nv}, false, false, b));
    datagrams.push_back(std::move(b));
  }
  tr::InputMessage m;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto e = dec->decode(datagrams[i], 0.0, m);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(m.q.data());
    i = (i + 1) % datagrams.size();
  }
}
BENCHMARK(noitomLive)->Name("suit/noitom_binary_frame/teleomap")->Unit(benchmark::kMicrosecond);

// The file importer (BVH parse and extraction) on the same file, per frame.
void noitomFileImport(benchmark::State& state) {
  const std::string text = teleomap::readTextFile(kClip);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto anim = tio::parseBvh(text, kClip);
    const auto clip = tio::extractArmMotion(anim, {});
    benchmark::DoNotOptimize(clip.q.data());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                           static_cast<double>(anim.frames()));
  }
}
BENCHMARK(noitomFileImport)->Name("suit/noitom_binary_frame/file_import")->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
