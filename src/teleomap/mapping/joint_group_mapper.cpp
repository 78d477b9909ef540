#include "teleomap/mapping/joint_group_mapper.hpp"

#include <fmt/core.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "teleomap/core/error.hpp"
#include "teleomap/core/fast_math.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::mapping {

namespace {
// [rad] a slave this close to the mapped pose on every joint needs no engage ramp.
constexpr double kEngagedTolerance = 1e-6;
// The compression past a bound: u / sqrt(1 + u^2), slope 1 at 0, below 1 for ever. Its tail is
// algebraic (1 - 1 / (2 u^2)), not exponential as tanh's: far past the bound the output still
// moves with the input, so a slave does not park on its limit while the hand moves on.
inline double soften(double u) noexcept { return u / std::sqrt(1.0 + u * u); }

// Position of the origin of `link` in the base frame, propagated from the link back to the
// base: p <- origin.p + origin.R * Rot(axis, q) * p. Only a point is carried, not the frames,
// which makes this several times cheaper than full forward kinematics (the elbow condition, the
// tool goal's palm).
Eigen::Vector3d linkOrigin(const kinematics::Model& model, int link, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  const auto& steps = model.steps();
  if (link <= 0) return Eigen::Vector3d::Zero();
  // The link's own joint does not move its origin: start from that joint's origin.
  Eigen::Vector3d p = steps[static_cast<size_t>(link - 1)].origin.p;
  for (int i = link - 2; i >= 0; --i) {
    const kinematics::Model::Step& st = steps[static_cast<size_t>(i)];
    if (st.type == kinematics::JointType::Revolute) {
      const int k = static_cast<int>(st.axis_kind) - 1;
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      // A point on a coordinate rotation axis does not move (the upper-arm roll and the elbow
      // point): skip the sincos.
      const bool on_axis = st.axis_kind != kinematics::Model::AxisKind::General && p[a] == 0.0 && p[b] == 0.0;
      double sn = 0.0, cs = 1.0;
      if (!on_axis) math::sincos(q[st.q_index], sn, cs);
      if (on_axis) {
      } else if (st.axis_kind != kinematics::Model::AxisKind::General) {
        sn *= st.axis_sign;
        const double pa = p[a], pb = p[b];
        p[a] = cs * pa - sn * pb;
        p[b] = sn * pa + cs * pb;
      } else {
        const Eigen::Vector3d& u = st.axis;
        p = cs * p + sn * u.cross(p) + (1.0 - cs) * u.dot(p) * u;
      }
    } else if (st.type == kinematics::JointType::Prismatic) {
      p += q[st.q_index] * st.axis;
    }
    p = st.origin_rotation_is_identity ? Eigen::Vector3d(p + st.origin.p) : Eigen::Vector3d(st.origin.R * p + st.origin.p);
  }
  return p;
}

}  // namespace

double engageBlend(double u) noexcept {
  // Speed rises as (1 - cos) over the first quarter, holds, and falls the same way over the last:
  // zero speed and acceleration at both ends like a minimum-jerk blend, but a peak speed of 4/3
  // the mean instead of 1.875, so a ramp bound by a joint's speed limit ends 1.4x sooner.
  constexpr double r = kEngageRampShare, v = 1.0 / (1.0 - kEngageRampShare);
  const auto rise = [&](double x) { return v * (0.5 * x - r / (2.0 * M_PI) * std::sin(M_PI * x / r)); };
  if (!(u > 0.0)) return 0.0;
  if (u >= 1.0) return 1.0;
  if (u < r) return rise(u);
  if (u > 1.0 - r) return 1.0 - rise(1.0 - u);
  return v * (u - 0.5 * r);
}

std::optional<Limiter> limiterFromName(std::string_view name) {
  if (name == "follow") return Limiter::Follow;
  if (name == "follow-joint") return Limiter::FollowJoint;
  if (name == "per-joint") return Limiter::PerJoint;
  return std::nullopt;
}

JointGroupMapper::JointGroupMapper(MappingTable table, kinematics::Model master,
                                   const kinematics::Model& slave, const HabitualWorkspace* habitual,
                                   MapperOptions options)
    : table_(std::move(table)), master_(std::move(master)), options_(options), slave_(slave) {
  if (table_.masterNq() != master_.nq()) {
    throw InputError(fmt::format("{}: the table has {} master joints, the master model {} has {}",
                                 table_.source, table_.masterNq(), master_.name(), master_.nq()));
  }
  if (table_.slaveNq() != slave.nq()) {
    throw InputError(fmt::format("{}: the table has {} slave joints, the slave model {} has {}",
                                 table_.source, table_.slaveNq(), slave.name(), slave.nq()));
  }
  // Each option named with its range; NaN fails every check. A fraction above 1 would move the
  // slave faster than its velocity limits.
  const auto check = [](const char* name, double v, bool ok, const char* range) {
    if (!ok || !std::isfinite(v)) throw InputError(fmt::format("mapper options: {} = {} must be {}", name, v, range));
  };
  check("velocity_fraction", options_.velocity_fraction,
        options_.velocity_fraction > 0 && options_.velocity_fraction <= 1, "in (0, 1]");
  check("engage_fraction", options_.engage_fraction, options_.engage_fraction > 0 && options_.engage_fraction <= 1,
        "in (0, 1]");
  check("max_dt", options_.max_dt, options_.max_dt > 0, "> 0 [s]");
  check("position_margin", options_.position_margin, options_.position_margin >= 0, ">= 0 [rad]");
  check("catchup_time", options_.catchup_time, options_.catchup_time >= 0, ">= 0 [s]");
  if (!(options_.catchup_lag > 0)) {  // infinity allowed: never
    throw InputError(fmt::format("mapper options: catchup_lag = {} must be > 0 [rad] (inf: never)", options_.catchup_lag));
  }
  check("engage_time", options_.engage_time, options_.engage_time >= 0, ">= 0 [s]");
  check("limit_band", options_.limit_band, options_.limit_band >= 0, ">= 0 [rad]");
  check("parked_tolerance", options_.parked_tolerance, options_.parked_tolerance >= 0, ">= 0 [rad]");
  check("tool_damping", options_.tool_damping, options_.tool_damping > 0, "> 0 [m]");
  check("tool_goal_damping", options_.tool_goal_damping, options_.tool_goal_damping > 0, "> 0 [m]");
  if (options_.tool_goal_iterations < 0 || options_.tool_goal_iterations > 20) {
    throw InputError(fmt::format("mapper options: tool_goal_iterations = {} must be in [0, 20]", options_.tool_goal_iterations));
  }
  check("parked_slope", options_.parked_slope, options_.parked_slope > 0 && options_.parked_slope <= 1, "in (0, 1]");
  // soften'(u) = (1 + u^2)^-1.5 < parked_slope  <=>  u^2 > parked_slope^(-2/3) - 1.
  parked_u2_ = std::pow(options_.parked_slope, -2.0 / 3.0) - 1.0;
  tool_link_ = options_.tool_link.empty() ? slave.numLinks() - 1 : slave.linkIndex(options_.tool_link);
  if (tool_link_ < 0) {
    throw InputError(fmt::format("mapper options: tool_link '{}' is not a link of {}", options_.tool_link, slave.name()));
  }
  if (options_.limiter == Limiter::Follow) tool_ws_.emplace(slave_);
  if (table_.tool_goal.enabled && options_.tool_goal_iterations > 0) {
    const ToolGoal& g = table_.tool_goal;
    goal_tool_link_ = slave.linkIndex(g.link);
    goal_palm_link_ = master_.linkIndex(g.palm);
    goal_shoulder_link_ = master_.linkIndex(g.shoulder);
    if (goal_tool_link_ < 0) throw InputError(fmt::format("{}: tool_goal.link '{}' is not a link of {}", table_.source, g.link, slave.name()));
    if (goal_palm_link_ < 0 || goal_shoulder_link_ < 0) {
      throw InputError(fmt::format("{}: tool_goal.palm '{}' / shoulder '{}' are not both links of the master model {}",
                                   table_.source, g.palm, g.shoulder, master_.name()));
    }
    goal_ws_.emplace(slave_);
  }
  const int nm = master_.nq();
  const int ns = slave.nq();
  limits_.lower = slave.lowerLimits().array() + options_.position_margin;
  limits_.upper = slave.upperLimits().array() - options_.position_margin;
  limits_.velocity = slave.velocityLimits();
  // The table's hand-edited ranges narrow the limits for it.
  for (int i = 0; i < ns && i < static_cast<int>(table_.adjust.size()); ++i) {
    const SlaveAdjust& a = table_.adjust[static_cast<size_t>(i)];
    if (a.has_range) {
      limits_.lower[i] = std::max(limits_.lower[i], a.range_lower);
      limits_.upper[i] = std::min(limits_.upper[i], a.range_upper);
    }
  }
  for (int i = 0; i < ns; ++i) {
    if (!(limits_.lower[i] <= limits_.upper[i])) {
      throw InputError(fmt::format("{}: position margin {} rad leaves no range for joint {}", slave.name(),
                                   options_.position_margin, slave.coordinateName(i)));
    }
  }
  const bool compress = options_.beyond_habitual == BeyondHabitual::Compress;
  // Master clamp: the ranges the table covers, intersected with the habitual workspace.
  master_lower_.resize(nm);
  master_upper_.resize(nm);
  for (int j = 0; j < nm; ++j) {
    master_lower_[j] = table_.coverageLower(j);
    master_upper_[j] = table_.coverageUpper(j);
    if (habitual != nullptr && options_.clamp_to_habitual) {
      if (const JointRange* r = habitual->masterRange(table_.master_joints[static_cast<size_t>(j)])) {
        master_lower_[j] = std::max(master_lower_[j], r->lower);
        master_upper_[j] = std::min(master_upper_[j], r->upper);
      }
    }
    if (!(master_lower_[j] <= master_upper_[j])) {
      throw InputError(fmt::format("{}: the habitual range of master joint {} does not meet the range "
                                   "the table's segments cover", table_.source,
                                   table_.master_joints[static_cast<size_t>(j)]));
    }
  }
  // Compress: past a habitual bound the angle may go on into the rest of the operator's model
  // range (tanh: slope 1 at the bound, never past the model's limit).
  master_reach_lo_ = Eigen::VectorXd::Zero(nm);
  master_reach_hi_ = Eigen::VectorXd::Zero(nm);
  if (compress) {
    for (int j = 0; j < nm; ++j) {
      master_reach_lo_[j] = std::max(0.0, master_lower_[j] - master_.lowerLimits()[j]);
      master_reach_hi_[j] = std::max(0.0, master_.upperLimits()[j] - master_upper_[j]);
      if (!std::isfinite(master_reach_lo_[j])) master_reach_lo_[j] = 0.0;
      if (!std::isfinite(master_reach_hi_[j])) master_reach_hi_[j] = 0.0;
    }
  }
  // The slave's compression starts at its habitual range (where the tables keep their targets)
  // or limit_band before the limit, whichever comes first.
  slave_knee_lo_ = limits_.lower;
  slave_knee_hi_ = limits_.upper;
  if (compress) {
    for (int i = 0; i < ns; ++i) {
      const double span = limits_.upper[i] - limits_.lower[i];
      const double band = std::min(options_.limit_band, 0.25 * span);
      double lo = limits_.lower[i] + band, hi = limits_.upper[i] - band;
      if (habitual != nullptr) {
        if (const JointRange* r = habitual->slaveRange(slave.coordinateName(i))) {
          lo = std::max(lo, r->lower);
          hi = std::min(hi, r->upper);
          if (lo >= hi) lo = hi = 0.5 * (lo + hi);
        }
      }
      slave_knee_lo_[i] = lo;
      slave_knee_hi_[i] = hi;
    }
  }
  // The table compiled for the cycle. Rows of one master joint, segment, weight and condition are
  // linear in that joint: they sum to one slope and one intercept per slave joint (k and
  // d - k q0 added up), a "group". A cycle tests each segment once (the segment of a joint
  // changes rarely: a well-predicted branch) and sums all groups of an active segment densely,
  // a zero weight or the other condition multiplying by 0: per-row branches on weights and
  // conditions were most of the cycle, mispredicted as the operator moves.
  weights_.push_back(1.0);  // slot 0: the weight of rows without one
  weights_.push_back(0.0);  // slot 1: rows of the elbow condition that does not hold
  std::vector<std::size_t> weight_rows;  // one table row per distinct weight (master joint and hat)
  std::vector<int> weight_of(table_.rows.size(), 0);
  for (std::size_t i = 0; i < table_.rows.size(); ++i) {
    const MappingRow& r = table_.rows[i];
    if (r.weight_master < 0) continue;
    const auto it = std::find_if(weight_rows.begin(), weight_rows.end(),
                                 [&](std::size_t w) { return sameWeight(table_.rows[w], r); });
    weight_of[i] = 2 + static_cast<int>(it - weight_rows.begin());
    if (it != weight_rows.end()) continue;
    weight_rows.push_back(i);
    weights_.push_back(1.0);
    // hatWeight as min(1, max(0, min(left, right))) with each side a line a x + b (+inf for a
    // side without a ramp): the same values without branches.
    constexpr double inf = std::numeric_limits<double>::infinity();
    Hat h{r.weight_master, 0.0, inf, 0.0, inf};
    if (r.weight_peak > r.weight_lo) {
      h.left_a = 1.0 / (r.weight_peak - r.weight_lo);
      h.left_b = -r.weight_lo * h.left_a;
    }
    if (r.weight_hi > r.weight_peak) {
      h.right_a = -1.0 / (r.weight_hi - r.weight_peak);
      h.right_b = -r.weight_hi * h.right_a;
    }
    hats_.push_back(h);
  }
  std::vector<std::size_t> order(table_.rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto key = [&](std::size_t i) {
    const MappingRow& r = table_.rows[i];
    return std::make_tuple(r.master, r.has_range, r.has_range ? r.range_lower : 0.0,
                           r.has_range ? r.range_upper : 0.0, weight_of[i], static_cast<int>(r.condition));
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  detail::CompiledTable& t = compiled_;
  t.lanes = ns <= 4 ? 4 : ns <= 8 ? 8 : ns;  // padded with zeros to a fixed width where it fits
  for (std::size_t i = 0; i < order.size();) {
    std::size_t e = i + 1;
    while (e < order.size() && key(order[e]) == key(order[i])) ++e;
    const MappingRow& r = table_.rows[order[i]];
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo = -inf, hi = inf;
    if (r.has_range) {
      lo = r.range_lower;
      // The top segment includes its upper end: x <= hi is x < the next double above hi.
      hi = r.range_upper >= table_.coverageUpper(r.master) ? std::nextafter(r.range_upper, inf) : r.range_upper;
      // Compress: the outer segments go on linearly past the range the table covers.
      if (compress && r.range_lower <= table_.coverageLower(r.master)) lo = -inf;
      if (compress && r.range_upper >= table_.coverageUpper(r.master)) hi = inf;
    }
    if (t.segments.empty() || t.segments.back().master != r.master || t.segments.back().lo != lo ||
        t.segments.back().hi != hi) {
      t.segments.push_back(detail::CompiledTable::Segment{r.master, lo, hi, static_cast<int>(t.weight_above.size()), 0});
    }
    const int coef = static_cast<int>(t.coefs.size());  // = group * 2 * lanes
    t.coefs.resize(t.coefs.size() + 2 * static_cast<std::size_t>(t.lanes), 0.0);
    for (std::size_t k = i; k < e; ++k) {
      const MappingRow& row = table_.rows[order[k]];
      t.coefs[static_cast<std::size_t>(coef + row.slave)] += row.k;
      t.coefs[static_cast<std::size_t>(coef + t.lanes + row.slave)] += row.d - row.k * row.q0;
    }
    t.weight_above.push_back(r.condition == Condition::ElbowBelowShoulder ? 1 : weight_of[order[i]]);
    t.weight_below.push_back(r.condition == Condition::ElbowAboveShoulder ? 1 : weight_of[order[i]]);
    t.segments.back().end = static_cast<int>(t.weight_above.size());
    i = e;
  }
  uses_condition_ = table_.usesElbowCondition();
  elbow_link_ = master_.linkIndex(table_.condition.elbow_link);
  shoulder_link_ = master_.linkIndex(table_.condition.shoulder_link);
  if (uses_condition_ && (elbow_link_ < 0 || shoulder_link_ < 0)) {
    throw InputError(fmt::format("{}: condition links '{}' / '{}' are not both links of the master model {}",
                                 table_.source, table_.condition.elbow_link,
                                 table_.condition.shoulder_link, master_.name()));
  }
  slave_offset_ = Eigen::VectorXd::Zero(ns);
  for (int i = 0; i < ns && i < static_cast<int>(table_.slave_offset.size()); ++i) {
    slave_offset_[i] = table_.slave_offset[static_cast<size_t>(i)];
  }
  // The hand-edited layer scales and shifts each joint about the slave's home: the rows' output
  // for the middle of the operator's habitual workspace.
  adjust_centre_ = Eigen::VectorXd::Zero(ns);
  for (int i = 0; i < ns && i < static_cast<int>(table_.adjust.size()); ++i) {
    has_adjust_ = has_adjust_ || !table_.adjust[static_cast<size_t>(i)].identity();
  }
  // The middle of the habitual workspace (of the model's range where a joint has no habitual
  // bound, 0 where it has neither).
  master_centre_ = Eigen::VectorXd::Zero(nm);
  for (int j = 0; j < nm; ++j) {
    double lo = master_lower_[j], hi = master_upper_[j];
    if (!std::isfinite(lo)) lo = master_.lowerLimits()[j];
    if (!std::isfinite(hi)) hi = master_.upperLimits()[j];
    master_centre_[j] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  }
  if (has_adjust_) {
    evaluate(master_centre_, !uses_condition_ || elbowHeight(master_centre_) >= 0.0, adjust_centre_);
    if (goal_ws_) stepTowardsToolGoal(toolGoal(master_centre_), adjust_centre_);
  }
  q_eff_ = Eigen::VectorXd::Zero(nm);
  offset_ = Eigen::VectorXd::Zero(nm);
  q_at_clutch_ = Eigen::VectorXd::Zero(nm);
  last_input_ = Eigen::VectorXd::Zero(nm);
  mapped_ = Eigen::VectorXd::Zero(ns);
  target_ = Eigen::VectorXd::Zero(ns);
  clampToPositionLimits(target_, limits_);
  mapped_ = target_;
  goal_ = target_;
  prev_goal_ = target_;
  scratch_ = target_;
  engage_from_ = target_;
}

JointGroupMapper::ToolGoalWorkspace::ToolGoalWorkspace(const kinematics::Model& s)
    : slave(s), jacobian(3, s.nq()), q(Eigen::VectorXd::Zero(s.nq())) {}

Eigen::Vector3d JointGroupMapper::toolGoal(const Eigen::Ref<const Eigen::VectorXd>& q_human) noexcept {
  if (!goal_ws_ || q_human.size() != master_.nq()) return Eigen::Vector3d::Zero();
  // Two link origins propagated as points (the elbow condition's way): a third of the time of the
  // operator's whole forward kinematics.
  const Eigen::Vector3d palm = linkOrigin(master_, goal_palm_link_, q_human) - linkOrigin(master_, goal_shoulder_link_, q_human);
  return table_.tool_goal.offset + table_.tool_goal.scale * palm;
}

bool JointGroupMapper::stepTowardsToolGoal(const Eigen::Vector3d& goal, Eigen::Ref<Eigen::VectorXd> q) noexcept {
  if (!goal_ws_ || q.size() != slave_.nq()) return false;
  ToolGoalWorkspace& w = *goal_ws_;
  const auto tool = static_cast<std::size_t>(goal_tool_link_);
  const double d2 = options_.tool_goal_damping * options_.tool_goal_damping;
  w.q = q;
  for (int it = 0; it < options_.tool_goal_iterations; ++it) {
    // dq = J^T (J J^T + d^2 I)^-1 (goal - tool): the least joint motion towards the goal, damped
    // so that near a singular pose (or a goal out of reach) the joints move a bounded amount. The
    // Jacobian is taken anew at every step (reusing the first, a chord method, saved 90 ns of the
    // two steps' 460 and lost 2 of 14 tuning runs on lingxi5).
    kinematics::forwardKinematics(slave_, w.slave, w.q);
    const Eigen::Vector3d p = w.slave.link_pose[tool].p;
    kinematics::pointLinearJacobian(slave_, w.slave, goal_tool_link_, p, w.jacobian);
    Eigen::Matrix3d a = d2 * Eigen::Matrix3d::Identity();
    for (Eigen::Index k = 0; k < w.q.size(); ++k) a.noalias() += w.jacobian.col(k) * w.jacobian.col(k).transpose();
    // A 3 x 3 symmetric positive definite matrix (at least d^2 I): its inverse by cofactors
    // costs a third of an LDLT factorisation and solve (perf, 2026-12-22).
    const Eigen::Vector3d y = a.inverse() * (goal - p);
    for (Eigen::Index k = 0; k < w.q.size(); ++k) w.q[k] += w.jacobian.col(k).dot(y);
  }
  if (!w.q.allFinite()) return false;
  q = w.q;
  return true;
}

void JointGroupMapper::engage(const Eigen::Ref<const Eigen::VectorXd>& q_slave_current) noexcept {
  if (q_slave_current.size() == target_.size() && q_slave_current.allFinite()) {
    target_ = q_slave_current;
  }
  // A pose outside the limits is pulled in: the only case where the first command is not the
  // current pose, and a reason for the caller to look at the slave.
  clampToPositionLimits(target_, limits_);
  startRamp(options_.engage_time);
}

void JointGroupMapper::startRamp(double min_time) noexcept {
  state_ = State::Engaging;
  release_pending_ = false;
  engage_from_ = target_;
  prev_goal_ = target_;
  engage_min_time_ = min_time;
  engage_duration_ = -1.0;
  engage_elapsed_ = 0.0;
}

void JointGroupMapper::clutch() noexcept {
  if (state_ == State::NotEngaged) return;
  state_ = State::Clutched;
  q_at_clutch_ = last_input_;
  release_pending_ = false;
}

void JointGroupMapper::release() noexcept {
  if (state_ != State::Clutched) return;
  release_pending_ = true;
}

void JointGroupMapper::resetAnchor() noexcept { offset_.setZero(); }


double JointGroupMapper::elbowHeight(const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  if (elbow_link_ < 0 || shoulder_link_ < 0) return 0.0;
  return linkOrigin(master_, elbow_link_, q).z() - linkOrigin(master_, shoulder_link_, q).z();
}

namespace {

using V4 = double __attribute__((vector_size(32)));  // GCC/Clang vector: 4 doubles

// Eq. 1 over the compiled groups: per active segment, the slope and intercept sums weighted
// over its groups, then x * slope + intercept; V vectors of 4 slave joints (V = 1: up to 4
// joints, V = 2: up to 8). Built for AVX2/FMA too where the CPU has it (GCC picks the variant
// when the library loads); the default variant is SSE2.
template <int V>
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
void sumGroups(const detail::CompiledTable& t, const double* x_of, const double* w, const int* weight_of,
               double* out, int ns) noexcept {
  // Two sets of sums, even and odd groups, so that consecutive groups do not wait on each
  // other's additions; a group adds (w x) slope + w intercept straight into them.
  V4 o0[V] = {}, o1[V] = {};
  const double* coefs = t.coefs.data();
  for (const auto& seg : t.segments) {
    const double x = x_of[seg.master];
    if (!(x >= seg.lo && x < seg.hi)) continue;  // a NaN angle matches no segment
    const auto add = [&](int g, V4* o) {
      const double wr = w[weight_of[g]], wx = wr * x;
      const double* kg = coefs + static_cast<std::ptrdiff_t>(g) * 8 * V;
      for (int v = 0; v < V; ++v) {
        V4 kv, cv;  // unaligned loads (memcpy: no aliasing or alignment assumptions)
        std::memcpy(&kv, kg + 4 * v, sizeof kv);
        std::memcpy(&cv, kg + 4 * (V + v), sizeof cv);
        o[v] += wx * kv + wr * cv;
      }
    };
    int g = seg.first;
    for (; g + 1 < seg.end; g += 2) {
      add(g, o0);
      add(g + 1, o1);
    }
    if (g < seg.end) add(g, o0);
  }
  V4 o[V];
  for (int v = 0; v < V; ++v) o[v] = o0[v] + o1[v];
  for (int s = 0; s < ns; ++s) out[s] += o[s / 4][s % 4];
}

// More than 8 slave joints: the same, scalar.
void sumGroupsScalar(const detail::CompiledTable& t, const double* x_of, const double* w, const int* weight_of,
                     double* out, int ns) noexcept {
  for (const auto& seg : t.segments) {
    const double x = x_of[seg.master];
    if (!(x >= seg.lo && x < seg.hi)) continue;
    for (int g = seg.first; g < seg.end; ++g) {
      const double wr = w[weight_of[g]];
      const double* kg = t.coefs.data() + static_cast<std::ptrdiff_t>(g) * 2 * t.lanes;
      for (int s = 0; s < ns; ++s) out[s] += wr * (kg[s] * x + kg[t.lanes + s]);
    }
  }
}

}  // namespace

void JointGroupMapper::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, bool elbow_above,
                                Eigen::Ref<Eigen::VectorXd> out) const noexcept {
  double* o = out.data();
  const double* x_of = q.data();
  const int ns = static_cast<int>(out.size());
  for (int i = 0; i < ns; ++i) o[i] = slave_offset_[i];
  double* w = weights_.data();
  const int nh = static_cast<int>(hats_.size());
  for (int k = 0; k < nh; ++k) {
    const Hat& h = hats_[static_cast<std::size_t>(k)];
    const double x = x_of[h.master];
    w[k + 2] = std::min(1.0, std::max(0.0, std::min(h.left_a * x + h.left_b, h.right_a * x + h.right_b)));
  }
  const int* weight_of = elbow_above ? compiled_.weight_above.data() : compiled_.weight_below.data();
  switch (compiled_.lanes) {
    case 4: sumGroups<1>(compiled_, x_of, w, weight_of, o, ns); break;
    case 8: sumGroups<2>(compiled_, x_of, w, weight_of, o, ns); break;
    default: sumGroupsScalar(compiled_, x_of, w, weight_of, o, ns);
  }
}

MapResult JointGroupMapper::update(const Eigen::Ref<const Eigen::VectorXd>& q_human, double dt) noexcept {
  MapStatus st;
  const bool valid = q_human.size() == q_eff_.size() && q_human.allFinite() && std::isfinite(dt) && dt > 0.0;
  if (!valid) {
    st.flags |= kInputRejected;
  } else {
    if (state_ == State::Clutched && release_pending_) {
      // Re-anchor q^H_0: the master's displacement during the clutch no longer counts.
      offset_ += q_human - q_at_clutch_;
      // The re-anchored mapping continues from the held pose: a ramp only as long as the
      // distance left needs, without the engage's minimum time.
      startRamp(0.0);
    }
    last_input_ = q_human;
  }
  if (valid && state_ != State::Clutched) {
    // One pass: remove the clutch offset and clamp into the habitual / table ranges.
    const double* qh = q_human.data();
    const double* off = offset_.data();
    const double* lo = master_lower_.data();
    const double* hi = master_upper_.data();
    double* qe = q_eff_.data();
    const double* reach_lo = master_reach_lo_.data();
    const double* reach_hi = master_reach_hi_.data();
    for (Eigen::Index j = 0; j < q_eff_.size(); ++j) {
      const double raw = qh[j] - off[j];
      double v = raw;
      if (raw > hi[j]) {
        v = reach_hi[j] > 0.0 ? hi[j] + reach_hi[j] * soften((raw - hi[j]) / reach_hi[j]) : hi[j];
        st.master_clamped |= jointBit(static_cast<int>(j));
      } else if (raw < lo[j]) {
        v = reach_lo[j] > 0.0 ? lo[j] - reach_lo[j] * soften((lo[j] - raw) / reach_lo[j]) : lo[j];
        st.master_clamped |= jointBit(static_cast<int>(j));
      }
      qe[j] = v;
    }
    if (st.master_clamped != 0) st.flags |= kOutsideHabitual;
    if (uses_condition_) {
      const double h = elbowHeight(q_eff_);
      st.elbow_height = h;
      const double band = 0.5 * table_.condition.hysteresis;
      if (!elbow_known_) {
        elbow_above_ = h >= 0.0;
        elbow_known_ = true;
      } else if (elbow_above_ && h < -band) {
        elbow_above_ = false;
      } else if (!elbow_above_ && h > band) {
        elbow_above_ = true;
      }
    }
    evaluate(q_eff_, elbow_above_, mapped_);
    // The tool goal before the hand-edited layer, so that an engineer's sign, gain or offset
    // still changes what the slave does.
    if (goal_ws_ && !stepTowardsToolGoal(toolGoal(q_eff_), mapped_)) st.flags |= kToolGoalFailed;
    if (has_adjust_) {
      for (Eigen::Index i = 0; i < mapped_.size(); ++i) {
        const SlaveAdjust& a = table_.adjust[static_cast<size_t>(i)];
        const double c = adjust_centre_[i];
        mapped_[i] = c + a.sign * a.gain * (mapped_[i] - c) + a.offset;
      }
    }
    // Past the slave's knees the output is compressed into the rest of its range (slope 1 at the
    // knee, never reaching the limit): the slave keeps moving with the hand instead of parking.
    for (Eigen::Index i = 0; i < mapped_.size(); ++i) {
      const double x = mapped_[i];
      const double khi = slave_knee_hi_[i], klo = slave_knee_lo_[i];
      const double whi = limits_.upper[i] - khi, wlo = klo - limits_.lower[i];
      // Compressed this deep, the joint follows less than parked_slope of the table's motion:
      // it is held at its limit in all but name, and counts as at it (u^2 >= parked_u2).
      if (x > khi && whi > 0.0) {
        const double u = (x - khi) / whi;
        mapped_[i] = khi + whi * soften(u);
        st.limit_band |= jointBit(static_cast<int>(i));
        if (u * u >= parked_u2_) st.position_limited |= jointBit(static_cast<int>(i));
      } else if (x < klo && wlo > 0.0) {
        const double u = (klo - x) / wlo;
        mapped_[i] = klo - wlo * soften(u);
        st.limit_band |= jointBit(static_cast<int>(i));
        if (u * u >= parked_u2_) st.position_limited |= jointBit(static_cast<int>(i));
      }
    }
    if (st.limit_band != 0) st.flags |= kInLimitBand;
    st.position_limited |= clampToPositionLimits(mapped_, limits_);
    for (Eigen::Index i = 0; i < mapped_.size(); ++i) {
      if (mapped_[i] - limits_.lower[i] <= options_.parked_tolerance ||
          limits_.upper[i] - mapped_[i] <= options_.parked_tolerance) {
        st.position_limited |= jointBit(static_cast<int>(i));
      }
    }
    if (st.position_limited != 0) st.flags |= kAtPositionLimit;
    if (state_ == State::Engaging || state_ == State::Tracking) {
      const double h = std::min(dt, options_.max_dt);
      if (state_ == State::Engaging) {
        if (engage_duration_ < 0.0) {
          // The ramp's duration, once, from the distance to cover: the blend's peak speed is
          // kEngagePeakSpeed distance / duration.
          // Already at the mapped pose (engaged where the operator is): no ramp at all.
          double t = 0.0;
          double distance = 0.0;
          for (Eigen::Index k = 0; k < mapped_.size(); ++k) {
            const double d = std::abs(mapped_[k] - engage_from_[k]);
            distance = std::max(distance, d);
            const double v = options_.engage_fraction * limits_.velocity[k];
            if (v > 0.0 && std::isfinite(v)) t = std::max(t, kEngagePeakSpeed * d / v);
          }
          engage_duration_ = distance > kEngagedTolerance ? std::max(t, engage_min_time_) : 0.0;
        }
        engage_elapsed_ += h;
        const double u = engage_duration_ > 0.0 ? std::min(1.0, engage_elapsed_ / engage_duration_) : 1.0;
        const double sigma = engageBlend(u);
        goal_ = engage_from_ + sigma * (mapped_ - engage_from_);
        if (u >= 1.0) state_ = State::Tracking;
      } else {
        goal_ = mapped_;
      }
      if (options_.limiter == Limiter::PerJoint) {
        st.velocity_limited = rateLimit(target_, goal_, limits_, options_.velocity_fraction, h, target_);
      } else if (options_.limiter == Limiter::FollowJoint) {
        st.velocity_limited = followLimit(target_, prev_goal_, goal_, limits_, options_.velocity_fraction, h,
                                          options_.catchup_time, options_.catchup_lag, scratch_);
        target_ = scratch_;
      } else {
        st.velocity_limited = followToolLimit(slave_, tool_link_, target_, prev_goal_, goal_, limits_,
                                              options_.velocity_fraction, h, options_.catchup_time,
                                              options_.catchup_lag, options_.tool_damping, *tool_ws_, scratch_);
        target_ = scratch_;
      }
      prev_goal_ = goal_;
      if (st.velocity_limited != 0) st.flags |= kVelocityLimited;
    }
  }
  if (state_ == State::Engaging) st.flags |= kEngaging;
  if (state_ == State::Clutched) st.flags |= kClutched;
  if (state_ == State::NotEngaged) st.flags |= kNotEngaged;
  if (uses_condition_ && elbow_above_) st.flags |= kElbowAbove;
  return MapResult{target_, mapped_, st};
}

}  // namespace teleomap::mapping
