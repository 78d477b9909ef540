// The Python module, safety: the sensor rig, the scene its simulated sensors see, the simulated
// readings and the safety filter.
#include "module_common.hpp"

#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/safety/sensor_rig.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"

namespace teleomap_python {

namespace {

// ---- safety: the rig, simulated readings, the filter. The classes keep their own copies of the
// model and rig, which the C++ objects only reference.
namespace tsaf = teleomap::safety;

teleomap::cycle::SafetySettings settingsOf(const std::string& yaml) {
  return teleomap::cycle::parseSafetySettings(yaml, "safety");
}

struct PyRig {
  tk::Model model;
  tsaf::SensorRig rig;
};

PyRig makeRig(const tk::Model& model, const std::string& safety_yaml) {
  return PyRig{model, tsaf::makeSensorRig(model, settingsOf(safety_yaml).rig)};
}

class PyProximity {
 public:
  PyProximity(const PyRig& rig, const std::string& safety_yaml)
      : rig_(rig), sim_(rig_.model, rig_.rig, settingsOf(safety_yaml).proximity),
        readings_(static_cast<size_t>(rig_.rig.numSensors())),
        hits_(static_cast<size_t>(rig_.rig.numSensors())) {}

  py::tuple read(const Eigen::Ref<const Eigen::VectorXd>& q, const teleomap::sim::Scene& scene,
                 double t) {
    checkSize("read: q", q.size(), rig_.model.nq());
    checkFinite("read: q", q);
    if (!std::isfinite(t)) throw teleomap::InputError("read: t must be a finite time [s]");
    sim_.read(q, scene, t, readings_, hits_);
    const auto n = static_cast<py::ssize_t>(readings_.size());
    py::array_t<double> distance(n);
    py::array_t<bool> valid(n);
    py::array_t<int> obstacle(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      distance.mutable_at(i) = readings_[static_cast<size_t>(i)].distance;
      valid.mutable_at(i) = readings_[static_cast<size_t>(i)].valid;
      obstacle.mutable_at(i) = hits_[static_cast<size_t>(i)];
    }
    return py::make_tuple(distance, valid, obstacle);
  }

 private:
  PyRig rig_;
  teleomap::sim::ProximitySimulator sim_;
  std::vector<tsaf::Reading> readings_;
  std::vector<int> hits_;
};

class PySafetyFilter {
 public:
  PySafetyFilter(const PyRig& rig, const std::string& safety_yaml)
      : rig_(rig), filter_(rig_.model, rig_.rig, settingsOf(safety_yaml).filter),
        readings_(static_cast<size_t>(rig_.rig.numSensors())) {}

  void reset(const Eigen::Ref<const Eigen::VectorXd>& q) {
    checkSize("reset: q", q.size(), rig_.model.nq());
    checkFinite("reset: q", q);
    filter_.reset(q);
  }

  py::dict update(const Eigen::Ref<const Eigen::VectorXd>& previous_command,
                  const Eigen::Ref<const Eigen::VectorXd>& target, const InArray& distance,
                  double dt, std::optional<py::array_t<bool>> valid) {
    checkSize("update: previous_command", previous_command.size(), rig_.model.nq());
    checkSize("update: target", target.size(), rig_.model.nq());
    checkSize("update: distance", distance.size(), rig_.rig.numSensors());
    if (valid) checkSize("update: valid", valid->size(), rig_.rig.numSensors());
    checkFinite("update: previous_command", previous_command);
    checkFinite("update: target", target);
    checkStep("update: dt", dt, false);
    for (size_t i = 0; i < readings_.size(); ++i) {
      readings_[i].distance = distance.data()[i];
      readings_[i].valid = valid ? valid->data()[i] : true;
    }
    const tsaf::SafetyResult& r = filter_.update(previous_command, target, readings_, dt);
    py::dict d;
    d["command"] = Eigen::VectorXd(r.command);
    d["scale"] = Eigen::VectorXd(r.scale);
    d["status"] = tsaf::toString(r.status);
    d["min_distance"] = r.min_distance;
    d["closest_sensor"] = r.closest_sensor;
    d["velocity_limited"] = r.velocity_limited;
    d["position_limited"] = r.position_limited;
    static constexpr const char* kZones[] = {"free", "caution", "stop"};
    py::list events;
    for (const tsaf::AlarmEvent& e : r.events) {
      py::dict ev;
      ev["time"] = e.time;
      ev["sensor"] = e.sensor;
      ev["link"] = rig_.model.link(e.link).name;
      ev["level"] = kZones[static_cast<int>(e.level)];
      ev["previous"] = kZones[static_cast<int>(e.previous)];
      ev["distance"] = e.distance;
      ev["approach_speed"] = e.approach_speed;
      events.append(ev);
    }
    d["events"] = events;
    return d;
  }

 private:
  PyRig rig_;
  tsaf::SafetyFilter filter_;
  std::vector<tsaf::Reading> readings_;
};

}  // namespace

void bindSafety(py::module_& m) {
  // ---- safety
  const char* kYamlDoc = "safety_yaml: a scenario's `safety:` block as YAML text (docs/scenarios.md; '' = defaults)";
  py::class_<PyRig>(m, "SensorRig", "The proximity sensors on the slave's links (paper section 4).")
      .def(py::init(&makeRig), py::arg("model"), py::arg("safety_yaml") = "", kYamlDoc)
      .def_property_readonly("num_sensors", [](const PyRig& r) { return r.rig.numSensors(); })
      .def_property_readonly("names", [](const PyRig& r) {
             std::vector<std::string> v;
             for (const auto& s : r.rig.sensors) v.push_back(s.name);
             return v;
           })
      .def_property_readonly("links", [](const PyRig& r) {
             std::vector<std::string> v;
             for (const auto& s : r.rig.sensors) v.push_back(r.model.link(s.link).name);
             return v;
           }, "The link each sensor sits on.")
      .def_property_readonly("positions", [](const PyRig& r) {
             std::vector<Eigen::Vector3d> v;
             for (const auto& s : r.rig.sensors) v.push_back(s.position);
             return rowsArray(v, 3);
           }, "(S, 3) [m] in the sensor's link frame.")
      .def_property_readonly("directions", [](const PyRig& r) {
             std::vector<Eigen::Vector3d> v;
             for (const auto& s : r.rig.sensors) v.push_back(s.direction);
             return rowsArray(v, 3);
           }, "(S, 3) unit sensing axes in the link frame.")
      .def_property_readonly("ranges", [](const PyRig& r) {
             std::vector<double> v;
             for (const auto& s : r.rig.sensors) v.push_back(s.range);
             return v;
           }, "[m] per sensor.")
      .def_property_readonly("human_places", [](const PyRig& r) {
             std::vector<std::string> v;
             for (const auto& s : r.rig.sensors) {
               v.push_back(std::string(tsaf::toString(s.place.segment)) + ", " +
                           tsaf::toString(s.place.position) + ", " + tsaf::toString(s.place.side));
             }
             return v;
           }, "Where on the operator's arm each sensor's alarm is shown.");
  py::class_<teleomap::sim::Scene>(m, "Scene", "Obstacles around the slave.")
      .def_readonly("name", &teleomap::sim::Scene::name)
      .def_property_readonly("obstacles", [](const teleomap::sim::Scene& sc) {
             std::vector<std::string> v;
             for (const auto& o : sc.obstacles) v.push_back(o.name);
             return v;
           });
  m.def("load_scene", [](const std::string& name_or_path) { return teleomap::sim::loadScene(name_or_path); },
        py::arg("name_or_path"), "A scene YAML file or built-in name (fig8b_wall, kitchen).");
  py::class_<PyProximity>(m, "ProximitySimulator", "Simulated readings of a rig in a scene.")
      .def(py::init<const PyRig&, const std::string&>(), py::arg("rig"), py::arg("safety_yaml") = "",
           kYamlDoc)
      .def("read", &PyProximity::read, py::arg("q"), py::arg("scene"), py::arg("t") = 0.0,
           "Readings at slave angles q [rad], time t [s]: (distance (S,) [m], inf = nothing in "
           "range; valid (S,) bool; obstacle (S,) index of the obstacle seen, -1 = none).");
  py::class_<PySafetyFilter>(m, "SafetyFilter",
                             "The per-cycle safety filter: Eq. 2 joint selection, Eq. 3 scaling.")
      .def(py::init<const PyRig&, const std::string&>(), py::arg("rig"), py::arg("safety_yaml") = "",
           kYamlDoc)
      .def("reset", &PySafetyFilter::reset, py::arg("q"), "Start at slave angles q [rad].")
      .def("update", &PySafetyFilter::update, py::arg("previous_command"), py::arg("target"),
           py::arg("distance"), py::arg("dt"), py::arg("valid") = std::nullopt,
           "One cycle: the last command and the mapper's target [rad], the readings (distance (S,) "
           "[m], inf = nothing), dt [s], valid (S,) bool (default all) -> {command [rad], scale "
           "(per joint, 0..1), status (free/caution/stop/fault), min_distance [m], closest_sensor, "
           "velocity_limited, position_limited, events}.");
}

}  // namespace teleomap_python
