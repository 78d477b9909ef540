// The Python module `teleomap` (pybind11): models, motions and the joint-group mapper with numpy
// arrays in and out. Errors are teleomap.InputError (a ValueError) with the C++ message, which
// names the file, line or key as the CLI does. Long calls release the GIL.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"
#include "teleomap/runtime/auth.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/runtime/robot_protocol.hpp"
#include "teleomap/runtime/server_stream.hpp"
#include "teleomap/runtime/session.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/safety/sensor_rig.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/report_writer.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/sim_runner.hpp"

namespace py = pybind11;
namespace tk = teleomap::kinematics;
namespace th = teleomap::human;
namespace tmap = teleomap::mapping;

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// C-contiguous float64 only: a matching numpy array is used in place, anything else is converted.
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void checkSize(const char* what, Eigen::Index got, int want) {
  if (got != want) {
    throw teleomap::InputError(std::string(what) + ": expected " + std::to_string(want) +
                               " values, got " + std::to_string(got));
  }
}

// Python callers get an error for values the C++ cycle would only flag (issue 22): a NaN angle
// or time step is a bug of the caller, not a reading to hold through.
void checkFinite(const char* what, const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw teleomap::InputError(std::string(what) + ": value " + std::to_string(i + 1) + " is not finite");
    }
  }
}
void checkFinite(const char* what, const Eigen::Ref<const Eigen::VectorXd>& v) { checkFinite(what, v.data(), v.size()); }
void checkStep(const char* what, double dt, bool zero_ok) {
  if (!std::isfinite(dt) || dt < 0.0 || (!zero_ok && dt == 0.0)) {
    throw teleomap::InputError(std::string(what) + ": " + std::to_string(dt) + " must be a finite time step " +
                               (zero_ok ? ">= 0" : "> 0") + " [s]");
  }
}

std::vector<std::string> linkNames(const tk::Model& m) {
  std::vector<std::string> names;
  for (const tk::Link& l : m.links()) names.push_back(l.name);
  return names;
}

std::vector<std::string> coordinateNames(const tk::Model& m) {
  std::vector<std::string> names;
  for (int k = 0; k < m.nq(); ++k) names.push_back(m.coordinateName(k));
  return names;
}

// Every link frame as an (L, 4, 4) homogeneous transform in the base frame.
py::array_t<double> framesArray(const tk::Data& d) {
  const auto L = static_cast<py::ssize_t>(d.link_pose.size());
  py::array_t<double> out({L, py::ssize_t{4}, py::ssize_t{4}});
  auto o = out.mutable_unchecked<3>();
  for (py::ssize_t l = 0; l < L; ++l) {
    const tk::Pose& p = d.link_pose[static_cast<size_t>(l)];
    for (py::ssize_t r = 0; r < 3; ++r) {
      for (py::ssize_t c = 0; c < 3; ++c) o(l, r, c) = p.R(r, c);
      o(l, r, 3) = p.p(r);
    }
    o(l, 3, 0) = o(l, 3, 1) = o(l, 3, 2) = 0.0;
    o(l, 3, 3) = 1.0;
  }
  return out;
}

template <typename Vec>
py::array_t<double> rowsArray(const std::vector<Vec>& rows, py::ssize_t width) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::array_t<double> out({n, width});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (py::ssize_t j = 0; j < width; ++j) o(i, j) = rows[static_cast<size_t>(i)][j];
  }
  return out;
}

struct PyMotion {
  std::string name, source;
  double rate = 0.0;
  py::array_t<double> q, time;
  py::object reference_hand = py::none();
  py::object grip = py::none();
  std::vector<std::string> warnings;  // what a recording's import could not tell (MotionClip::import_warnings)
};

PyMotion loadMotion(const std::string& name_or_path, double rate, bool left_arm,
                    std::optional<std::array<std::string, 4>> joints, double stature,
                    bool degrees, const std::string& units, const std::string& up_axis,
                    int calibration_frame, const std::string& calibration_pose,
                    const std::string& torso_reference, const std::string& calibration_file,
                    const std::string& auto_calibration) {
  teleomap::io::MotionLoadOptions o;
  o.frame_rate_override = rate;
  o.left_arm = left_arm;
  if (joints) o.joint_names = *joints;
  o.stature = stature;
  o.degrees = degrees;
  o.units = units;
  o.up_axis = up_axis;
  o.calibration_frame = calibration_frame;
  o.calibration_pose = calibration_pose;
  o.torso_reference = torso_reference;
  o.calibration_file = calibration_file;
  o.auto_calibration = auto_calibration;
  th::MotionClip clip;
  {
    py::gil_scoped_release release;  // BVH/FBX decoding can take a while
    clip = teleomap::io::loadMotion(name_or_path, o);
  }
  PyMotion m;
  m.name = clip.name;
  m.source = clip.source;
  m.rate = clip.rate;
  m.warnings = clip.import_warnings;
  const auto n = static_cast<py::ssize_t>(clip.size());
  m.q = py::array_t<double>({n, py::ssize_t{7}});
  auto q = m.q.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (py::ssize_t j = 0; j < 7; ++j) q(i, j) = clip.q[static_cast<size_t>(i)][j];
  }
  m.time = py::array_t<double>(n, clip.time.data());
  if (!clip.reference_hand.empty()) {
    m.reference_hand = rowsArray(clip.reference_hand, 3);
  }
  if (clip.grip.size() == clip.size()) m.grip = py::array_t<double>(n, clip.grip.data());
  return m;
}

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

// ---- runtime: the datagrams of `teleomap serve` (docs/runtime.md)
namespace tr = teleomap::runtime;

std::span<const std::uint8_t> bytesOf(const py::bytes& b) {
  char* data = nullptr;
  Py_ssize_t size = 0;
  PyBytes_AsStringAndSize(b.ptr(), &data, &size);
  return {reinterpret_cast<const std::uint8_t*>(data), static_cast<std::size_t>(size)};
}

py::bytes encodeAngles(std::uint64_t seq, double t, const std::vector<double>& q, bool binary) {
  if (q.empty() || q.size() > tr::kMaxAngles) {
    throw teleomap::InputError("encode_angles: 1.." + std::to_string(tr::kMaxAngles) +
                               " angles, got " + std::to_string(q.size()));
  }
  std::array<std::uint8_t, tr::kMaxDatagram> buf{};
  const std::size_t n =
      binary ? tr::encodeBinaryAngles(seq, t, q, buf)
             : tr::encodeJsonAngles(seq, t, q, std::span<char>(reinterpret_cast<char*>(buf.data()), buf.size()));
  if (n == 0) throw teleomap::InputError("encode_angles: the datagram does not fit 1400 bytes");
  return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
}

py::dict decodeInput(const py::bytes& datagram) {
  tr::InputMessage msg;
  const tr::DecodeError e = tr::decodeInput(bytesOf(datagram), msg);
  if (e != tr::DecodeError::None) {
    throw teleomap::InputError("decode_input: " + std::string(tr::toString(e)));
  }
  static constexpr const char* kKinds[] = {"angles", "status", "clutch", "unclutch", "hello", "welcome"};
  py::dict d;
  d["type"] = kKinds[static_cast<int>(msg.kind)];
  d["seq"] = msg.seq;
  d["t"] = msg.t;
  d["q"] = std::vector<double>(msg.q.begin(), msg.q.begin() + msg.count);
  if (msg.has_grip) d["grip"] = msg.grip;
  return d;
}

// The sender's side of a session (docs/runtime.md, "Sessions and replay"): hello, welcome, then
// every datagram sealed with the session key and numbered from 1.
// The 32 pre-shared bytes, or None; anything else names the argument.
std::optional<tr::AuthKey> optionalKey(const py::object& key, const char* what) {
  if (key.is_none()) return std::nullopt;
  if (!py::isinstance<py::bytes>(key)) {
    throw py::type_error(std::string(what) + ": key must be 32 bytes or None, got " +
                         std::string(py::str(py::type::of(key).attr("__name__"))));
  }
  const auto b = bytesOf(key.cast<py::bytes>());
  tr::AuthKey k{};
  if (b.size() != k.size()) {
    throw teleomap::InputError(std::string(what) + ": key: expected 32 bytes, got " + std::to_string(b.size()));
  }
  std::copy(b.begin(), b.end(), k.begin());
  return k;
}

class PySessionClient {
 public:
  explicit PySessionClient(const py::object& key) : client_(optionalKey(key, "SessionClient")) {}
  py::bytes hello() {
    std::array<std::uint8_t, 256> buf{};
    const std::size_t n = client_.hello(buf);
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  bool acceptWelcome(const py::bytes& datagram) { return client_.acceptWelcome(bytesOf(datagram)); }
  bool established() const { return client_.established(); }
  std::uint64_t nextSeq() { return client_.nextSeq(); }
  py::bytes seal(const py::bytes& payload) const {
    std::array<std::uint8_t, tr::kMaxRobotDatagram + tr::kAuthTagBytes> buf{};
    const std::size_t n = client_.seal(bytesOf(payload), buf);
    if (n == 0) throw teleomap::InputError("seal: the payload is larger than 4096 bytes");
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  py::object open(const py::bytes& datagram) const {
    std::span<const std::uint8_t> payload;
    if (!client_.open(bytesOf(datagram), payload)) return py::none();
    return py::bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
  }

 private:
  tr::SessionClient client_;
};

// The robot's side of the command stream (docs/runtime.md, "Command datagrams"): the tag under
// the key of the command session the datagram names, each datagram once and in order, and never
// one of an older server run than the newest heard.
class PyCommandReceiver {
 public:
  PyCommandReceiver(const py::object& key, double max_age)
      : receiver_(optionalKey(key, "CommandReceiver"), checkAge(max_age)) {}
  py::tuple accept(const py::bytes& datagram, const py::object& now) {
    double t = 0.0;
    if (now.is_none()) {
      t = tr::unixSeconds();
    } else {
      if (!PyNumber_Check(now.ptr()) || py::isinstance<py::bool_>(now)) {
        throw py::type_error("CommandReceiver.accept: now must be a Unix time [s] or None, got " +
                             std::string(py::str(py::type::of(now).attr("__name__"))));
      }
      t = now.cast<double>();
      if (!std::isfinite(t) || t < 0.0) throw teleomap::InputError("CommandReceiver.accept: now must be a Unix time >= 0 [s]");
    }
    tr::StreamHeader h;
    const tr::StreamVerdict v = receiver_.accept(bytesOf(datagram), t, h);
    const bool taken = v == tr::StreamVerdict::Accepted || v == tr::StreamVerdict::NewSession;
    py::object payload = py::none();
    if (taken) payload = py::bytes(reinterpret_cast<const char*>(h.payload.data()), h.payload.size());
    return py::make_tuple(std::string(tr::toString(v)), payload);
  }
  std::uint64_t count(const std::string& verdict) const {
    for (std::size_t i = 0; i < tr::kStreamVerdictCount; ++i) {
      const auto v = static_cast<tr::StreamVerdict>(i);
      if (tr::toString(v) == verdict) return receiver_.count(v);
    }
    throw teleomap::InputError("CommandReceiver.count: unknown verdict '" + verdict + "'");
  }

 private:
  static double checkAge(double max_age) {
    if (!(max_age >= 0.0 && std::isfinite(max_age))) throw teleomap::InputError("CommandReceiver: max_age must be >= 0 [s]");
    return max_age;
  }
  tr::CommandReceiver receiver_;
};

class PyAuthenticator {
 public:
  explicit PyAuthenticator(const py::bytes& key) : auth_(toKey(key)) {}
  py::bytes sign(const py::bytes& payload) const {
    std::array<std::uint8_t, tr::kMaxDatagram + tr::kAuthTagBytes> buf{};
    const std::size_t n = auth_.sign(bytesOf(payload), buf);
    if (n == 0) throw teleomap::InputError("sign: the payload is larger than 1400 bytes");
    return py::bytes(reinterpret_cast<const char*>(buf.data()), n);
  }
  py::object verify(const py::bytes& datagram) const {
    std::span<const std::uint8_t> payload;
    if (!auth_.verify(bytesOf(datagram), payload)) return py::none();
    return py::bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
  }

 private:
  static tr::AuthKey toKey(const py::bytes& key) {
    const auto b = bytesOf(key);
    tr::AuthKey k{};
    if (b.size() != k.size()) {
      throw teleomap::InputError("Authenticator: the key has " + std::to_string(b.size()) +
                                 " bytes, expected 32");
    }
    std::copy(b.begin(), b.end(), k.begin());
    return k;
  }
  tr::Authenticator auth_;
};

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

// ---- sim: a scenario's run, its arrays, and the metrics exactly as `teleomap sim` writes them
namespace ts = teleomap::sim;

struct PySimRun {
  ts::SimResult result;
  py::dict metrics;
};

// The metrics.json, cycles.csv and alarms.jsonl of `teleomap sim` into `dir`.
void writeSimFiles(const PySimRun& run, const std::string& dir) {
  if (dir.empty()) throw teleomap::InputError("SimRun.write: dir is empty");
  py::gil_scoped_release release;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw teleomap::InputError("SimRun.write: dir '" + dir + "': cannot create the folder (" +
                               (ec ? ec.message() : std::string("a file is in the way")) + ")");
  }
  ts::writeSimOutputs(run.result, dir);
}

PySimRun runScenario(const std::string& name_or_path) {
  PySimRun run;
  std::string metrics_text;
  {
    py::gil_scoped_release release;
    run.result = ts::runScenario(ts::loadScenario(name_or_path));
    // The dict is the library's own metrics.json, so it has every field the CLI writes.
    std::string tmpl = (std::filesystem::temp_directory_path() / "teleomap-py-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder");
    ts::writeSimOutputs(run.result, tmpl);
    std::ifstream in(std::filesystem::path(tmpl) / "metrics.json");
    std::ostringstream ss;
    ss << in.rdbuf();
    metrics_text = ss.str();
    std::error_code ec;
    std::filesystem::remove_all(tmpl, ec);
  }
  run.metrics = py::module_::import("json").attr("loads")(metrics_text);
  return run;
}

}  // namespace

PYBIND11_MODULE(teleomap, m) {
  m.doc() =
      "teleomap: joint-space motion mapping from a human arm (7 angles) to a robot arm.\n"
      "Angles in radians, lengths in metres, times in seconds, rates in Hz.";
  // InputError, and the filesystem errors of paths the caller gave, as teleomap.InputError. The
  // message is decoded with backslashreplace: it may quote a non-UTF-8 path or value, which
  // pybind11's own translator turned into an empty message.
  static py::exception<teleomap::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](const std::string& text) {
      PyObject* msg = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "backslashreplace");
      PyErr_SetObject(input_error.ptr(), msg);
      Py_XDECREF(msg);
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const teleomap::InputError& e) {
      raise(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      raise(e.path1().string() + ": " + e.code().message());
    }
  });
  m.attr("__version__") = "0.1.0";
  m.def("data_dir", [] { return teleomap::dataDir().string(); },
        "The data folder the library uses (built-in robots, tables, motions, scenarios).");

  // ---- models
  py::class_<tk::Model>(m, "Model", "A serial chain read from a URDF.")
      .def_property_readonly("name", &tk::Model::name)
      .def_property_readonly("nq", &tk::Model::nq, "Number of coordinates (moving joints).")
      .def_property_readonly("link_names", &linkNames, "Link names, base first (L of them).")
      .def_property_readonly("joint_names", &coordinateNames, "Joint name of each coordinate.")
      .def_property_readonly("lower_limits", &tk::Model::lowerLimits, "[rad] (-inf: none).")
      .def_property_readonly("upper_limits", &tk::Model::upperLimits, "[rad] (+inf: none).")
      .def_property_readonly("velocity_limits", &tk::Model::velocityLimits, "[rad/s] (+inf: none).")
      .def("link_index", [](const tk::Model& model, const std::string& name) {
             return model.linkIndex(name);
           }, py::arg("name"), "Index of a link, -1 when absent.")
      .def("fk", [](const tk::Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
             checkSize("fk: q", q.size(), model.nq());
             checkFinite("fk: q", q);
             tk::Data d(model);
             tk::forwardKinematics(model, d, q);
             return framesArray(d);
           }, py::arg("q"),
           "Every link frame at q [rad]: an (L, 4, 4) array of homogeneous transforms in the base "
           "frame [m].")
      .def("jacobians", [](const tk::Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
             checkSize("jacobians: q", q.size(), model.nq());
             checkFinite("jacobians: q", q);
             tk::Data d(model);
             tk::forwardKinematicsAndJacobians(model, d, q);
             const auto L = static_cast<py::ssize_t>(d.link_jacobian.size());
             py::array_t<double> out({L, py::ssize_t{6}, static_cast<py::ssize_t>(model.nq())});
             auto o = out.mutable_unchecked<3>();
             for (py::ssize_t l = 0; l < L; ++l) {
               for (py::ssize_t r = 0; r < 6; ++r) {
                 for (py::ssize_t c = 0; c < model.nq(); ++c) {
                   o(l, r, c) = d.link_jacobian[static_cast<size_t>(l)](r, c);
                 }
               }
             }
             return out;
           }, py::arg("q"),
           "The geometric Jacobian of every link frame origin at q: an (L, 6, nq) array, rows "
           "linear [m/rad] then angular [rad/rad] velocity, base frame.");

  m.def("load_robot", [](const std::string& name_or_path, const std::string& base_link,
                         const std::string& tip_link, double length_scale) {
          return tk::loadUrdfModel(tk::resolveRobot(name_or_path),
                                   tk::ChainSelection{base_link, tip_link, length_scale});
        }, py::arg("name_or_path"), py::arg("base_link") = "", py::arg("tip_link") = "",
        py::arg("length_scale") = 1.0,
        // The built-in names from the data folder, so that the docstring names every one (jaco2 too).
        ("A URDF file or built-in robot name (" + [] {
          std::string names;
          for (const auto& n : teleomap::builtinNames("robots", {".urdf"})) names += (names.empty() ? "" : ", ") + n;
          return names;
        }() + ") to a Model; base link '' = the root, tip link '' = the only leaf.").c_str());
  m.def("robot_profile", [](const std::string& robot) {
          const tk::Model model = tk::loadUrdfModel(tk::resolveRobot(robot));
          const tmap::RobotProfile p = tmap::loadRobotProfile(robot, model);
          py::dict d;
          d["robot"] = p.robot;
          d["source"] = p.source;
          d["tip_link"] = p.tip_link;
          d["table"] = p.table;
          d["habitual"] = p.habitual;
          return d;
        }, py::arg("robot"),
        "A robot's profile (data/robots/<robot>.profile.yaml, else derived from the URDF) as a dict: robot, "
        "source, tip_link, table (its default mapping table, '' = none), habitual (its habitual workspace, "
        "'' = the operator's ranges only): the defaults `teleomap map --robot R` uses.");
  m.def("load_human_arm", &th::loadHumanArm, py::arg("stature") = th::kDefaultStature,
        py::arg("urdf") = "human_right_arm",
        "The operator's right-arm model (7 joints) scaled to a stature [m] in [1.0, 2.5].");

  // ---- motion
  py::class_<PyMotion>(m, "Motion", "A motion of the operator's right arm.")
      .def_readonly("name", &PyMotion::name)
      .def_readonly("source", &PyMotion::source, "File path or builtin:<name>.")
      .def_readonly("rate", &PyMotion::rate, "[Hz] nominal frame rate.")
      .def_readonly("q", &PyMotion::q, "(N, 7) [rad] the paper's angles q1..q7 per frame.")
      .def_readonly("time", &PyMotion::time, "(N,) [s] from 0, strictly increasing.")
      .def_readonly("reference_hand", &PyMotion::reference_hand,
                    "(N, 3) [m] palm centre in the shoulder frame when the source knows it, else None.")
      .def_readonly("grip", &PyMotion::grip,
                    "(N,) grasp aperture 0 (closed) .. 1 (open) when the source has one (thumb and index bones, "
                    "a CSV grip column), else None.")
      .def_readonly("warnings", &PyMotion::warnings,
                    "What a recording's import could not tell (e.g. q5..q7 outside the human limits on many "
                    "frames: a wrong wrist reference) and the option that fixes it; empty for other sources.")
      .def("__len__", [](const PyMotion& mo) { return mo.time.shape(0); });
  m.def("load_motion", &loadMotion, py::arg("name_or_path"), py::arg("rate") = 0.0,
        py::arg("left_arm").noconvert() = false, py::arg("joints") = std::nullopt,
        py::arg("stature") = th::kDefaultStature, py::arg("degrees").noconvert() = false, py::arg("units") = "",
        py::arg("up_axis") = "", py::arg("calibration_frame") = -1, py::arg("calibration_pose") = "",
        py::arg("torso_reference") = "", py::arg("calibration_file") = "", py::arg("auto_calibration") = "",
        "A built-in motion name or a BVH/FBX/CSV file to a Motion. rate [Hz] overrides the "
        "file's (0: keep); left_arm mirrors a left arm; joints names the four skeleton joints "
        "(shoulder, upper arm, forearm, hand; None: detect); stature [m]; degrees: CSV values in "
        "degrees when the header does not say. Recordings (the CLI's import options, "
        "docs/motion-sources.md): units ('' = detect; m, cm, mm, in, ft, cmu or metres per unit), "
        "up_axis ('' = detect; x, y, z, -x, -y, -z), calibration_frame (-1: none) with "
        "calibration_pose (tpose, npose or a CSV), torso_reference ('' = the clip; rest), "
        "calibration_file (a saved calibration of the same rig), auto_calibration ('' = fallback; on, off: a "
        "T- or N-pose held at the start as the calibration frame).");
  m.def("builtin_motions", &teleomap::io::builtinMotionNames, "The built-in motion names.");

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
                       double catchup_lag) {
             tmap::MapperOptions o;
             o.catchup_lag = catchup_lag;
             o.velocity_fraction = velocity_fraction;
             o.engage_fraction = engage_fraction;
             o.max_dt = max_dt;
             o.position_margin = position_margin;
             o.catchup_time = catchup_time;
             o.engage_time = engage_time;
             if (limiter == "follow") {
               o.limiter = tmap::Limiter::Follow;
             } else if (limiter == "per-joint") {
               o.limiter = tmap::Limiter::PerJoint;
             } else {
               throw teleomap::InputError("Mapper: limiter must be 'follow' or 'per-joint', got '" + limiter + "'");
             }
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
           py::arg("catchup_lag") = tmap::MapperOptions{}.catchup_lag,
           "velocity_fraction [-]: share of the slave's velocity limits the command may use; engage_fraction [-]: "
           "share the engage ramp's own peak speed may use; max_dt [s]: a longer gap counts as this; "
           "position_margin [rad] kept clear of the limits; catchup_time [s]: the follow limiter's time constant "
           "for the lag; catchup_lag [rad]: a lag beyond it (a jump of the target) is pulled in whole within the "
           "remaining budget (inf: never); engage_time [s]: the engage ramp's duration (longer only when a joint needs it); "
           "limiter: 'follow' (direction-keeping, default) or 'per-joint' (each joint clipped, for comparison); "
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

  // ---- sim
  py::class_<PySimRun>(m, "SimRun", "One scenario's run through the serve pipeline.")
      .def_property_readonly("name", [](const PySimRun& r) { return r.result.scenario.name; })
      .def_property_readonly("motion", [](const PySimRun& r) { return r.result.motion_source; })
      .def_readonly("metrics", &PySimRun::metrics,
                    "The metrics as `teleomap sim` writes them to metrics.json (a dict).")
      .def_property_readonly("time", [](const PySimRun& r) {
             return py::array_t<double>(static_cast<py::ssize_t>(r.result.time.size()),
                                        r.result.time.data());
           }, "(N,) [s] cycle times.")
      .def_property_readonly("human", [](const PySimRun& r) { return rowsArray(r.result.human, 7); },
                             "(N, 7) [rad] master angles per cycle.")
      .def_property_readonly("target", [](const PySimRun& r) {
             return rowsArray(r.result.target, r.result.target.empty() ? 0 : r.result.target[0].size());
           }, "(N, nq) [rad] the mapper's output per cycle.")
      .def_property_readonly("command", [](const PySimRun& r) {
             return rowsArray(r.result.command, r.result.command.empty() ? 0 : r.result.command[0].size());
           }, "(N, nq) [rad] the command after the safety filter.")
      .def_property_readonly("hand", [](const PySimRun& r) { return rowsArray(r.result.hand, 3); },
                             "(N, 3) [m] the operator's palm.")
      .def_property_readonly("ee", [](const PySimRun& r) { return rowsArray(r.result.ee, 3); },
                             "(N, 3) [m] the slave's end effector at the command.")
      .def_property_readonly("safety", [](const PySimRun& r) {
             std::vector<std::string> levels;
             for (const auto& st : r.result.status) levels.emplace_back(teleomap::cycle::toString(st.safety));
             return levels;
           }, "Safety level per cycle: free, caution or stop.")
      .def_property_readonly("alarms", [](const PySimRun& r) {
             py::list out;
             for (const ts::AlarmRecord& a : r.result.alarms) {
               py::dict d;
               d["t"] = a.t;
               d["level"] = a.level;
               d["event"] = a.event;
               d["sensor"] = a.sensor;
               d["link"] = a.link;
               d["distance"] = a.distance;
               d["human_place"] = a.human_place;
               out.append(d);
             }
             return out;
           }, "Alarm events: t [s], level, event (raise/clear), sensor, link, distance [m], human_place.")
      .def("write", &writeSimFiles, py::arg("dir"),
           "Write cycles.csv, alarms.jsonl and metrics.json into dir, as `teleomap sim` does.");
  m.def("run_scenario", &runScenario, py::arg("name_or_path"),
        "Run a scenario file or built-in name (see builtin_scenarios()); the GIL is released.");
  m.def("builtin_scenarios", &ts::builtinScenarioNames, "The built-in scenario names.");
  m.def("write_report", [](const std::vector<const PySimRun*>& runs, const std::string& dir,
                           const std::string& title) {
          std::vector<ts::SimResult> results;
          // None converts to a null pointer (it crashed the interpreter: issue 22, item 10).
          for (std::size_t i = 0; i < runs.size(); ++i) {
            if (runs[i] == nullptr) {
              throw py::type_error("write_report: runs[" + std::to_string(i) + "] is None, expected a SimRun (run_scenario())");
            }
            results.push_back(runs[i]->result);
          }
          if (results.empty()) throw teleomap::InputError("write_report: runs is empty (give at least one SimRun)");
          if (dir.empty()) throw teleomap::InputError("write_report: dir is empty");
          if (PyObject* t = PyUnicode_DecodeUTF8(title.data(), static_cast<Py_ssize_t>(title.size()), "strict")) {
            Py_DECREF(t);
          } else {  // bytes that are not UTF-8: the report's JSON cannot hold them
            PyErr_Clear();
            throw teleomap::InputError("write_report: title is not UTF-8 text");
          }
          ts::ReportOptions o;
          o.title = title;
          py::gil_scoped_release release;
          ts::writeReport(results, dir, o);
        }, py::arg("runs"), py::arg("dir"), py::arg("title") = "teleomap report",
        "The offline HTML report of some runs into dir (index.html opens offline).");

  // ---- runtime
  m.def("encode_angles", &encodeAngles, py::arg("seq"), py::arg("t"), py::arg("q"),
        py::arg("binary").noconvert() = true,
        "An input datagram for `teleomap serve`: sequence number, sender time t [s], angles q "
        "[rad] (1..16), in the binary (TMA1) or the JSON form; no authentication tag.");
  m.def("decode_input", &decodeInput, py::arg("datagram"),
        "An input datagram (without its tag) as serve decodes it: {'type', 'seq', 't' [s], 'q' "
        "[rad]}; InputError naming the reason (malformed, truncated, not_finite, ...).");
  m.def("load_auth_key", [](const std::string& path) {
          const tr::AuthKey k = tr::loadAuthKey(path);
          return py::bytes(reinterpret_cast<const char*>(k.data()), k.size());
        }, py::arg("path"), "A key file of 64 hexadecimal characters to its 32 bytes.");
  py::class_<PySessionClient>(m, "SessionClient",
                              "The sender's side of a serve session: send hello(), pass the answer to "
                              "accept_welcome(), then seal() every datagram numbered with next_seq().")
      .def(py::init<const py::object&>(), py::arg("key") = py::none(), "key: the 32 pre-shared bytes, or None")
      .def("hello", &PySessionClient::hello, "A new hello datagram (a fresh nonce), tagged with the key.")
      .def("accept_welcome", &PySessionClient::acceptWelcome, py::arg("datagram"),
           "True when the datagram is the valid welcome answering the last hello.")
      .def_property_readonly("established", &PySessionClient::established)
      .def("next_seq", &PySessionClient::nextSeq, "The session's next sequence number (1, 2, ...).")
      .def("seal", &PySessionClient::seal, py::arg("payload"), "payload + its tag under the session key.")
      .def("open", &PySessionClient::open, py::arg("datagram"),
           "The payload of a datagram from serve tagged with the session key, else None.");
  py::class_<PyCommandReceiver>(m, "CommandReceiver",
                                "The robot's check of serve's commands (no robot session): the tag under the "
                                "named command session's key, each once and in order, no older server run.")
      .def(py::init<const py::object&, double>(), py::arg("key") = py::none(), py::arg("max_age") = 0.0,
           "key: the 32 pre-shared bytes, or None; max_age [s]: 0 = no clock check")
      .def("accept", &PyCommandReceiver::accept, py::arg("datagram"), py::arg("now") = py::none(),
           "(verdict, payload): verdict accepted, new_session, bad_auth, malformed, replayed, old_session "
           "or stale; payload (the JSON without the tag) when taken, else None. now: Unix time [s].")
      .def("count", &PyCommandReceiver::count, py::arg("verdict"), "Datagrams judged so far with that verdict.");
  py::class_<PyAuthenticator>(m, "Authenticator",
                              "Pre-shared-key datagram authentication (libsodium crypto_auth).")
      .def(py::init<const py::bytes&>(), py::arg("key"))
      .def("sign", &PyAuthenticator::sign, py::arg("payload"), "payload + its 32-byte tag.")
      .def("verify", &PyAuthenticator::verify, py::arg("datagram"),
           "The payload when the trailing tag is valid, else None.");
}
