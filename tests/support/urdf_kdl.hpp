#pragma once
// A URDF as a KDL tree, built the way ROS's kdl_parser builds it, from urdfdom's parse: one KDL
// segment per link, its joint at the joint origin with the axis in the parent frame. It replaces
// libkdl_parser (whose Debian package pulls in ~95 ROS and Boost packages); the kinematics of the
// oracle stay KDL's, and none of teleomap's own model code is used.
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <string>

namespace teleomap::test {

/// The KDL tree of a URDF text. Throws std::runtime_error when urdfdom cannot parse it.
KDL::Tree kdlTreeFromUrdf(const std::string& urdf_xml);

/// The KDL chain between two links of a URDF text. Throws std::runtime_error when the URDF does
/// not parse or the links are not connected.
KDL::Chain kdlChainFromUrdf(const std::string& urdf_xml, const std::string& base,
                            const std::string& tip);

}  // namespace teleomap::test
