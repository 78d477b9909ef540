// The loop's stop ramp (issue 22, item 4; docs/runtime.md, "The loop"): every joint decelerates
// from the last command's velocity within the stop deceleration and never speeds up, whatever the
// safety layer lets through (property test over random ramps and layers, `--count`, `--seed`);
// and in the real loop, a watchdog stop while the safety filter holds the arm at the Fig. 8(b)
// wall decelerates within 3 rad/s^2 from the speed the arm had (before the fix it jumped to the
// velocity limits for 12-30 ms, then to 0 in one cycle: about 500 rad/s^2).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "support/kdl_oracle.hpp"
#include "support/processes.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/stop_ramp.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;
namespace fs = std::filesystem;

namespace {

// A stand-in for the safety layer on the ramp's steps: each joint's step scaled by a factor.
enum class Layer { Constant, Random, Falling };

}  // namespace

TEST(StopRamp, NeverSpeedsAJointUpAndDeceleratesWithinTheLimit) {
  std::mt19937_64 rng(teleomap::test::testSeed(2204));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int n = teleomap::test::testCount(20000);
  const double a = 3.0;
  int constant_cases = 0, cycles_checked = 0;
  double worst_deceleration = 0.0;
  for (int i = 0; i < n; ++i) {
    const int nq = 1 + static_cast<int>(u01(rng) * 7);
    const Layer layer = static_cast<Layer>(i % 3);
    const Eigen::VectorXd lower = Eigen::VectorXd::Constant(nq, -2.0), upper = Eigen::VectorXd::Constant(nq, 2.0);
    Eigen::VectorXd command(nq), actual(nq), requested(nq), factor(nq);
    for (int j = 0; j < nq; ++j) {
      command[j] = -1.5 + 3.0 * u01(rng);
      factor[j] = u01(rng) < 0.2 ? 1.0 : (u01(rng) < 0.2 ? 0.0 : 0.05 + 0.95 * u01(rng));
      // What was asked of the layer is within the velocity limits (1.2 rad/s here); the layer made
      // `actual` out of it with its factor (Constant), or with any factor, or the request pointed
      // elsewhere (the catch-up and the increment scaled apart).
      requested[j] = u01(rng) < 0.1 ? 0.0 : -1.2 + 2.4 * u01(rng);
      actual[j] = layer == Layer::Constant ? factor[j] * requested[j]
                                           : (u01(rng) < 0.5 ? u01(rng) * requested[j] : -1.2 + 2.4 * u01(rng));
    }
    if (layer == Layer::Constant) ++constant_cases;
    tr::StopRamp ramp;
    ramp.resize(nq);
    ramp.begin(actual, {requested.data(), static_cast<std::size_t>(nq)});
    Eigen::VectorXd step(nq), max_step(nq), moved(nq), last = actual;
    const double dt0 = 0.00025 + 0.008 * u01(rng);
    int cycles = 0;
    const int most = static_cast<int>(std::ceil(2.5 / (a * 0.00025))) + 2;  // the slowest possible ramp
    while (ramp.moving()) {
      ASSERT_LT(++cycles, most) << "case " << i << ": the ramp does not end";
      const double dt = u01(rng) < 0.8 ? dt0 : 0.00025 + 0.008 * u01(rng);  // cycles of any length
      ramp.next(command, lower, upper, a, dt, step, max_step);
      for (int j = 0; j < nq; ++j) {
        double f = factor[j];
        if (layer == Layer::Random) f = u01(rng);
        if (layer == Layer::Falling) factor[j] = f = factor[j] * (0.9 + 0.1 * u01(rng));
        // The layer scales the step within its cap (TeleopPipeline::guard does the same).
        moved[j] = std::clamp(f * step[j], -max_step[j], max_step[j]);
      }
      command += moved;
      ramp.observe(moved, dt);
      for (int j = 0; j < nq; ++j) {
        const double v = moved[j] / dt;
        ASSERT_GE(command[j], lower[j] - 1e-12);
        ASSERT_LE(command[j], upper[j] + 1e-12);
        ASSERT_LE(std::abs(v), std::abs(last[j]) * (1.0 + 1e-12) + 1e-12) << "case " << i << " joint " << j << ": sped up";
        ASSERT_GE(v * actual[j], 0.0) << "case " << i << " joint " << j << ": turned round";
        if (layer == Layer::Constant && std::abs(v) > 0.0) {
          const double deceleration = (std::abs(last[j]) - std::abs(v)) / dt;
          worst_deceleration = std::max(worst_deceleration, deceleration);
          ASSERT_LE(deceleration, a * (1.0 + 1e-9) + 1e-9) << "case " << i << " joint " << j;
        }
        last[j] = v;
      }
      ++cycles_checked;
    }
  }
  std::printf("stop ramps: %d cases (%d under a constant layer), %d cycles; worst deceleration under a constant "
              "layer %.6f rad/s^2\n", n, constant_cases, cycles_checked, worst_deceleration);
  EXPECT_GT(cycles_checked, n);
}

namespace {

// The log's rows of one run: t, state, the slave command, the safety status.
struct LogRow {
  double t = 0.0;
  std::string state, safety;
  std::vector<double> cmd;
};

std::vector<LogRow> readLog(const fs::path& path, int nq) {
  std::vector<LogRow> rows;
  const auto cells = teleomap::test::readCsvCells(path);
  for (std::size_t r = 1; r < cells.size(); ++r) {
    LogRow row;
    row.t = std::stod(cells[r][0]);
    row.state = cells[r][1];
    for (int j = 0; j < nq; ++j) row.cmd.push_back(std::stod(cells[r][9 + static_cast<std::size_t>(j)]));
    row.safety = cells[r][9 + static_cast<std::size_t>(nq)];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// The kite through Table 1 against the Fig. 8(b) wall, replayed by the loop at 500 Hz and cut at
// 4.3 s: from 3.79 s the filter holds the gripper at the stop margin while the operator pushes
// on (the turret slides along the wall at 0.04-0.25 rad/s). Then the input ends: the watchdog
// stops the arm.
TEST(StopRamp, WatchdogStopWhileTheFilterHoldsTheArmAtTheWallDeceleratesWithinTheLimit) {
  cy::TeleopConfig tc;
  tc.table = "lingxi5_table1";
  // The scene below (held at the stop margin from 3.79 s to the cut) was laid out on the command
  // of the joint-step limiter; the tool-direction limiter's command reaches the wall on another
  // path. What is tested is the stop ramp, not the limiter.
  tc.mapper.limiter = teleomap::mapping::Limiter::FollowJoint;
  cy::TeleopPipeline pipeline(tc, teleomap::sim::sceneSimulation("fig8b_wall"));
  teleomap::human::MotionClip clip = teleomap::io::loadMotion("kite", {});
  std::size_t keep = 0;
  while (keep < clip.size() && clip.time[keep] <= 4.3) ++keep;
  clip.time.resize(keep);
  clip.q.resize(keep);
  clip.grip.clear();
  const fs::path log = fs::temp_directory_path() / ("teleomap_stop_ramp_" + std::to_string(::getpid()) + ".csv");
  tr::ServeConfig c;
  c.rate = 500;
  c.send_to.reset();
  c.replay = &clip;
  c.log_path = log.string();
  c.duration = 8.0;  // a bound; the replay ends the run once the arm rests
  // The kite's first mapped pose, as sim starts (the engage ramp is not what this test is about).
  Eigen::VectorXd start = Eigen::VectorXd::Zero(pipeline.slaveDof());
  pipeline.startEngagedAt(clip.q.front(), 0.002, start);
  c.initial_slave = start;
  const Eigen::VectorXd lo = pipeline.master().lowerLimits(), hi = pipeline.master().upperLimits();
  c.input_limits.lower.assign(lo.data(), lo.data() + lo.size());
  c.input_limits.upper.assign(hi.data(), hi.data() + hi.size());
  tr::ControlLoop loop(c, pipeline);
  std::atomic<bool> stop{false};
  loop.run(stop);
  ASSERT_EQ(loop.summary().watchdog_stops, 1u);
  ASSERT_EQ(loop.summary().log_dropped, 0u);
  const int nq = pipeline.slaveDof();
  const std::vector<LogRow> rows = readLog(log, nq);
  fs::remove(log);
  std::size_t first = 0, rest = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (first == 0 && rows[r].state == "watchdog_stopping") first = r;
    if (first > 0 && rows[r].state == "watchdog_holding") {
      rest = r;
      break;
    }
  }
  ASSERT_GT(first, 10u);
  ASSERT_GT(rest, first);
  // The filter holds the arm at the wall when the input ends.
  ASSERT_EQ(rows[first - 1].safety, "stop") << "t " << rows[first - 1].t;
  // The loop's own dt: the real time since the last cycle, at most four periods (a cycle woken
  // late on a loaded machine moves by four periods' worth, not by the time it slept).
  const auto loopDt = [&](std::size_t r) { return std::min(rows[r].t - rows[r - 1].t, 4.0 / c.rate); };
  const auto velocity = [&](std::size_t r, int j) {
    return (rows[r].cmd[static_cast<std::size_t>(j)] - rows[r - 1].cmd[static_cast<std::size_t>(j)]) / loopDt(r);
  };
  double worst_deceleration = 0.0, worst_speedup = 0.0, fastest = 0.0;
  for (int j = 0; j < nq; ++j) fastest = std::max(fastest, std::abs(velocity(first - 1, j)));
  for (std::size_t r = first; r <= rest; ++r) {
    const double dt = loopDt(r);
    for (int j = 0; j < nq; ++j) {
      const double v = velocity(r, j), before = velocity(r - 1, j);
      // The log's 9 digits: about 1e-9 rad per row, 1e-6 rad/s over a 2 ms cycle; its time too.
      worst_speedup = std::max(worst_speedup, std::abs(v) - std::abs(before));
      if (r > first || std::abs(v) > 0.0) worst_deceleration = std::max(worst_deceleration, (std::abs(before) - std::abs(v)) / dt);
    }
    EXPECT_NE(rows[r].safety, "free") << "t " << rows[r].t << ": the arm is at the wall";
  }
  std::printf("watchdog stop at the wall: %zu ramp cycles, from %.4f rad/s, worst deceleration %.3f rad/s^2, worst "
              "speed-up %.2e rad/s\n", rest - first, fastest, worst_deceleration, worst_speedup);
  EXPECT_LE(worst_speedup, 2e-5) << "a joint sped up during the stop";
  EXPECT_LE(worst_deceleration, 3.0 + 0.05) << "the ramp decelerated beyond --watchdog's 3 rad/s^2";
  // At rest within the time 3 rad/s^2 takes from the velocity limits (the ramp runs on the speed
  // that was asked of the filter, which was slowing the turret by kappa).
  EXPECT_LE(rows[rest].t - rows[first].t, pipeline.slave().velocityLimits().maxCoeff() / 3.0 + 0.05);
  EXPECT_EQ(loop.summary().limit_violations, 0u);
}
