// A rig checked in random scenes (see rig_check.hpp).
#include "teleomap/sim/rig_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <exception>
#include <mutex>
#include <thread>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/sim/proximity.hpp"

namespace teleomap::sim {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.norm() > 1e-12 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitZ();
}

// Clearance of every link capsule, the fixed ones included.
double clearanceAll(const kinematics::Model& m, kinematics::Data& d, const Scene& scene, const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(m, d, q);
  double best = 1e9;
  for (int l = 0; l < m.numLinks(); ++l) {
    Eigen::Vector3d a, b;
    double r = 0.0;
    if (!linkCapsule(m, d, l, a, b, r)) continue;
    for (const auto& o : scene.obstacles) best = std::min(best, segmentSignedDistance(o, a, b) - r);
  }
  return best;
}

// log of the binomial probability mass.
double logPmf(int i, int n, double p) {
  if (p <= 0.0) return i == 0 ? 0.0 : -INFINITY;
  if (p >= 1.0) return i == n ? 0.0 : -INFINITY;
  return std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
         (n - i) * std::log1p(-p);
}

double cdf(int k, int n, double p) {
  double s = 0.0;
  for (int i = 0; i <= k; ++i) s += std::exp(logPmf(i, n, p));
  return s;
}

}  // namespace

Eigen::VectorXd RandomScene::target(double t) const {
  if (path && !path->empty()) {
    const double x = std::max(0.0, t / path_dt) + path_start;
    const int last = static_cast<int>(path->size()) - 1;
    const int i = std::min(static_cast<int>(x), last);
    const int j = std::min(i + 1, last);
    const double f = std::clamp(x - i, 0.0, 1.0);
    return (1.0 - f) * (*path)[static_cast<size_t>(i)] + f * (*path)[static_cast<size_t>(j)];
  }
  const double u = std::clamp(t / move_time, 0.0, 1.0);
  const double s = u * u * (3.0 - 2.0 * u);
  return q0 + s * (q1 - q0);
}

namespace {

std::vector<int> sceneLinks(const kinematics::Model& m) {
  std::vector<int> links;
  for (int min_moving : {2, 1}) {
    for (int l = 0; l < m.numLinks(); ++l)
      if (m.link(l).geometry.present && m.coordinatesMovingLink(l) >= min_moving) links.push_back(l);
    if (!links.empty()) break;
  }
  if (links.empty()) throw InputError("random scenes on " + m.name() + ": no moving link with collision geometry");
  return links;
}

// One or two walls or boxes across (up to 10 cm deep) or beside (up to 15 cm clear) a random
// point of a random link's capsule (its rounded ends included) at the pose in `d`.
void placeObstacles(const kinematics::Model& m, const kinematics::Data& d, const std::vector<int>& links,
                    std::mt19937_64& rng, double obstacle_size, RandomScene& c) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int l = links[static_cast<size_t>(u01(rng) * static_cast<double>(links.size())) % links.size()];
  Eigen::Vector3d a, b;
  double r = 0.0;
  linkCapsule(m, d, l, a, b, r);
  const double f = -0.15 + 1.3 * u01(rng);
  const Eigen::Vector3d P = a + std::clamp(f, 0.0, 1.0) * (b - a);
  const int n_obstacles = u01(rng) < 0.3 ? 2 : 1;
  c.crossing = u01(rng) < 0.5;
  for (int k = 0; k < n_obstacles; ++k) {
    const Eigen::Vector3d Pk = k == 0 ? P : Eigen::Vector3d(P + 0.4 * randomUnit(rng));
    const double gap = c.crossing ? -(r + 0.1 * u01(rng)) : r + 0.15 * u01(rng);
    const Eigen::Vector3d n = randomUnit(rng);
    if (u01(rng) < 0.3) {
      c.scene.obstacles.push_back(Obstacle::plane("wall" + std::to_string(k), Pk - gap * n, n));
    } else {
      const Eigen::Vector3d size(obstacle_size + 0.45 * u01(rng), obstacle_size + 0.45 * u01(rng),
                                 obstacle_size + 0.45 * u01(rng));
      std::normal_distribution<double> g(0.0, 1.0);
      const Eigen::Matrix3d R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
      const double support = 0.5 * (size.array() * (R.transpose() * n).array().abs()).sum();
      c.scene.obstacles.push_back(Obstacle::box("box" + std::to_string(k), Pk - (gap + support) * n, size, R));
    }
  }
}

}  // namespace

RandomScene makeRandomScene(const kinematics::Model& m, std::uint64_t seed, int index, double obstacle_size,
                            double start_clearance) {
  std::mt19937_64 rng(splitmix(seed ^ splitmix(static_cast<std::uint64_t>(index) + 1)));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  kinematics::Data d(m);
  const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
  const std::vector<int> links = sceneLinks(m);
  for (int attempt = 0;; ++attempt) {
    RandomScene c;
    c.q0.resize(m.nq());
    c.q1.resize(m.nq());
    for (int j = 0; j < m.nq(); ++j) {
      const double a = std::max(lo[j], -2.0), b = std::min(hi[j], 2.0);
      c.q0[j] = a + (b - a) * u01(rng);
      c.q1[j] = std::clamp(c.q0[j] + (u01(rng) * 1.2 - 0.6), lo[j], hi[j]);
    }
    const double tstar = c.move_time * (0.4 + 0.6 * u01(rng));
    kinematics::forwardKinematics(m, d, c.target(tstar));
    placeObstacles(m, d, links, rng, obstacle_size, c);
    if (attempt < 1000 && clearanceAll(m, d, c.scene, c.q0) < start_clearance) continue;
    c.noise_seed = rng();
    return c;
  }
}

RandomScene makeRecordedScene(const kinematics::Model& m, const std::vector<Recording>& recordings, std::uint64_t seed,
                              int index, double obstacle_size, double duration, double start_clearance) {
  if (recordings.empty()) throw InputError("recorded scenes: no recording");
  std::mt19937_64 rng(splitmix(seed ^ splitmix(static_cast<std::uint64_t>(index) + 0x51ED)));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  kinematics::Data d(m);
  const std::vector<int> links = sceneLinks(m);
  double total = 0.0;
  for (const auto& r : recordings) total += static_cast<double>(r.targets.size());
  for (int attempt = 0;; ++attempt) {
    // A recording in proportion to its length, a window inside it.
    double pick = u01(rng) * total;
    size_t ri = 0;
    while (ri + 1 < recordings.size() && pick >= static_cast<double>(recordings[ri].targets.size())) {
      pick -= static_cast<double>(recordings[ri].targets.size());
      ++ri;
    }
    const Recording& rec = recordings[ri];
    if (rec.targets.size() < 2) throw InputError("recorded scenes: recording " + rec.name + " has fewer than 2 frames");
    const int window = std::min(static_cast<int>(rec.targets.size()) - 1, static_cast<int>(std::lround(duration / rec.dt)));
    RandomScene c;
    c.path = &rec.targets;
    c.path_dt = rec.dt;
    c.path_start = static_cast<int>(u01(rng) * (static_cast<double>(rec.targets.size()) - window - 1));
    c.duration = window * rec.dt;
    c.move_time = c.duration;
    c.q0 = rec.targets[static_cast<size_t>(c.path_start)];
    c.q1 = rec.targets[static_cast<size_t>(c.path_start + window)];
    const double tstar = c.duration * (0.3 + 0.6 * u01(rng));
    kinematics::forwardKinematics(m, d, c.target(tstar));
    placeObstacles(m, d, links, rng, obstacle_size, c);
    if (attempt < 1000 && clearanceAll(m, d, c.scene, c.q0) < start_clearance) continue;
    c.noise_seed = rng();
    return c;
  }
}

double binomialUpper95(int k, int n) {
  if (n <= 0) return 1e4;
  if (k >= n) return 1e4;
  double lo = static_cast<double>(k) / n, hi = 1.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(k, n, mid) > 0.025 ? lo : hi) = mid;
  }
  return 1e4 * hi;
}

double binomialLower95(int k, int n) {
  if (n <= 0 || k <= 0) return 0.0;
  double lo = 0.0, hi = static_cast<double>(k) / n;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    // P(X >= k; mid) = 1 - cdf(k - 1)
    (1.0 - cdf(k - 1, n, mid) < 0.025 ? lo : hi) = mid;
  }
  return 1e4 * lo;
}

double SceneCheck::upper95() const { return binomialUpper95(contacts, scenes); }
double SceneCheck::lower95() const { return binomialLower95(contacts, scenes); }

SceneCheck checkRigInScenes(const kinematics::Model& model, const safety::RigConfig& rig_config,
                            const SceneCheckOptions& o) {
  if (o.scenes < 0 || o.threads < 1 || o.substeps < 1) throw InputError("scene check: scenes >= 0, threads and substeps >= 1");
  const safety::SensorRig rig = safety::makeSensorRig(model, rig_config);
  const bool recorded = o.recordings && !o.recordings->empty();
  auto makeScene = [&](int index) {
    return recorded ? makeRecordedScene(model, *o.recordings, o.seed, index, o.obstacle_size, o.recorded_duration)
                    : makeRandomScene(model, o.seed, index, o.obstacle_size);
  };
  if (o.scenes > 0 || !o.only.empty()) (void)makeScene(0);  // throws here, not in a thread
  std::vector<int> indices = o.only;
  if (indices.empty())
    for (int i = 0; i < o.scenes; ++i) indices.push_back(i);
  struct Result {
    bool ran = false, contact = false, capsule_contact = false;
    int link = -1, cycle = -1, cycles = 0;
    double min_clearance = 1e9, joint = 0.0;
  };
  std::vector<Result> results(indices.size());
  std::atomic<size_t> next{0};
  std::atomic<int> touched{0};
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    safety::SafetyFilter filter(model, rig, o.safety);
    safety::ProximityConfig pc;
    pc.noise_stddev = o.noise_stddev;
    pc.dropout_probability = o.dropout_probability;
    ProximitySimulator prox(model, rig, pc);
    kinematics::Data d(model);
    std::vector<safety::Reading> readings(static_cast<size_t>(rig.numSensors()));
    Eigen::VectorXd q, qs;
    const ClearanceOracle oracle = o.make_oracle ? o.make_oracle() : ClearanceOracle{};
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= indices.size()) return;
      if (o.time_limit > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > o.time_limit)
        return;
      if (o.stop_after_contacts > 0 && touched.load() >= o.stop_after_contacts) return;
      const RandomScene c = makeScene(indices[i]);
      Result& res = results[i];
      prox.reseed(c.noise_seed);
      q = c.q0;
      filter.reset(q);
      const int steps = static_cast<int>(std::lround(c.duration / c.dt));
      for (int k = 1; k <= steps; ++k) {
        const double t = k * c.dt;
        prox.read(q, c.scene, t - c.dt, readings);
        const Eigen::VectorXd target = c.target(t);
        const safety::SafetyResult& r = filter.update(q, target, readings, c.dt);
        // The end of the step, and (when near) the poses between the two cycles.
        double clr = 1e9, capsule = 1e9;
        int link = -1;
        for (int st = o.substeps; st >= 1; --st) {
          if (st < o.substeps && capsule >= 0.05) break;  // far at the end: no pose between can touch
          qs = q + (static_cast<double>(st) / o.substeps) * (r.command - q);
          kinematics::forwardKinematics(model, d, qs);
          int ls = -1;
          const double ts = t - c.dt + c.dt * st / o.substeps;
          const double cs = minimumClearance(model, d, c.scene, ts, &ls, nullptr, 0.2);
          capsule = std::min(capsule, cs);
          double cc = cs;
          if (oracle) cc = cs < o.oracle_margin ? oracle(d, c.scene, ts) : std::max(cs, o.oracle_margin);
          if (cc < clr) {
            clr = cc;
            link = ls;
          }
        }
        if (capsule < 0.0) res.capsule_contact = true;
        if (clr < res.min_clearance) res.min_clearance = clr;
        if (clr < 0.0 && !res.contact) {
          res.contact = true;
          res.link = link;
          res.cycle = k;
        }
        q = r.command;
        res.joint += (q - target).norm();
        ++res.cycles;
      }
      if (res.contact) touched.fetch_add(1);
      res.ran = true;
    }
  };
  // An exception in a worker (a bad scene, an oracle's error) stops every worker and is rethrown here.
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&] {
    try {
      worker();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(indices.size());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < o.threads; ++t) pool.emplace_back(guarded);
  guarded();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  SceneCheck out;
  for (size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    if (!r.ran) continue;
    ++out.scenes;
    out.cycles += r.cycles;
    out.joint_error += r.joint;
    out.min_clearance = std::min(out.min_clearance, r.min_clearance);
    if (r.capsule_contact) ++out.capsule_contacts;
    if (r.contact) {
      ++out.contacts;
      out.deepest = std::max(out.deepest, -r.min_clearance);
      out.contact_list.push_back({indices[i], r.link, r.cycle, -r.min_clearance});
    }
  }
  out.joint_error /= static_cast<double>(std::max<long>(1, out.cycles));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace teleomap::sim
