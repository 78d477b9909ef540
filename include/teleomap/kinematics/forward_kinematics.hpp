#pragma once
// Forward kinematics and geometric Jacobians, algorithm(model, data, q) style. None of these
// functions allocates or throws; q must have model.nq() entries (checked in debug builds only).
#include <Eigen/Core>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"

namespace teleomap::kinematics {

/// Every link frame, joint axis and joint origin in the base frame.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The Jacobians of all link frame origins, from the poses of the last forwardKinematics().
void computeLinkJacobians(const Model& model, Data& data);

/// Both of the above in one pass.
void forwardKinematicsAndJacobians(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q);

/// Geometric Jacobian (6 x nq, base frame) of a point fixed on `link`, given in the base frame at
/// the configuration of the last forwardKinematics(). Columns of joints past the link are zero.
void pointJacobian(const Model& model, const Data& data, int link, const Eigen::Vector3d& point,
                   Eigen::Ref<Matrix6Xd> jacobian);

/// Linear-velocity rows only (3 x nq) of pointJacobian(): what proximity sensing needs.
void pointLinearJacobian(const Model& model, const Data& data, int link,
                         const Eigen::Vector3d& point,
                         Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian);

}  // namespace teleomap::kinematics
