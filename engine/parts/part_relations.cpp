#include "engine/parts/part_relations.h"

#include <algorithm>
#include <cmath>

namespace fclass {
namespace {

std::vector<int> strided(const std::vector<int>& idx, int max_points) {
  if (static_cast<int>(idx.size()) <= max_points) return idx;
  std::vector<int> out;
  const double stride = static_cast<double>(idx.size()) / max_points;
  for (int i = 0; i < max_points; ++i) out.push_back(idx[static_cast<size_t>(i * stride)]);
  return out;
}

// Brute-force closest pair of two index lists.
void closest(const std::vector<Eigen::Vector3d>& p, const std::vector<int>& a,
             const std::vector<int>& b, double& best, int& ia, int& ib) {
  for (int i : a)
    for (int j : b) {
      const double d = (p[i] - p[j]).squaredNorm();
      if (d < best) {
        best = d;
        ia = i;
        ib = j;
      }
    }
}

}  // namespace

double directionAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::clamp(c, 0.0, 1.0));
}

ClosestPair closestPair(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& a,
                        const std::vector<int>& b, int max_points) {
  ClosestPair cp;
  if (a.empty() || b.empty()) {
    cp.distance = INFINITY;
    return cp;
  }
  double best = INFINITY;
  int ia = a[0], ib = b[0];
  closest(points, strided(a, max_points), strided(b, max_points), best, ia, ib);
  // Refine: all points of each part near the coarse pair.
  const double r = std::sqrt(best) + 0.02;
  std::vector<int> na, nb;
  for (int i : a)
    if ((points[i] - points[ib]).norm() <= r + 0.02) na.push_back(i);
  for (int j : b)
    if ((points[j] - points[ia]).norm() <= r + 0.02) nb.push_back(j);
  closest(points, strided(na, 4 * max_points), strided(nb, 4 * max_points), best, ia, ib);
  cp.distance = std::sqrt(best);
  cp.a = points[ia];
  cp.b = points[ib];
  return cp;
}

PartRelation relateParts(const PrimitivePart& pa, const PrimitivePart& pb,
                         const std::vector<Eigen::Vector3d>& points, Connection connection,
                         int boundary_length, int max_points) {
  const PrimitivePart& a = pa.id <= pb.id ? pa : pb;
  const PrimitivePart& b = pa.id <= pb.id ? pb : pa;
  PartRelation r;
  r.a = a.id;
  r.b = b.id;
  r.connection = connection;
  r.boundary_length = boundary_length;
  r.angle = directionAngle(a.direction, b.direction);
  const ClosestPair cp = closestPair(points, a.point_indices, b.point_indices, max_points);
  r.min_distance = cp.distance;
  r.contact = (cp.a + cp.b) / 2;
  return r;
}

}  // namespace fclass
