#include "engine/parts/part_relations.h"

#include <algorithm>
#include <cmath>

#include "engine/parts/strided_sample.h"

namespace fclass {
namespace {

// Closest pair of two index lists: the first pair (a in order, then b in order) at the
// smallest squared distance below `best`, as a double loop over both lists would find it.
// b is swept in x order outward from each point of a, up to where the x gap alone
// exceeds the best distance so far; a point of a whose distance to b's bounding box
// already reaches the best is skipped (no point of b can be nearer).
void closest(const std::vector<Eigen::Vector3d>& p, const std::vector<int>& a,
             const std::vector<int>& b, double& best, int& ia, int& ib) {
  if (b.empty()) return;
  const IndexedPointBox box(p, b);
  struct Entry {
    double x;
    int order;  // position in b
    int index;
  };
  std::vector<Entry> by_x(b.size());
  for (size_t k = 0; k < b.size(); ++k) by_x[k] = {p[b[k]].x(), static_cast<int>(k), b[k]};
  std::sort(by_x.begin(), by_x.end(), [](const Entry& l, const Entry& r) {
    return l.x != r.x ? l.x < r.x : l.order < r.order;
  });
  for (int i : a) {
    const Eigen::Vector3d& q = p[i];
    if (box.squaredGapTo(q) >= best) continue;
    double local = best;
    int found_order = -1, found_index = -1;
    auto consider = [&](const Entry& e) {
      const double d = (q - p[e.index]).squaredNorm();
      if (d < local || (d == local && found_order >= 0 && e.order < found_order)) {
        local = d;
        found_order = e.order;
        found_index = e.index;
      }
    };
    const auto start = std::lower_bound(by_x.begin(), by_x.end(), q.x(),
                                        [](const Entry& e, double x) { return e.x < x; });
    for (auto it = start; it != by_x.end(); ++it) {
      const double dx = it->x - q.x();
      if (dx * dx > local) break;
      consider(*it);
    }
    for (auto it = start; it != by_x.begin();) {
      --it;
      const double dx = q.x() - it->x;
      if (dx * dx > local) break;
      consider(*it);
    }
    if (found_order >= 0) {
      best = local;
      ia = i;
      ib = found_index;
    }
  }
}

}  // namespace

IndexedPointBox::IndexedPointBox(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<int>& indices)
    : lo(points[indices.front()]), hi(points[indices.front()]) {
  for (int i : indices) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
}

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
  closest(points, stridedSample(a, max_points), stridedSample(b, max_points), best, ia, ib);
  // Refine: all points of each part near the coarse pair.
  const double r = std::sqrt(best) + 0.02;
  std::vector<int> na, nb;
  for (int i : a)
    if ((points[i] - points[ib]).norm() <= r + 0.02) na.push_back(i);
  for (int j : b)
    if ((points[j] - points[ia]).norm() <= r + 0.02) nb.push_back(j);
  closest(points, stridedSample(na, 4 * max_points), stridedSample(nb, 4 * max_points), best, ia,
          ib);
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
