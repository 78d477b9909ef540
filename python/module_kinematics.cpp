// The Python module, kinematics: robot models (URDF), forward kinematics and Jacobians, robot
// profiles, the operator's arm model.
#include "module_common.hpp"

#include "teleomap/core/data_paths.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/robot_profile.hpp"

namespace th = teleomap::human;
namespace tmap = teleomap::mapping;

namespace teleomap_python {

void bindKinematics(py::module_& m) {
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
}

}  // namespace teleomap_python
