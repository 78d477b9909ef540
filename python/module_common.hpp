#pragma once
// Shared by the files of the Python module `teleomap` (one per stage, module_<stage>.cpp; the module
// itself is teleomap_module.cpp): argument checks, array conversions, and each stage's bind function.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"

namespace teleomap_python {

namespace py = pybind11;
namespace tk = teleomap::kinematics;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// C-contiguous float64 only: a matching numpy array is used in place, anything else is converted.
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline void checkSize(const char* what, Eigen::Index got, int want) {
  if (got != want) {
    throw teleomap::InputError(std::string(what) + ": expected " + std::to_string(want) +
                               " values, got " + std::to_string(got));
  }
}

// Python callers get an error for values the C++ cycle would only flag (issue 22): a NaN angle
// or time step is a bug of the caller, not a reading to hold through.
inline void checkFinite(const char* what, const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw teleomap::InputError(std::string(what) + ": value " + std::to_string(i + 1) + " is not finite");
    }
  }
}
inline void checkFinite(const char* what, const Eigen::Ref<const Eigen::VectorXd>& v) { checkFinite(what, v.data(), v.size()); }
inline void checkStep(const char* what, double dt, bool zero_ok) {
  if (!std::isfinite(dt) || dt < 0.0 || (!zero_ok && dt == 0.0)) {
    throw teleomap::InputError(std::string(what) + ": " + std::to_string(dt) + " must be a finite time step " +
                               (zero_ok ? ">= 0" : "> 0") + " [s]");
  }
}

inline std::vector<std::string> linkNames(const tk::Model& m) {
  std::vector<std::string> names;
  for (const tk::Link& l : m.links()) names.push_back(l.name);
  return names;
}

inline std::vector<std::string> coordinateNames(const tk::Model& m) {
  std::vector<std::string> names;
  for (int k = 0; k < m.nq(); ++k) names.push_back(m.coordinateName(k));
  return names;
}

// Every link frame as an (L, 4, 4) homogeneous transform in the base frame.
inline py::array_t<double> framesArray(const tk::Data& d) {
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

// Each stage's classes and functions, in the module's order (teleomap_module.cpp).
void bindKinematics(py::module_& m);  // module_kinematics.cpp: models, robot profiles, the human arm
void bindIo(py::module_& m);          // module_io.cpp: motions
void bindMapping(py::module_& m);     // module_mapping.cpp: tables, synthesis, habitual workspace, mapper
void bindSafety(py::module_& m);      // module_safety.cpp: rig, scene, simulated readings, filter
void bindSim(py::module_& m);         // module_sim.cpp: scenario runs, their files, the report
void bindRuntime(py::module_& m);     // module_runtime.cpp: the datagrams and sessions of `serve`

}  // namespace teleomap_python
