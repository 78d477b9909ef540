#include "teleomap/mapping/mapping_table.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "../core/yaml_text.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace teleomap::mapping {

const char* toString(Condition c) {
  switch (c) {
    case Condition::ElbowAboveShoulder: return "elbow_above_shoulder";
    case Condition::ElbowBelowShoulder: return "elbow_below_shoulder";
    default: return "none";
  }
}

bool MappingTable::usesElbowCondition() const {
  return std::any_of(rows.begin(), rows.end(),
                     [](const MappingRow& r) { return r.condition != Condition::None; });
}

double MappingTable::maxDiscontinuity() const {
  double m = 0.0;
  for (const auto& d : discontinuities) m = std::max(m, d.size);
  return m;
}

double MappingTable::coverageLower(int master) const {
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& r : rows) {
    if (r.master != master) continue;
    if (!r.has_range) return -std::numeric_limits<double>::infinity();
    lo = std::min(lo, r.range_lower);
  }
  return std::isfinite(lo) ? lo : -std::numeric_limits<double>::infinity();
}

double MappingTable::coverageUpper(int master) const {
  double hi = -std::numeric_limits<double>::infinity();
  for (const auto& r : rows) {
    if (r.master != master) continue;
    if (!r.has_range) return std::numeric_limits<double>::infinity();
    hi = std::max(hi, r.range_upper);
  }
  return std::isfinite(hi) ? hi : std::numeric_limits<double>::infinity();
}

bool parseAngle(const std::string& raw, double& value) {
  std::string t;
  for (char ch : raw) {
    if (ch != ' ' && ch != '\t') t.push_back(ch);
  }
  if (t.empty()) return false;
  std::string lower = t;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == ".nan" || lower == "nan") {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (lower == ".inf" || lower == "+.inf" || lower == "inf") {
    value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (lower == "-.inf" || lower == "-inf") {
    value = -std::numeric_limits<double>::infinity();
    return true;
  }
  double sign = 1.0;
  if (t[0] == '-' || t[0] == '+') {
    if (t[0] == '-') sign = -1.0;
    t.erase(0, 1);
  }
  const auto number = [](const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
  };
  const auto pi_pos = t.find("pi");
  if (pi_pos == std::string::npos) {
    double v = 0.0;
    if (!number(t, v)) return false;
    value = sign * v;
    return true;
  }
  // [N*]pi[/M]
  double factor = 1.0;
  if (pi_pos > 0) {
    if (t[pi_pos - 1] != '*' || !number(t.substr(0, pi_pos - 1), factor)) return false;
  }
  double divisor = 1.0;
  const std::string rest = t.substr(pi_pos + 2);
  if (!rest.empty()) {
    if (rest[0] != '/' || !number(rest.substr(1), divisor) || divisor == 0.0) return false;
  }
  value = sign * factor * M_PI / divisor;
  return true;
}

namespace {

struct Ctx {
  std::string source;
  std::string where(const YAML::Node& n) const {
    return n.Mark().line >= 0 ? fmt::format("{}:{}", source, n.Mark().line + 1) : source;
  }
};

double angleOf(const Ctx& ctx, const YAML::Node& n, const std::string& what) {
  double v = 0.0;
  if (!n.IsScalar() || !parseAngle(n.Scalar(), v)) {
    throw InputError(fmt::format("{}: {} must be a number (or N*pi/M), got '{}'", ctx.where(n), what,
                                 n.IsScalar() ? n.Scalar() : std::string("a non-scalar")));
  }
  if (!std::isfinite(v)) {
    throw InputError(fmt::format("{}: {} is not finite ({})", ctx.where(n), what, n.Scalar()));
  }
  return v;
}

int jointOf(const Ctx& ctx, const YAML::Node& n, const std::vector<std::string>& names,
            const std::string& what, const std::string& row) {
  if (!n || !n.IsScalar()) {
    throw InputError(fmt::format("{}: {}: {} joint missing (a 1-based number or a joint name)",
                                 ctx.where(n), row, what));

  }
  const std::string s = n.Scalar();
  std::string known;
  for (size_t i = 0; i < names.size(); ++i) known += fmt::format("{}{}={}", i ? ", " : "", i + 1, names[i]);
  char* end = nullptr;
  const long idx = std::strtol(s.c_str(), &end, 10);
  if (!s.empty() && end == s.c_str() + s.size()) {
    if (idx < 1 || idx > static_cast<long>(names.size())) {
      throw InputError(fmt::format("{}: {}: {} joint {} does not exist (the {} model has {}: {})",
                                   ctx.where(n), row, what, s, what, names.size(), known));
    }
    return static_cast<int>(idx - 1);
  }
  const auto it = std::find(names.begin(), names.end(), s);
  if (it == names.end()) {
    throw InputError(fmt::format("{}: {}: unknown {} joint '{}' (known: {})", ctx.where(n), row, what, s, known));
  }
  return static_cast<int>(it - names.begin());
}

std::vector<std::string> coordinateNames(const kinematics::Model& m) {
  std::vector<std::string> names;
  for (int k = 0; k < m.nq(); ++k) names.push_back(m.coordinateName(k));
  return names;
}

Condition parseCondition(const Ctx& ctx, const YAML::Node& n) {
  std::string s = yamlScalar(n, ctx.source, "condition");  // a list or a mapping is no condition
  std::replace(s.begin(), s.end(), ' ', '_');
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (s == "elbow_above_shoulder") return Condition::ElbowAboveShoulder;
  if (s == "elbow_below_shoulder") return Condition::ElbowBelowShoulder;
  if (s.empty() || s == "none") return Condition::None;
  throw InputError(fmt::format("{}: unknown condition '{}' (known: elbow_above_shoulder, "
                               "elbow_below_shoulder; a master range goes in 'range: [lo, hi]')",
                               ctx.where(n), n.Scalar()));
}

bool compatible(Condition row, Condition state) {
  return row == Condition::None || state == Condition::None || row == state;
}

// Eq. 1 summed over the rows active in a condition state, at master angles q.
double rowsAt(const MappingTable& t, const Eigen::VectorXd& q, Condition state, int slave) {
  double v = 0.0;
  for (const MappingRow& r : t.rows) {
    if (r.slave != slave || !compatible(r.condition, state)) continue;
    const double x = q[r.master];
    if (r.has_range && !(x >= r.range_lower && x <= r.range_upper)) continue;
    v += rowWeight(r, q.data()) * (r.k * (x - r.q0) + r.d);
  }
  return v;
}

// Continuity across the elbow condition: on points where the operator's elbow passes shoulder
// height (found by bisection between seeded random poses inside the table's coverage and the
// master's limits), the rows of both states must agree. A jump there is a warning with its size
// (Table 1 itself has one: with the upper arm straight sideways the elbow stays at shoulder
// height whatever q1, and q1 switches from the slave shoulder to the slave elbow).
void checkConditionContinuity(MappingTable& t, const kinematics::Model& master) {
  if (!t.usesElbowCondition()) return;
  const int elbow = master.linkIndex(t.condition.elbow_link);
  const int shoulder = master.linkIndex(t.condition.shoulder_link);
  if (elbow < 0 || shoulder < 0 || master.nq() != t.masterNq()) return;  // the mapper reports these
  kinematics::Data d(master);
  const auto height = [&](const Eigen::VectorXd& q) {
    kinematics::forwardKinematics(master, d, q);
    return d.link_pose[static_cast<size_t>(elbow)].p.z() - d.link_pose[static_cast<size_t>(shoulder)].p.z();
  };
  Eigen::VectorXd lo = master.lowerLimits(), hi = master.upperLimits();
  for (int j = 0; j < t.masterNq(); ++j) {
    lo[j] = std::max({lo[j], t.coverageLower(j), -M_PI});
    hi[j] = std::min({hi[j], t.coverageUpper(j), M_PI});
  }
  std::mt19937_64 rng(20181);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto sample = [&] {
    Eigen::VectorXd q(t.masterNq());
    for (int j = 0; j < t.masterNq(); ++j) q[j] = lo[j] + (hi[j] - lo[j]) * u(rng);
    return q;
  };
  double worst = 0.0;
  int worst_slave = 0;
  Eigen::VectorXd worst_q;
  for (int n = 0; n < 400; ++n) {
    Eigen::VectorXd a = sample(), b = sample();
    const double ha = height(a);
    if ((ha > 0) == (height(b) > 0)) continue;
    for (int it = 0; it < 50; ++it) {
      const Eigen::VectorXd m = 0.5 * (a + b);
      ((height(m) > 0) == (ha > 0) ? a : b) = m;
    }
    const Eigen::VectorXd q = 0.5 * (a + b);
    for (int i = 0; i < t.slaveNq(); ++i) {
      const double jump = std::abs(rowsAt(t, q, Condition::ElbowAboveShoulder, i) - rowsAt(t, q, Condition::ElbowBelowShoulder, i));
      if (jump > worst) worst = jump, worst_slave = i, worst_q = q;
    }
  }
  t.max_condition_jump = worst;
  if (worst > 1e-6) {
    std::string pose;
    for (Eigen::Index j = 0; j < worst_q.size(); ++j) pose += fmt::format("{}{:.3f}", j ? ", " : "", worst_q[j]);
    t.warnings.push_back(fmt::format(
        "{}: jump of up to {:.3g} rad on slave joint {} ({}) where the elbow passes shoulder height (elbow "
        "condition), e.g. at master angles [{}]; the mapper's hysteresis keeps it from chattering there",
        t.source, worst, worst_slave + 1, t.slave_joints[static_cast<size_t>(worst_slave)], pose));
  }
}

// Segments of one master joint must tile its covered range: no overlaps, no gaps.
void validateSegments(MappingTable& t) {
  constexpr double kTol = 1e-12;
  // Where two segments meet: a jump above 1e-6 rad (a table printed with fewer digits) is a
  // warning with its size, above 0.01 rad (0.57 deg, a visible jerk of the slave) an error.
  constexpr double kWarnSegmentJump = 1e-6;
  constexpr double kMaxSegmentJump = 0.01;
  // Rows with one weight (or none) form one piecewise function of their master joint: its
  // segments tile the range; rows with another weight are another function.
  std::vector<const MappingRow*> weight_groups;  // one representative per distinct weight
  for (const auto& r : t.rows) {
    if (std::none_of(weight_groups.begin(), weight_groups.end(), [&](const MappingRow* g) { return sameWeight(*g, r); })) {
      weight_groups.push_back(&r);
    }
  }
  for (const MappingRow* group : weight_groups) {
    for (int j = 0; j < t.masterNq(); ++j) {
      std::vector<const MappingRow*> ranged;
      const MappingRow* unranged = nullptr;
      for (const auto& r : t.rows) {
        if (r.master != j || !sameWeight(r, *group)) continue;
        (r.has_range ? ranged.push_back(&r) : void(unranged = &r));
      }
      if (ranged.empty()) continue;
      if (unranged != nullptr) {
        throw InputError(fmt::format(
            "{}: master joint {} ({}) mixes rows with a range (row {}) and without (row {}); give every "
            "row of a piecewise joint its segment",
            t.source, j + 1, t.master_joints[static_cast<size_t>(j)], ranged.front()->source_row,
            unranged->source_row));
      }
      // Distinct segments, sorted.
      struct Seg { double lo, hi; int row; };
      std::vector<Seg> segs;
      for (const auto* r : ranged) {
        const bool same = std::any_of(segs.begin(), segs.end(), [&](const Seg& s) {
          return std::abs(s.lo - r->range_lower) < kTol && std::abs(s.hi - r->range_upper) < kTol;
        });
        if (!same) segs.push_back({r->range_lower, r->range_upper, r->source_row});
      }
      std::sort(segs.begin(), segs.end(), [](const Seg& a, const Seg& b) { return a.lo < b.lo; });
      for (size_t s = 1; s < segs.size(); ++s) {
        const Seg& a = segs[s - 1];
        const Seg& b = segs[s];
        if (b.lo < a.hi - kTol) {
          throw InputError(fmt::format(
              "{}: master joint {} ({}): segment [{:.6g}, {:.6g}] (row {}) overlaps [{:.6g}, {:.6g}] "
              "(row {})", t.source, j + 1, t.master_joints[static_cast<size_t>(j)], b.lo, b.hi, b.row,
              a.lo, a.hi, a.row));
        }
        if (b.lo > a.hi + kTol) {
          throw InputError(fmt::format(
              "{}: master joint {} ({}): gap between segment [{:.6g}, {:.6g}] (row {}) and "
              "[{:.6g}, {:.6g}] (row {})", t.source, j + 1, t.master_joints[static_cast<size_t>(j)],
              a.lo, a.hi, a.row, b.lo, b.hi, b.row));
        }
        // Continuity at the boundary, per slave joint and condition state.
        const double at = a.hi;
        const bool cond = std::any_of(ranged.begin(), ranged.end(),
                                      [](const MappingRow* r) { return r->condition != Condition::None; });
        const std::vector<Condition> states =
            cond ? std::vector<Condition>{Condition::ElbowAboveShoulder, Condition::ElbowBelowShoulder}
                 : std::vector<Condition>{Condition::None};
        for (Condition state : states) {
          for (int i = 0; i < t.slaveNq(); ++i) {
            double left = 0.0, right = 0.0;
            std::vector<int> rows_involved;
            for (const auto* r : ranged) {
              if (r->slave != i || !compatible(r->condition, state)) continue;
              const double v = r->k * (at - r->q0) + r->d;
              if (std::abs(r->range_upper - a.hi) < kTol && std::abs(r->range_lower - a.lo) < kTol) {
                left += v;
                rows_involved.push_back(r->source_row);
              } else if (std::abs(r->range_lower - b.lo) < kTol && std::abs(r->range_upper - b.hi) < kTol) {
                right += v;
                rows_involved.push_back(r->source_row);
              }
            }
            const double jump = std::abs(right - left);
            if (jump > kMaxSegmentJump) {
              throw InputError(fmt::format(
                  "{}: jump of {:.3g} rad on slave joint {} ({}) where segments of master joint {} ({}) meet at "
                  "{:.6g} rad{}; at most {} rad is accepted (a warning), make the segments meet",
                  t.source, jump, i + 1, t.slave_joints[static_cast<size_t>(i)], j + 1,
                  t.master_joints[static_cast<size_t>(j)], at,
                  state == Condition::None ? "" : fmt::format(", with {}", toString(state)), kMaxSegmentJump));
            }
            if (jump > kWarnSegmentJump) {
              t.discontinuities.push_back({j, i, at, jump, state});
              std::string rows_text;
              for (int rr : rows_involved) rows_text += fmt::format("{}{}", rows_text.empty() ? "" : ", ", rr);
              t.warnings.push_back(fmt::format(
                  "{}: discontinuity of {:.3g} rad on slave joint {} ({}) where segments of master joint "
                  "{} ({}) meet at {:.6g} rad (rows {}){}",
                  t.source, jump, i + 1, t.slave_joints[static_cast<size_t>(i)], j + 1,
                  t.master_joints[static_cast<size_t>(j)], at, rows_text,
                  state == Condition::None ? "" : fmt::format(", with {}", toString(state))));
            }
          }
        }
      }
    }
  }
}

}  // namespace

MappingTable loadMappingTableFromString(const std::string& yaml, const std::string& source_name,
                                        const kinematics::Model& slave,
                                        const kinematics::Model* master) {
  Ctx ctx{source_name};
  YAML::Node root = parseYamlText(yaml, source_name);
  if (!root.IsMap()) throw InputError(source_name + ": a mapping table must be a YAML map with 'rows'");
  MappingTable t;
  t.source = source_name;
  // Unknown keys are errors: a typo such as `slave_ofset:` must not silently drop an offset.
  for (const auto& kv : root) {
    static const char* known[] = {"name", "description", "master_model", "slave_model", "condition",
                                  "slave_offset", "adjust", "rows", "synthesis", "tool_goal"};
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; })) {
      throw InputError(fmt::format("{}: unknown key '{}' (known: name, description, master_model, slave_model, "
                                   "condition, slave_offset, adjust, rows, synthesis, tool_goal)", ctx.where(kv.first), key));
    }
  }
  // yamlScalar names the line and the key of a list or a mapping where a name belongs.
  const auto text = [&](const YAML::Node& n, const std::string& key) { return yamlScalar(n, source_name, key); };
  t.name = root["name"] ? text(root["name"], "name") : std::string();
  if (root["master_model"]) t.master_model = text(root["master_model"], "master_model");
  if (root["slave_model"] && text(root["slave_model"], "slave_model") != slave.name()) {
    t.warnings.push_back(fmt::format("{}: table written for slave '{}', used with '{}'", source_name,
                                     root["slave_model"].Scalar(), slave.name()));
  }
  if (const YAML::Node c = root["condition"]) {
    yamlRequireMap(c, source_name, "condition", "elbow_link, shoulder_link, hysteresis");
    for (const auto& kv : c) {
      const std::string key = kv.first.Scalar();
      if (key != "elbow_link" && key != "shoulder_link" && key != "hysteresis") {
        throw InputError(fmt::format("{}: unknown key 'condition.{}' (known: elbow_link, shoulder_link, hysteresis)",
                                     ctx.where(kv.first), key));
      }
    }
    if (c["elbow_link"]) t.condition.elbow_link = text(c["elbow_link"], "condition.elbow_link");
    if (c["shoulder_link"]) t.condition.shoulder_link = text(c["shoulder_link"], "condition.shoulder_link");
    if (c["hysteresis"]) {
      t.condition.hysteresis = angleOf(ctx, c["hysteresis"], "condition.hysteresis");
      if (t.condition.hysteresis < 0) {
        throw InputError(fmt::format("{}: condition.hysteresis must be >= 0 [m]", ctx.where(c["hysteresis"])));
      }
    }
  }
  std::optional<kinematics::Model> loaded_master;
  if (master == nullptr) {
    loaded_master = kinematics::loadUrdfModel(kinematics::resolveRobot(t.master_model));
    master = &*loaded_master;
  }
  t.master_joints = coordinateNames(*master);
  t.slave_joints = coordinateNames(slave);
  t.slave_offset.assign(t.slave_joints.size(), 0.0);
  if (const YAML::Node off = root["slave_offset"]) {
    if (!off.IsMap()) throw InputError(fmt::format("{}: slave_offset must map slave joints to angles [rad]", ctx.where(off)));
    for (const auto& kv : off) {
      const int i = jointOf(ctx, kv.first, t.slave_joints, "slave", "slave_offset");
      t.slave_offset[static_cast<size_t>(i)] = angleOf(ctx, kv.second, "slave_offset." + kv.first.Scalar());
    }
  }

  t.adjust.assign(t.slave_joints.size(), SlaveAdjust{});
  if (const YAML::Node adj = root["adjust"]) {
    // adjust: {JOINT: {sign: -1, gain: 1.2, offset: 0.1, range: [lo, hi]}}: the engineer's layer.
    if (!adj.IsMap()) throw InputError(fmt::format("{}: adjust must map slave joints to {{sign, gain, offset, range}}", ctx.where(adj)));
    for (const auto& kv : adj) {
      const int i = jointOf(ctx, kv.first, t.slave_joints, "slave", "adjust");
      const std::string what = "adjust." + kv.first.Scalar();
      const YAML::Node& a = kv.second;
      if (!a.IsMap()) throw InputError(fmt::format("{}: {} must be a map {{sign, gain, offset, range}}", ctx.where(a), what));
      SlaveAdjust& out = t.adjust[static_cast<size_t>(i)];
      for (const auto& e : a) {
        const std::string key = e.first.IsScalar() ? e.first.Scalar() : std::string("(not a name)");
        if (key == "sign") {
          out.sign = angleOf(ctx, e.second, what + ".sign");
          if (out.sign != 1.0 && out.sign != -1.0) {
            throw InputError(fmt::format("{}: {}.sign must be 1 or -1, got {}", ctx.where(e.second), what, out.sign));
          }
        } else if (key == "gain") {
          out.gain = angleOf(ctx, e.second, what + ".gain");
          if (!(out.gain > 0.0) || out.gain > 100.0) {
            throw InputError(fmt::format("{}: {}.gain must be in (0, 100], got {}", ctx.where(e.second), what, out.gain));
          }
        } else if (key == "offset") {
          out.offset = angleOf(ctx, e.second, what + ".offset");
        } else if (key == "range") {
          if (!e.second.IsSequence() || e.second.size() != 2) {
            throw InputError(fmt::format("{}: {}.range must be [lower, upper]", ctx.where(e.second), what));
          }
          out.has_range = true;
          out.range_lower = angleOf(ctx, e.second[0], what + ".range lower");
          out.range_upper = angleOf(ctx, e.second[1], what + ".range upper");
          const kinematics::Joint& jt = slave.joint(slave.jointOfCoordinate(i));
          if (!(out.range_lower < out.range_upper)) {
            throw InputError(fmt::format("{}: {}.range [{}, {}] is empty or reversed", ctx.where(e.second), what,
                                         out.range_lower, out.range_upper));
          }
          if (jt.limits.has_position_limits && (out.range_lower < jt.limits.lower || out.range_upper > jt.limits.upper)) {
            throw InputError(fmt::format("{}: {}.range [{}, {}] leaves the joint's limits [{}, {}] of {}", ctx.where(e.second),
                                         what, out.range_lower, out.range_upper, jt.limits.lower, jt.limits.upper, slave.name()));
          }
        } else {
          throw InputError(fmt::format("{}: unknown key '{}.{}' (known: sign, gain, offset, range)", ctx.where(e.first), what, key));
        }
      }
    }
  }

  if (const YAML::Node g = root["tool_goal"]) {
    yamlRequireMap(g, source_name, "tool_goal", "link, scale, offset, palm, shoulder");
    ToolGoal& tg = t.tool_goal;
    tg.enabled = true;
    for (const auto& kv : g) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
      if (key == "link") {
        tg.link = text(kv.second, "tool_goal.link");
      } else if (key == "palm") {
        tg.palm = text(kv.second, "tool_goal.palm");
      } else if (key == "shoulder") {
        tg.shoulder = text(kv.second, "tool_goal.shoulder");
      } else if (key == "scale") {
        tg.scale = angleOf(ctx, kv.second, "tool_goal.scale");
        if (!(tg.scale > 0.0) || tg.scale > 100.0) {
          throw InputError(fmt::format("{}: tool_goal.scale must be in (0, 100], got {}", ctx.where(kv.second), tg.scale));
        }
      } else if (key == "offset") {
        if (!kv.second.IsSequence() || kv.second.size() != 3) {
          throw InputError(fmt::format("{}: tool_goal.offset must be [x, y, z] [m]", ctx.where(kv.second)));
        }
        for (int k = 0; k < 3; ++k) {
          tg.offset[k] = angleOf(ctx, kv.second[static_cast<size_t>(k)], fmt::format("tool_goal.offset[{}]", k));
        }
      } else {
        throw InputError(fmt::format("{}: unknown key 'tool_goal.{}' (known: link, scale, offset, palm, shoulder)",
                                     ctx.where(kv.first), key));
      }
    }
    if (tg.link.empty()) throw InputError(fmt::format("{}: tool_goal needs a link (the slave's tool)", ctx.where(g)));
    if (slave.linkIndex(tg.link) < 0) {
      throw InputError(fmt::format("{}: tool_goal.link '{}' is not a link of {}", ctx.where(g["link"]), tg.link, slave.name()));
    }
    for (const auto& [key, name] : {std::pair{"palm", tg.palm}, {"shoulder", tg.shoulder}}) {
      if (master->linkIndex(name) < 0) {
        throw InputError(fmt::format("{}: tool_goal.{} '{}' is not a link of the master model {}", ctx.where(g), key, name,
                                     master->name()));
      }
    }
  }

  const YAML::Node rows = root["rows"];
  if (!rows || !rows.IsSequence() || rows.size() == 0) {
    throw InputError(source_name + ": 'rows' must be a non-empty list of table rows");
  }
  int n = 0;
  for (const YAML::Node& row : rows) {
    ++n;
    const std::string at = fmt::format("{} row {}", ctx.where(row), n);
    if (!row.IsMap()) throw InputError(at + ": a row must be a map {master, slave, k, d, q0, ...}");
    for (const auto& kv : row) {
      const std::string key = kv.first.Scalar();
      static const char* known[] = {"motion", "master", "slave", "k", "d", "q0", "condition", "range", "weight"};
      if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; })) {
        throw InputError(fmt::format("{}: unknown key '{}' (known: motion, master, slave, k, d, q0, "
                                     "condition, range, weight)", at, key));
      }
    }
    MappingRow r;
    r.source_row = n;
    r.source_line = row.Mark().line + 1;
    try {
      r.motion = row["motion"] ? yamlScalar(row["motion"], source_name, fmt::format("row {} motion", n)) : std::string();
      const auto need = [&](const char* key) {
        if (!row[key]) throw InputError(fmt::format("{}: missing '{}'", at, key));
        return row[key];
      };
      r.master = jointOf(ctx, need("master"), t.master_joints, "master", fmt::format("row {}", n));
      r.slave = jointOf(ctx, need("slave"), t.slave_joints, "slave", fmt::format("row {}", n));
      r.k = angleOf(ctx, need("k"), fmt::format("row {} k", n));
      r.d = row["d"] ? angleOf(ctx, row["d"], fmt::format("row {} d", n)) : 0.0;
      r.q0 = row["q0"] ? angleOf(ctx, row["q0"], fmt::format("row {} q0", n)) : 0.0;
      if (row["condition"]) r.condition = parseCondition(ctx, row["condition"]);
      if (const YAML::Node range = row["range"]) {
        if (!range.IsSequence() || range.size() != 2) {
          throw InputError(fmt::format("{}: range must be [lower, upper] in rad", at));
        }
        r.has_range = true;
        r.range_lower = angleOf(ctx, range[0], fmt::format("row {} range lower", n));
        r.range_upper = angleOf(ctx, range[1], fmt::format("row {} range upper", n));
        if (!(r.range_lower < r.range_upper)) {
          throw InputError(fmt::format("{}: empty or reversed range [{}, {}]", at, r.range_lower, r.range_upper));
        }
      }
      if (const YAML::Node w = row["weight"]) {
        // weight: {master: JOINT, hat: [lo, peak, hi]}
        if (!w.IsMap() || !w["master"] || !w["hat"] || w.size() != 2) {
          throw InputError(fmt::format("{}: weight must be {{master: JOINT, hat: [lo, peak, hi]}}", at));
        }
        r.weight_master = jointOf(ctx, w["master"], t.master_joints, "master", fmt::format("row {} weight", n));
        const YAML::Node hat = w["hat"];
        if (!hat.IsSequence() || hat.size() != 3) {
          throw InputError(fmt::format("{}: weight.hat must be [lo, peak, hi] in rad", at));
        }
        r.weight_lo = angleOf(ctx, hat[0], fmt::format("row {} weight lo", n));
        r.weight_peak = angleOf(ctx, hat[1], fmt::format("row {} weight peak", n));
        r.weight_hi = angleOf(ctx, hat[2], fmt::format("row {} weight hi", n));
        if (!(r.weight_lo <= r.weight_peak && r.weight_peak <= r.weight_hi && r.weight_lo < r.weight_hi)) {
          throw InputError(fmt::format("{}: weight.hat [{}, {}, {}] must have lo <= peak <= hi and lo < hi", at,
                                       r.weight_lo, r.weight_peak, r.weight_hi));
        }
        if (r.weight_master == r.master) {
          throw InputError(fmt::format("{}: weight.master is the row's own master joint; use segments (range) for that", at));
        }
      }
    } catch (const YAML::Exception& e) {
      throw InputError(fmt::format("{}: {}", at, e.msg));
    }
    t.rows.push_back(r);
  }
  validateSegments(t);
  checkConditionContinuity(t, *master);
  return t;
}

bool sameWeight(const MappingRow& a, const MappingRow& b) noexcept {
  return a.weight_master == b.weight_master &&
         (a.weight_master < 0 || (a.weight_lo == b.weight_lo && a.weight_peak == b.weight_peak && a.weight_hi == b.weight_hi));
}

double rowWeight(const MappingRow& r, const double* q) noexcept {
  return r.weight_master < 0 ? 1.0 : hatWeight(q[r.weight_master], r.weight_lo, r.weight_peak, r.weight_hi);
}

std::filesystem::path resolveMappingTable(const std::string& name_or_path) {
  return resolveDataFile(name_or_path, "tables", {".yaml", ".yml"}, "mapping table", [](const std::string& n) {
    return !(n.size() >= 9 && n.compare(n.size() - 9, 9, "_habitual") == 0);
  });
}

MappingTable loadMappingTable(const std::string& name_or_path, const kinematics::Model& slave) {
  const auto path = resolveMappingTable(name_or_path);
  return loadMappingTableFromString(readTextFile(path, "mapping table"), path.string(), slave);
}

}  // namespace teleomap::mapping
