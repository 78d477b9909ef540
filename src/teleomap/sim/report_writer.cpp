#include "teleomap/sim/report_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/core/json_text.hpp"
#include "teleomap/metrics/metrics_json.hpp"
#include "teleomap/sim/scene.hpp"
#include <Eigen/Geometry>

namespace teleomap::sim {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Positions rounded to 0.1 mm: finer than any figure shows, and data.js stays small.
double r4(double x) { return std::round(x * 1e4) / 1e4; }
json vec3(const Eigen::Vector3d& v) { return json::array({r4(v.x()), r4(v.y()), r4(v.z())}); }
json vecX(const Eigen::VectorXd& v) { return json(std::vector<double>(v.data(), v.data() + v.size())); }
json nullable(double v) { return v >= 0 ? json(v) : json(); }
// A clearance: signed (negative = the links went into an obstacle), null without a scene.
json clearance(const std::optional<double>& v) { return v ? json(r4(*v)) : json(); }
json contactDepth(const SimMetrics& m) {
  return m.min_obstacle_distance ? json(r4(std::max(0.0, -*m.min_obstacle_distance))) : json();
}
json intuitive(const metrics::PathFeel& f) {
  return f.similarity.valid ? json(f.similarity.intuitive_distance) : json();
}
json shape(const metrics::PathFeel& f) { return f.similarity.valid ? json(f.similarity.shape_distance) : json(); }

json sceneJsonOf(const std::string& name) {
  json out = json::array();
  if (name.empty()) return out;
  const sim::Scene scene = sim::loadScene(name);
  for (const auto& o : scene.obstacles) {
    json j;
    switch (o.type) {
      case sim::ShapeType::Plane:
        j = {{"type", "plane"}, {"point", vec3(o.position)}, {"normal", vec3(o.normal)}, {"size", 3.0}};
        break;
      case sim::ShapeType::Box: {
        const Eigen::Vector3d rpy = o.rotation.eulerAngles(2, 1, 0).reverse();
        j = {{"type", "box"}, {"center", vec3(o.position)}, {"half_extents", vec3(o.half_extents)}, {"rpy", vec3(rpy)}};
        break;
      }
      case sim::ShapeType::Sphere:
        j = {{"type", "sphere"}, {"center", vec3(o.position)}, {"radius", o.radius}};
        break;
      case sim::ShapeType::Capsule:
        j = {{"type", "capsule"}, {"a", vec3(o.position)}, {"b", vec3(o.end)}, {"radius", o.radius}};
        break;
      case sim::ShapeType::Mesh: {
        // The page draws boxes: a mesh as its bounding box (its triangles stay in the scene file).
        const Eigen::Vector3d rpy = o.rotation.eulerAngles(2, 1, 0).reverse();
        const Eigen::Vector3d c = o.position + o.rotation * (0.5 * (o.mesh->boxMin() + o.mesh->boxMax()));
        j = {{"type", "box"}, {"center", vec3(c)}, {"half_extents", vec3(0.5 * (o.mesh->boxMax() - o.mesh->boxMin()))},
             {"rpy", vec3(rpy)}, {"mesh_triangles", o.mesh->numTriangles()}};
        break;
      }
    }
    j["name"] = o.name;
    if (o.velocity.norm() > 0) j["velocity"] = vec3(o.velocity);
    out.push_back(j);
  }
  return out;
}

json sceneJson(const SimResult& r) { return sceneJsonOf(r.scenario.scene); }

json scenarioJson(const SimResult& r, int max_frames) {
  const std::size_t n = r.time.size();
  const std::size_t stride = n > static_cast<std::size_t>(max_frames) ? (n + max_frames - 1) / max_frames : 1;
  json time = json::array(), hf = json::array(), sf = json::array(), hand = json::array(),
       ee = json::array(), jh = json::array(), jt = json::array(), jc = json::array(),
       dist = json::array(), status = json::array(), scale = json::array(), fired = json::array(),
       fired_pos = json::array();
  const bool has_safety = r.has_safety;
  for (std::size_t f = 0; f < n; f += stride) {
    time.push_back(r.time[f]);
    json h = json::array();
    for (const auto& p : r.human_points[f]) h.push_back(vec3(p));
    hf.push_back(h);
    json s = json::array();
    for (const auto& p : r.slave_points[f]) s.push_back(vec3(p));
    sf.push_back(s);
    hand.push_back(vec3(r.hand[f]));
    ee.push_back(vec3(r.ee[f]));
    jh.push_back(std::vector<double>(r.human[f].data(), r.human[f].data() + 7));
    jt.push_back(vecX(r.target[f]));
    jc.push_back(vecX(r.command[f]));
    dist.push_back(nullable(r.status[f].min_distance));
    status.push_back(std::string(cycle::toString(r.status[f].safety)));
    if (has_safety) {
      scale.push_back(vecX(r.scale[f]));
      fired.push_back(r.fired[f]);
      json fp = json::array();
      for (const auto& p : r.fired_positions[f]) fp.push_back(vec3(p));
      fired_pos.push_back(fp);
    }
  }
  const SimMetrics& m = r.metrics;
  json j = {
      {"name", r.scenario.name},
      {"description", r.scenario.description},
      {"mapping", r.scenario.teleop.mapping == cycle::MappingKind::Table ? "table" : "baseline"},
      {"method", r.method},
      {"rate", r.scenario.rate},
      {"time", time},
      {"human", {{"points", {"shoulder", "elbow", "wrist", "palm"}}, {"frames", hf}}},
      {"slave", {{"points", r.slave_link_names}, {"radius", r.slave_radius}, {"frames", sf}}},
      {"hand_path", hand},
      {"ee_path", ee},
      {"joints", {{"human_names", {"q1", "q2", "q3", "q4", "q5", "q6", "q7"}}, {"human", jh},
                  {"slave_names", r.slave_joint_names}, {"slave_target", jt}, {"slave_command", jc}}},
      {"alarms", json::array()},
      {"metrics", {{"direction_cosine", metrics::toJson(m.run.mapped.direction.mean_cosine)},
                   {"reversed_share", metrics::toJson(m.run.mapped.direction.reversed_share)},
                   {"intuitive_distance", intuitive(m.run.mapped)},
                   {"direction_cosine_command", metrics::toJson(m.run.commanded.direction.mean_cosine)},
                   {"intuitive_distance_command", intuitive(m.run.commanded)},
                   {"shape_distance", shape(m.run.commanded)},
                   {"upper_arm_error_deg", metrics::toJson(m.run.mapped.posture.upper_arm.mean, 180 / M_PI)},
                   {"forearm_error_deg", metrics::toJson(m.run.mapped.posture.forearm.mean, 180 / M_PI)},
                   {"longest_freeze_s", metrics::toJson(m.run.commanded.longest_freeze)},
                   {"lag_s", metrics::toJson(m.run.commanded.lag)},
                   {"peak_joint_speed", m.run.smoothness.peak_speed},
                   {"ik_failures", m.ik_failures},
                   {"time_per_frame_us", metrics::toJson(m.run.timing.samples > 0 ? metrics::Maybe(m.run.timing.mean) : std::nullopt, 1e6)},
                   {"min_obstacle_distance", clearance(m.min_obstacle_distance)},
                   {"contact_depth", contactDepth(m)},
                   {"contact_frames", m.min_obstacle_distance ? json(m.contact_frames) : json()},
                   {"alarms", m.alarms}}}};
  if (has_safety) {
    j["safety"] = {{"min_distance", dist}, {"status", status}, {"scale", scale}, {"fired", fired},
                   {"fired_positions", fired_pos},
                   {"zones", {{"caution", r.caution_distance}, {"stop", r.stop_distance}, {"kappa", r.kappa}}}};
  }
  if (r.gripper.present()) {
    // The gripper over time: the operator's aperture (null where there is none) and the command.
    json ap = json::array(), cmd = json::array(), mode = json::array();
    for (std::size_t f = 0; f < n; f += stride) {
      const mapping::GripStep& g = r.status[f].grip;
      ap.push_back(g.aperture >= 0 ? json(std::round(g.aperture * 1e4) / 1e4) : json());
      cmd.push_back(g.command);
      mode.push_back(std::string(mapping::toString(g.mode)));
    }
    j["gripper"] = {{"joint", r.gripper.joint}, {"type", r.gripper.type}, {"closed", r.gripper.closed},
                    {"open", r.gripper.open}, {"source", r.grip_source}, {"aperture", ap}, {"command", cmd},
                    {"mode", mode}};
  }
  if (!r.skeleton_names.empty() && r.skeleton.size() == n) {
    // The recording's skeleton in the model's shoulder frame, for the import check overlay.
    json frames = json::array();
    for (std::size_t f = 0; f < n; f += stride) {
      json pts = json::array();
      // 1 mm: the overlay is for the eye (and keeps data.js from growing by half on a recording).
      for (const auto& p : r.skeleton[f]) {
        pts.push_back(json::array({std::round(p.x() * 1e3) / 1e3, std::round(p.y() * 1e3) / 1e3, std::round(p.z() * 1e3) / 1e3}));
      }
      frames.push_back(pts);
    }
    j["skeleton"] = {{"points", r.skeleton_names}, {"frames", frames}};
  }
  j["scene"] = sceneJson(r);
  if (r.coverage) {
    // Where the rig is blind (docs/report-format.md, "coverage"): per link the largest unseen
    // probe and every blind probe of that size, in the link frame, and the links' orientations
    // per drawn frame to place them on the moving arm.
    const RigCoverage& c = *r.coverage;
    static const std::vector<std::string> kinds = {"sphere", "edge_along", "edge_around", "edge_oblique", "corner"};
    json links = json::array();
    for (const LinkCoverage& l : c.links) {
      json spots = json::array();
      for (const BlindSpot& b : l.largest_spots) {
        const auto k = std::find(kinds.begin(), kinds.end(), b.probe) - kinds.begin();
        spots.push_back({r4(b.point.x()), r4(b.point.y()), r4(b.point.z()), r4(b.normal.x()), r4(b.normal.y()),
                         r4(b.normal.z()), static_cast<int>(k)});
      }
      links.push_back({{"link", l.link}, {"index", l.link_index}, {"speed", l.speed},
                       {"required_clearance", l.required_clearance}, {"probes", l.probes}, {"blind", l.blind},
                       {"blind_sphere", l.blind_sphere}, {"blind_edge", l.blind_edge},
                       {"blind_corner", l.blind_corner}, {"largest", l.largest_blind}, {"spots", spots}});
    }
    json rotations = json::array();
    if (r.slave_rotations.size() == n) {
      for (std::size_t f = 0; f < n; f += stride) {
        json fr = json::array();
        for (const LinkCoverage& l : c.links) {
          const Eigen::Quaterniond& q = r.slave_rotations[f][static_cast<std::size_t>(l.link_index)];
          fr.push_back({r4(q.w()), r4(q.x()), r4(q.y()), r4(q.z())});
        }
        rotations.push_back(fr);
      }
    }
    j["coverage"] = {{"rig", r.coverage_rig}, {"obstacle_size", r.coverage_size}, {"sensors", c.sensors},
                     {"rays", c.rays}, {"sees_all", c.seesAll()}, {"kinds", kinds}, {"links", links},
                     {"rotations", rotations}};
  } else if (!r.coverage_note.empty()) {
    j["coverage"] = {{"rig", r.coverage_rig}, {"note", r.coverage_note}};
  }
  for (const auto& a : r.alarms) {
    j["alarms"].push_back({{"t", a.t}, {"level", a.level}, {"event", a.event}, {"sensor", a.sensor},
                           {"link", a.link}, {"distance", a.distance}, {"human_place", a.human_place}});
  }
  return j;
}

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

json summaryJson(const std::vector<SimResult>& results) {
  json rows = json::array();
  for (const auto& r : results) {
    const SimMetrics& m = r.metrics;
    rows.push_back({r.scenario.name, r.method.empty() ? "table" : r.method,
                    metrics::toJson(m.run.mapped.direction.mean_cosine), metrics::toJson(m.run.mapped.direction.reversed_share),
                    intuitive(m.run.mapped), metrics::toJson(m.run.commanded.direction.mean_cosine),
                    intuitive(m.run.commanded), shape(m.run.commanded),
                    clearance(m.min_obstacle_distance), contactDepth(m), m.alarms, m.ik_failures,
                    metrics::toJson(m.run.timing.samples > 0 ? metrics::Maybe(m.run.timing.mean) : std::nullopt, 1e6)});
  }
  return {{"columns", {"scenario", "mapping", "direction cosine", "reversed windows", "intuitive distance",
                       "direction cosine (command)", "intuitive distance (command)", "shape distance (command)",
                       "min obstacle distance [m]", "contact depth [m]", "alarms", "IK failures", "time per frame [us]"}},
          {"rows", rows}};
}

}  // namespace

std::string sceneJsonText(const std::string& scene_name_or_path) { return jsonText(sceneJsonOf(scene_name_or_path)); }

std::optional<std::vector<std::string>> previousReportFiles(const fs::path& dir) {
  std::ifstream in(dir / "data.js", std::ios::binary);
  std::string head(32, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (head.rfind("window.TELEOMAP_REPORT", 0) != 0) return std::nullopt;
  std::vector<std::string> files;
  std::error_code ec;
  for (const char* f : {"index.html", "report.js", "report.css", "data.js"}) {
    if (fs::is_regular_file(dir / f, ec)) files.emplace_back(f);
  }
  for (const auto& run : fs::directory_iterator(dir / "runs", ec)) {
    if (!run.is_directory()) continue;
    for (const char* f : {"cycles.csv", "alarms.jsonl", "metrics.json"}) {
      if (fs::is_regular_file(run.path() / f, ec)) files.push_back("runs/" + run.path().filename().string() + "/" + f);
    }
  }
  return files;
}

void writeReport(const std::vector<SimResult>& results, OutputFolder& out, const ReportOptions& options) {
  if (options.max_frames < 1) {
    throw InputError("report: max_frames must be at least 1, got " + std::to_string(options.max_frames));
  }
  const fs::path assets = dataDir() / "report";
  std::error_code ec;
  if (!fs::is_regular_file(assets / "index.html", ec)) {
    throw InputError((assets / "index.html").string() + ": the report page is missing from the data folder");
  }
  for (const auto& r : results) checkOutputName(r.scenario.name, "scenario name");
  for (const auto& entry : fs::directory_iterator(assets)) {
    if (entry.is_regular_file()) out.write(entry.path().filename(), readTextFile(entry.path()));
  }
  json doc = {{"title", options.title}, {"generated", isoNow()}, {"complete", true},
              {"summary", summaryJson(results)}, {"scenarios", json::array()}};
  for (const auto& r : results) doc["scenarios"].push_back(scenarioJson(r, options.max_frames));
  out.write("data.js", "window.TELEOMAP_REPORT = " + jsonText(doc) + ";\n");
  for (const auto& r : results) writeSimOutputs(r, out.dir() / "runs" / r.scenario.name);
  out.commit();
}

void writeReport(const std::vector<SimResult>& results, const fs::path& dir, const ReportOptions& options) {
  OutputSpec spec;
  spec.path = dir;
  spec.what = "report folder";
  spec.force = options.force;
  spec.writer = "teleomap (sim::writeReport)";
  spec.adopt = previousReportFiles;
  OutputFolder out(std::move(spec));
  writeReport(results, out, options);
}

}  // namespace teleomap::sim
