// Fitting a table's tool goal to its own rows (see tool_goal.hpp).
#include "teleomap/mapping/tool_goal.hpp"

#include <fmt/core.h>

#include <cmath>
#include <random>
#include <vector>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"

namespace teleomap::mapping {

ToolGoal fitToolGoal(const MappingTable& table, const kinematics::Model& master, const kinematics::Model& slave,
                     const HabitualWorkspace* habitual, const std::string& tool_link, const ToolGoalFitOptions& o) {
  if (!(o.share > 0.0 && o.share <= 2.0)) throw InputError(fmt::format("tool goal share: {} is outside (0, 2]", o.share));
  if (o.samples < 10 || o.samples > 1000000) throw InputError(fmt::format("tool goal samples: {} is outside [10, 1e6]", o.samples));
  const int tool = slave.linkIndex(tool_link);
  if (tool < 0) throw InputError(fmt::format("tool goal: '{}' is not a link of {}", tool_link, slave.name()));
  ToolGoal g;
  g.enabled = true;
  g.link = tool_link;
  const int palm = master.linkIndex(g.palm), shoulder = master.linkIndex(g.shoulder);
  if (palm < 0 || shoulder < 0) {
    throw InputError(fmt::format("tool goal: the master model {} has no links '{}' and '{}'", master.name(), g.palm, g.shoulder));
  }
  // The rows alone: a copy of the table without a goal, through the mapper's own evaluation.
  MappingTable rows_only = table;
  rows_only.tool_goal = ToolGoal{};
  JointGroupMapper mapper(rows_only, master, slave, habitual);
  const int nm = master.nq(), ns = slave.nq();
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  kinematics::Data dm(master), ds(slave);
  Eigen::VectorXd qh(nm), qs(ns);
  std::vector<Eigen::Vector3d> palms, tools;
  Eigen::Vector3d mp = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
  for (int n = 0; n < o.samples; ++n) {
    for (int j = 0; j < nm; ++j) {
      double lo = mapper.masterLower()[j], hi = mapper.masterUpper()[j];
      if (!std::isfinite(lo)) lo = master.lowerLimits()[j];
      if (!std::isfinite(hi)) hi = master.upperLimits()[j];
      if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
      double x = 0.5 * (lo + hi);
      for (int tries = 0; tries < 100 && hi > lo; ++tries) {
        const double c = 0.5 * (lo + hi) + 0.25 * (hi - lo) * gauss(rng);
        if (c >= lo && c <= hi) {
          x = c;
          break;
        }
      }
      qh[j] = x;
    }
    mapper.evaluate(qh, !table.usesElbowCondition() || mapper.elbowHeight(qh) >= 0.0, qs);
    qs = qs.cwiseMax(mapper.limits().lower).cwiseMin(mapper.limits().upper);
    kinematics::forwardKinematics(master, dm, qh);
    kinematics::forwardKinematics(slave, ds, qs);
    palms.push_back(dm.link_pose[static_cast<std::size_t>(palm)].p - dm.link_pose[static_cast<std::size_t>(shoulder)].p);
    tools.push_back(ds.link_pose[static_cast<std::size_t>(tool)].p);
    mp += palms.back();
    mt += tools.back();
  }
  mp /= o.samples;
  mt /= o.samples;
  double spp = 0.0, spt = 0.0;
  for (std::size_t n = 0; n < palms.size(); ++n) {
    spp += (palms[n] - mp).squaredNorm();
    spt += (palms[n] - mp).dot(tools[n] - mt);
  }
  if (!(spp > 1e-12)) throw InputError(fmt::format("tool goal: the operator's palm does not move over the habitual workspace"));
  const double s = spt / spp;
  if (!(s > 0.0)) {
    throw InputError(fmt::format("{}: the table's tool moves against the palm on average (scale {:.3f}); no tool goal", table.source, s));
  }
  g.scale = o.share * s;
  g.offset = mt - g.scale * mp;
  return g;
}

std::string toolGoalYaml(const ToolGoal& g) {
  return fmt::format("tool_goal: {{link: {}, scale: {:.6f}, offset: [{:.6f}, {:.6f}, {:.6f}]}}\n", g.link, g.scale, g.offset.x(),
                     g.offset.y(), g.offset.z());
}

}  // namespace teleomap::mapping
