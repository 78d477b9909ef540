#pragma once
// Triangle meshes in scenes (a scanned room, a piece of furniture: STL, OBJ, PLY through Assimp)
// with a bounding-volume hierarchy, so that a ray cast or a distance query costs what is near the
// query, not the mesh's size. A mesh is a surface (not a solid): its distance is unsigned, and a
// ray hits its first triangle. Brute-force versions of the queries are kept for the benchmark and
// the tests. Every query is allocation-free and exact (to rounding).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace teleomap::sim {

// A triangle mesh with its bounding-volume hierarchy (the header above); immutable once built.
class TriangleMesh {
 public:
  /// Builds the hierarchy (split by surface area near the root, then at the median along the
  /// longest axis, up to 4 triangles a leaf; for ray casts, collapsed to 4 children a node).
  /// Throws InputError naming `source` on no triangle, a non-finite vertex or an index out of range.
  TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
               const std::string& source = "mesh");

  /// The distance along origin + s * direction (unit) to the first triangle, s in [0, max_range];
  /// +inf when none.
  double rayCast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const {
    int none = -1;
    return rayCast(origin, direction, max_range, none);
  }
  /// The same, with a hint between calls (a sensor's ray from one cycle to the next): the triangle
  /// `hint` names is tested first, which shortens the ray before the traversal (any triangle is
  /// a valid hint: the result is the same); on return it names the triangle hit (or is kept).
  double rayCast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range, int& hint) const;
  /// Whether origin + s * direction, s in [0, max_range], may hit a triangle: false when the
  /// segment misses the mesh's box (Ericson 5.3.3, separating axes, no division, widened by a
  /// margin far above rounding). rayCast's first step, inline for callers with many rays.
  bool mayHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const {
    if (!(max_range < std::numeric_limits<double>::infinity())) return max_range >= 0.0;
    const Eigen::Vector3d orel = origin - centre_;
    const double scale = orel.cwiseAbs().maxCoeff() + extent_;
    const Eigen::Vector3d h = 0.5 * max_range * direction, m = orel + h;
    const Eigen::Vector3d e = half_ + Eigen::Vector3d::Constant(1e-9 * scale);
    const Eigen::Vector3d ah = h.cwiseAbs() + Eigen::Vector3d::Constant(1e-9 * scale);
    if (std::abs(m.x()) > e.x() + ah.x() || std::abs(m.y()) > e.y() + ah.y() || std::abs(m.z()) > e.z() + ah.z())
      return false;
    const double slack = 1e-9 * scale * (scale + max_range);
    return !(std::abs(m.y() * h.z() - m.z() * h.y()) > e.y() * ah.z() + e.z() * ah.y() + slack ||
             std::abs(m.z() * h.x() - m.x() * h.z()) > e.x() * ah.z() + e.z() * ah.x() + slack ||
             std::abs(m.x() * h.y() - m.y() * h.x()) > e.x() * ah.y() + e.y() * ah.x() + slack) &&
           max_range >= 0.0;
  }
  /// mayHit for up to 32 rays from one origin at once (their directions in three arrays of n):
  /// bit k set when ray k may hit (the same test, the rays side by side: vectorised).
  std::uint32_t mayHitMask(const Eigen::Vector3d& origin, const double* dx, const double* dy, const double* dz, int n,
                           double max_range) const;
  /// The smallest distance from the segment [a, b] to the surface, or `cutoff` when every
  /// triangle is farther (then the result is a lower bound: a query far from the mesh is cheap).
  double segmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         double cutoff = std::numeric_limits<double>::infinity()) const;
  // The smallest distance from a point to the surface (as segmentDistance()).
  double pointDistance(const Eigen::Vector3d& p, double cutoff = std::numeric_limits<double>::infinity()) const {
    return segmentDistance(p, p, cutoff);
  }
  /// Whether some triangle may lie within `radius` of the sphere's centre (by the hierarchy's boxes).
  bool nearSphere(const Eigen::Vector3d& centre, double radius) const;
  /// Whether some triangle may lie within `radius` of the segment [a, b] (by the hierarchy's
  /// boxes; conservative: false means none does). Stops at the first leaf found.
  bool nearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) const;


  /// The same by testing every triangle (the benchmark's baseline).
  double rayCastBruteForce(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const;
  // (see rayCastBruteForce)
  double segmentDistanceBruteForce(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  // [m] the vertices, as given.
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  // Vertex indices of each triangle, as given.
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }
  // Number of triangles.
  int numTriangles() const { return static_cast<int>(triangles_.size()); }
  // [m] lower corner of the axis-aligned box around every vertex.
  const Eigen::Vector3d& boxMin() const { return nodes_.front().lo; }
  // [m] its upper corner.
  const Eigen::Vector3d& boxMax() const { return nodes_.front().hi; }

 private:
  struct Tri {
    Eigen::Vector3d a, e1, e2;
  };
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;  // leaf: triangles tris_[first, first + count)
    int right = -1;            // inner node: left child is the next node, right child here
  };
  // The ray casts' hierarchy: the binary one collapsed to 4 children a node, their boxes in
  // single precision relative to the root box's centre, rounded outwards (mesh.cpp: the traversal
  // widens each box by a margin above float rounding, so it never misses what double would hit).
  struct alignas(16) Node4 {
    float b[2][3][4];  // [lower, upper][axis][child]
    int child[4];      // >= 0: inner node; kEmpty: no child; else ~(first * 8 + count) of a leaf
  };
  int build(int first, int count, std::vector<Eigen::Vector3d>& centroids, int depth);
  int build4(int binary_node);
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<Tri> tris_;   // in hierarchy order
  std::vector<Node> nodes_;
  std::vector<Node4> nodes4_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();  // of the root box
  Eigen::Vector3d half_ = Eigen::Vector3d::Zero();    // its half extents
  double extent_ = 0.0;                               // the largest of them
};

/// A mesh file (STL, OBJ, PLY, anything Assimp reads), every mesh inside it, scaled by `scale`.
/// Throws InputError naming the file when it cannot be read or holds no triangle.
std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::filesystem::path& file, double scale = 1.0);

/// Squared distance between the segment [p, q] and the triangle (a, a + e1, a + e2).
double segmentTriangleDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& e1, const Eigen::Vector3d& e2);

}  // namespace teleomap::sim
