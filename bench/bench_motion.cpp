// Import of the 25 s, 3029-frame CMU clip plus angle extraction (peer: Assimp's own BVH import,
// without any extraction), and the kite generator.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace {
const std::string kClip = std::string(TELEOMAP_BENCH_DATA_DIR) + "/mocap/cmu_13_26_direct_traffic_wave.bvh";

void importAndExtract(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) {
    state.SkipWithError("no CMU clip");
    return;
  }
  for (auto _ : state) {
    const auto anim = teleomap::io::readBvhFile(kClip);
    const auto clip = teleomap::io::extractArmMotion(anim, {});
    benchmark::DoNotOptimize(clip.q.data());
  }
}
BENCHMARK(importAndExtract)->Name("motion/cmu_13_26_import_extract/teleomap")->Unit(benchmark::kMillisecond);

void parseOnly(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) {
    state.SkipWithError("no CMU clip");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(teleomap::io::readBvhFile(kClip).time.data());
}
BENCHMARK(parseOnly)->Name("motion/cmu_13_26_parse/teleomap")->Unit(benchmark::kMillisecond);

void assimpParse(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) {
    state.SkipWithError("no CMU clip");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(teleomap::io::readWithAssimp(kClip).time.data());
}
BENCHMARK(assimpParse)->Name("motion/cmu_13_26_parse/assimp")->Unit(benchmark::kMillisecond);

void kite(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(teleomap::human::makeSyntheticMotion("kite").q.data());
}
BENCHMARK(kite)->Name("motion/kite_generate/teleomap")->Unit(benchmark::kMillisecond);
}  // namespace
