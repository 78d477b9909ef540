// One full control cycle of `teleomap serve`: decode a JSON datagram, mapping and safety
// (TeleopPipeline), encode the command; the joint-group table against the Cartesian
// forward-inverse baseline (KDL IK, warm-started) on the same frames, in the same run.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;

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

void fullCycle(benchmark::State& state, cy::MappingKind kind) {
  cy::TeleopConfig c;
  c.mapping = kind;
  cy::TeleopPipeline p(c);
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
    const cy::PipelineStatus st = p.step(q, 0.0, 0.002, cmd);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(tr::encodeJsonAngles(i, 0.0, {cmd.data(), static_cast<size_t>(cmd.size())}, out));
  }
}

const int registered = [] {
  benchmark::RegisterBenchmark("serve_cycle/cmu_13_26/teleomap", fullCycle, cy::MappingKind::Table);
  benchmark::RegisterBenchmark("serve_cycle/cmu_13_26/baseline", fullCycle, cy::MappingKind::Baseline);
  return 0;
}();

}  // namespace

// Issue 13 targets: one cycle with the robot stream's 125 real readings in (decode both streams,
// mapping, safety filter on the real readings at the measured pose, encode), the table against the
// baseline; and the safety filter alone on those readings, Eq. 2's joint selection against the
// uniform scale. The readings are what the Fig. 8(b) wall gives along the kite (simulated once in
// the set-up, then replayed as the robot's datagrams).
namespace {

struct RobotFrames {
  std::vector<std::string> operator_datagrams;
  std::vector<std::vector<std::uint8_t>> robot_datagrams;
  std::vector<Eigen::VectorXd> measured, target;
  std::vector<std::vector<teleomap::safety::Reading>> readings;
  int sensors = 0;
};

const RobotFrames& robotFrames() {
  static const RobotFrames f = [] {
    setenv("TELEOMAP_DATA_DIR", TELEOMAP_BENCH_DATA_DIR, 0);
    RobotFrames out;
    const auto clip = teleomap::io::loadMotion("kite");
    cy::TeleopConfig c;
    c.table = "lingxi5_table1";
    cy::TeleopPipeline p(c, teleomap::sim::sceneSimulation("fig8b_wall"));
    out.sensors = p.numSensors();
    Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
    p.startEngagedAt(clip.q[0], 0.01, cmd);
    char buf[512];
    std::vector<std::uint8_t> bin(tr::kMaxRobotDatagram);
    for (std::size_t i = 0; i < clip.size(); ++i) {
      const Eigen::VectorXd before = cmd;
      p.step(clip.q[i], static_cast<double>(i) * 0.01, 0.01, cmd);
      const std::size_t n = tr::encodeJsonAngles(i + 1, static_cast<double>(i) * 0.01, {clip.q[i].data(), 7}, buf);
      out.operator_datagrams.emplace_back(buf, n);
      tr::RobotMessage m;
      m.seq = i + 1;
      m.t = static_cast<double>(i) * 0.01;
      m.nq = static_cast<std::uint8_t>(before.size());
      for (Eigen::Index j = 0; j < before.size(); ++j) m.q[static_cast<std::size_t>(j)] = before[j];
      m.n_sensors = static_cast<std::uint16_t>(p.readings().size());
      for (std::size_t k = 0; k < p.readings().size(); ++k) m.distance[k] = p.readings()[k].distance;
      const std::size_t nb = tr::encodeRobotStateBinary(m, bin);
      out.robot_datagrams.emplace_back(bin.begin(), bin.begin() + static_cast<long>(nb));
      out.measured.push_back(before);
      out.target.push_back(p.target());
      out.readings.push_back(p.readings());
    }
    return out;
  }();
  return f;
}

void robotCycle(benchmark::State& state, cy::MappingKind kind) {
  const RobotFrames& f = robotFrames();
  cy::TeleopConfig c;
  c.mapping = kind;
  c.table = "lingxi5_table1";
  cy::TeleopPipeline p(c);  // no scene: the readings come from the robot's datagrams
  Eigen::VectorXd cmd = f.measured.front();
  p.engage(cmd);
  tr::InputMessage msg;
  static tr::RobotMessage robot;
  std::vector<teleomap::safety::Reading> readings(static_cast<std::size_t>(f.sensors));
  std::vector<double> measured(static_cast<std::size_t>(p.slaveDof()));
  char out[2048];
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.operator_datagrams.size();
    const std::string& d = f.operator_datagrams[k];
    tr::decodeInput({reinterpret_cast<const std::uint8_t*>(d.data()), d.size()}, msg);
    tr::decodeRobotState(f.robot_datagrams[k], robot);
    for (std::size_t j = 0; j < measured.size(); ++j) measured[j] = robot.q[j];
    for (std::size_t s = 0; s < robot.n_sensors; ++s) readings[s] = {robot.distance[s], true};
    p.setFeedback(measured, readings);
    teleomap::human::ArmAngles q;
    for (int j = 0; j < 7; ++j) q[j] = msg.q[static_cast<size_t>(j)];
    const cy::PipelineStatus st = p.step(q, 0.0, 0.01, cmd);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(tr::encodeJsonAngles(i, 0.0, {cmd.data(), static_cast<size_t>(cmd.size())}, out));
  }
  state.counters["readings"] = static_cast<double>(f.sensors);
}

void filterOnReadings(benchmark::State& state, teleomap::safety::JointSelection selection) {
  const RobotFrames& f = robotFrames();
  static const auto model = teleomap::kinematics::loadUrdfModel(teleomap::kinematics::resolveRobot("lingxi5"));
  teleomap::safety::SafetyConfig sc;
  sc.selection = selection;
  teleomap::safety::SafetyFilter filter(model, teleomap::safety::makeSensorRig(model), sc);
  filter.reset(f.measured.front());
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.measured.size();
    filter.setSensingPose(f.measured[k]);
    benchmark::DoNotOptimize(filter.update(f.measured[k], f.target[k], f.readings[k], 0.01));
  }
}

const int registered_robot = [] {
  benchmark::RegisterBenchmark("serve_cycle_robot/125_readings/teleomap", robotCycle, cy::MappingKind::Table);
  benchmark::RegisterBenchmark("serve_cycle_robot/125_readings/baseline", robotCycle, cy::MappingKind::Baseline);
  benchmark::RegisterBenchmark("safety/real_readings/teleomap", filterOnReadings, teleomap::safety::JointSelection::Jacobian);
  benchmark::RegisterBenchmark("safety/real_readings/uniform", filterOnReadings, teleomap::safety::JointSelection::Uniform);
  return 0;
}();

}  // namespace
