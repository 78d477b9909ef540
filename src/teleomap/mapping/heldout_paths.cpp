#include "teleomap/mapping/heldout_paths.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "teleomap/core/error.hpp"

namespace teleomap::mapping {

std::vector<human::MotionClip> makeHeldoutPaths(const kinematics::Model& master, const HabitualWorkspace& habitual,
                                                const HeldoutPathOptions& o) {
  if (o.paths < 1 || o.paths > 10000) throw InputError(fmt::format("held-out paths: {} is outside [1, 10000]", o.paths));
  if (!std::isfinite(o.duration) || o.duration <= 0 || o.duration > 3600) {
    throw InputError(fmt::format("held-out paths: duration {} s is outside (0, 3600]", o.duration));
  }
  if (!std::isfinite(o.rate) || o.rate < 1 || o.rate > 10000) {
    throw InputError(fmt::format("held-out paths: rate {} Hz is outside [1, 10000]", o.rate));
  }
  const int nh = master.nq();
  if (nh != human::ArmAngles::RowsAtCompileTime) {
    throw InputError(fmt::format("held-out paths: the operator model {} has {} joints, not 7", master.name(), nh));
  }
  std::vector<double> lo(static_cast<size_t>(nh)), hi(static_cast<size_t>(nh));
  for (int j = 0; j < nh; ++j) {
    const JointRange r = habitualMasterRange(habitual, master, j);
    lo[static_cast<size_t>(j)] = r.lower, hi[static_cast<size_t>(j)] = r.upper;
  }
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int frames = std::max(2, static_cast<int>(std::lround(o.rate * o.duration)));
  struct Sine {
    double amplitude, frequency, phase;
  };
  std::vector<human::MotionClip> out;
  out.reserve(static_cast<size_t>(o.paths));
  for (int p = 0; p < o.paths; ++p) {
    std::vector<double> centre(static_cast<size_t>(nh));
    for (int j = 0; j < nh; ++j) {
      const double l = lo[static_cast<size_t>(j)], h = hi[static_cast<size_t>(j)];
      double x;
      do {
        x = 0.5 * (l + h) + 0.25 * (h - l) * gauss(rng);
      } while (x < l || x > h);
      centre[static_cast<size_t>(j)] = x;
    }
    std::vector<bool> moving(static_cast<size_t>(nh));
    bool any = false;
    for (int j = 0; j < nh; ++j) any |= (moving[static_cast<size_t>(j)] = uni(rng) < 0.5);
    if (!any) moving[static_cast<size_t>(std::min(nh - 1, static_cast<int>(uni(rng) * nh)))] = true;
    const double top = uni(rng) < 0.5 ? 0.3 : 0.1;
    std::vector<std::vector<Sine>> sines(static_cast<size_t>(nh));
    for (int j = 0; j < nh; ++j) {
      if (!moving[static_cast<size_t>(j)]) continue;
      const double span = hi[static_cast<size_t>(j)] - lo[static_cast<size_t>(j)];
      for (int k = 0; k < 2; ++k) {
        const double a = span * (0.03 + (top - 0.03) * uni(rng));
        const double f = 0.3 + 0.9 * uni(rng);
        const double ph = 2 * M_PI * uni(rng);
        sines[static_cast<size_t>(j)].push_back({a, f, ph});
      }
    }
    human::MotionClip c;
    c.name = fmt::format("heldout_{}", p);
    c.source = fmt::format("heldout paths, seed {}", o.seed);
    c.rate = o.rate;
    c.grip_source = "none (a held-out path)";
    c.time.resize(static_cast<size_t>(frames));
    c.q.resize(static_cast<size_t>(frames));
    for (int k = 0; k < frames; ++k) {
      const double t = k / o.rate;
      c.time[static_cast<size_t>(k)] = t;
      human::ArmAngles& q = c.q[static_cast<size_t>(k)];
      for (int j = 0; j < nh; ++j) {
        double v = centre[static_cast<size_t>(j)];
        for (const Sine& s : sines[static_cast<size_t>(j)]) v += s.amplitude * std::sin(2 * M_PI * s.frequency * t + s.phase);
        q[j] = std::clamp(v, lo[static_cast<size_t>(j)], hi[static_cast<size_t>(j)]);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace teleomap::mapping
