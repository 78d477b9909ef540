// Triangle meshes with a bounding-volume hierarchy (see mesh.hpp).
#include "teleomap/sim/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <climits>
#include <cmath>
#include <cstring>
#include <numeric>

#include "teleomap/core/error.hpp"

namespace teleomap::sim {

namespace {

using Eigen::Vector3d;
constexpr int kLeaf = 4;
// Split by surface area (SAH) for the top kSahDepth levels, then at the median: the tree is at most
// kSahDepth + 31 levels deep, and a 4-wide walk holds at most 3 entries a level on its stack.
constexpr int kSahDepth = 24;
constexpr int kStack = 3 * (kSahDepth + 32) + 4;
constexpr int kEmpty = INT_MIN;  // Node4::child: no child in this slot

// Four children's box planes at once (GCC/Clang vector extension: SSE on x86-64, NEON on ARM,
// plain code elsewhere).
typedef float v4f __attribute__((vector_size(16)));
typedef int v4i __attribute__((vector_size(16)));
inline v4f load4(const float* p) {
  v4f v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// The float nearest x on the side away from the box's inside (lower bounds down, upper up).
inline float roundDown(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}
inline float roundUp(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
}

// Ericson, Real-Time Collision Detection 5.1.5: the closest point of a triangle to p.
Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentSegmentDistance2(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2, const Vector3d& q2) {
  const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-24;
  double s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) return r.squaredNorm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).squaredNorm();
}

// Moller-Trumbore: the ray parameter of the hit, or +inf.
inline double rayTriangle(const Vector3d& o, const Vector3d& d, const Vector3d& a, const Vector3d& e1, const Vector3d& e2) {
  const Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return INFINITY;
  const Vector3d tv = o - a;
  const double un = tv.dot(pv);
  const Vector3d qv = tv.cross(e1);
  const double vn = d.dot(qv);
  // Most triangles a ray is tested against it misses: reject those before the division, by the
  // numerators, with margins (1e-12 relative; 1e-200 against an underflow to -0) so that only what
  // the test below rejects is rejected here (the result is bitwise the same).
  {
    const double D = std::abs(det), us = det > 0.0 ? un : -un, vs = det > 0.0 ? vn : -vn;
    const double lim = D * (1.0 + 1e-12), tiny = D * 1e-200;
    if (us < -tiny || us > lim || vs < -tiny || us + vs > lim) return INFINITY;
  }
  const double inv = 1.0 / det;
  const double u = un * inv;
  if (u < 0.0 || u > 1.0) return INFINITY;
  const double v = vn * inv;
  if (v < 0.0 || u + v > 1.0) return INFINITY;
  const double t = e2.dot(qv) * inv;
  return t >= 0.0 ? t : INFINITY;
}

// Entry distance of a ray into a box (slab test with the inverse direction), or +inf.
inline double rayBoxEntry(const Vector3d& o, const Vector3d& inv, const Vector3d& lo, const Vector3d& hi, double tmax) {
  double t0 = 0.0, t1 = tmax;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - o[k]) * inv[k], b = (hi[k] - o[k]) * inv[k];
    if (a > b) std::swap(a, b);
    t0 = a > t0 ? a : t0;  // NaN (0 * inf on a face) leaves t0 as it was
    t1 = b < t1 ? b : t1;
    if (t0 > t1) return INFINITY;
  }
  return t0;
}

// A lower bound of the distance between the segment [a, b] and a box: the gap between the box
// and the segment's own bounding box.
inline double segmentBoxGap2(const Vector3d& smin, const Vector3d& smax, const Vector3d& lo, const Vector3d& hi) {
  double g2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, lo[k] - smax[k], smin[k] - hi[k]});
    g2 += g * g;
  }
  return g2;
}

// A lower bound of the distance between the segment and a box: the larger of the gap between
// their bounding boxes and the distance from the box's centre to the segment less its half diagonal.
inline double segmentBoxBound2(const Vector3d& a, const Vector3d& ab, double inv_len2, const Vector3d& smin,
                               const Vector3d& smax, const Vector3d& lo, const Vector3d& hi) {
  const double g2 = segmentBoxGap2(smin, smax, lo, hi);
  const Vector3d c = 0.5 * (lo + hi);
  const double t = std::clamp((c - a).dot(ab) * inv_len2, 0.0, 1.0);
  const double s = (a + t * ab - c).norm() - 0.5 * (hi - lo).norm();
  return s > 0.0 ? std::max(g2, s * s) : g2;
}

}  // namespace

double segmentTriangleDistance2(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& e1,
                                const Vector3d& e2) {
  const Vector3d b = a + e1, c = a + e2;
  const Vector3d pq = q - p;
  if (pq.squaredNorm() > 0.0) {
    const double len = pq.norm();
    const double t = rayTriangle(p, pq / len, a, e1, e2);
    if (t <= len) return 0.0;
  }
  double best = (closestOnTriangle(p, a, b, c) - p).squaredNorm();
  best = std::min(best, (closestOnTriangle(q, a, b, c) - q).squaredNorm());
  best = std::min(best, segmentSegmentDistance2(p, q, a, b));
  best = std::min(best, segmentSegmentDistance2(p, q, b, c));
  best = std::min(best, segmentSegmentDistance2(p, q, c, a));
  return best;
}

TriangleMesh::TriangleMesh(std::vector<Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
                           const std::string& source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) throw InputError(source + ": the mesh has no triangle");
  for (const auto& v : vertices_)
    if (!v.allFinite()) throw InputError(source + ": a mesh vertex is not finite");
  const int nv = static_cast<int>(vertices_.size());
  for (const auto& t : triangles_)
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv) throw InputError(source + ": a triangle's vertex index is out of range");
  tris_.resize(triangles_.size());
  std::vector<Vector3d> centroids(triangles_.size());
  for (size_t i = 0; i < triangles_.size(); ++i) {
    const auto& t = triangles_[i];
    const Vector3d& a = vertices_[static_cast<size_t>(t[0])];
    tris_[i] = {a, vertices_[static_cast<size_t>(t[1])] - a, vertices_[static_cast<size_t>(t[2])] - a};
    centroids[i] = a + (tris_[i].e1 + tris_[i].e2) / 3.0;
  }
  nodes_.reserve(2 * triangles_.size() / kLeaf + 2);
  build(0, static_cast<int>(tris_.size()), centroids, 0);
  centre_ = 0.5 * (nodes_[0].lo + nodes_[0].hi);
  half_ = 0.5 * (nodes_[0].hi - nodes_[0].lo);
  extent_ = half_.maxCoeff();
  if (!std::isfinite(centre_.squaredNorm()) || !(extent_ < 1e30))
    throw InputError(source + ": the mesh's vertices are too far apart");
  nodes4_.reserve(nodes_.size() / 2 + 1);
  build4(0);
}

int TriangleMesh::build4(int binary_node) {
  // Up to 4 children: the binary node's two, then the inner child of largest surface split into its
  // two until there are 4 or only leaves.
  int kids[4] = {binary_node, -1, -1, -1};
  int n = 1;
  auto inner = [&](int b) { return nodes_[static_cast<size_t>(b)].right >= 0; };
  auto area = [&](int b) {
    const Vector3d e = nodes_[static_cast<size_t>(b)].hi - nodes_[static_cast<size_t>(b)].lo;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  };
  while (n < 4) {
    int pick = -1;
    for (int k = 0; k < n; ++k)
      if (inner(kids[k]) && (pick < 0 || area(kids[k]) > area(kids[pick]))) pick = k;
    if (pick < 0) break;
    const int b = kids[pick];
    kids[pick] = b + 1;
    kids[n++] = nodes_[static_cast<size_t>(b)].right;
  }
  const int index = static_cast<int>(nodes4_.size());
  nodes4_.emplace_back();
  for (int k = 0; k < 4; ++k) {
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    int child = kEmpty;
    if (k < n) {
      const Node& c = nodes_[static_cast<size_t>(kids[k])];
      for (int a = 0; a < 3; ++a) {
        lo[a] = roundDown(c.lo[a] - centre_[a]);
        hi[a] = roundUp(c.hi[a] - centre_[a]);
      }
      child = c.right >= 0 ? build4(kids[k]) : ~(c.first * 8 + c.count);
    }
    Node4& node = nodes4_[static_cast<size_t>(index)];
    for (int a = 0; a < 3; ++a) {
      node.b[0][a][k] = lo[a];
      node.b[1][a][k] = hi[a];
    }
    node.child[k] = child;
  }
  return index;
}

int TriangleMesh::build(int first, int count, std::vector<Vector3d>& centroids, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vector3d lo = Vector3d::Constant(INFINITY), hi = Vector3d::Constant(-INFINITY);
  Vector3d clo = lo, chi = hi;
  for (int i = first; i < first + count; ++i) {
    const Tri& t = tris_[static_cast<size_t>(i)];
    for (const Vector3d& p : {t.a, Vector3d(t.a + t.e1), Vector3d(t.a + t.e2)}) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    clo = clo.cwiseMin(centroids[static_cast<size_t>(i)]);
    chi = chi.cwiseMax(centroids[static_cast<size_t>(i)]);
  }
  nodes_[static_cast<size_t>(index)].lo = lo;
  nodes_[static_cast<size_t>(index)].hi = hi;
  if (count <= kLeaf) {
    nodes_[static_cast<size_t>(index)].first = first;
    nodes_[static_cast<size_t>(index)].count = count;
    return index;
  }
  std::vector<int> idx(static_cast<size_t>(count));
  std::iota(idx.begin(), idx.end(), first);
  int half = 0;
  if (depth < kSahDepth) {
    // Binned surface-area heuristic: the split between centroid bins that minimises the sum over
    // both sides of triangles x box surface (a grid's cells stay whole: boxes that overlap less).
    constexpr int kBins = 16;
    auto area = [](const Vector3d& l, const Vector3d& h) {
      const Vector3d e = (h - l).cwiseMax(0.0);
      return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
    };
    double best_cost = INFINITY;
    int best_axis = -1, best_bin = -1;
    for (int a = 0; a < 3; ++a) {
      const double extent = chi[a] - clo[a];
      if (!(extent > 0.0) || !std::isfinite(extent)) continue;  // (a bin from inf or NaN: undefined)
      auto bin = [&](int i) {
        return std::clamp(static_cast<int>((centroids[static_cast<size_t>(i)][a] - clo[a]) / extent * kBins), 0, kBins - 1);
      };
      int n[kBins] = {};
      Vector3d bl[kBins], bh[kBins];
      for (int b = 0; b < kBins; ++b) bl[b] = Vector3d::Constant(INFINITY), bh[b] = Vector3d::Constant(-INFINITY);
      for (int i = first; i < first + count; ++i) {
        const int b = bin(i);
        const Tri& t = tris_[static_cast<size_t>(i)];
        ++n[b];
        for (const Vector3d& p : {t.a, Vector3d(t.a + t.e1), Vector3d(t.a + t.e2)}) {
          bl[b] = bl[b].cwiseMin(p);
          bh[b] = bh[b].cwiseMax(p);
        }
      }
      double right_cost[kBins] = {};  // of bins [b, kBins)
      Vector3d rl = Vector3d::Constant(INFINITY), rh = Vector3d::Constant(-INFINITY);
      int rn = 0;
      for (int b = kBins - 1; b > 0; --b) {
        rl = rl.cwiseMin(bl[b]), rh = rh.cwiseMax(bh[b]), rn += n[b];
        right_cost[b] = rn * area(rl, rh);
      }
      Vector3d ll = Vector3d::Constant(INFINITY), lh = Vector3d::Constant(-INFINITY);
      int ln = 0;
      for (int b = 0; b + 1 < kBins; ++b) {  // left: bins [0, b]
        ll = ll.cwiseMin(bl[b]), lh = lh.cwiseMax(bh[b]), ln += n[b];
        if (ln == 0 || ln == count) continue;
        const double cost = ln * area(ll, lh) + right_cost[b + 1];
        if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = b;
      }
    }
    if (best_axis >= 0) {
      const int a = best_axis;
      const double extent = chi[a] - clo[a];
      const auto mid = std::partition(idx.begin(), idx.end(), [&](int i) {
        return std::clamp(static_cast<int>((centroids[static_cast<size_t>(i)][a] - clo[a]) / extent * kBins), 0, kBins - 1) <= best_bin;
      });
      half = static_cast<int>(mid - idx.begin());
    }
  }
  if (half <= 0 || half >= count) {
    // Median split by centroid along the longest axis.
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    half = count / 2;
    std::nth_element(idx.begin(), idx.begin() + half, idx.end(), [&](int x, int y) {
      return centroids[static_cast<size_t>(x)][axis] < centroids[static_cast<size_t>(y)][axis];
    });
  }
  // Triangles and centroids permuted together.
  std::vector<Tri> t2(static_cast<size_t>(count));
  std::vector<Vector3d> c2(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    t2[static_cast<size_t>(k)] = tris_[static_cast<size_t>(idx[static_cast<size_t>(k)])];
    c2[static_cast<size_t>(k)] = centroids[static_cast<size_t>(idx[static_cast<size_t>(k)])];
  }
  std::copy(t2.begin(), t2.end(), tris_.begin() + first);
  std::copy(c2.begin(), c2.end(), centroids.begin() + first);
  build(first, half, centroids, depth + 1);
  const int right = build(first + half, count - half, centroids, depth + 1);
  nodes_[static_cast<size_t>(index)].right = right;
  return index;
}

double TriangleMesh::rayCast(const Vector3d& o, const Vector3d& d, double max_range, int& hint) const {
  if (!mayHit(o, d, max_range)) return INFINITY;
  const Vector3d orel = o - centre_;
  const double scale = orel.cwiseAbs().maxCoeff() + extent_;
  // The slab test in float, 4 boxes at a time, relative to the root's centre. Each box is widened
  // by delta on every side, through the origin: near planes are reached from o + delta, far ones
  // from o - delta (along the ray's sign per axis). Float rounding of the origin, the boxes'
  // planes, the subtraction, the inverse and the product moves each plane by less than
  // 2^-24 (|o| + 4 |plane - o| + ...) < 2.4e-7 scale; delta is 1e-6 scale, so a box the ray
  // enters in exact arithmetic within best is always entered here (a NaN, 0 * inf on a plane of
  // a parallel ray, drops that plane's constraint: only wider).
  const double delta = 1e-6 * scale;
  int nr[3];
  v4f on[3], of[3], inv[3];
  {
    v4f dv = {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z()), 1.0f};
    const v4f iv = 1.0f / dv;
    for (int k = 0; k < 3; ++k) {
      const bool neg = std::signbit(dv[k]);
      nr[k] = neg ? 1 : 0;
      const double sh = neg ? -delta : delta;
      on[k] = v4f{} + static_cast<float>(orel[k] + sh);
      of[k] = v4f{} + static_cast<float>(orel[k] - sh);
      inv[k] = v4f{} + iv[k];
    }
  }
  double best = max_range;
  bool hit = false;
  int best_tri = -1;
  // The hint triangle is tested first (a hit there only prunes more) and not again in its leaf:
  // the same test gives the same value, which could change nothing there.
  const int tested = hint >= 0 && hint < static_cast<int>(tris_.size()) ? hint : -1;
  if (tested >= 0) {
    const Tri& t = tris_[static_cast<size_t>(hint)];
    const double s = rayTriangle(o, d, t.a, t.e1, t.e2);
    if (s <= best) {
      best = s;
      hit = true;
      best_tri = hint;
    }
  }
  v4f best4 = v4f{} + roundUp(best);
  // The stack: node and entry distance in separate arrays (a pair written as two fields and read
  // back as one word stalls store forwarding).
  int stack_node[kStack];
  float stack_t[kStack];
  int top = 0;
  stack_node[0] = 0;
  stack_t[top++] = 0.0f;
  while (top > 0) {
    --top;
    if (static_cast<double>(stack_t[top]) > best) continue;  // a nearer hit was found since it was pushed
    const int node = stack_node[top];
    if (node < 0) {  // a leaf
      const int first = (~node) >> 3, end = first + ((~node) & 7);
      for (int i = first; i < end; ++i) {
        if (i == tested) continue;
        const Tri& t = tris_[static_cast<size_t>(i)];
        const double s = rayTriangle(o, d, t.a, t.e1, t.e2);
        if (s < best || (s == best && !hit)) {
          best = s;
          hit = true;
          best_tri = i;
        }
      }
      best4 = v4f{} + roundUp(best);
      continue;
    }
    const Node4& n = nodes4_[static_cast<size_t>(node)];
    v4f t0 = v4f{}, t1 = best4;
    for (int k = 0; k < 3; ++k) {
      const v4f lo = (load4(n.b[nr[k]][k]) - on[k]) * inv[k];
      const v4f hi = (load4(n.b[1 - nr[k]][k]) - of[k]) * inv[k];
      t0 = lo > t0 ? lo : t0;  // NaN: t0 kept
      t1 = hi < t1 ? hi : t1;
    }
    const v4i in = t0 <= t1;
    if (top + 4 > kStack) continue;  // depth of a median split: never
    // The children entered, pushed farthest first (the nearest is visited first): insertion into
    // the top of the stack.
    const int base = top;
    for (int k = 0; k < 4; ++k) {
      if (!in[k] || n.child[k] == kEmpty) continue;
      const float tk = t0[k];
      int j = top++;
      while (j > base && stack_t[j - 1] < tk) {
        stack_t[j] = stack_t[j - 1];
        stack_node[j] = stack_node[j - 1];
        --j;
      }
      stack_t[j] = tk;
      stack_node[j] = n.child[k];
    }
  }
  if (!hit) return INFINITY;
  hint = best_tri;
  return best;
}

std::uint32_t TriangleMesh::mayHitMask(const Vector3d& o, const double* dx, const double* dy, const double* dz, int n,
                                       double max_range) const {
  n = std::clamp(n, 0, 32);
  const std::uint32_t all = n == 32 ? ~0u : (1u << n) - 1u;
  if (!(max_range < INFINITY)) return max_range >= 0.0 ? all : 0u;
  if (!(max_range >= 0.0)) return 0u;
  // mayHit's separating axes and margins, per ray.
  const Vector3d orel = o - centre_;
  const double scale = orel.cwiseAbs().maxCoeff() + extent_;
  const double margin = 1e-9 * scale, slack = 1e-9 * scale * (scale + max_range), half = 0.5 * max_range;
  const double ex = half_.x() + margin, ey = half_.y() + margin, ez = half_.z() + margin;
  const double ox = orel.x(), oy = orel.y(), oz = orel.z();
  std::uint32_t mask = 0;
  for (int k = 0; k < n; ++k) {
    const double hx = half * dx[k], hy = half * dy[k], hz = half * dz[k];
    const double mx = ox + hx, my = oy + hy, mz = oz + hz;
    const double ax = std::abs(hx) + margin, ay = std::abs(hy) + margin, az = std::abs(hz) + margin;
    const bool miss = std::abs(mx) > ex + ax || std::abs(my) > ey + ay || std::abs(mz) > ez + az ||
                      std::abs(my * hz - mz * hy) > ey * az + ez * ay + slack ||
                      std::abs(mz * hx - mx * hz) > ex * az + ez * ax + slack ||
                      std::abs(mx * hy - my * hx) > ex * ay + ey * ax + slack;
    mask |= (miss ? 0u : 1u) << k;
  }
  return mask;
}

double TriangleMesh::segmentDistance(const Vector3d& a, const Vector3d& b, double cutoff) const {
  const Vector3d smin = a.cwiseMin(b), smax = a.cwiseMax(b), ab = b - a;
  const double inv_len2 = ab.squaredNorm() > 0.0 ? 1.0 / ab.squaredNorm() : 0.0;
  double best2 = cutoff * cutoff;
  struct Entry {
    int node;
    double bound2;
  };
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, segmentBoxBound2(a, ab, inv_len2, smin, smax, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.bound2 >= best2) continue;
    const Node& n = nodes_[static_cast<size_t>(e.node)];
    if (n.right < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const Tri& t = tris_[static_cast<size_t>(i)];
        best2 = std::min(best2, segmentTriangleDistance2(a, b, t.a, t.e1, t.e2));
      }
      if (best2 == 0.0) return 0.0;
      continue;
    }
    if (top + 2 > kStack) continue;
    const int left = e.node + 1;
    const Node& L = nodes_[static_cast<size_t>(left)];
    const Node& R = nodes_[static_cast<size_t>(n.right)];
    const double gl = segmentBoxBound2(a, ab, inv_len2, smin, smax, L.lo, L.hi);
    const double gr = segmentBoxBound2(a, ab, inv_len2, smin, smax, R.lo, R.hi);
    // The nearer child is visited first (pushed last).
    if (gl <= gr) {
      if (gr < best2) stack[top++] = {n.right, gr};
      if (gl < best2) stack[top++] = {left, gl};
    } else {
      if (gl < best2) stack[top++] = {left, gl};
      if (gr < best2) stack[top++] = {n.right, gr};
    }
  }
  return std::sqrt(best2);
}

bool TriangleMesh::nearSegment(const Vector3d& a, const Vector3d& b, double r) const {
  const Vector3d smin = a.cwiseMin(b), smax = a.cwiseMax(b), ab = b - a;
  const double inv_len2 = ab.squaredNorm() > 0.0 ? 1.0 / ab.squaredNorm() : 0.0;
  const double r2 = r * r;
  int stack[kStack];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int ni = stack[--top];
    const Node& n = nodes_[static_cast<size_t>(ni)];
    if (segmentBoxBound2(a, ab, inv_len2, smin, smax, n.lo, n.hi) > r2) continue;
    if (n.right < 0) return true;
    if (top + 2 > kStack) return true;
    stack[top++] = n.right;
    stack[top++] = ni + 1;
  }
  return false;
}

bool TriangleMesh::nearSphere(const Vector3d& c, double r) const {
  // On the 4-wide hierarchy in float (as rayCast): the radius widened by 1e-6 of the scale, far
  // above the rounding of the gaps (< 2.4e-7 of it) and of their squares.
  const Vector3d crel = c - centre_;
  const double scale = crel.cwiseAbs().maxCoeff() + extent_ + r;
  if (!std::isfinite(scale)) return true;
  const float rr = roundUp(r + 1e-6 * scale);
  const v4f r2 = v4f{} + rr * rr * (1.0f + 1e-6f);
  const v4f cx = v4f{} + static_cast<float>(crel.x()), cy = v4f{} + static_cast<float>(crel.y()),
            cz = v4f{} + static_cast<float>(crel.z());
  const v4f zero = v4f{};
  int stack[kStack];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node4& n = nodes4_[static_cast<size_t>(stack[--top])];
    v4f g2 = zero;
    const v4f cs[3] = {cx, cy, cz};
    for (int k = 0; k < 3; ++k) {
      const v4f below = load4(n.b[0][k]) - cs[k], above = cs[k] - load4(n.b[1][k]);
      v4f g = below > above ? below : above;
      g = g > zero ? g : zero;
      g2 += g * g;
    }
    const v4i in = g2 <= r2;
    for (int k = 0; k < 4; ++k) {
      if (!in[k] || n.child[k] == kEmpty) continue;
      if (n.child[k] < 0) return true;
      if (top >= kStack) return true;
      stack[top++] = n.child[k];
    }
  }
  return false;
}

double TriangleMesh::rayCastBruteForce(const Vector3d& o, const Vector3d& d, double max_range) const {
  double best = INFINITY;
  for (const Tri& t : tris_) best = std::min(best, rayTriangle(o, d, t.a, t.e1, t.e2));
  return best <= max_range ? best : INFINITY;
}

double TriangleMesh::segmentDistanceBruteForce(const Vector3d& a, const Vector3d& b) const {
  double best2 = INFINITY;
  for (const Tri& t : tris_) best2 = std::min(best2, segmentTriangleDistance2(a, b, t.a, t.e1, t.e2));
  return std::sqrt(best2);
}

std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::filesystem::path& file, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw InputError(file.string() + ": mesh scale must be > 0");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->HasMeshes())
    throw InputError(file.string() + ": cannot read a mesh: " + (scene ? "no mesh inside" : importer.GetErrorString()));
  std::vector<Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(v.size());
    for (unsigned k = 0; k < am->mNumVertices; ++k)
      v.emplace_back(scale * am->mVertices[k].x, scale * am->mVertices[k].y, scale * am->mVertices[k].z);
    for (unsigned k = 0; k < am->mNumFaces; ++k)
      if (am->mFaces[k].mNumIndices == 3)
        t.emplace_back(base + static_cast<int>(am->mFaces[k].mIndices[0]), base + static_cast<int>(am->mFaces[k].mIndices[1]),
                       base + static_cast<int>(am->mFaces[k].mIndices[2]));
  }
  return std::make_shared<const TriangleMesh>(std::move(v), std::move(t), file.string());
}

}  // namespace teleomap::sim
