// Import of the 25 s, 3029-frame CMU clip plus angle extraction (peer: Assimp's own BVH import,
// without any extraction), the same for a 1-minute clip at 120 fps (issue 12's target: under
// 100 ms; the CMU clip's frames repeated to 7200, written once to a temporary file), and the kite
// generator.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

// The CMU clip's frames cycled to 60 s at 120 fps (7200 frames), as a file.
const std::string& oneMinuteClip() {
  static const std::string path = [] {
    std::ifstream in(kClip);
    std::string line, header;
    std::vector<std::string> frames;
    bool motion = false;
    while (std::getline(in, line)) {
      if (!motion) {
        if (line.rfind("Frames:", 0) == 0) continue;
        header += line + "\n";
        if (line.rfind("Frame Time:", 0) == 0) motion = true;
      } else if (!line.empty()) {
        frames.push_back(line);
      }
    }
    const std::string out = (std::filesystem::temp_directory_path() / "teleomap_bench_one_minute_120fps.bvh").string();
    std::ofstream f(out);
    const std::size_t at = header.find("Frame Time:");
    f << header.substr(0, at) << "Frames: 7200\nFrame Time: 0.0083333333\n";
    for (std::size_t i = 0; i < 7200; ++i) f << frames[i % frames.size()] << "\n";
    return out;
  }();
  return path;
}

void oneMinuteImport(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) {
    state.SkipWithError("no CMU clip");
    return;
  }
  const std::string& path = oneMinuteClip();
  for (auto _ : state) {
    const auto anim = teleomap::io::readBvhFile(path);
    const auto clip = teleomap::io::extractArmMotion(anim, {});
    benchmark::DoNotOptimize(clip.q.data());
  }
}
BENCHMARK(oneMinuteImport)->Name("motion/one_minute_120fps_import_extract/teleomap")->Unit(benchmark::kMillisecond);

void oneMinuteAssimp(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) {
    state.SkipWithError("no CMU clip");
    return;
  }
  const std::string& path = oneMinuteClip();
  for (auto _ : state) benchmark::DoNotOptimize(teleomap::io::readWithAssimp(path).time.data());
}
BENCHMARK(oneMinuteAssimp)->Name("motion/one_minute_120fps_import_extract/assimp_parse_only")->Unit(benchmark::kMillisecond);

void kite(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(teleomap::human::makeSyntheticMotion("kite").q.data());
}
BENCHMARK(kite)->Name("motion/kite_generate/teleomap")->Unit(benchmark::kMillisecond);
}  // namespace
