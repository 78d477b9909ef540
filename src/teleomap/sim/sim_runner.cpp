#include "teleomap/sim/sim_runner.hpp"

#include <fmt/core.h>

#include <chrono>
#include <limits>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <nlohmann/json.hpp>

#include "teleomap/core/error.hpp"
#include "teleomap/core/json_text.hpp"
#include "teleomap/core/output.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/metrics/metrics_json.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace teleomap::sim {

void recordArmPoses(SimResult& r, const kinematics::Data& master,
                    const std::array<int, human::kDrawPoints>& draw, const kinematics::Data& slave, int tool) {
  std::array<Eigen::Vector3d, human::kDrawPoints> hp;
  for (size_t k = 0; k < hp.size(); ++k) hp[k] = master.link_pose[static_cast<size_t>(draw[k])].p;
  std::vector<Eigen::Vector3d> sp;
  sp.reserve(slave.link_pose.size());
  for (const auto& pose : slave.link_pose) sp.push_back(pose.p);
  r.human_points.push_back(hp);
  r.slave_points.push_back(std::move(sp));
  r.hand.push_back(hp.back());
  r.ee.push_back(slave.link_pose[static_cast<size_t>(tool)].p);
}

void computeRunMetrics(SimResult& r, const kinematics::Model& slave, const mapping::RobotProfile& profile,
                       const std::vector<double>& cycle_seconds) {
  const int tool = slave.linkIndex(profile.tip_link);
  const metrics::Counterparts c = mapping::counterpartLinks(profile, slave);
  // The operator's segments from the drawn points (shoulder, elbow, wrist, palm).
  metrics::ArmDirections human;
  for (const auto& p : r.human_points) {
    human.upper_arm.push_back(p[1] - p[0]);
    human.forearm.push_back(p[2] - p[1]);
  }
  kinematics::Data d(slave);
  std::vector<std::vector<Eigen::Vector3d>> mapped_points;
  r.ee_target.clear();
  const std::vector<Eigen::VectorXd>& mapped = r.mapped.size() == r.time.size() ? r.mapped : r.command;
  for (const auto& q : mapped) {
    kinematics::forwardKinematics(slave, d, q);
    std::vector<Eigen::Vector3d> pts;
    for (const auto& pose : d.link_pose) pts.push_back(pose.p);
    mapped_points.push_back(std::move(pts));
    r.ee_target.push_back(d.link_pose[static_cast<size_t>(tool)].p);
  }
  metrics::RunMetrics& m = r.metrics.run;
  m.frames = static_cast<int>(r.time.size());
  m.mapped = metrics::pathFeel(r.hand, r.ee_target, r.time, human, metrics::armDirections(mapped_points, c));
  m.commanded = metrics::pathFeel(r.hand, r.ee, r.time, human, metrics::armDirections(r.slave_points, c));
  long clamped = 0, pos = 0, vel = 0;
  for (const auto& st : r.status) clamped += st.clamped, pos += st.position_limited, vel += st.velocity_limited;
  m.clamped_share = metrics::share(clamped, m.frames);
  m.position_limited_share = metrics::share(pos, m.frames);
  m.velocity_limited_share = metrics::share(vel, m.frames);
  m.smoothness = metrics::jointSmoothness(r.command, r.time);
  // Against the operator's mapped target when it is known (sim; a serve log has only the command).
  if (r.mapped.size() == r.time.size()) m.joint_error = metrics::jointError(r.mapped, r.command);
  if (!cycle_seconds.empty()) m.timing = metrics::timingStats(cycle_seconds);
}

namespace {

// Coverage of the run's rig on its robot (the report draws its blind regions). The same robot and
// rig in many scenarios (`demo`) are analysed once: the analysis takes about a second.
RigCoverage coverageOf(const kinematics::Model& slave, const safety::RigConfig& rig, const CoverageOptions& o) {
  std::string key = slave.name();
  for (const auto& l : slave.links())
    key += fmt::format("|{}:{}:{}:{}", l.name, l.geometry.present, l.geometry.length, l.geometry.radius);
  safety::RigFile rf;
  rf.config = rig;
  key += "|" + safety::rigYaml(rf) +
         fmt::format("|{}|{}|{}|{}|{}", o.obstacle_size, o.cycle_time, o.latency_cycles, o.stop_distance, o.detect_distance);
  static std::mutex mutex;
  static std::map<std::string, RigCoverage> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, analyseCoverage(slave, rig, o)).first;
  return it->second;
}

}  // namespace

SimResult runScenario(const Scenario& scenario) {
  SimResult r;
  r.scenario = scenario;
  const human::MotionClip clip = io::loadMotion(scenario.motion, scenario.motion_options);
  r.motion_source = clip.source;
  r.warnings = clip.import_warnings;
  // The cap holds whatever sets the length: `duration`, or the motion itself (a long or
  // mis-timed recording) when duration is 0.
  const double end = scenario.duration > 0 ? scenario.duration : clip.duration() + scenario.settle;
  if (!(end <= kMaxScenarioDuration)) {
    throw InputError(fmt::format("{}: motion: {} lasts {:.6g} s (+ settle {:.6g} s); a scenario runs at most "
                                 "{:.0f} s (set `duration:` to run the start of it)",
                                 scenario.source, clip.source, clip.duration(), scenario.settle,
                                 kMaxScenarioDuration));
  }
  // The scene plugs into the cycle as its simulated world; the runner keeps it for the clearance.
  std::unique_ptr<SceneSimulation> world = sceneSimulation(scenario.scene);
  const Scene* scene = world ? &world->scene() : nullptr;
  const SceneIndex* scene_index = world ? &world->index() : nullptr;
  std::vector<int> clearance_candidates;  // the scene index's buffer for the clearances (sized once)
  cycle::TeleopPipeline pipeline(scenario.teleop, std::move(world));
  r.method = scenario.teleop.mapping == cycle::MappingKind::Table
                 ? std::filesystem::path(pipeline.tableSource()).stem().string()
                 : "baseline";
  const kinematics::Model& slave = pipeline.slave();
  for (const auto& l : slave.links()) r.slave_link_names.push_back(l.name);
  for (int k = 0; k < slave.nq(); ++k) r.slave_joint_names.push_back(slave.coordinateName(k));
  for (const auto& l : slave.links()) {
    if (l.geometry.present) {
      r.slave_radius = l.geometry.radius;
      break;
    }
  }

  r.gripper = pipeline.gripper().spec();
  r.grip_source = clip.grip_source.empty() ? std::string("none: the motion has no grasp aperture") : clip.grip_source;
  const auto apertureAt = [&](std::size_t i) {
    return clip.grip.size() == clip.size() ? clip.grip[i] : std::numeric_limits<double>::quiet_NaN();
  };
  pipeline.setAperture(apertureAt(0));
  if (clip.skeleton.size() == clip.size()) r.skeleton_names = clip.skeleton_names;
  const double dt = 1.0 / scenario.rate;
  Eigen::VectorXd command = Eigen::VectorXd::Zero(slave.nq());
  if (scenario.initial_slave.size() > 0) {
    if (scenario.initial_slave.size() != slave.nq()) {
      throw InputError(scenario.source + ": initial_slave: " + std::to_string(scenario.initial_slave.size()) +
                       " values, the robot has " + std::to_string(slave.nq()) + " joints");
    }
    if (!scenario.initial_slave.allFinite()) throw InputError(scenario.source + ": initial_slave: an angle is not finite");
    if (scenario.start_engaged) {
      throw InputError(scenario.source + ": initial_slave: only with `start: ramp` (with `start: engaged` the slave "
                       "starts at the mapped pose of frame 0)");
    }
    // "FILE:LINE: " as every scenario error names its place.
    const std::string where = scenario.source +
                              (scenario.initial_slave_line > 0 ? ":" + std::to_string(scenario.initial_slave_line) : "") + ": ";
    for (int j = 0; j < slave.nq(); ++j) {
      // Never clamped silently: a start beyond the limits is a mistake in the scenario.
      const double q = scenario.initial_slave[j], lo = pipeline.slaveLower()[j], hi = pipeline.slaveUpper()[j];
      if (!(q >= lo && q <= hi)) {
        throw InputError(fmt::format("{}initial_slave[{}]: {:.6g} rad is outside the limits of joint '{}', [{:.6g}, {:.6g}] rad",
                                     where, j, q, slave.coordinateName(j), lo, hi));
      }
    }
    command = scenario.initial_slave;
  }
  command = command.cwiseMax(pipeline.slaveLower()).cwiseMin(pipeline.slaveUpper());  // the zero pose
  if (scenario.start_engaged) {
    // The recording starts with the slave already at the mapped pose, as if placed there before
    // the motion: nothing moves it there unlogged (every cycle that moves the arm is a row).
    pipeline.startEngagedAt(clip.q.front(), dt, command);
  } else {
    pipeline.engage(command);
  }

  const auto frames = static_cast<std::size_t>(std::floor(end / dt + 1e-9)) + 1;
  std::vector<double> cycle_seconds;
  cycle_seconds.reserve(frames);
  std::size_t index = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) * dt;
    while (index + 1 < clip.size() && clip.time[index + 1] <= t + 1e-12) ++index;
    pipeline.setAperture(apertureAt(index));
    const auto t0 = std::chrono::steady_clock::now();
    cycle::PipelineStatus st = pipeline.step(clip.q[index], t, dt, command);
    cycle_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const cycle::AlarmNotice& a : st.alarms) {
      r.alarms.push_back({a.t, std::string(cycle::toString(a.level)), a.raised ? "raise" : "clear",
                          a.sensor, a.link, a.distance, a.human_place});
      if (a.raised) ++r.metrics.alarms;
    }
    st.alarms = {};
    r.time.push_back(t);
    r.human.push_back(clip.q[index]);
    if (clip.skeleton.size() == clip.size()) r.skeleton.push_back(clip.skeleton[index]);
    recordArmPoses(r, pipeline.masterData(), pipeline.masterDrawLinks(), pipeline.slaveData(), pipeline.toolLink());
    r.target.push_back(pipeline.target());
    r.mapped.push_back(pipeline.mapped());
    r.command.push_back(command);
    r.status.push_back(st);
    if (st.clamped) ++r.metrics.clamped_frames;
    if (const safety::SafetyResult* sr = pipeline.safetyResult()) {
      std::vector<Eigen::Quaterniond> rot;
      rot.reserve(pipeline.slaveData().link_pose.size());
      for (const auto& pose : pipeline.slaveData().link_pose) rot.emplace_back(pose.R);
      r.slave_rotations.push_back(std::move(rot));
      r.scale.push_back(sr->scale);
      std::vector<int> fired;
      std::vector<Eigen::Vector3d> fired_pos;
      const auto& readings = pipeline.readings();
      const safety::SensorRig& rig = *pipeline.rig();
      for (int s = 0; s < rig.numSensors(); ++s) {
        if (readings[static_cast<size_t>(s)].valid && std::isfinite(readings[static_cast<size_t>(s)].distance)) {
          fired.push_back(s);
          const auto& sensor = rig.sensors[static_cast<size_t>(s)];
          // The readings were taken at the previous pose; draw them where they sit now.
          fired_pos.push_back(pipeline.slaveData().link_pose[static_cast<size_t>(sensor.link)] * sensor.position);
        }
      }
      r.fired.push_back(std::move(fired));
      r.fired_positions.push_back(std::move(fired_pos));
    }
    if (scene) {
      // Through the scene's index: the obstacles near the arm, the loop's result.
      const double c = minimumClearance(slave, pipeline.slaveData(), *scene, t, nullptr, nullptr, kNoHit,
                                        scene_index, &clearance_candidates);
      r.clearance.push_back(c);
      // Signed: a negative clearance is a contact and must show as one (issue 22 item 2), never
      // as "no obstacle".
      r.metrics.min_obstacle_distance = std::min(r.metrics.min_obstacle_distance.value_or(c), c);
      if (c < 0) {
        if (r.metrics.contact_frames++ == 0) r.metrics.first_contact_t = t;
      }
    }
  }
  r.metrics.frames = static_cast<int>(frames);
  r.has_safety = pipeline.safetyResult() != nullptr;
  r.has_scene = scene != nullptr;
  r.caution_distance = scenario.teleop.safety.filter.zones.caution_distance;
  r.stop_distance = scenario.teleop.safety.filter.zones.stop_distance;
  r.kappa = scenario.teleop.safety.filter.zones.kappa;
  if (r.has_safety) {
    const safety::RigFile rig = safety::loadRig(scenario.rig.empty() ? std::string("designed") : scenario.rig);
    CoverageOptions co;
    // The rig's declared size, else the size `teleomap rig` analyses by default.
    co.obstacle_size = rig.obstacle_size > 0.0 ? rig.obstacle_size : 0.05;
    co.cycle_time = dt;
    co.stop_distance = r.stop_distance;
    co.detect_distance = r.caution_distance;
    try {
      r.coverage = coverageOf(slave, scenario.teleop.safety.rig, co);
    } catch (const InputError& e) {
      // Outside what the analysis takes (a rate below 1 Hz, zones beyond 5 m): the run stands, the
      // report says why there are no blind regions.
      r.coverage_note = e.what();
    }
    r.coverage_rig = rig.name;
    r.coverage_size = co.obstacle_size;
  }
  r.metrics.ik_failures = pipeline.ikFailures();
  computeRunMetrics(r, slave, pipeline.profile(), cycle_seconds);
  return r;
}

void writeSimOutputs(const SimResult& r, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the run folder: " + ec.message());
  std::ostringstream csv;
  csv << "# teleomap sim " << r.scenario.name << "; angles [rad], positions [m], time [s]\n";
  csv << "t";
  for (int k = 1; k <= 7; ++k) csv << ",qh" << k;
  csv << ",hand_x,hand_y,hand_z";
  for (const auto& n : r.slave_joint_names) csv << ",target_" << n;
  const bool mapped = r.mapped.size() == r.time.size();
  if (mapped) {
    for (const auto& n : r.slave_joint_names) csv << ",mapped_" << n;
  }
  for (const auto& n : r.slave_joint_names) csv << ",cmd_" << n;
  csv << ",ee_x,ee_y,ee_z,safety,min_distance,engaging,clamped,limited";
  if (r.has_safety) {
    for (const auto& n : r.slave_joint_names) csv << ",scale_" << n;
  }
  if (r.has_scene) csv << ",clearance";
  const bool grip = r.gripper.present();
  if (grip) csv << ",aperture,grip_" << r.gripper.joint << ",grip_mode";
  csv << "\n";
  csv.precision(10);
  for (std::size_t f = 0; f < r.time.size(); ++f) {
    csv << r.time[f];
    for (int k = 0; k < 7; ++k) csv << ',' << r.human[f][k];
    for (int k = 0; k < 3; ++k) csv << ',' << r.hand[f][k];
    for (Eigen::Index k = 0; k < r.target[f].size(); ++k) csv << ',' << r.target[f][k];
    if (mapped) {
      for (Eigen::Index k = 0; k < r.mapped[f].size(); ++k) csv << ',' << r.mapped[f][k];
    }
    for (Eigen::Index k = 0; k < r.command[f].size(); ++k) csv << ',' << r.command[f][k];
    for (int k = 0; k < 3; ++k) csv << ',' << r.ee[f][k];
    const auto& st = r.status[f];
    csv << ',' << cycle::toString(st.safety) << ',';
    if (st.min_distance >= 0) csv << st.min_distance;
    csv << ',' << st.engaging << ',' << st.clamped << ',' << st.limited;
    if (r.has_safety) {
      for (Eigen::Index k = 0; k < r.scale[f].size(); ++k) csv << ',' << r.scale[f][k];
    }
    if (r.has_scene) csv << ',' << r.clearance[f];
    if (grip) {
      csv << ',';
      if (st.grip.aperture >= 0) csv << st.grip.aperture;  // empty: no aperture this frame
      csv << ',' << st.grip.command << ',' << mapping::toString(st.grip.mode);
    }
    csv << '\n';
  }
  writeFileChecked(dir / "cycles.csv", csv.str());
  std::string alarms;
  for (const auto& a : r.alarms) {
    alarms += jsonText(nlohmann::json{{"t", a.t}, {"level", a.level}, {"event", a.event}, {"sensor", a.sensor},
                                      {"link", a.link}, {"distance", a.distance}, {"human_place", a.human_place}});
    alarms += '\n';
  }
  writeFileChecked(dir / "alarms.jsonl", alarms);
  writeFileChecked(dir / "metrics.json", jsonText(simMetricsJson(r), 2) + "\n");
}

nlohmann::json simMetricsJson(const SimResult& r) {
  const SimMetrics& m = r.metrics;
  const bool scene = m.min_obstacle_distance.has_value();
  nlohmann::json j = {
      {"scenario", r.scenario.name},
      {"motion", r.motion_source},
      {"mapping", r.scenario.teleop.mapping == cycle::MappingKind::Table ? "table" : "baseline"},
      {"method", r.method},
      {"rate_hz", r.scenario.rate},
      {"frames", m.frames},
      {"ik_failures", m.ik_failures},
      // Signed clearance (negative: a contact); null only without a scene.
      {"min_obstacle_distance_m", scene ? nlohmann::json(*m.min_obstacle_distance) : nlohmann::json()},
      {"obstacle_contact", scene ? nlohmann::json{{"frames", m.contact_frames},
                                                  {"max_depth_m", std::max(0.0, -*m.min_obstacle_distance)},
                                                  {"first_t_s", m.contact_frames > 0 ? nlohmann::json(m.first_contact_t)
                                                                                     : nlohmann::json()}}
                                 : nlohmann::json()},
      {"alarms", m.alarms},
      {"clamped_frames", m.clamped_frames},
      {"warnings", r.warnings}};
  j.update(metrics::toJson(m.run));
  if (r.gripper.present()) {
    int no_source = 0;
    for (const auto& st : r.status) no_source += st.grip.mode == mapping::GripMode::HoldNoSource;
    j["gripper"] = {{"joint", r.gripper.joint}, {"type", r.gripper.type}, {"aperture_source", r.grip_source},
                    {"frames_held_without_aperture", no_source}};
  }
  return j;
}

}  // namespace teleomap::sim
