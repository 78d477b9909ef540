#include "teleomap/kinematics/forward_kinematics.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

#include "teleomap/core/fast_math.hpp"

namespace teleomap::kinematics {

namespace {

// R * Rot(axis, angle) for a coordinate axis: only two columns of R change (12 flops instead of
// a full 3x3 product), which is most of why this beats KDL's general per-segment frames.
inline void rotateAboutCoordinateAxis(Eigen::Matrix3d& R, int axis, double c, double s) {
  const int a = (axis + 1) % 3;
  const int b = (axis + 2) % 3;
  const Eigen::Vector3d ca = R.col(a);
  const Eigen::Vector3d cb = R.col(b);
  R.col(a) = c * ca + s * cb;
  R.col(b) = c * cb - s * ca;
}

inline Eigen::Matrix3d axisAngle(const Eigen::Vector3d& u, double c, double s) {
  const double t = 1.0 - c;
  Eigen::Matrix3d m;
  m << t * u.x() * u.x() + c, t * u.x() * u.y() - s * u.z(), t * u.x() * u.z() + s * u.y(),
      t * u.x() * u.y() + s * u.z(), t * u.y() * u.y() + c, t * u.y() * u.z() - s * u.x(),
      t * u.x() * u.z() - s * u.y(), t * u.y() * u.z() + s * u.x(), t * u.z() * u.z() + c;
  return m;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  assert(q.size() == model.nq());
  const auto& steps = model.steps();
  data.link_pose[0] = Pose{};
  for (size_t i = 0; i < steps.size(); ++i) {
    const Model::Step& st = steps[i];
    const Pose& parent = data.link_pose[i];
    Pose& child = data.link_pose[i + 1];
    child.p.noalias() = parent.R * st.origin.p;
    child.p += parent.p;
    if (st.origin_rotation_is_identity) {
      child.R = parent.R;
    } else {
      child.R.noalias() = parent.R * st.origin.R;
    }
    data.joint_position[i] = child.p;
    if (st.type == JointType::Revolute) {
      const double angle = q[st.q_index];
      double s = 0.0;
      double c = 1.0;
      math::sincos(angle, s, c);
      if (st.axis_kind != Model::AxisKind::General) {
        const int k = static_cast<int>(st.axis_kind) - 1;
        data.joint_axis[i] = st.axis_sign * child.R.col(k);
        rotateAboutCoordinateAxis(child.R, k, c, st.axis_sign * s);
      } else {
        data.joint_axis[i].noalias() = child.R * st.axis;
        const Eigen::Matrix3d r = child.R * axisAngle(st.axis, c, s);
        child.R = r;
      }
    } else if (st.type == JointType::Prismatic) {
      data.joint_axis[i].noalias() = child.R * st.axis;
      child.p += q[st.q_index] * data.joint_axis[i];
    } else {
      data.joint_axis[i].setZero();
    }
  }
}

void computeLinkJacobians(const Model& model, Data& data) {
  const auto& steps = model.steps();
  const int nl = model.numLinks();
  for (int l = 0; l < nl; ++l) {
    Matrix6Xd& J = data.link_jacobian[static_cast<size_t>(l)];
    const Eigen::Vector3d& p = data.link_pose[static_cast<size_t>(l)].p;
    // Joints 0..l-1 move link l.
    for (int i = 0; i < l; ++i) {
      const Model::Step& st = steps[static_cast<size_t>(i)];
      if (st.q_index < 0) continue;
      const Eigen::Vector3d& z = data.joint_axis[static_cast<size_t>(i)];
      if (st.type == JointType::Revolute) {
        J.col(st.q_index).head<3>() = z.cross(p - data.joint_position[static_cast<size_t>(i)]);
        J.col(st.q_index).tail<3>() = z;
      } else {
        J.col(st.q_index).head<3>() = z;
        J.col(st.q_index).tail<3>().setZero();
      }
    }
    for (int k = model.coordinatesMovingLink(l); k < model.nq(); ++k) J.col(k).setZero();
  }
}

void forwardKinematicsAndJacobians(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  computeLinkJacobians(model, data);
}

namespace {

// Columns of the Jacobian of a point fixed on `link`: linear rows always, angular rows when the
// matrix has six (one loop for both public functions).
template <typename Matrix>
void fillPointJacobian(const Model& model, const Data& data, int link, const Eigen::Vector3d& point,
                       Matrix& jacobian) {
  constexpr bool kAngular = Matrix::RowsAtCompileTime == 6;
  const auto& steps = model.steps();
  for (int i = 0; i < link; ++i) {
    const Model::Step& st = steps[static_cast<size_t>(i)];
    if (st.q_index < 0) continue;
    const Eigen::Vector3d& z = data.joint_axis[static_cast<size_t>(i)];
    const bool revolute = st.type == JointType::Revolute;
    jacobian.col(st.q_index).template head<3>() =
        revolute ? Eigen::Vector3d(z.cross(point - data.joint_position[static_cast<size_t>(i)])) : z;
    if constexpr (kAngular) {
      if (revolute) {
        jacobian.col(st.q_index).template tail<3>() = z;
      } else {
        jacobian.col(st.q_index).template tail<3>().setZero();
      }
    }
  }
  for (int k = model.coordinatesMovingLink(link); k < model.nq(); ++k) jacobian.col(k).setZero();
}

}  // namespace

void pointLinearJacobian(const Model& model, const Data& data, int link,
                         const Eigen::Vector3d& point,
                         Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian) {
  fillPointJacobian(model, data, link, point, jacobian);
}

void pointJacobian(const Model& model, const Data& data, int link, const Eigen::Vector3d& point,
                   Eigen::Ref<Matrix6Xd> jacobian) {
  fillPointJacobian(model, data, link, point, jacobian);
}

}  // namespace teleomap::kinematics
