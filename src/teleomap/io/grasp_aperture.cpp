#include "teleomap/io/grasp_aperture.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "teleomap/core/error.hpp"

namespace teleomap::io {

namespace {

std::string lower(const std::string& s) {
  std::string out;
  for (char c : s) out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return out;
}

/// The first child joint of `j` (-1: none).
int firstChild(const SkeletonAnimation& anim, int j) {
  for (size_t k = 0; k < anim.joints.size(); ++k) {
    if (anim.joints[k].parent == j) return static_cast<int>(k);
  }
  return -1;
}

/// A finger below `hand` whose name contains one of `words` (and not `exclude`), nearest the
/// hand (parents come before children, so the first found is the finger's root); -1: none.
int findFinger(const SkeletonAnimation& anim, int hand, std::initializer_list<const char*> words, const char* exclude) {
  for (size_t k = 0; k < anim.joints.size(); ++k) {
    if (anim.joints[k].end_site) continue;
    int a = anim.joints[k].parent;
    while (a >= 0 && a != hand) a = anim.joints[static_cast<size_t>(a)].parent;
    if (a != hand) continue;
    const std::string nm = lower(anim.joints[k].name);
    if (exclude != nullptr && nm.find(exclude) != std::string::npos) continue;
    for (const char* w : words) {
      if (nm.find(w) != std::string::npos) return static_cast<int>(k);
    }
  }
  return -1;
}

/// The tip of the chain starting at `j`: follow the first child down to a leaf.
int chainTip(const SkeletonAnimation& anim, int j) {
  for (int guard = 0; guard < 64; ++guard) {
    const int c = firstChild(anim, j);
    if (c < 0) break;
    j = c;
  }
  return j;
}

}  // namespace

GraspAperture graspAperture(const SkeletonAnimation& anim, int hand, const ApertureRange& range) {
  if (!(std::isfinite(range.closed_deg) && std::isfinite(range.open_deg) && range.closed_deg >= 0.0 &&
        range.open_deg <= 180.0 && range.closed_deg < range.open_deg)) {
    throw InputError(fmt::format("grip range {},{} deg: give closed < open, both in [0, 180] deg", range.closed_deg,
                                 range.open_deg));
  }
  GraspAperture g;
  g.hand = hand;
  if (hand < 0 || static_cast<size_t>(hand) >= anim.joints.size()) {
    g.missing = "no hand joint";
    return g;
  }
  const int thumb = findFinger(anim, hand, {"thumb"}, nullptr);
  int index = findFinger(anim, hand, {"index"}, "thumb");
  if (index < 0) index = findFinger(anim, hand, {"finger", "middle"}, "thumb");
  if (thumb < 0 || index < 0) {
    g.missing = fmt::format("the skeleton has no {} below '{}'", thumb < 0 ? "thumb" : "index finger",
                            anim.joints[static_cast<size_t>(hand)].name);
    return g;
  }
  g.thumb_tip = chainTip(anim, thumb);
  g.index_tip = chainTip(anim, index);
  const size_t h = static_cast<size_t>(hand), t = static_cast<size_t>(g.thumb_tip), x = static_cast<size_t>(g.index_tip);
  std::vector<Eigen::Quaterniond> gr;
  std::vector<Eigen::Vector3d> gp;
  // Zero length in the rest pose is zero in every pose (offsets are constant): a converter that
  // dropped the finger offsets (two of the three shipped CMU clips) leaves no geometry to read.
  globalPose(anim, -1, gr, gp);
  const double hand_scale = anim.joints[h].parent >= 0 ? (gp[h] - gp[static_cast<size_t>(anim.joints[h].parent)]).norm() : 1.0;
  const double tiny = 1e-3 * std::max(hand_scale, 1e-9);
  const double lt = (gp[t] - gp[h]).norm(), li = (gp[x] - gp[h]).norm();
  if (!(lt > tiny) || !(li > tiny)) {
    g.missing = fmt::format("the {} ('{}' to '{}') has zero length in the skeleton", !(lt > tiny) ? "thumb" : "index finger",
                            anim.joints[h].name, anim.joints[!(lt > tiny) ? t : x].name);
    return g;
  }
  const double lo = range.closed_deg * M_PI / 180.0, hi = range.open_deg * M_PI / 180.0;
  const int n = anim.frames();
  g.angle.reserve(static_cast<size_t>(n));
  g.aperture.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    globalPose(anim, i, gr, gp);
    const Eigen::Vector3d a = gp[t] - gp[h], b = gp[x] - gp[h];
    // atan2 of |a x b| and a.b: accurate near 0 and 180 deg, where acos is not.
    const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
    if (!std::isfinite(angle)) {
      throw InputError(fmt::format("{}: frame {}: the thumb or index position is not finite", anim.source, i));
    }
    g.angle.push_back(angle);
    g.aperture.push_back(std::clamp((angle - lo) / (hi - lo), 0.0, 1.0));
  }
  g.source = fmt::format("thumb-index angle at '{}' (thumb tip '{}', index tip '{}'), {:g}..{:g} deg = closed..open",
                         anim.joints[h].name, anim.joints[t].name, anim.joints[x].name, range.closed_deg, range.open_deg);
  return g;
}

}  // namespace teleomap::io
