#include "engine/parts/blobs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/parts/trimmed_range.h"

namespace fclass {

Eigen::Vector3d uprightExtents(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<int>& idx, double trim) {
  if (idx.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int i : idx) m += points[i].head<2>();
  m /= static_cast<double>(idx.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (int i : idx) C += (points[i].head<2>() - m) * (points[i].head<2>() - m).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  const Eigen::Vector2d ax = es.eigenvectors().col(1), ay = es.eigenvectors().col(0);
  std::vector<double> px, py, pz;
  for (int i : idx) {
    px.push_back(points[i].head<2>().dot(ax));
    py.push_back(points[i].head<2>().dot(ay));
    pz.push_back(points[i].z());
  }
  const auto [x0, x1] = trimmedRange(px, trim);
  const auto [y0, y1] = trimmedRange(py, trim);
  const auto [z0, z1] = trimmedRange(pz, trim);
  return {x1 - x0, y1 - y0, z1 - z0};
}

std::vector<Blob> findBlobs(const std::vector<PrimitivePart>& parts,
                            const std::vector<PartRelation>& relations,
                            const std::vector<Eigen::Vector3d>& points, const BlobOptions& o) {
  const int n = static_cast<int>(parts.size());
  std::vector<int> comp(n, -1);
  std::vector<std::vector<int>> adj(n);
  for (const PartRelation& r : relations) {
    if (r.connection != Connection::kConnected) continue;
    if (r.a < 0 || r.b < 0 || r.a >= n || r.b >= n) continue;
    if (parts[r.a].kind != PartKind::kPlate || parts[r.b].kind != PartKind::kPlate) continue;
    adj[r.a].push_back(r.b);
    adj[r.b].push_back(r.a);
  }
  std::vector<Blob> blobs;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0 || parts[s].kind != PartKind::kPlate) continue;
    std::vector<int> members, stack = {s};
    comp[s] = s;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      members.push_back(v);
      for (int w : adj[v])
        if (comp[w] < 0) {
          comp[w] = s;
          stack.push_back(w);
        }
    }
    std::sort(members.begin(), members.end());
    // A single plate is a blob only when it is a curved closed-form surface (sphere or
    // ellipsoid) of similar dimensions.
    const QuadricType qt = parts[s].quadric.type;
    if (members.size() == 1 && !(o.allow_single_deformed && parts[s].deformed &&
                                 (qt == QuadricType::kSphere || qt == QuadricType::kEllipsoid)))
      continue;
    std::vector<int> idx;
    for (int p : members)
      idx.insert(idx.end(), parts[p].point_indices.begin(), parts[p].point_indices.end());
    std::sort(idx.begin(), idx.end());
    const Eigen::Vector3d e = uprightExtents(points, idx);
    if (!(e.maxCoeff() > 0) || e.minCoeff() < o.min_dimension_ratio * e.maxCoeff()) continue;
    Blob b;
    b.id = static_cast<int>(blobs.size());
    b.parts = members;
    b.extents = e;
    b.centroid.setZero();
    b.min_z = INFINITY;
    b.max_z = -INFINITY;
    for (int i : idx) b.centroid += points[i];
    b.centroid /= static_cast<double>(idx.size());
    for (int p : members) {
      b.min_z = std::min(b.min_z, parts[p].min_z);
      b.max_z = std::max(b.max_z, parts[p].max_z);
    }
    blobs.push_back(b);
  }
  return blobs;
}

}  // namespace fclass
