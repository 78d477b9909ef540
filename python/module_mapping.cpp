// The Python module, mapping: mapping tables, table synthesis, the habitual workspace and the
// joint-group mapper with its per-frame batch loop.
#include "module_common.hpp"

#include "teleomap/core/data_paths.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"

namespace th = teleomap::human;
namespace tmap = teleomap::mapping;

namespace teleomap_python {

namespace {

// A C-contiguous float64 buffer of a Python object (a numpy array), released on scope exit.
struct Float64Buffer {
  Py_buffer view{};
  double* data = nullptr;
  Eigen::Index size = 0;
  Float64Buffer(const char* what, py::handle obj, bool writable) {
    const int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj.ptr(), &view, flags) != 0) {
      PyErr_Clear();
      throw teleomap::InputError(std::string(what) + ": expected a C-contiguous" +
                                 (writable ? " writeable" : "") + " float64 array");
    }
    if (view.itemsize != 8 || view.format == nullptr || std::string_view(view.format) != "d") {
      PyBuffer_Release(&view);
      throw teleomap::InputError(std::string(what) + ": expected float64 values");
    }
    data = static_cast<double*>(view.buf);
    size = static_cast<Eigen::Index>(view.len / 8);
  }
  ~Float64Buffer() { PyBuffer_Release(&view); }
  Float64Buffer(const Float64Buffer&) = delete;
  Float64Buffer& operator=(const Float64Buffer&) = delete;
};

// The mapper with the habitual workspace it was built from, and the per-frame batch loop.
class PyMapper {
 public:
  PyMapper(const tmap::MappingTable& table, const tk::Model& master, const tk::Model& slave,
           std::optional<tmap::HabitualWorkspace> habitual, const tmap::MapperOptions& options)
      : habitual_(std::move(habitual)),
        mapper_(table, master, slave, habitual_ ? &*habitual_ : nullptr, options),
        nq_(slave.nq()),
        nm_(master.nq()) {}

  void engage(const Eigen::Ref<const Eigen::VectorXd>& q_slave) {
    checkSize("engage: q_slave", q_slave.size(), nq_);
    checkFinite("engage: q_slave", q_slave);
    mapper_.engage(q_slave);
  }
  void clutch() { mapper_.clutch(); }
  void release() { mapper_.release(); }
  void resetAnchor() { mapper_.resetAnchor(); }
  bool engaged() const { return mapper_.engaged(); }

  // The arrays are made directly (one allocation each, a memcpy) and the input read through the
  // buffer protocol when it is a C-contiguous float64 array: pybind11's Eigen casters cost
  // 0.2-0.5 us per argument and per result.
  py::tuple update(py::handle q_human, double dt) {
    Eigen::VectorXd converted;
    const double* q = nullptr;
    std::optional<Float64Buffer> buf;
    if (PyObject_CheckBuffer(q_human.ptr())) {
      try {
        buf.emplace("update: q_human", q_human, false);
        checkSize("update: q_human", buf->size, nm_);
        q = buf->data;
      } catch (const teleomap::InputError&) {
        buf.reset();
      }
    }
    if (q == nullptr) {  // a list, a float32 or strided array: convert once
      // Each item a number: numpy would turn None into NaN, and pybind11's cast of anything else
      // fails with RuntimeError "Unable to cast".
      if (py::isinstance<py::list>(q_human) || py::isinstance<py::tuple>(q_human)) {
        for (const py::handle item : q_human) {
          if (item.is_none() || !PyNumber_Check(item.ptr())) {
            throw py::type_error("update: q_human must be 7 numbers [rad], got an item of type " +
                                 std::string(py::str(py::type::of(item).attr("__name__"))));
          }
        }
      }
      try {
        converted = q_human.cast<Eigen::VectorXd>();
      } catch (const py::cast_error&) {
        throw py::type_error("update: q_human must be 7 angles [rad] (a float64 array or a list of numbers), got " +
                             std::string(py::str(py::type::of(q_human).attr("__name__"))));
      }
      checkSize("update: q_human", converted.size(), nm_);
      q = converted.data();
    }
    checkStep("update: dt", dt, true);
    const tmap::MapResult r = mapper_.update(Eigen::Map<const Eigen::VectorXd>(q, nm_), dt);
    py::array_t<double> target(nq_), mapped(nq_);
    std::memcpy(target.mutable_data(), r.target.data(), sizeof(double) * static_cast<std::size_t>(nq_));
    std::memcpy(mapped.mutable_data(), r.mapped.data(), sizeof(double) * static_cast<std::size_t>(nq_));
    return py::make_tuple(std::move(target), std::move(mapped), r.status.flags);
  }

  // The low-overhead form: the buffer protocol on C-contiguous float64 arrays, no conversion
  // (pybind11's array and Eigen casters cost 0.2-0.5 us per argument), the target into `out`.
  std::uint32_t updateInto(py::handle q_human, double dt, py::handle out) {
    const Float64Buffer q("update_into: q_human", q_human, false);
    const Float64Buffer o("update_into: out", out, true);
    checkSize("update_into: q_human", q.size, nm_);
    checkSize("update_into: out", o.size, nq_);
    checkStep("update_into: dt", dt, true);
    const tmap::MapResult r = mapper_.update(Eigen::Map<const Eigen::VectorXd>(q.data, nm_), dt);
    Eigen::Map<Eigen::VectorXd>(o.data, nq_) = r.target;
    return r.status.flags;
  }

  // Frames (N, 7) with their times (N) through update(), continuing from the mapper's state; the
  // first frame's step is dt0. Targets go straight into `out` (N, nq), flags into an (N) array.
  py::tuple mapBatch(const InArray& q, const InArray& time, double dt0, const py::object& out_opt) {
    if (q.ndim() != 2 || q.shape(1) != nm_) {
      throw teleomap::InputError("map_batch: q must have shape (N, " + std::to_string(nm_) + ")");
    }
    const py::ssize_t n = q.shape(0);
    if (time.ndim() != 1 || time.shape(0) != n) {
      throw teleomap::InputError("map_batch: time must have shape (N,) with N = " +
                                 std::to_string(n));
    }
    checkStep("map_batch: dt0", dt0, true);
    for (py::ssize_t i = 0; i < n; ++i) {
      const double t = time.data()[i];
      if (!std::isfinite(t) || (i > 0 && t < time.data()[i - 1])) {
        throw teleomap::InputError("map_batch: time must be finite and non-decreasing (time[" + std::to_string(i) +
                                   "] = " + std::to_string(t) + ")");
      }
    }
    py::array_t<double> out;
    if (!out_opt.is_none()) {
      // The caller's own array or an error: a converted copy (float32, strided) would take the
      // targets and be thrown away.
      if (!py::array_t<double, py::array::c_style>::check_(out_opt)) {
        throw teleomap::InputError("map_batch: out must be a writeable C-contiguous float64 array "
                                   "of shape (" + std::to_string(n) + ", " + std::to_string(nq_) + ")");
      }
      out = py::reinterpret_borrow<py::array_t<double>>(out_opt);
      if (out.ndim() != 2 || out.shape(0) != n || out.shape(1) != nq_ ||
          !(out.flags() & py::array::c_style) || !out.writeable()) {
        throw teleomap::InputError("map_batch: out must be a writeable C-contiguous float64 array "
                                   "of shape (" + std::to_string(n) + ", " + std::to_string(nq_) +
                                   ")");
      }
    } else {
      out = py::array_t<double>({n, static_cast<py::ssize_t>(nq_)});
    }
    py::array_t<std::uint32_t> flags(n);
    const double* qp = q.data();
    const double* tp = time.data();
    double* op = out.mutable_data();
    std::uint32_t* fp = flags.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        const double dt = i == 0 ? dt0 : tp[i] - tp[i - 1];
        const tmap::MapResult r =
            mapper_.update(Eigen::Map<const Eigen::VectorXd>(qp + i * nm_, nm_), dt);
        Eigen::Map<Eigen::VectorXd>(op + i * nq_, nq_) = r.target;
        fp[i] = r.status.flags;
      }
    }
    return py::make_tuple(out, flags);
  }

 private:
  std::optional<tmap::HabitualWorkspace> habitual_;
  tmap::JointGroupMapper mapper_;
  int nq_, nm_;
};

// ---- table synthesis, loaded the way `teleomap synthesize ROBOT` loads it
py::dict synthesizeTable(const std::string& robot, const std::string& tip,
                         const std::string& habitual_name, int samples, int segments,
                         std::uint64_t seed, double scale, double margin, double min_contribution,
                         double natural_share, bool keep_samples,
                         const std::vector<Eigen::MatrixXd>& probe_paths) {
  tmap::SynthesisResult res;
  {
    py::gil_scoped_release release;  // seconds for thousands of samples
    tk::ChainSelection sel;
    sel.tip_link = tip;
    const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot(robot), sel);
    tmap::RobotProfile profile = tmap::loadRobotProfile(robot, slave);
    if (!tip.empty() && profile.tip_link != tip) profile = tmap::deriveRobotProfile(slave, tip);
    const tk::Model master = th::loadHumanArm();
    const std::string hab = !habitual_name.empty() ? habitual_name
                            : !profile.habitual.empty() ? profile.habitual : "operator_habitual";
    const tmap::HabitualWorkspace habitual = tmap::loadHabitualWorkspace(hab, &master, &slave);
    tmap::SynthesisOptions o;
    o.samples = samples;
    o.segments = segments;
    o.seed = seed;
    o.scale = scale;
    o.limit_margin = margin;
    o.min_contribution = min_contribution;
    o.natural_share = natural_share;
    o.keep_samples = keep_samples;
    for (const Eigen::MatrixXd& path : probe_paths) {
      if (path.cols() != 7) {
        throw teleomap::InputError("synthesize_table: probe_paths: each path is (N, 7) operator angles, got " +
                                   std::to_string(path.cols()) + " columns");
      }
      checkFinite("synthesize_table: probe_paths", path.data(), path.size());
      auto& p = o.probe_paths.emplace_back();
      for (Eigen::Index r = 0; r < path.rows(); ++r) p.push_back(path.row(r).transpose());
    }
    res = tmap::synthesizeTable(master, slave, profile, habitual, o);
  }
  py::dict d;
  d["yaml"] = res.yaml;
  d["slave_joints"] = res.slave_joints;
  d["residual_rms"] = res.residual_rms;
  d["residual_max"] = res.residual_max;
  d["tool_error_rms"] = res.tool_error_rms;
  d["target_tool_error_rms"] = res.target_tool_error_rms;
  d["scale"] = res.scale;
  d["rows"] = res.rows;
  d["samples"] = res.samples;
  const auto stack = [](const std::vector<Eigen::VectorXd>& v) {
    Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), v.empty() ? 0 : v.front().size());
    for (size_t i = 0; i < v.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
    return m;
  };
  if (keep_samples) {
    d["sample_master"] = stack(res.sample_master);
    d["sample_slave"] = stack(res.sample_slave);
  }
  py::list probes;
  for (const auto& p : res.probe_targets) probes.append(stack(p));
  d["probe_targets"] = probes;
  return d;
}

}  // namespace

void bindMapping(py::module_& m) {
  // ---- mapping
  py::class_<tmap::MappingTable>(m, "MappingTable", "Rows of Eq. 1 (paper Table 1).")
      .def_readonly("name", &tmap::MappingTable::name)
      .def_readonly("source", &tmap::MappingTable::source)
      .def_readonly("master_joints", &tmap::MappingTable::master_joints)
      .def_readonly("slave_joints", &tmap::MappingTable::slave_joints)
      .def_readonly("warnings", &tmap::MappingTable::warnings)
      .def_property_readonly("max_discontinuity", &tmap::MappingTable::maxDiscontinuity, "[rad]");
  m.def("load_table", &tmap::loadMappingTable, py::arg("name_or_path"), py::arg("slave"),
        "A mapping-table YAML file or built-in name (lingxi5_table1, ...) for a slave Model.");
  m.def("load_table_from_string", [](const std::string& yaml, const std::string& source_name,
                                     const tk::Model& slave) {
          return tmap::loadMappingTableFromString(yaml, source_name, slave);
        }, py::arg("yaml"), py::arg("source_name"), py::arg("slave"),
        "A mapping table from YAML text (e.g. synthesize_table()['yaml']); source_name names it "
        "in errors.");
  // The library's defaults, which `teleomap synthesize` uses too: the two give the same table.
  const tmap::SynthesisOptions synth_defaults;
  m.def("synthesize_table", &synthesizeTable, py::arg("robot"), py::arg("tip") = "",
        py::arg("habitual") = "", py::arg("samples") = synth_defaults.samples,
        py::arg("segments") = synth_defaults.segments, py::arg("seed") = synth_defaults.seed,
        py::arg("scale") = synth_defaults.scale, py::arg("margin") = synth_defaults.limit_margin,
        py::arg("min_contribution") = synth_defaults.min_contribution,
        py::arg("natural_share") = synth_defaults.natural_share,
        py::arg("keep_samples").noconvert() = false, py::arg("probe_paths") = std::vector<Eigen::MatrixXd>{},
        "A mapping table for any serial arm, as `teleomap synthesize ROBOT` writes it "
        "(docs/mapping.md, Table synthesis): robot a URDF or built-in name; tip link ('' = the "
        "profile's); habitual workspace ('' = the robot's own, else operator_habitual); samples; "
        "segments per master joint; seed; scale palm -> tool (0 = automatic); margin [rad] inside "
        "the limits; min_contribution [rad]; natural_share of the samples drawn around the "
        "middle of the habitual ranges (the rest uniform); keep_samples: also return the fit samples "
        "and their targets; probe_paths: (N, 7) operator paths [rad] whose targets to return (for "
        "studies of the table form). Returns {yaml, slave_joints, residual_rms [rad], "
        "residual_max [rad], tool_error_rms [m], target_tool_error_rms [m], scale, rows, "
        "samples, probe_targets (one (N, nq) array per probe path), and with keep_samples "
        "sample_master (S, 7) and sample_slave (S, nq)}. The GIL is released.");
  py::class_<tmap::HabitualWorkspace>(m, "HabitualWorkspace", "Joint ranges the operator uses.")
      .def_readonly("name", &tmap::HabitualWorkspace::name)
      .def_readonly("source", &tmap::HabitualWorkspace::source);
  m.def("load_habitual", [](const std::string& name_or_path, const tk::Model* master,
                            const tk::Model* slave) {
          return tmap::loadHabitualWorkspace(name_or_path, master, slave);
        }, py::arg("name_or_path"), py::arg("master") = nullptr, py::arg("slave") = nullptr,
        "A habitual-workspace YAML file or built-in name (lingxi5_habitual).");

  py::enum_<tmap::MapFlag>(m, "MapFlag", py::arithmetic(), "Bits of the flags of update().")
      .value("OUTSIDE_HABITUAL", tmap::kOutsideHabitual)
      .value("AT_POSITION_LIMIT", tmap::kAtPositionLimit)
      .value("VELOCITY_LIMITED", tmap::kVelocityLimited)
      .value("ENGAGING", tmap::kEngaging)
      .value("INPUT_REJECTED", tmap::kInputRejected)
      .value("CLUTCHED", tmap::kClutched)
      .value("NOT_ENGAGED", tmap::kNotEngaged)
      .value("ELBOW_ABOVE", tmap::kElbowAbove);

  py::class_<PyMapper>(m, "Mapper", "The joint-group mapper with limits, engage and clutch.")
      .def(py::init([](const tmap::MappingTable& table, const tk::Model& master,
                       const tk::Model& slave, std::optional<tmap::HabitualWorkspace> habitual,
                       double velocity_fraction, double engage_fraction, double max_dt,
                       double position_margin, double catchup_time, double engage_time,
                       const std::string& limiter, bool clamp_to_habitual, const std::string& beyond_habitual,
                       double catchup_lag, const std::string& tool_link, int tool_goal_iterations) {
             tmap::MapperOptions o;
             o.tool_goal_iterations = tool_goal_iterations;
             o.catchup_lag = catchup_lag;
             o.velocity_fraction = velocity_fraction;
             o.engage_fraction = engage_fraction;
             o.max_dt = max_dt;
             o.position_margin = position_margin;
             o.catchup_time = catchup_time;
             o.engage_time = engage_time;
             const std::optional<tmap::Limiter> l = tmap::limiterFromName(limiter);
             if (!l) {
               throw teleomap::InputError("Mapper: limiter must be 'follow', 'follow-joint' or 'per-joint', got '" +
                                          limiter + "'");
             }
             o.limiter = *l;
             o.tool_link = tool_link;
             o.clamp_to_habitual = clamp_to_habitual;
             if (beyond_habitual == "compress") {
               o.beyond_habitual = tmap::BeyondHabitual::Compress;
             } else if (beyond_habitual == "clamp") {
               o.beyond_habitual = tmap::BeyondHabitual::Clamp;
             } else {
               throw teleomap::InputError("Mapper: beyond_habitual must be 'compress' or 'clamp', got '" + beyond_habitual + "'");
             }
             return std::make_unique<PyMapper>(table, master, slave, std::move(habitual), o);
           }),
           py::arg("table"), py::arg("master"), py::arg("slave"), py::arg("habitual") = std::nullopt,
           py::arg("velocity_fraction") = 1.0, py::arg("engage_fraction") = 1.0,
           py::arg("max_dt") = 0.05, py::arg("position_margin") = 0.0,
           py::arg("catchup_time") = 5.0, py::arg("engage_time") = 2.0, py::arg("limiter") = "follow",
           py::arg("clamp_to_habitual").noconvert() = true, py::arg("beyond_habitual") = "compress",
           py::arg("catchup_lag") = tmap::MapperOptions{}.catchup_lag, py::arg("tool_link") = "",
           py::arg("tool_goal_iterations") = tmap::MapperOptions{}.tool_goal_iterations,
           "velocity_fraction [-]: share of the slave's velocity limits the command may use; engage_fraction [-]: "
           "share the engage ramp's own peak speed may use; max_dt [s]: a longer gap counts as this; "
           "position_margin [rad] kept clear of the limits; catchup_time [s]: the follow limiter's time constant "
           "for the lag; catchup_lag [rad]: a lag beyond it (a jump of the target) is pulled in whole within the "
           "remaining budget (inf: never); engage_time [s]: the engage ramp's duration (longer only when a joint needs it); "
           "limiter: 'follow' (the operator's step, corrected so the tool keeps the target's direction while the "
           "command lags, scaled into the budget; default), 'follow-joint' (without the correction) or 'per-joint' "
           "(each joint clipped), the last two for comparison; tool_link: the link whose origin keeps its direction "
           "('' = the slave's last link); tool_goal_iterations: damped steps of the table's output towards its tool "
           "goal (0: the rows alone; tables without tool_goal: are unchanged); "
           "beyond_habitual: 'compress' (past the habitual workspace the map goes on, compressed; default) or 'clamp'.")
      .def("engage", &PyMapper::engage, py::arg("q_slave"),
           "Start from the slave's current angles [rad]: ramp to the mapped pose, then track.")
      .def("clutch", &PyMapper::clutch, "Hold the target, ignore the master until release().")
      .def("release", &PyMapper::release, "Follow the master again, re-anchored where it is.")
      .def("reset_anchor", &PyMapper::resetAnchor, "Drop the clutch re-anchoring offset.")
      .def_property_readonly("engaged", &PyMapper::engaged)
      .def("update", &PyMapper::update, py::arg("q_human"), py::arg("dt"),
           "One control cycle: master angles (7,) [rad], dt [s] -> (target (nq,) [rad], mapped "
           "(nq,) [rad] before the velocity limits, flags: MapFlag bits).")
      .def("update_into", &PyMapper::updateInto, py::arg("q_human"), py::arg("dt"),
           py::arg("out"),
           "update() for a real-time loop: q_human and out C-contiguous float64 arrays (7,) and "
           "(nq,), used in place (no conversion); the target is written into out; returns the "
           "flags.")
      .def("map_batch", &PyMapper::mapBatch, py::arg("q"), py::arg("time"), py::arg("dt0"),
           py::arg("out") = py::none(),
           "update() over frames q (N, 7) [rad] at times (N,) [s], continuing from the mapper's "
           "state; the first frame's dt is dt0 [s]. Returns (target (N, nq) [rad], flags (N,) "
           "uint32); targets are written into out (C-contiguous float64 (N, nq)) when given. The "
           "GIL is released.");
}

}  // namespace teleomap_python
