#include "teleomap/mapping/joint_group_mapper.hpp"

#include <fmt/core.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "teleomap/core/error.hpp"
#include "teleomap/core/fast_math.hpp"

namespace teleomap::mapping {

JointGroupMapper::JointGroupMapper(MappingTable table, kinematics::Model master,
                                   const kinematics::Model& slave, const HabitualWorkspace* habitual,
                                   MapperOptions options)
    : table_(std::move(table)), master_(std::move(master)), options_(options) {
  if (table_.masterNq() != master_.nq()) {
    throw InputError(fmt::format("{}: the table has {} master joints, the master model {} has {}",
                                 table_.source, table_.masterNq(), master_.name(), master_.nq()));
  }
  if (table_.slaveNq() != slave.nq()) {
    throw InputError(fmt::format("{}: the table has {} slave joints, the slave model {} has {}",
                                 table_.source, table_.slaveNq(), slave.name(), slave.nq()));
  }
  if (!(options_.velocity_fraction > 0) || !(options_.engage_fraction > 0) || !(options_.max_dt > 0) ||
      !(options_.position_margin >= 0)) {
    throw InputError("mapper options: velocity_fraction, engage_fraction and max_dt must be > 0, "
                     "position_margin >= 0");
  }
  const int nm = master_.nq();
  const int ns = slave.nq();
  limits_.lower = slave.lowerLimits().array() + options_.position_margin;
  limits_.upper = slave.upperLimits().array() - options_.position_margin;
  limits_.velocity = slave.velocityLimits();
  for (int i = 0; i < ns; ++i) {
    if (!(limits_.lower[i] <= limits_.upper[i])) {
      throw InputError(fmt::format("{}: position margin {} rad leaves no range for joint {}", slave.name(),
                                   options_.position_margin, slave.coordinateName(i)));
    }
  }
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
  for (const MappingRow& r : table_.rows) {
    Row row{r.master, r.slave, r.k, r.d, r.q0, r.range_lower, r.range_upper, r.has_range, false, r.condition};
    if (r.weight_master >= 0) {
      const auto it = std::find_if(weight_rows_.begin(), weight_rows_.end(),
                                   [&](std::size_t w) { return sameWeight(table_.rows[w], r); });
      row.weight = static_cast<int>(it - weight_rows_.begin());
      if (it == weight_rows_.end()) weight_rows_.push_back(static_cast<std::size_t>(&r - table_.rows.data()));
    }
    row.top_inclusive = r.has_range && r.range_upper >= table_.coverageUpper(r.master);
    rows_.push_back(row);
  }
  // Rows grouped by master joint and segment, so that a cycle tests each segment once and skips
  // the rows of inactive segments (a synthesised table has ~100 rows, of which ~30 are active).
  std::stable_sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) {
    if (a.master != b.master) return a.master < b.master;
    if (a.has_range != b.has_range) return !a.has_range;
    if (a.has_range && (a.lo != b.lo || a.hi != b.hi)) return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
    return a.weight < b.weight;  // rows of one weight together: a zero weight skips them all
  });
  for (size_t i = 0; i < rows_.size();) {
    size_t e = i + 1;
    while (e < rows_.size() && rows_[e].master == rows_[i].master && rows_[e].has_range == rows_[i].has_range &&
           (!rows_[i].has_range || (rows_[e].lo == rows_[i].lo && rows_[e].hi == rows_[i].hi))) {
      ++e;
    }
    for (size_t k = i; k < e; ++k) rows_[k].group_end = static_cast<int>(e);
    for (size_t k = i; k < e;) {
      size_t f = k + 1;
      while (f < e && rows_[f].weight == rows_[k].weight) ++f;
      for (size_t m = k; m < f; ++m) rows_[m].weight_end = static_cast<int>(f);
      k = f;
    }
    i = e;
  }
  weights_.assign(weight_rows_.size(), 1.0);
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
  q_eff_ = Eigen::VectorXd::Zero(nm);
  offset_ = Eigen::VectorXd::Zero(nm);
  q_at_clutch_ = Eigen::VectorXd::Zero(nm);
  last_input_ = Eigen::VectorXd::Zero(nm);
  mapped_ = Eigen::VectorXd::Zero(ns);
  scratch_ = Eigen::VectorXd::Zero(ns);
  target_ = Eigen::VectorXd::Zero(ns);
  clampToPositionLimits(target_, limits_);
  mapped_ = target_;
}

void JointGroupMapper::engage(const Eigen::Ref<const Eigen::VectorXd>& q_slave_current) noexcept {
  if (q_slave_current.size() == target_.size() && q_slave_current.allFinite()) {
    target_ = q_slave_current;
  }
  // A pose outside the limits is pulled in: the only case where the first command is not the
  // current pose, and a reason for the caller to look at the slave.
  clampToPositionLimits(target_, limits_);
  state_ = State::Engaging;
  release_pending_ = false;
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

namespace {

// Position of the origin of `link` in the base frame, propagated from the link back to the
// base: p <- origin.p + origin.R * Rot(axis, q) * p. Only a point is carried, not the frames,
// which makes this several times cheaper than full forward kinematics for the elbow condition.
double linkOriginHeight(const kinematics::Model& model, int link,
                        const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  const auto& steps = model.steps();
  if (link <= 0) return 0.0;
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
  return p.z();
}

}  // namespace

double JointGroupMapper::elbowHeight(const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  if (elbow_link_ < 0 || shoulder_link_ < 0) return 0.0;
  return linkOriginHeight(master_, elbow_link_, q) - linkOriginHeight(master_, shoulder_link_, q);
}

void JointGroupMapper::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, bool elbow_above,
                                Eigen::Ref<Eigen::VectorXd> out) const noexcept {
  double* o = out.data();
  const double* x_of = q.data();
  for (Eigen::Index i = 0; i < out.size(); ++i) o[i] = slave_offset_[i];
  const Condition state = elbow_above ? Condition::ElbowAboveShoulder : Condition::ElbowBelowShoulder;
  double* w = weights_.data();
  for (size_t k = 0; k < weight_rows_.size(); ++k) w[k] = rowWeight(table_.rows[weight_rows_[k]], x_of);
  const Row* rows = rows_.data();
  const int n = static_cast<int>(rows_.size());
  for (int i = 0; i < n;) {
    const Row& g = rows[i];
    const double x = x_of[g.master];
    if (g.has_range && !(x >= g.lo && (x < g.hi || (g.top_inclusive && x <= g.hi)))) {
      i = g.group_end;  // the whole segment is inactive
      continue;
    }
    while (i < g.group_end) {
      const Row& first = rows[i];
      const double wr = first.weight < 0 ? 1.0 : w[first.weight];
      if (wr == 0.0) {  // a hat is 0 over most of its master's range: skip its rows
        i = first.weight_end;
        continue;
      }
      for (const int end = first.weight_end; i < end; ++i) {
        const Row& r = rows[i];
        if (r.condition != Condition::None && r.condition != state) continue;
        o[r.slave] += wr * (r.k * (x - r.q0) + r.d);
      }
    }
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
      state_ = State::Engaging;
      release_pending_ = false;
    }
    last_input_ = q_human;
    have_input_ = true;
  }
  if (valid && state_ != State::Clutched) {
    // One pass: remove the clutch offset and clamp into the habitual / table ranges.
    const double* qh = q_human.data();
    const double* off = offset_.data();
    const double* lo = master_lower_.data();
    const double* hi = master_upper_.data();
    double* qe = q_eff_.data();
    for (Eigen::Index j = 0; j < q_eff_.size(); ++j) {
      const double raw = qh[j] - off[j];
      const double v = std::clamp(raw, lo[j], hi[j]);
      if (v != raw) st.master_clamped |= jointBit(static_cast<int>(j));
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
    st.position_limited = clampToPositionLimits(mapped_, limits_);
    if (st.position_limited != 0) st.flags |= kAtPositionLimit;
    if (state_ == State::Engaging || state_ == State::Tracking) {
      const double h = std::min(dt, options_.max_dt);
      const double fraction = state_ == State::Engaging ? options_.engage_fraction : options_.velocity_fraction;
      st.velocity_limited = rateLimit(target_, mapped_, limits_, fraction, h, target_);
      if (state_ == State::Engaging) {
        if (((mapped_ - target_).cwiseAbs().array() <= options_.engaged_tolerance).all()) {
          state_ = State::Tracking;
          st.velocity_limited = 0;
        }
      }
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
