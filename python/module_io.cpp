// The Python module, io: motions (built-in, BVH, FBX, CSV) as numpy arrays.
#include "module_common.hpp"

#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/io/motion_source.hpp"

namespace th = teleomap::human;

namespace teleomap_python {

namespace {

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

}  // namespace

void bindIo(py::module_& m) {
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
}

}  // namespace teleomap_python
