#pragma once
// Small helpers shared by the verbs: parsing number lists, printing chain frames.
#include <Eigen/Core>
#include <string>

#include "teleomap/kinematics/model.hpp"

namespace teleomap::cli {

/// "0.1,0.2,-0.3" -> vector; throws InputError naming `what` and the bad item.
Eigen::VectorXd parseNumberList(const std::string& text, const std::string& what);

/// Print every link frame of `model` at `q`: a table, or JSON when `json` is true.
void printChainFrames(const kinematics::Model& model, const std::string& source,
                      const Eigen::VectorXd& q, bool json);

}  // namespace teleomap::cli
