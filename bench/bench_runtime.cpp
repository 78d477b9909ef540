// One full control cycle of `teleomap serve`: decode a JSON datagram, mapping and safety
// (TeleopPipeline), encode the command; the joint-group table against the Cartesian
// forward-inverse baseline (KDL IK, warm-started) on the same frames, in the same run.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/teleop_pipeline.hpp"

namespace tr = teleomap::runtime;

namespace {

struct Frames {
  std::vector<std::string> datagrams;
};

const Frames& frames() {
  static const Frames f = [] {
    setenv("TELEOMAP_DATA_DIR", TELEOMAP_BENCH_DATA_DIR, 0);
    Frames out;
    const auto clip = teleomap::io::loadMotion(std::string(TELEOMAP_BENCH_DATA_DIR) + "/mocap/cmu_13_26_direct_traffic_wave.bvh");
    char buf[512];
    for (std::size_t i = 0; i < clip.size(); ++i) {
      const std::size_t n = tr::encodeJsonAngles(i + 1, static_cast<double>(i) / 120.0, {clip.q[i].data(), 7}, buf);
      out.datagrams.emplace_back(buf, n);
    }
    return out;
  }();
  return f;
}

void fullCycle(benchmark::State& state, tr::MappingKind kind) {
  tr::TeleopConfig c;
  c.mapping = kind;
  tr::TeleopPipeline p(c);
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  const Frames& f = frames();
  std::size_t i = 0;
  tr::InputMessage msg;
  char out[1024];
  for (auto _ : state) {
    const std::string& d = f.datagrams[i++ % f.datagrams.size()];
    tr::decodeInput({reinterpret_cast<const std::uint8_t*>(d.data()), d.size()}, msg);
    teleomap::human::ArmAngles q;
    for (int k = 0; k < 7; ++k) q[k] = msg.q[static_cast<size_t>(k)];
    const tr::PipelineStatus st = p.step(q, 0.0, 0.002, cmd);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(tr::encodeJsonAngles(i, 0.0, {cmd.data(), static_cast<size_t>(cmd.size())}, out));
  }
}

const int registered = [] {
  benchmark::RegisterBenchmark("serve_cycle/cmu_13_26/teleomap", fullCycle, tr::MappingKind::Table);
  benchmark::RegisterBenchmark("serve_cycle/cmu_13_26/baseline", fullCycle, tr::MappingKind::Baseline);
  return 0;
}();

}  // namespace
