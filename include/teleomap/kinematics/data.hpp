#pragma once
// The workspace of the kinematics algorithms, sized once for a model so that no call allocates.
#include <Eigen/Core>
#include <vector>

#include "teleomap/kinematics/model.hpp"

namespace teleomap::kinematics {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Data {
  explicit Data(const Model& model);

  std::vector<Pose> link_pose;                   // every link frame in the base frame
  std::vector<Eigen::Vector3d> joint_axis;       // joint axes in the base frame (unit)
  std::vector<Eigen::Vector3d> joint_position;   // joint frame origins in the base frame
  /// Geometric Jacobian of each link frame origin (rows: linear velocity, angular velocity; base
  /// frame; columns: q). Columns of coordinates that do not move the link are zero. Filled by
  /// computeLinkJacobians().
  std::vector<Matrix6Xd> link_jacobian;
};

}  // namespace teleomap::kinematics
