#pragma once
// Mapping tables synthesised for any serial arm (SPEC 6): Eq. 1 rows that make the slave follow
// the operator, written in the same YAML the mapper reads.
//
// 1. Sample the operator's habitual workspace, seeded: by default around its middle (a normal of
//    a quarter of each range, kept inside it), where daily motion concentrates; optionally
//    uniform over the ranges (natural_share).
// 2. For each sample, a posture-consistent slave target (NLopt L-BFGS inside the slave's limits
//    minus a margin): the tool at the palm's position relative to the centre of the operator's
//    habitual workspace, scaled, from the centre of the slave's (the paper's habitual workspaces
//    matched); the slave's upper arm and forearm counterparts along the operator's; the tool
//    pointing and rolling as the hand does. Each target is reached by continuation from the home
//    pose (the middle of the ranges), so that all targets lie on one branch of the slave.
// 3. Fit, per master joint, one continuous piecewise-linear function on each slave joint (knots
//    spread over the habitual range) by linear least squares (Eigen): the tool-position error
//    (joint errors weighted by the Jacobian at the target), the tool's response to each operator
//    joint against the target's (finite differences; this is what makes the tool move the way
//    the palm moves), a small joint-space share and a smoothness term across segments.
//    Plus, for every pair of master joints (a, b), a bilinear function on a coarser grid
//    (pair_segments per joint): the interaction an additive table cannot express (the effect of
//    upper-arm roll on the hand depends on the shoulder pitch), written as rows of master a
//    weighted by hats of master b. Continuity across segments holds by construction (hat basis). With use_condition, separate
//    functions for the elbow above / below the shoulder, joined by a continuity term on the
//    boundary (off by default: it did not improve the metrics).
// 4. Drop master -> slave pairs whose effect stays below min_contribution and refit: fewer rows.
// 5. The table's tool goal (tool_goal.hpp): an affine copy of the palm fitted to the rows, which
//    the mapper's few damped steps pull the tool onto at run time.
// Deterministic for a seed. Nothing but the URDFs (and the profile, when there is one) is used.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/robot_profile.hpp"

namespace teleomap::mapping {

// How synthesizeTable() samples, targets and fits (the steps above).
struct SynthesisOptions {
  int samples = 6000;              // [-] fit samples of the operator's habitual workspace
  int test_samples = 500;          // [-] held-out samples for the reported residuals
  std::uint64_t seed = 1;          // [-] sampling seed
  int segments = 3;                // [-] piecewise segments per master joint (1..8)
  int pair_segments = 2;           // [-] grid of the pairwise terms per joint (0 = none: additive, 1..4)
  double pair_min_contribution = 0.03;  // [rad] a pairwise term whose values stay within this is dropped
  double pair_ridge = 1e-3;        // [-] penalty on the pairwise values, per sample (they are many: keeps
                                   //     the fit from following the sampling noise)
  double limit_margin = 0.05;      // [rad] targets kept this far inside a revolute joint's position limits
  double prismatic_margin = 0.005; // [m] ... and inside a prismatic joint's (its stroke is in metres)
  double scale = 0.0;              // [-] palm -> tool scale; 0: auto_scale x the ratio of the spreads of the
                                   //     slave's tool (over its habitual ranges) and the operator's palm
  double auto_scale = 0.8;         // [-] share of the slave's spread used by the automatic scale
  double min_contribution = 0.03;  // [rad] smaller effects of a master joint on a slave joint are dropped
  // [-] upper arm and forearm alignment in the target (per segment), and the tool's orientation
  // following the hand's; unset: the robot profile's (`synthesis:` in its profile), else 0.05.
  std::optional<double> posture_weight;
  // (see posture_weight)
  std::optional<double> orientation_weight;
  // [-] joint-space share of the fit (the rest is tool position), and the weight of the tool's
  // response to each operator joint (direction of motion); unset: the profile's, else 0.02 and 1.
  std::optional<double> joint_weight;
  // (see joint_weight)
  std::optional<double> derivative_weight;
  double smoothness = 1e-3;  // [-] penalty on slope changes between segments
  double natural_share = 1.0;      // [-] share of samples drawn around home (normal, sd = range / 4,
                                   //     kept inside the ranges); the rest uniform over the ranges
  bool use_condition = false;      // separate functions with the elbow above / below the shoulder
  double continuity_weight = 100.0;  // [-] agreement of the two where the elbow passes shoulder height
  std::function<void(const std::string& stage, int done, int total)> progress;  // optional
  // Predict the terms the drop passes keep from one cheap accumulation and start the exact passes
  // there (without the elbow condition): the same table, about half the time; false: drop pass
  // by pass from every term (the reference the tests compare with).
  bool predict_terms = true;
  double tool_goal_share = 0.8;    // [-] the table's tool goal (tool_goal.hpp) at this share of the rows' own scale;
                                   //     0: none (the rows alone)
  int threads = 0;                 // [-] threads for the targets; 0: one per core (the table is the same for any)
  // For studies of the table form (scripts/studies): keep the fit samples and their targets, and
  // compute the targets along given operator paths (continuation from home to the first pose,
  // then each pose warm-started from the last, as a slave driven by the targets would move).
  bool keep_samples = false;
  std::vector<std::vector<Eigen::VectorXd>> probe_paths;  // [rad] operator poses
};

// A synthesised table, with how well it reproduces the targets.
struct SynthesisResult {
  std::string yaml;                      // the table, ready for loadMappingTableFromString()
  std::vector<std::string> slave_joints;  // in q^R order
  std::vector<double> residual_rms;      // [rad] per slave joint: table vs target, held-out samples
  std::vector<double> residual_max;      // [rad]
  double tool_error_rms = 0.0;           // [m] tool of the table's output vs the target's tool, held out
  double target_tool_error_rms = 0.0;    // [m] target tool vs scaled palm (how well the slave can copy)
  double scale = 0.0;                    // [-] the palm -> tool scale used
  int rows = 0;  // rows of the table
  int samples = 0;  // fit samples used
  int fit_passes = 0;                    // exact accumulations of the fit's normal equations
  std::vector<Eigen::VectorXd> sample_master, sample_slave;  // with keep_samples: q^H and its target
  std::vector<std::vector<Eigen::VectorXd>> probe_targets;   // per probe path, the target per pose
};

/// Throws InputError for a slave that cannot take a table: fewer than 2 movable joints before
/// the tip, a joint without position limits not bounded by the habitual workspace's slave ranges
/// (a URDF "continuous" joint has the loader's default range: kinematics::kContinuousJointRange),
/// no room inside a joint's limits once the margin is taken, an unknown tip link, bad options.
SynthesisResult synthesizeTable(const kinematics::Model& master, const kinematics::Model& slave,
                                const RobotProfile& profile, const HabitualWorkspace& habitual,
                                const SynthesisOptions& options = {});

}  // namespace teleomap::mapping
