// Live suit streams: every datagram of a clip decoded into the seven angles (header checks, values,
// the skeleton's pose, the importer's per-frame decomposition), against the file importer on the
// same motion in the same run (parse, where there is a file, plus extraction). Both process the
// whole clip per iteration, so the ratio is per frame; items/s = frames/s (1e6 / items_per_second
// = us per frame). Target: under 5 us per live frame.
#include <benchmark/benchmark.h>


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
  for (auto _ : state) {
    for (const auto& d : datagrams) {
      const auto e = dec->decode(d, 0.0, m);
      benchmark::DoNotOptimize(e);
      benchmark::DoNotOptimize(m.q.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(datagrams.size()));
}
BENCHMARK(xsensLive)->Name("suit/xsens_clip/teleomap")->Unit(benchmark::kMillisecond);

// The same clip as joint-angle datagrams (type 20): 22 joints' Euler angles to the model's segments.
void xsensJointAnglesLive(benchmark::State& state) {
  const auto& mvn = mvnClip();
  auto dec = tr::SuitDecoder::xsens({});
  std::vector<std::vector<std::uint8_t>> datagrams;
  std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
  for (int i = 0; i < mvn.frames(); ++i) {
    tr::mvnJointAngles(mvn, i, joints);
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    std::vector<std::uint8_t> b(2048);
    b.resize(tr::encodeMvnJointAngles(h, joints, b));
    datagrams.push_back(std::move(b));
  }
  tr::InputMessage m;
  for (auto _ : state) {
    for (const auto& d : datagrams) {
      const auto e = dec->decode(d, 0.0, m);
      benchmark::DoNotOptimize(e);
      benchmark::DoNotOptimize(m.q.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(datagrams.size()));
}
BENCHMARK(xsensJointAnglesLive)->Name("suit/xsens_joint_angles_clip/teleomap")->Unit(benchmark::kMillisecond);

// The file importer on what the joint angles convey (the clip's rotations on the model, io::mvnOnModel), per frame.
void xsensJointAnglesFileImport(benchmark::State& state) {
  const tio::SkeletonAnimation model = tio::mvnOnModel(mvnClip());
  for (auto _ : state) {
    const auto clip = tio::extractArmMotion(model, {});
    benchmark::DoNotOptimize(clip.q.data());
  }
  state.SetItemsProcessed(state.iterations() * model.frames());
}
BENCHMARK(xsensJointAnglesFileImport)->Name("suit/xsens_joint_angles_clip/file_import")->Unit(benchmark::kMillisecond);

// A gloved suit: CMU 13_26 (thumb and index bones) as pose datagrams with the 40 finger-tracking
// segments (63 items), the grasp aperture read from them; against the same clip's 23-segment
// datagrams in the same run (the cost of the finger block and the aperture).
const tio::SkeletonAnimation& mvnFingerClip() {
  static const tio::SkeletonAnimation a =
      tio::asMvnSegments(tio::readBvhFile(std::string(TELEOMAP_BENCH_DATA_DIR) + "/mocap/cmu_13_26_direct_traffic_wave.bvh"), {}, true);
  return a;
}

void xsensFingersLive(benchmark::State& state) {
  const bool fingers = state.range(0) != 0;
  const auto& mvn = mvnFingerClip();
  auto dec = tr::SuitDecoder::xsens({});
  std::vector<std::vector<std::uint8_t>> datagrams;
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fseg;
  std::vector<tr::MvnSegmentPose> all;
  for (int i = 0; i < mvn.frames(); ++i) {
    tr::mvnSegmentPoses(mvn, i, seg);
    tr::mvnFingerPoses(mvn, i, fseg);
    all.assign(seg.begin(), seg.end());
    if (fingers) all.insert(all.end(), fseg.begin(), fseg.end());
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    h.finger_segments = fingers ? 40 : 0;
    std::vector<std::uint8_t> b(tr::kMaxSuitDatagram);
    b.resize(tr::encodeMvnPose(h, all, b));
    datagrams.push_back(std::move(b));
  }
  tr::InputMessage m;
  for (auto _ : state) {
    for (const auto& d : datagrams) {
      const auto e = dec->decode(d, 0.0, m);
      benchmark::DoNotOptimize(e);
      benchmark::DoNotOptimize(m.q.data());
      benchmark::DoNotOptimize(m.grip);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(datagrams.size()));
}
BENCHMARK(xsensFingersLive)->Name("suit/xsens_13_26/teleomap_body_only")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(xsensFingersLive)->Name("suit/xsens_13_26/teleomap_with_fingers")->Arg(1)->Unit(benchmark::kMillisecond);

// The file importer on the same motion (as MVN segments), per frame.
void xsensFileImport(benchmark::State& state) {
  const auto& mvn = mvnClip();
  for (auto _ : state) {
    const auto clip = tio::extractArmMotion(mvn, {});
    benchmark::DoNotOptimize(clip.q.data());
  }
  state.SetItemsProcessed(state.iterations() * mvn.frames());
}
BENCHMARK(xsensFileImport)->Name("suit/xsens_clip/file_import")->Unit(benchmark::kMillisecond);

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
  for (auto _ : state) {
    for (const auto& d : datagrams) {
      const auto e = dec->decode(d, 0.0, m);
      benchmark::DoNotOptimize(e);
      benchmark::DoNotOptimize(m.q.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(datagrams.size()));
}
BENCHMARK(noitomLive)->Name("suit/noitom_binary_clip/teleomap")->Unit(benchmark::kMillisecond);

// The file importer (BVH parse and extraction) on the same file, per frame.
void noitomFileImport(benchmark::State& state) {
  const std::string text = teleomap::readTextFile(kClip);
  std::int64_t frames = 0;
  for (auto _ : state) {
    const auto anim = tio::parseBvh(text, kClip);
    const auto clip = tio::extractArmMotion(anim, {});
    benchmark::DoNotOptimize(clip.q.data());
    frames = anim.frames();
  }
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(noitomFileImport)->Name("suit/noitom_binary_clip/file_import")->Unit(benchmark::kMillisecond);

}  // namespace
