#include "teleomap/mapping/table_synthesis.hpp"

#include <fmt/core.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <random>
#include <thread>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/mapping/tool_goal.hpp"

namespace teleomap::mapping {

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

int needLink(const kinematics::Model& m, const std::string& name, const char* what) {
  const int i = m.linkIndex(name);
  if (i < 0) throw InputError(fmt::format("{}: no link '{}' ({})", m.name(), name, what));
  return i;
}

// What the slave is asked to copy from one operator pose, in the operator's shoulder frame.
struct HumanPose {
  Vector3d palm;
  Vector3d upper_dir, fore_dir;  // unit
  Matrix3d hand;                 // hand frame
};

class HumanFeatures {
 public:
  explicit HumanFeatures(const kinematics::Model& master)
      : m_(master), d_(master),
        shoulder_(needLink(master, "shoulder", "operator's shoulder")),
        elbow_(needLink(master, "elbow_link", "operator's elbow")),
        wrist_(needLink(master, "wrist_link", "operator's wrist")),
        palm_(needLink(master, "palm", "operator's palm")),
        hand_(needLink(master, "hand", "operator's hand frame")) {}

  HumanPose pose(const VectorXd& q) {
    kinematics::forwardKinematics(m_, d_, q);
    const Vector3d s = p(shoulder_), e = p(elbow_), w = p(wrist_);
    return {p(palm_) - s, (e - s).normalized(), (w - e).normalized(), d_.link_pose[static_cast<size_t>(hand_)].R};
  }
  // [m] elbow above the shoulder, as the mapper's condition judges it (origins of the links).
  double elbowHeight(const VectorXd& q) {
    kinematics::forwardKinematics(m_, d_, q);
    return p(elbow_).z() - p(shoulder_).z();
  }
  double reach() {
    kinematics::forwardKinematics(m_, d_, VectorXd::Zero(m_.nq()));
    return (p(elbow_) - p(shoulder_)).norm() + (p(wrist_) - p(elbow_)).norm() + (p(palm_) - p(wrist_)).norm();
  }

 private:
  Vector3d p(int link) const { return d_.link_pose[static_cast<size_t>(link)].p; }
  const kinematics::Model& m_;
  kinematics::Data d_;
  int shoulder_, elbow_, wrist_, palm_, hand_;
};

// The posture-consistent target of one operator pose: NLopt (L-BFGS with bounds) on
//   |tool - (shoulder + s palm)|^2 / (s reach)^2 + w_p (2 - u.u_h - f.f_h) + w_o |R R_off - R_h|^2 / 8
//   + 1e-4 |q - q_warm|^2
// with forward-difference gradients (nq <= 7 and FK is tens of nanoseconds).
class TargetSolver {
 public:
  TargetSolver(const kinematics::Model& slave, const RobotProfile& prof, VectorXd lower, VectorXd upper,
               double scale, double human_reach, const SynthesisOptions& o)
      : m_(slave), d_(slave), lower_(std::move(lower)), upper_(std::move(upper)), scale_(scale),
        length_(scale * human_reach), human_reach_(human_reach), o_(o),
        ua_(needLink(slave, prof.upper_arm_from, "upper_arm from")),
        ub_(needLink(slave, prof.upper_arm_to, "upper_arm to")),
        fa_(needLink(slave, prof.forearm_from, "forearm from")),
        fb_(needLink(slave, prof.forearm_to, "forearm to")),
        tip_(needLink(slave, prof.tip_link, "tip")) {
    const VectorXd mid = neutral();
    kinematics::forwardKinematics(m_, d_, mid);
    shoulder_ = p(ua_);
  }

  VectorXd neutral() const { return (0.5 * (lower_ + upper_)).cwiseMax(lower_).cwiseMin(upper_); }
  Vector3d shoulder() const { return shoulder_; }
  // The tool goal of a palm position: the workspaces' centres matched, then scaled.
  Vector3d goal(const Vector3d& palm) const { return center_ + scale_ * (palm - human_center_); }
  void setScale(double s) {
    scale_ = s;
    length_ = s * human_reach_;
  }
  void setCentres(const Vector3d& human_center, const Vector3d& slave_center) {
    human_center_ = human_center;
    center_ = slave_center;
  }

  double cost(const VectorXd& q, const HumanPose& h, const VectorXd& warm, bool orient) {
    kinematics::forwardKinematics(m_, d_, q);
    const Vector3d goal = center_ + scale_ * (h.palm - human_center_);
    double c = (p(tip_) - goal).squaredNorm() / (length_ * length_);
    const Vector3d u = p(ub_) - p(ua_), f = p(fb_) - p(fa_);
    const double nu = u.norm(), nf = f.norm();
    if (nu > 1e-9) c += *o_.posture_weight * (1.0 - u.dot(h.upper_dir) / nu);
    if (nf > 1e-9) c += *o_.posture_weight * (1.0 - f.dot(h.fore_dir) / nf);
    if (orient) {
      // The tool points as the hand points, and rolls as the hand rolls about that direction
      // (the roll compared in the plane across the tool's direction: smooth for arms that cannot
      // match the whole orientation, such as a 5-DOF arm).
      const Matrix3d t = rot(tip_) * r_off_;
      const Vector3d x_t = t.col(0), y_t = t.col(1), x_h = h.hand.col(0);
      Vector3d y_h = h.hand.col(1) - h.hand.col(1).dot(x_t) * x_t;
      const double ny = y_h.norm();
      c += *o_.orientation_weight * (1.0 - x_t.dot(x_h));
      if (ny > 1e-6) c += *o_.orientation_weight * (1.0 - y_t.dot(y_h) / ny);
    }
    c += 1e-4 * (q - warm).squaredNorm();
    return c;
  }

  // Best of a warm start and the neutral start.
  VectorXd solve(const HumanPose& h, const VectorXd& warm, bool orient) {
    // The warm start keeps neighbouring targets on one branch; the neutral start is taken only
    // when it is clearly better (a warm start stuck in a poor local minimum).
    VectorXd best = warm.cwiseMax(lower_).cwiseMin(upper_);
    double bc = run(best, h, warm, orient);
    VectorXd q = neutral_;
    const double c = run(q, h, warm, orient);
    if (c < 0.7 * bc) best = q;
    return best;
  }

  // From `warm` only: the local response of a target to a small change of the operator's pose.
  VectorXd solveLocal(const HumanPose& h, const VectorXd& warm) {
    VectorXd q = warm;
    run(q, h, warm, true);
    return q;
  }

  void setReference(const HumanPose& h0) {
    neutral_ = neutral();
    const VectorXd q_ref = solve(h0, neutral_, false);
    kinematics::forwardKinematics(m_, d_, q_ref);
    r_off_ = rot(tip_).transpose() * h0.hand;
    neutral_ = q_ref;
  }

  Vector3d tool(const VectorXd& q) {
    kinematics::forwardKinematics(m_, d_, q);
    return p(tip_);
  }
  // Tool-position Jacobian (3 x nq) at q.
  Eigen::Matrix<double, 3, Eigen::Dynamic> toolJacobian(const VectorXd& q) {
    kinematics::forwardKinematics(m_, d_, q);
    Eigen::Matrix<double, 3, Eigen::Dynamic> j(3, m_.nq());
    kinematics::pointLinearJacobian(m_, d_, tip_, p(tip_), j);
    return j;
  }
  double length() const { return length_; }

 private:
  struct Ctx {
    TargetSolver* self;
    const HumanPose* h;
    const VectorXd* warm;
    bool orient;
  };
  static double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    auto* c = static_cast<Ctx*>(data);
    const auto n = static_cast<Eigen::Index>(x.size());
    VectorXd q = Eigen::Map<const VectorXd>(x.data(), n);
    const double f0 = c->self->cost(q, *c->h, *c->warm, c->orient);
    if (!grad.empty()) {
      constexpr double kStep = 1e-6;
      for (Eigen::Index k = 0; k < n; ++k) {
        const double keep = q[k];
        // Step inward at an upper bound so that the cost is never evaluated outside the limits.
        const double step = keep + kStep > c->self->upper_[k] ? -kStep : kStep;
        q[k] = keep + step;
        grad[static_cast<size_t>(k)] = (c->self->cost(q, *c->h, *c->warm, c->orient) - f0) / step;
        q[k] = keep;
      }
    }
    return f0;
  }
  double run(VectorXd& q, const HumanPose& h, const VectorXd& warm, bool orient) {
    const auto n = static_cast<unsigned>(q.size());
    nlopt::opt opt(nlopt::LD_LBFGS, n);
    opt.set_lower_bounds(std::vector<double>(lower_.data(), lower_.data() + n));
    opt.set_upper_bounds(std::vector<double>(upper_.data(), upper_.data() + n));
    Ctx ctx{this, &h, &warm, orient};
    opt.set_min_objective(&TargetSolver::objective, &ctx);
    opt.set_ftol_abs(1e-12);
    opt.set_xtol_abs(1e-9);
    opt.set_maxeval(400);
    std::vector<double> x(q.data(), q.data() + n);
    double f = 1e300;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Round-off limited or out of evaluations: x holds the best point found.
      f = cost(Eigen::Map<VectorXd>(x.data(), q.size()), h, warm, orient);
    }
    q = Eigen::Map<VectorXd>(x.data(), q.size());
    return f;
  }
  Vector3d p(int link) const { return d_.link_pose[static_cast<size_t>(link)].p; }
  Matrix3d rot(int link) const { return d_.link_pose[static_cast<size_t>(link)].R; }

  const kinematics::Model& m_;
  kinematics::Data d_;
  VectorXd lower_, upper_, neutral_;
  double scale_, length_, human_reach_;
  const SynthesisOptions& o_;
  int ua_, ub_, fa_, fb_, tip_;
  Vector3d shoulder_ = Vector3d::Zero();
  Vector3d center_ = Vector3d::Zero(), human_center_ = Vector3d::Zero();
  Matrix3d r_off_ = Matrix3d::Identity();
};

// Continuous piecewise-linear functions on uniform knots b_0..b_K; the value at b_0 is 0 (the
// constant goes into the slave offset), so a function is its K knot values v_1..v_K.
struct Knots {
  double lo = 0, hi = 0;
  int segments = 1;
  double at(int m) const { return lo + (hi - lo) * m / segments; }
  // The slope of the function at x as weights on knots 1..K (v_0 = 0), added into `row`.
  template <class Row>
  void slope(double x, Row&& row, Eigen::Index offset, double factor) const {
    const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0) * segments;
    const int m = std::min(static_cast<int>(std::floor(t)), segments - 1);
    const double inv = factor * segments / (hi - lo);
    if (m >= 1) row[offset + m - 1] -= inv;
    row[offset + m] += inv;
  }
  // Hat weights of x (clamped into [lo, hi]) on knots 1..K, added into `row` at `offset`.
  template <class Row>
  void weights(double x, Row&& row, Eigen::Index offset) const {
    const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0) * segments;
    const int m = std::min(static_cast<int>(std::floor(t)), segments - 1);
    const double f = t - m;
    if (m >= 1) row[offset + m - 1] += 1.0 - f;
    row[offset + m] += f;
  }
};

std::string num(double v) {
  if (std::abs(v) < 5e-10) v = 0.0;
  return fmt::format("{:.8f}", v);
}

// The margin a slave joint's targets keep from its limits, in the joint's own unit.
double jointMargin(const kinematics::Joint& jt, const SynthesisOptions& o) {
  return jt.type == kinematics::JointType::Prismatic ? o.prismatic_margin : o.limit_margin;
}
const char* jointUnit(const kinematics::Joint& jt) { return jt.type == kinematics::JointType::Prismatic ? "m" : "rad"; }

bool hasPrismatic(const kinematics::Model& slave) {
  for (int k = 0; k < slave.nq(); ++k) {
    if (slave.joint(slave.jointOfCoordinate(k)).type == kinematics::JointType::Prismatic) return true;
  }
  return false;
}

// Header lines for slaves whose joints are not all revolute with limits from the URDF: the unit
// of every slave joint (a prismatic joint's offset, d and range are metres, its k metres per
// operator radian) and the continuous joints' default range. Empty otherwise, so that the tables
// of all-revolute arms keep their bytes.
std::string jointUnitsHeader(const kinematics::Model& slave) {
  const bool prismatic = hasPrismatic(slave);
  bool continuous = false;
  for (int k = 0; k < slave.nq(); ++k) continuous = continuous || slave.joint(slave.jointOfCoordinate(k)).limits.continuous;
  std::string y;
  if (prismatic) {
    y += "# Units per slave joint (slave_offset, d and range in it; k in it per operator rad):";
    for (int k = 0; k < slave.nq(); ++k) {
      y += fmt::format(" {} {}{}", slave.coordinateName(k), jointUnit(slave.joint(slave.jointOfCoordinate(k))),
                       k + 1 < slave.nq() ? "," : ".\n");
    }
  }
  if (continuous) {
    y += "# Continuous in the URDF, bounded to the default range (docs/kinematics.md):";
    bool first = true;
    for (int k = 0; k < slave.nq(); ++k) {
      const kinematics::Joint& jt = slave.joint(slave.jointOfCoordinate(k));
      if (!jt.limits.continuous) continue;
      y += fmt::format("{} {} [{:.4f}, {:.4f}]", first ? "" : ",", jt.name, jt.limits.lower, jt.limits.upper);
      first = false;
    }
    y += ".\n";
  }
  return y;
}

// The continuation of a target from home: kContinuationSteps along the straight line from the operator's
// home pose to q_h, each solve warm-started from the last.
constexpr int kContinuationSteps = 8;
VectorXd continueFromHome(TargetSolver& solver, HumanFeatures& human, const VectorXd& home_h, const VectorXd& q_h,
                          const VectorXd& from) {
  VectorXd w = from;
  for (int k = 1; k <= kContinuationSteps; ++k) {
    const double f = static_cast<double>(k) / kContinuationSteps;
    w = solver.solveLocal(human.pose(home_h + f * (q_h - home_h)), w);
  }
  return w;
}

// Every sample's target (continued from home_s) and, for the first `fit_samples`, its response to
// each operator joint (a finite step of 0.02 rad, inward at the top of the range). Each target
// depends on its own sample only, so the samples are shared among `threads` threads, each with
// its own copy of the solver and of the operator model: the results are the same bits for any
// number of threads (tested). Progress is reported from the calling thread.
void computeTargets(const TargetSolver& solver, const HumanFeatures& human, const VectorXd& home_h,
                    const VectorXd& home_s, const std::vector<Knots>& knots, const std::vector<VectorXd>& qh,
                    int fit_samples, bool derivative, int threads, const SynthesisOptions& o, std::vector<VectorXd>& qs,
                    std::vector<MatrixXd>& dq) {
  const int total = static_cast<int>(qh.size());
  std::atomic<int> next{0}, done{0};
  std::vector<std::exception_ptr> errors(static_cast<size_t>(threads));
  const auto work = [&](int t) {
    try {
      TargetSolver s = solver;
      HumanFeatures h = human;
      for (int n = next++; n < total; n = next++) {
        const VectorXd& walk = qh[static_cast<size_t>(n)];
        const VectorXd warm = continueFromHome(s, h, home_h, walk, home_s);
        qs[static_cast<size_t>(n)] = warm;
        if (n < fit_samples && derivative) {
          MatrixXd D(warm.size(), walk.size());
          for (Eigen::Index j = 0; j < walk.size(); ++j) {
            const Knots& kn = knots[static_cast<size_t>(j)];
            const double step = walk[j] + 0.02 > kn.hi ? -0.02 : 0.02;
            VectorXd moved = walk;
            moved[j] += step;
            D.col(j) = (s.solveLocal(h.pose(moved), warm) - warm) / step;
          }
          dq[static_cast<size_t>(n)] = D;
        }
        ++done;
        if (t == 0 && o.progress) {
          const int d = done.load();
          if (d % 250 == 0) o.progress("targets", d, total);
        }
      }
    } catch (...) {
      errors[static_cast<size_t>(t)] = std::current_exception();
      next = total;  // the others stop at their next sample
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  if (o.progress) o.progress("targets", total, total);
}

// Which terms the fit keeps (the drop passes of synthesizeTable), predicted from one cheap
// accumulation instead of one full one per pass. The full normal matrix is A^T M A summed over
// the samples, with A = I (x) phi^T: every slave joint's function has the same basis phi (the
// constant, K hats per master joint, K2 x K2 bilinear values per pair) while all terms are
// active, so its block (i, k) is sum_n M_n(i, k) P_n with P_n = phi phi^T + sum_j w_j^2 gamma_j
// gamma_j^T (gamma_j: the slope along master joint j) and M_n = wt^2 J^T J + wj^2 I. That costs
// about 1/(3 + ns) of the dense rank updates. Dropping terms removes their rows and columns, so
// each pass is a solve on a sub-matrix. The arithmetic differs from the dense passes only in
// rounding: the prediction agrees unless a term's effect lies within rounding of its threshold,
// and synthesizeTable's exact passes start from it and confirm it (docs/mapping.md).
struct FitLayout {
  int ns = 0, nh = 0, K = 0, K2 = 0;
  const std::vector<Knots>* knots = nullptr;
  const std::vector<Knots>* knots2 = nullptr;
  const std::vector<std::pair<int, int>>* pairs = nullptr;
  int np() const { return static_cast<int>(pairs->size()); }
  Eigen::Index block() const { return 1 + static_cast<Eigen::Index>(nh) * K + static_cast<Eigen::Index>(np()) * K2 * K2; }
  Eigen::Index single(int j) const { return 1 + static_cast<Eigen::Index>(j) * K; }
  Eigen::Index pair(int p) const { return 1 + static_cast<Eigen::Index>(nh) * K + static_cast<Eigen::Index>(p) * K2 * K2; }
  void hats(int j, double x, Eigen::Matrix<double, 1, 4>& w) const {
    w.setZero();
    (*knots2)[static_cast<size_t>(j)].weights(x, w, 0);
  }
  void slopes(int j, double x, Eigen::Matrix<double, 1, 4>& w) const {
    w.setZero();
    (*knots2)[static_cast<size_t>(j)].slope(x, w, 0, 1.0);
  }
  // phi(q): the value basis of one slave joint's function, every term active.
  void value(const VectorXd& q, VectorXd& phi) const {
    phi.setZero(block());
    phi[0] = 1.0;
    for (int j = 0; j < nh; ++j) (*knots)[static_cast<size_t>(j)].weights(q[j], phi, single(j));
    Eigen::Matrix<double, 1, 4> wa, wb;
    for (int p = 0; p < np(); ++p) {
      const auto [a, b] = (*pairs)[static_cast<size_t>(p)];
      hats(a, q[a], wa), hats(b, q[b], wb);
      for (int m = 0; m < K2; ++m) {
        for (int n = 0; n < K2; ++n) phi[pair(p) + m * K2 + n] += wa[m] * wb[n];
      }
    }
  }
  // gamma_j(q): d phi / d q_j.
  void slope(const VectorXd& q, int j, VectorXd& g) const {
    g.setZero(block());
    (*knots)[static_cast<size_t>(j)].slope(q[j], g, single(j), 1.0);
    Eigen::Matrix<double, 1, 4> sa, wb;
    for (int p = 0; p < np(); ++p) {
      const auto [a, b] = (*pairs)[static_cast<size_t>(p)];
      if (a != j && b != j) continue;
      if (a == j) slopes(a, q[a], sa), hats(b, q[b], wb);
      else hats(a, q[a], sa), slopes(b, q[b], wb);
      for (int m = 0; m < K2; ++m) {
        for (int n = 0; n < K2; ++n) g[pair(p) + m * K2 + n] += sa[m] * wb[n];
      }
    }
  }
};

// active[i][j], pair_active[i][p] as the drop passes would leave them (one elbow state).
void predictActiveTerms(const FitLayout& L, const std::vector<VectorXd>& qh, const std::vector<VectorXd>& qs,
                        const std::vector<MatrixXd>& dq, const std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>>& jac,
                        int samples, const SynthesisOptions& o, std::vector<std::vector<bool>>& active,
                        std::vector<std::vector<bool>>& pair_active) {
  const int ns = L.ns, nh = L.nh, np = L.np();
  const Eigen::Index c = L.block(), cols = c * ns;
  const double wt2 = 1.0 - *o.joint_weight, wj2 = *o.joint_weight;
  const bool derivative = *o.derivative_weight > 0;
  std::vector<MatrixXd> N(static_cast<size_t>(ns * ns));  // blocks (i, k), i >= k
  for (int i = 0; i < ns; ++i) {
    for (int k = 0; k <= i; ++k) N[static_cast<size_t>(i * ns + k)] = MatrixXd::Zero(c, c);
  }
  VectorXd rhs = VectorXd::Zero(cols), phi, g, r(ns);
  MatrixXd P(c, c);
  for (int n = 0; n < samples; ++n) {
    const VectorXd& q = qh[static_cast<size_t>(n)];
    const auto& J = jac[static_cast<size_t>(n)];
    const MatrixXd M = wt2 * J.transpose() * J + wj2 * MatrixXd::Identity(ns, ns);
    L.value(q, phi);
    P.noalias() = phi * phi.transpose();
    r = M * qs[static_cast<size_t>(n)];
    for (int i = 0; i < ns; ++i) rhs.segment(i * c, c) += r[i] * phi;
    if (derivative) {
      const MatrixXd& D = dq[static_cast<size_t>(n)];
      for (int j = 0; j < nh; ++j) {
        const Knots& kn = (*L.knots)[static_cast<size_t>(j)];
        const double w2 = *o.derivative_weight * (kn.hi - kn.lo) * (kn.hi - kn.lo);
        L.slope(q, j, g);
        P.noalias() += w2 * g * g.transpose();
        r = w2 * (M * D.col(j));
        for (int i = 0; i < ns; ++i) rhs.segment(i * c, c) += r[i] * g;
      }
    }
    for (int i = 0; i < ns; ++i) {
      for (int k = 0; k <= i; ++k) N[static_cast<size_t>(i * ns + k)].noalias() += M(i, k) * P;
    }
  }
  MatrixXd normal(cols, cols);
  for (int i = 0; i < ns; ++i) {
    for (int k = 0; k <= i; ++k) {
      normal.block(i * c, k * c, c, c) = N[static_cast<size_t>(i * ns + k)];
      if (k != i) normal.block(k * c, i * c, c, c) = N[static_cast<size_t>(i * ns + k)].transpose();
    }
  }
  // The penalties of the dense passes: smoothness, conditioning, the pairwise ridge.
  const double lambda = o.smoothness * samples;
  for (int i = 0; i < ns; ++i) {
    for (int j = 0; j < nh; ++j) {
      const Eigen::Index c0 = i * c + L.single(j);
      for (int m = 1; m < L.K; ++m) {
        Eigen::Index idx[3] = {c0 + m, c0 + m - 1, c0 + m - 2};
        const double v[3] = {1.0, -2.0, m >= 2 ? 1.0 : 0.0};
        for (int x = 0; x < 3; ++x) {
          for (int y = 0; y < 3; ++y) {
            if (v[x] != 0 && v[y] != 0) normal(idx[x], idx[y]) += lambda * v[x] * v[y];
          }
        }
      }
    }
  }
  normal.diagonal().array() += 1e-6 * samples;
  for (int i = 0; i < ns; ++i) {
    for (int p = 0; p < np; ++p) {
      for (int m = 0; m < L.K2 * L.K2; ++m) normal(i * c + L.pair(p) + m, i * c + L.pair(p) + m) += o.pair_ridge * samples;
    }
  }
  active.assign(static_cast<size_t>(ns), std::vector<bool>(static_cast<size_t>(nh), true));
  pair_active.assign(static_cast<size_t>(ns), std::vector<bool>(static_cast<size_t>(np), true));
  for (;;) {
    std::vector<Eigen::Index> keep;
    for (int i = 0; i < ns; ++i) {
      keep.push_back(i * c);
      for (int j = 0; j < nh; ++j) {
        if (!active[static_cast<size_t>(i)][static_cast<size_t>(j)]) continue;
        for (int m = 0; m < L.K; ++m) keep.push_back(i * c + L.single(j) + m);
      }
      for (int p = 0; p < np; ++p) {
        if (!pair_active[static_cast<size_t>(i)][static_cast<size_t>(p)]) continue;
        for (int m = 0; m < L.K2 * L.K2; ++m) keep.push_back(i * c + L.pair(p) + m);
      }
    }
    const MatrixXd sub = normal(keep, keep);
    const VectorXd sol = sub.ldlt().solve(rhs(keep));
    VectorXd theta = VectorXd::Zero(cols);
    theta(keep) = sol;
    bool changed = false;
    for (int i = 0; i < ns; ++i) {
      for (int j = 0; j < nh; ++j) {
        if (!active[static_cast<size_t>(i)][static_cast<size_t>(j)]) continue;
        const auto v = theta.segment(i * c + L.single(j), L.K);
        if (std::max(v.maxCoeff(), 0.0) - std::min(v.minCoeff(), 0.0) < o.min_contribution) {
          active[static_cast<size_t>(i)][static_cast<size_t>(j)] = false;
          changed = true;
        }
      }
      for (int p = 0; p < np; ++p) {
        if (!pair_active[static_cast<size_t>(i)][static_cast<size_t>(p)]) continue;
        const auto v = theta.segment(i * c + L.pair(p), L.K2 * L.K2);
        if (std::max(v.maxCoeff(), 0.0) - std::min(v.minCoeff(), 0.0) < o.pair_min_contribution) {
          pair_active[static_cast<size_t>(i)][static_cast<size_t>(p)] = false;
          changed = true;
        }
      }
    }
    if (!changed) return;
  }
}

int synthesisThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 16u));
}

}  // namespace

SynthesisResult synthesizeTable(const kinematics::Model& master, const kinematics::Model& slave,
                                const RobotProfile& prof, const HabitualWorkspace& habitual,
                                const SynthesisOptions& options) {
  SynthesisOptions o = options;
  if (!o.posture_weight) o.posture_weight = prof.posture_weight;
  if (!o.orientation_weight) o.orientation_weight = prof.orientation_weight;
  if (!o.joint_weight) o.joint_weight = prof.joint_weight;
  if (!o.derivative_weight) o.derivative_weight = prof.derivative_weight;
  if (!(o.tool_goal_share >= 0 && o.tool_goal_share <= 2)) {
    throw InputError(fmt::format("tool goal share: {} is outside [0, 2]", o.tool_goal_share));
  }
  if (o.samples < 50 || o.samples > 200000) throw InputError(fmt::format("samples: {} is outside [50, 200000]", o.samples));
  if (o.test_samples < 1 || o.test_samples > 200000) throw InputError(fmt::format("test samples: {} is outside [1, 200000]", o.test_samples));
  if (!(o.natural_share >= 0 && o.natural_share <= 1)) throw InputError(fmt::format("natural share: {} is outside [0, 1]", o.natural_share));
  if (o.segments < 1 || o.segments > 8) throw InputError(fmt::format("segments: {} is outside [1, 8]", o.segments));
  if (o.pair_segments < 0 || o.pair_segments > 4) throw InputError(fmt::format("pair segments: {} is outside [0, 4]", o.pair_segments));
  for (const auto& [name, v] : {std::pair{"limit margin", o.limit_margin}, {"prismatic margin", o.prismatic_margin}, {"scale", o.scale},
                                {"min contribution", o.min_contribution}, {"posture weight", *o.posture_weight},
                                {"orientation weight", *o.orientation_weight}, {"smoothness", o.smoothness},
                                {"derivative weight", *o.derivative_weight}, {"continuity weight", o.continuity_weight},
                                {"pair ridge", o.pair_ridge}, {"pair min contribution", o.pair_min_contribution}}) {
    if (!std::isfinite(v) || v < 0) throw InputError(fmt::format("{}: {} must be a finite number >= 0", name, v));
  }
  if (!std::isfinite(o.auto_scale) || o.auto_scale <= 0) {
    throw InputError(fmt::format("auto scale: {} must be a finite number > 0", o.auto_scale));
  }
  if (!std::isfinite(*o.joint_weight) || *o.joint_weight <= 0 || *o.joint_weight >= 1) {
    throw InputError(fmt::format("joint weight: {} must be in (0, 1)", *o.joint_weight));
  }
  const int nh = master.nq(), ns = slave.nq();
  if (ns < 2) throw InputError(fmt::format("{}: {} joint(s); a slave arm needs at least 2", slave.name(), ns));
  const int tip = needLink(slave, prof.tip_link, "tip");
  if (slave.coordinatesMovingLink(tip) < 2) {
    throw InputError(fmt::format("{}: only {} joint(s) move '{}'; a slave arm needs at least 2", slave.name(),
                                 slave.coordinatesMovingLink(tip), prof.tip_link));
  }

  // Slave bounds: position limits minus the margin, narrowed by the habitual slave ranges.
  VectorXd lower(ns), upper(ns);
  for (int k = 0; k < ns; ++k) {
    const kinematics::Joint& jt = slave.joint(slave.jointOfCoordinate(k));
    double lo = jt.limits.has_position_limits ? jt.limits.lower : -INFINITY;
    double hi = jt.limits.has_position_limits ? jt.limits.upper : INFINITY;
    if (const JointRange* r = habitual.slaveRange(jt.name)) lo = std::max(lo, r->lower), hi = std::min(hi, r->upper);
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      throw InputError(fmt::format("{}: joint '{}' has no position limits (continuous) and the habitual workspace {} "
                                   "gives it no range; add slave: {{{}: {{range: [lo, hi]}}}} to a habitual file",
                                   slave.name(), jt.name, habitual.source.empty() ? "(none)" : habitual.source, jt.name));
    }
    const double margin = jointMargin(jt, o);
    lo += margin, hi -= margin;
    if (!(lo < hi)) {
      throw InputError(fmt::format("{}: joint '{}': no room inside its limits with a margin of {} {}", slave.name(), jt.name,
                                   margin, jointUnit(jt)));
    }
    lower[k] = lo, upper[k] = hi;
  }
  // Master ranges: habitual ranges inside the model's limits.
  std::vector<Knots> knots(static_cast<size_t>(nh));
  for (int j = 0; j < nh; ++j) {
    const JointRange r = habitualMasterRange(habitual, master, j);
    knots[static_cast<size_t>(j)] = {r.lower, r.upper, o.segments};
  }

  // Pairwise terms: (a, b) with a < b, on a grid of pair_segments per joint.
  const int K2 = o.pair_segments;
  std::vector<std::pair<int, int>> pairs;
  if (K2 > 0) {
    for (int a = 0; a < nh; ++a) {
      for (int b = a + 1; b < nh; ++b) pairs.emplace_back(a, b);
    }
  }
  const int np = static_cast<int>(pairs.size());
  std::vector<Knots> knots2(static_cast<size_t>(nh));
  for (int j = 0; j < nh; ++j) knots2[static_cast<size_t>(j)] = {knots[static_cast<size_t>(j)].lo, knots[static_cast<size_t>(j)].hi, std::max(K2, 1)};

  HumanFeatures human(master);
  const double human_reach = human.reach();
  double slave_reach = 0;
  {
    kinematics::Data d(slave);
    kinematics::forwardKinematics(slave, d, VectorXd::Zero(ns));
    const auto P = [&](const std::string& l) { return d.link_pose[static_cast<size_t>(slave.linkIndex(l))].p; };
    slave_reach = (P(prof.upper_arm_to) - P(prof.upper_arm_from)).norm() +
                  (P(prof.forearm_to) - P(prof.forearm_from)).norm() + (P(prof.tip_link) - P(prof.forearm_to)).norm();
  }
  double scale = o.scale > 0 ? o.scale : slave_reach / human_reach;  // auto: refined below
  TargetSolver solver(slave, prof, lower, upper, scale, human_reach, o);
  std::vector<Vector3d> centre_candidates;
  size_t centre_choice = 0;  // 0: the operator's centre from the shoulder, 1: the slave's mid-range tool
  Vector3d palm_centre = Vector3d::Zero();
  {
    // The paper's habitual workspaces matched: the centre of the operator's (mean palm over the
    // habitual ranges) goes to the centre of the slave's (its tool at the middle of its ranges).
    std::mt19937_64 pre(o.seed ^ 0x9e3779b97f4a7c15ULL);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    constexpr int kCentreSamples = 2000;
    std::vector<Vector3d> palms, tools;
    VectorXd q(nh), qr(ns);
    for (int n = 0; n < kCentreSamples; ++n) {
      for (int j = 0; j < nh; ++j) q[j] = knots[static_cast<size_t>(j)].lo + (knots[static_cast<size_t>(j)].hi - knots[static_cast<size_t>(j)].lo) * u01(pre);
      palms.push_back(human.pose(q).palm);
      for (int k = 0; k < ns; ++k) qr[k] = lower[k] + (upper[k] - lower[k]) * u01(pre);
      tools.push_back(solver.tool(qr));
    }
    const auto spread = [](const std::vector<Vector3d>& v, Vector3d& mean) {
      mean.setZero();
      for (const auto& x : v) mean += x;
      mean /= static_cast<double>(v.size());
      double s2 = 0;
      for (const auto& x : v) s2 += (x - mean).squaredNorm();
      return std::sqrt(s2 / static_cast<double>(v.size()));
    };
    Vector3d palm_mean, tool_mean;
    const double palm_spread = spread(palms, palm_mean), tool_spread = spread(tools, tool_mean);
    if (o.scale <= 0) scale = o.auto_scale * tool_spread / palm_spread;
    solver.setScale(scale);
    // The centre of the slave's workspace: where the operator's habitual centre lies from the
    // shoulder, scaled, from the slave's shoulder (the two frames are aligned, REP-103), so that
    // the slave works in front of itself whatever the midpoints of its joint ranges are.
    // The other candidate: the slave's tool with every joint at the middle of its ranges. The one
    // whose targets copy the scaled palm better (probe samples below) is taken.
    centre_candidates = {solver.shoulder() + scale * palm_mean, solver.tool(solver.neutral())};
    palm_centre = palm_mean;
  }
  solver.setReference(human.pose(VectorXd::Zero(nh)));

  // Samples and their targets. Every target is reached by continuation from the home pose (the
  // middle of the operator's habitual ranges and its target), in small steps each warm-started
  // from the last: the targets are one continuous function of the operator's pose, on the
  // branch (elbow up or down, wrist flips) the slave takes from home, as it would when teleoperated.
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int total = o.samples + o.test_samples;
  std::vector<VectorXd> qh(static_cast<size_t>(total)), qs(static_cast<size_t>(total));
  std::vector<MatrixXd> dq(static_cast<size_t>(o.samples));  // d target / d q^H per fit sample
  VectorXd home_h(nh);
  for (int j = 0; j < nh; ++j) home_h[j] = 0.5 * (knots[static_cast<size_t>(j)].lo + knots[static_cast<size_t>(j)].hi);
  const auto draw = [&](std::mt19937_64& g, VectorXd& q) {
    const bool natural = o.natural_share > 0 && uni(g) < o.natural_share;
    for (int j = 0; j < nh; ++j) {
      const Knots& kn = knots[static_cast<size_t>(j)];
      if (natural) {
        // Around home, a quarter of the range as standard deviation, kept inside the range.
        double x;
        do {
          x = home_h[j] + 0.25 * (kn.hi - kn.lo) * gauss(g);
        } while (x < kn.lo || x > kn.hi);
        q[j] = x;
      } else {
        q[j] = kn.lo + (kn.hi - kn.lo) * uni(g);
      }
    }
  };
  const auto reach = [&](const VectorXd& q_h, const VectorXd& from) {
    return continueFromHome(solver, human, home_h, q_h, from);
  };
  // Choose the slave's workspace centre by how well the targets copy the scaled palm there; the
  // chosen centre's home target is the start of every continuation below.
  VectorXd home_s;
  {
    double best = 1e300;
    Vector3d best_centre = centre_candidates.front();
    size_t index = 0;
    VectorXd q(nh);
    for (const Vector3d& c : centre_candidates) {
      solver.setCentres(palm_centre, c);
      const VectorXd home = solver.solve(human.pose(home_h), solver.neutral(), true);
      std::mt19937_64 probe(o.seed + 7);
      double err = 0;
      for (int n = 0; n < 200; ++n) {
        draw(probe, q);
        err += (solver.tool(reach(q, home)) - solver.goal(human.pose(q).palm)).squaredNorm();
      }
      if (err < best) best = err, best_centre = c, centre_choice = index, home_s = home;
      ++index;
    }
    solver.setCentres(palm_centre, best_centre);
  }
  // The samples first (the random numbers in their order), then their targets, in parallel.
  VectorXd walk(nh);
  for (int n = 0; n < total; ++n) {
    draw(rng, walk);
    qh[static_cast<size_t>(n)] = walk;
  }
  computeTargets(solver, human, home_h, home_s, knots, qh, o.samples, *o.derivative_weight > 0, synthesisThreads(o.threads),
                 o, qs, dq);

  // The fit. With the elbow condition, two sets of functions: one while the operator's elbow is
  // above the shoulder, one while it is below (state 0 / 1), joined continuously where the elbow
  // passes shoulder height. Parameters per state and slave joint i: a constant, then K knot
  // values per active master joint j.
  const int S = o.use_condition ? 2 : 1;
  const auto stateOf = [&](const VectorXd& q_h) { return S == 2 && human.elbowHeight(q_h) < 0 ? 1 : 0; };
  std::vector<int> state(static_cast<size_t>(total));
  for (int n = 0; n < total; ++n) state[static_cast<size_t>(n)] = stateOf(qh[static_cast<size_t>(n)]);
  // Points on the boundary (elbow at shoulder height), by bisection between samples on either side.
  std::vector<VectorXd> boundary;
  if (S == 2) {
    for (int n = 0; n + 1 < o.samples && boundary.size() < 400; ++n) {
      const VectorXd& a0 = qh[static_cast<size_t>(n)];
      for (int m = n + 1; m < std::min(o.samples, n + 40); ++m) {
        if (state[static_cast<size_t>(n)] == state[static_cast<size_t>(m)]) continue;
        VectorXd lo_q = a0, hi_q = qh[static_cast<size_t>(m)];
        const double h_lo = human.elbowHeight(lo_q);
        for (int it = 0; it < 50; ++it) {
          const VectorXd mid = 0.5 * (lo_q + hi_q);
          ((human.elbowHeight(mid) > 0) == (h_lo > 0) ? lo_q : hi_q) = mid;
        }
        boundary.push_back(0.5 * (lo_q + hi_q));
        break;
      }
    }
  }
  const int K = o.segments;
  std::vector<std::vector<std::vector<bool>>> active(
      static_cast<size_t>(S), std::vector<std::vector<bool>>(static_cast<size_t>(ns), std::vector<bool>(static_cast<size_t>(nh), true)));
  // [state][i][j] column of v_ij1, -1 when inactive; [state][i] column of the constant.
  std::vector<std::vector<std::vector<Eigen::Index>>> offset;
  std::vector<std::vector<Eigen::Index>> const_col(static_cast<size_t>(S), std::vector<Eigen::Index>(static_cast<size_t>(ns)));
  // [state][i][p] column of the pair's K2 x K2 values (row-major: a's knot, then b's), -1 when inactive.
  std::vector<std::vector<std::vector<bool>>> pair_active(
      static_cast<size_t>(S), std::vector<std::vector<bool>>(static_cast<size_t>(ns), std::vector<bool>(static_cast<size_t>(np), true)));
  std::vector<std::vector<std::vector<Eigen::Index>>> pair_offset;
  const auto hatsOf = [&](int j, double x, Eigen::Matrix<double, 1, 4>& w) {
    w.setZero();
    knots2[static_cast<size_t>(j)].weights(x, w, 0);
  };
  const auto slopesOf = [&](int j, double x, Eigen::Matrix<double, 1, 4>& w) {
    w.setZero();
    knots2[static_cast<size_t>(j)].slope(x, w, 0, 1.0);
  };
  VectorXd theta;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> jac(static_cast<size_t>(o.samples));
  for (int n = 0; n < o.samples; ++n) jac[static_cast<size_t>(n)] = solver.toolJacobian(qs[static_cast<size_t>(n)]) / solver.length();
  const double wt = std::sqrt(1.0 - *o.joint_weight), wj = std::sqrt(*o.joint_weight);
  Eigen::Matrix<double, 1, 4> wa, wb, sa;
  const auto fillValue = [&](const VectorXd& q_h, int st, MatrixXd& A) {
    A.setZero();
    for (int i = 0; i < ns; ++i) {
      A(i, const_col[static_cast<size_t>(st)][static_cast<size_t>(i)]) = 1.0;
      for (int j = 0; j < nh; ++j) {
        const Eigen::Index c = offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)];
        if (c >= 0) knots[static_cast<size_t>(j)].weights(q_h[j], A.row(i), c);
      }
      for (int p = 0; p < np; ++p) {
        const Eigen::Index c = pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)];
        if (c < 0) continue;
        hatsOf(pairs[static_cast<size_t>(p)].first, q_h[pairs[static_cast<size_t>(p)].first], wa);
        hatsOf(pairs[static_cast<size_t>(p)].second, q_h[pairs[static_cast<size_t>(p)].second], wb);
        for (int m = 0; m < K2; ++m) {
          for (int n = 0; n < K2; ++n) A(i, c + m * K2 + n) += wa[m] * wb[n];
        }
      }
    }
  };
  const auto evaluate = [&](const VectorXd& q_h, VectorXd& out) {
    MatrixXd A(ns, theta.size());
    fillValue(q_h, stateOf(q_h), A);
    out = A * theta;
  };

  // Start from the terms the drop passes would keep (predicted cheaply), so that usually one
  // exact pass confirms them instead of one pass per round of drops.
  if (S == 1 && o.predict_terms) {
    const FitLayout layout{ns, nh, K, K2, &knots, &knots2, &pairs};
    predictActiveTerms(layout, qh, qs, dq, jac, o.samples, o, active[0], pair_active[0]);
  }
  int exact_passes = 0;
  // Each pass that changes anything drops at least one pair, so this ends.
  for (int pass = 0;; ++pass) {
    ++exact_passes;
    offset.assign(static_cast<size_t>(S), std::vector<std::vector<Eigen::Index>>(
                                              static_cast<size_t>(ns), std::vector<Eigen::Index>(static_cast<size_t>(nh), -1)));
    pair_offset.assign(static_cast<size_t>(S), std::vector<std::vector<Eigen::Index>>(
                                                   static_cast<size_t>(ns), std::vector<Eigen::Index>(static_cast<size_t>(np), -1)));
    Eigen::Index cols = 0;
    for (int st = 0; st < S; ++st) {
      for (int i = 0; i < ns; ++i) {
        const_col[static_cast<size_t>(st)][static_cast<size_t>(i)] = cols++;
        for (int j = 0; j < nh; ++j) {
          if (active[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)]) {
            offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)] = cols;
            cols += K;
          }
        }
        for (int p = 0; p < np; ++p) {
          if (pair_active[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)]) {
            pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)] = cols;
            cols += K2 * K2;
          }
        }
      }
    }
    MatrixXd normal = MatrixXd::Zero(cols, cols);
    VectorXd rhs = VectorXd::Zero(cols);
    MatrixXd A(ns, cols), B(3 + ns, cols), G(ns, cols), Bd(3 + ns, cols);
    VectorXd y(3 + ns), yd(3 + ns);
    for (int n = 0; n < o.samples; ++n) {
      const int st = state[static_cast<size_t>(n)];
      fillValue(qh[static_cast<size_t>(n)], st, A);
      const auto& J = jac[static_cast<size_t>(n)];
      B.topRows(3) = wt * J * A;
      B.bottomRows(ns) = wj * A;
      y.head(3) = wt * J * qs[static_cast<size_t>(n)];
      y.tail(ns) = wj * qs[static_cast<size_t>(n)];
      normal.selfadjointView<Eigen::Lower>().rankUpdate(B.transpose());  // lower half: LDLT reads only it
      rhs.noalias() += B.transpose() * y;
      if (*o.derivative_weight > 0) {
        // The tool's response to each operator joint: J (dq^R/dq^H_j) against the target's.
        // Weighted by the joint's habitual range, so that every joint's full motion counts alike.
        const MatrixXd& D = dq[static_cast<size_t>(n)];
        for (int j = 0; j < nh; ++j) {
          const Knots& kn = knots[static_cast<size_t>(j)];
          const double w = std::sqrt(*o.derivative_weight) * (kn.hi - kn.lo);
          G.setZero();
          const VectorXd& x = qh[static_cast<size_t>(n)];
          for (int i = 0; i < ns; ++i) {
            const Eigen::Index c = offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)];
            if (c >= 0) kn.slope(x[j], G.row(i), c, 1.0);
            for (int p = 0; p < np; ++p) {
              const auto [a, b] = pairs[static_cast<size_t>(p)];
              const Eigen::Index cp = pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)];
              if (cp < 0 || (a != j && b != j)) continue;
              // d/dx_j of the bilinear term: the slope along j times the hat weights along the other.
              if (a == j) slopesOf(a, x[a], sa), hatsOf(b, x[b], wb);
              else hatsOf(a, x[a], sa), slopesOf(b, x[b], wb);
              for (int m = 0; m < K2; ++m) {
                for (int q = 0; q < K2; ++q) G(i, cp + m * K2 + q) += sa[m] * wb[q];
              }
            }
          }
          Bd.topRows(3) = w * wt * J * G;
          Bd.bottomRows(ns) = w * wj * G;
          yd.head(3) = w * wt * J * D.col(j);
          yd.tail(ns) = w * wj * D.col(j);
          normal.selfadjointView<Eigen::Lower>().rankUpdate(Bd.transpose());
          rhs.noalias() += Bd.transpose() * yd;
        }
      }
    }
    // Continuity across the condition: both states give the same slave pose on the boundary.
    if (S == 2 && !boundary.empty()) {
      MatrixXd A1(ns, cols);
      const double w_boundary = o.continuity_weight * static_cast<double>(o.samples) / static_cast<double>(boundary.size());
      for (const VectorXd& qb : boundary) {
        fillValue(qb, 0, A);
        fillValue(qb, 1, A1);
        const MatrixXd Dd = A - A1;
        normal.noalias() += w_boundary * Dd.transpose() * Dd;
      }
    }
    // Smoothness: second differences of the knot values (v_0 = 0), scaled to the sample count.
    const double lambda = o.smoothness * o.samples;
    for (int st = 0; st < S; ++st) {
      for (int i = 0; i < ns; ++i) {
        for (int j = 0; j < nh; ++j) {
          const Eigen::Index c = offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)];
          if (c < 0) continue;
          for (int m = 1; m < K; ++m) {  // v_{m+1} - 2 v_m + v_{m-1}
            Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(cols);
            r[c + m] += 1.0;
            r[c + m - 1] -= 2.0;
            if (m >= 2) r[c + m - 2] += 1.0;
            normal.noalias() += lambda * r.transpose() * r;
          }
        }
      }
    }
    normal.diagonal().array() += 1e-6 * o.samples;  // conditioning: knots no sample reaches
    for (int st = 0; st < S; ++st) {
      for (int i = 0; i < ns; ++i) {
        for (int p = 0; p < np; ++p) {
          const Eigen::Index c = pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)];
          if (c < 0) continue;
          for (int m = 0; m < K2 * K2; ++m) normal(c + m, c + m) += o.pair_ridge * o.samples;
        }
      }
    }
    theta = normal.ldlt().solve(rhs);
    // Drop master -> slave pairs whose effect stays small; stop when nothing changes.
    bool changed = false;
    for (int st = 0; st < S; ++st) {
      for (int i = 0; i < ns; ++i) {
        for (int j = 0; j < nh; ++j) {
          const Eigen::Index c = offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)];
          if (c < 0) continue;
          double lo = 0, hi = 0;
          for (int m = 0; m < K; ++m) lo = std::min(lo, theta[c + m]), hi = std::max(hi, theta[c + m]);
          if (hi - lo < o.min_contribution) {
            active[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)] = false;
            changed = true;
          }
        }
        for (int p = 0; p < np; ++p) {
          const Eigen::Index c = pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)];
          if (c < 0) continue;
          double lo = 0, hi = 0;
          for (int m = 0; m < K2 * K2; ++m) lo = std::min(lo, theta[c + m]), hi = std::max(hi, theta[c + m]);
          if (hi - lo < o.pair_min_contribution) {
            pair_active[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)] = false;
            changed = true;
          }
        }
      }
    }
    // The bound is the most passes there can be (each drops a term); the fit usually converges
    // long before it, and then says it is done ("fit 2/2", not "fit 2/168" and silence).
    if (o.progress) o.progress("fit", pass + 1, changed ? S * ns * (nh + np) : pass + 1);
    if (!changed) break;
  }

  SynthesisResult res;
  res.fit_passes = exact_passes;
  if (o.keep_samples) {
    res.sample_master.assign(qh.begin(), qh.begin() + o.samples);
    res.sample_slave.assign(qs.begin(), qs.begin() + o.samples);
  }
  for (const auto& path : o.probe_paths) {
    std::vector<VectorXd>& out_path = res.probe_targets.emplace_back();
    VectorXd w;
    for (const VectorXd& q_h : path) {
      if (q_h.size() != nh) throw InputError(fmt::format("probe pose: {} angles, the operator has {}", q_h.size(), nh));
      w = out_path.empty() ? reach(q_h, home_s) : solver.solveLocal(human.pose(q_h), w);
      out_path.push_back(w);
    }
  }
  res.scale = scale;
  res.samples = o.samples;
  for (int k = 0; k < ns; ++k) res.slave_joints.push_back(slave.coordinateName(k));
  // Held-out residuals.
  res.residual_rms.assign(static_cast<size_t>(ns), 0.0);
  res.residual_max.assign(static_cast<size_t>(ns), 0.0);
  double tool_sq = 0, target_sq = 0;
  VectorXd out;
  for (int n = o.samples; n < total; ++n) {
    evaluate(qh[static_cast<size_t>(n)], out);
    const VectorXd& target = qs[static_cast<size_t>(n)];
    for (int i = 0; i < ns; ++i) {
      const double e = std::abs(out[i] - target[i]);
      res.residual_rms[static_cast<size_t>(i)] += e * e;
      res.residual_max[static_cast<size_t>(i)] = std::max(res.residual_max[static_cast<size_t>(i)], e);
    }
    const Vector3d t_target = solver.tool(target);
    tool_sq += (solver.tool(out.cwiseMax(lower).cwiseMin(upper)) - t_target).squaredNorm();
    target_sq += (t_target - solver.goal(human.pose(qh[static_cast<size_t>(n)]).palm)).squaredNorm();
  }
  for (double& r : res.residual_rms) r = std::sqrt(r / o.test_samples);
  res.tool_error_rms = std::sqrt(tool_sq / o.test_samples);
  res.target_tool_error_rms = std::sqrt(target_sq / o.test_samples);

  // The YAML.
  std::string y;
  y += fmt::format("# Synthesised by `teleomap synthesize {}` (docs/mapping.md, \"Table synthesis\"): Eq. 1 rows\n", slave.name());
  y += "# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate\n";
  y += "# rather than edit by hand. Angles in rad.\n";
  y += jointUnitsHeader(slave);
  y += fmt::format("name: {}_synth\nmaster_model: {}\nslave_model: {}\n", slave.name(), "human_right_arm", slave.name());
  y += fmt::format("synthesis: {{samples: {}, seed: {}, segments: {}, natural: {}, scale: {:.4f}, centre: {}, "
                   "pair_segments: {}, posture_weight: {}, orientation_weight: {}, joint_weight: {}, derivative_weight: {}, "
                   "limit_margin: {}, {}tip: {}, habitual: {}}}\n",
                   o.samples, o.seed, K, o.natural_share, scale, centre_choice == 0 ? "shoulder" : "mid_range", K2,
                   *o.posture_weight, *o.orientation_weight, *o.joint_weight, *o.derivative_weight, o.limit_margin,
                   hasPrismatic(slave) ? fmt::format("prismatic_margin: {}, ", o.prismatic_margin) : std::string(),
                   prof.tip_link, habitual.name);
  y += "slave_offset:\n";
  for (int i = 0; i < ns; ++i) {
    y += fmt::format("  {}: {}\n", slave.coordinateName(i), num(theta[const_col[0][static_cast<size_t>(i)]]));
  }
  if (S == 2) y += fmt::format("condition: {{elbow_link: elbow_link, shoulder_link: shoulder, hysteresis: 0.02}}\n");
  y += "rows:\n";
  for (int st = 0; st < S; ++st) {
    const char* cond = S == 1 ? "" : (st == 0 ? ", condition: elbow_above_shoulder" : ", condition: elbow_below_shoulder");
    for (int i = 0; i < ns; ++i) {
      // The second state's constant goes into the d of its first active master joint's segments.
      double shift = st == 0 ? 0.0 : theta[const_col[1][static_cast<size_t>(i)]] - theta[const_col[0][static_cast<size_t>(i)]];
      for (int j = 0; j < nh; ++j) {
        const Eigen::Index c = offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(j)];
        if (c < 0) continue;
        const Knots& kn = knots[static_cast<size_t>(j)];
        for (int m = 0; m < K; ++m) {
          const double v0 = m == 0 ? 0.0 : theta[c + m - 1];
          const double v1 = theta[c + m];
          const std::string a0 = num(kn.at(m)), b0 = num(kn.at(m + 1));
          const double k = (v1 - v0) / (std::stod(b0) - std::stod(a0));
          y += fmt::format("  - {{motion: \"{} -> {}\", master: {}, slave: {}, k: {}, d: {}, q0: {}, range: [{}, {}]{}}}\n",
                           master.coordinateName(j), slave.coordinateName(i), master.coordinateName(j),
                           slave.coordinateName(i), num(k), num(v0 + shift), a0, a0, b0, cond);
          ++res.rows;
        }
        shift = 0.0;
      }
      for (int p = 0; p < np; ++p) {
        const Eigen::Index c = pair_offset[static_cast<size_t>(st)][static_cast<size_t>(i)][static_cast<size_t>(p)];
        if (c < 0) continue;
        const auto [a, b] = pairs[static_cast<size_t>(p)];
        const Knots& ka = knots2[static_cast<size_t>(a)];
        const Knots& kb = knots2[static_cast<size_t>(b)];
        // value at (a's knot m, b's knot n), m, n = 1..K2; 0 on the lower knot of either.
        const auto v = [&](int m, int n) { return m == 0 || n == 0 ? 0.0 : theta[c + (m - 1) * K2 + (n - 1)]; };
        for (int nb = 1; nb <= K2; ++nb) {
          const std::string hat = fmt::format("[{}, {}, {}]", num(kb.at(nb - 1)), num(kb.at(nb)), num(kb.at(std::min(nb + 1, K2))));
          for (int m = 0; m < K2; ++m) {
            const std::string a0 = num(ka.at(m)), b0 = num(ka.at(m + 1));
            const double k = (v(m + 1, nb) - v(m, nb)) / (std::stod(b0) - std::stod(a0));
            y += fmt::format("  - {{motion: \"{} x {} -> {}\", master: {}, slave: {}, k: {}, d: {}, q0: {}, range: [{}, {}], "
                             "weight: {{master: {}, hat: {}}}{}}}\n",
                             master.coordinateName(a), master.coordinateName(b), slave.coordinateName(i), master.coordinateName(a),
                             slave.coordinateName(i), num(k), num(v(m, nb)), a0, a0, b0, master.coordinateName(b), hat, cond);
            ++res.rows;
          }
        }
      }
      if (shift != 0.0) {
        // No active pair in this state: its constant still needs a row (on the first master joint).
        const Knots& kn = knots[0];
        for (int m = 0; m < K; ++m) {
          const std::string a0 = num(kn.at(m)), b0 = num(kn.at(m + 1));
          y += fmt::format("  - {{motion: \"constant\", master: {}, slave: {}, k: 0, d: {}, q0: {}, range: [{}, {}]{}}}\n",
                           master.coordinateName(0), slave.coordinateName(i), num(shift), a0, a0, b0, cond);
          ++res.rows;
        }
      }
    }
  }
  if (res.rows == 0) throw InputError(fmt::format("{}: the fit left no rows (min contribution {} rad too large?)", slave.name(), o.min_contribution));
  if (o.tool_goal_share > 0.0) {
    const MappingTable rows = loadMappingTableFromString(y, slave.name() + "_synth", slave, &master);
    ToolGoalFitOptions go;
    go.share = o.tool_goal_share;
    go.seed = o.seed;
    const std::string goal = toolGoalYaml(fitToolGoal(rows, master, slave, &habitual, prof.tip_link, go));
    y.insert(y.find("\nrows:\n") + 1, goal);
  }
  res.yaml = y;
  return res;
}

}  // namespace teleomap::mapping
