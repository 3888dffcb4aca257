#include "engine/parts/part_fitting.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "engine/core/scatter.h"
#include "engine/parts/point_grid.h"
#include "engine/parts/trimmed_range.h"

namespace fclass {
namespace {

struct Frame {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns, descending variance
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();
};

/// The frame at `mean` whose axes are the eigenvectors of the covariance `c`, by
/// descending variance (negative eigenvalues clamped to zero).
Frame frameOfCovariance(const Eigen::Vector3d& mean, const Eigen::Matrix3d& c) {
  Frame f;
  f.mean = mean;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  for (int i = 0; i < 3; ++i) {
    f.axes.col(i) = es.eigenvectors().col(2 - i);
    f.variance[i] = std::max(0.0, es.eigenvalues()[2 - i]);
  }
  return f;
}

Frame principalFrame(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(std::max<size_t>(1, pts.size()));
  Scatter3 scatter;
  for (const auto& p : pts) scatter.add(p - mean);
  return frameOfCovariance(mean,
                           scatter.matrix() / static_cast<double>(std::max<size_t>(1, pts.size())));
}

/// Trimmed ranges (trimmedRange, `trim` of the points at each end) of `pts` along each
/// column of `axes`, measured from `origin` (m).
struct AxisRanges {
  Eigen::Vector3d lo, hi;
};
AxisRanges trimmedRanges(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& origin,
                         const Eigen::Matrix3d& axes, double trim) {
  AxisRanges r;
  std::vector<double> proj;
  proj.reserve(pts.size());
  for (int k = 0; k < 3; ++k) {
    proj.clear();
    for (const auto& p : pts) proj.push_back((p - origin).dot(axes.col(k)));
    std::tie(r.lo[k], r.hi[k]) = trimmedRange(proj, trim);
  }
  return r;
}

/// `f` with the sensor's depth noise taken out of its covariance: the noise moves each
/// point along its ray (unit `ray`, the mean direction from the sensor) by `sigma` (m, one
/// standard deviation), which adds sigma² · ray rayᵀ. The remaining variances (clamped at
/// zero) are those of the surface itself, so a strip a few centimetres wide read with
/// centimetres of noise (a leg's face at 3.5 m) shows its true aspect again.
Frame denoisedFrame(const Frame& f, const Eigen::Vector3d& ray, double sigma) {
  const Eigen::Matrix3d c = f.axes * f.variance.asDiagonal() * f.axes.transpose();
  return frameOfCovariance(f.mean, c - sigma * sigma * ray * ray.transpose());
}

/// Each voxel's occupied 26-neighbours (ascending voxel index), in one flat array.
class VoxelNeighbours {
 public:
  explicit VoxelNeighbours(const PointGrid& g) : offset_(g.voxelCount() + 1, 0) {
    // Every pair (w, v) of neighbours with w ascending, then bucketed by v (a stable
    // counting sort): each voxel's list comes out ascending without sorting it.
    std::vector<int> from, to;
    from.reserve(static_cast<size_t>(g.voxelCount()) * 9);  // a surface: about 8 each
    to.reserve(from.capacity());
    for (int w = 0; w < g.voxelCount(); ++w)
      g.forEachNeighbourVoxel(w, [&](int v) {
        from.push_back(w);
        to.push_back(v);
        ++offset_[v + 1];
      });
    for (int v = 0; v < g.voxelCount(); ++v) offset_[v + 1] += offset_[v];
    flat_.resize(from.size());
    std::vector<int> fill(offset_.begin(), offset_.end() - 1);
    for (size_t e = 0; e < from.size(); ++e) flat_[fill[to[e]]++] = from[e];
  }
  PointGrid::IndexRange operator[](int v) const {
    return {flat_.data() + offset_[v], flat_.data() + offset_[v + 1]};
  }

 private:
  std::vector<int> offset_, flat_;
};

struct Geodesic {
  double length = 0;                  // m, along voxel centroids, + one cell
  std::vector<Eigen::Vector3d> path;  // voxel centroids from one end to the other
};

/// Dijkstra over the 26-connected voxel graph from `src`; fills dist and prev.
void dijkstra(const PointGrid& g, const VoxelNeighbours& nbr, int src, std::vector<double>& dist,
              std::vector<int>& prev) {
  const int n = g.voxelCount();
  dist.assign(n, std::numeric_limits<double>::infinity());
  prev.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[src] = 0;
  pq.push({0, src});
  while (!pq.empty()) {
    auto [d, v] = pq.top();
    pq.pop();
    if (d > dist[v]) continue;
    for (int w : nbr[v]) {
      const double nd = d + (g.voxelCentroid(v) - g.voxelCentroid(w)).norm();
      if (nd < dist[w]) {
        dist[w] = nd;
        prev[w] = v;
        pq.push({nd, w});
      }
    }
  }
}

int farthest(const std::vector<double>& dist) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(dist.size()); ++i)
    if (std::isfinite(dist[i]) && (best < 0 || dist[i] > dist[best])) best = i;
  return best;
}

/// Geodesic diameter (double sweep) of the largest connected component of the grid;
/// the path along it only when `with_path`.
Geodesic geodesicDiameter(const PointGrid& g, const VoxelNeighbours& nbr, bool with_path) {
  Geodesic out;
  const int n = g.voxelCount();
  if (n == 0) return out;
  // Largest component: start from its first voxel.
  std::vector<int> comp(n, -1);
  int best_comp = -1, best_size = 0, best_seed = 0;
  for (int s = 0, c = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    int size = 0;
    std::vector<int> stack = {s};
    comp[s] = c;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      size += static_cast<int>(g.voxelPoints(v).size());
      for (int w : nbr[v])
        if (comp[w] < 0) {
          comp[w] = c;
          stack.push_back(w);
        }
    }
    if (size > best_size) {
      best_size = size;
      best_comp = c;
      best_seed = s;
    }
    ++c;
  }
  (void)best_comp;
  std::vector<double> dist;
  std::vector<int> prev;
  dijkstra(g, nbr, best_seed, dist, prev);
  const int a = farthest(dist);
  dijkstra(g, nbr, a, dist, prev);
  const int b = farthest(dist);
  out.length = dist[b] + g.cell();
  if (!with_path) return out;
  for (int v = b; v >= 0; v = prev[v]) out.path.push_back(g.voxelCentroid(v));
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

/// The point at arc-length fraction t of a polyline.
Eigen::Vector3d alongPath(const std::vector<Eigen::Vector3d>& path, double t) {
  if (path.size() == 1) return path[0];
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  double target = t * total, acc = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (acc + seg >= target && seg > 0)
      return path[i - 1] + (target - acc) / seg * (path[i] - path[i - 1]);
    acc += seg;
  }
  return path.back();
}

struct Measures {
  double area = 0, roughness = 0;
  Geodesic geo;
  std::vector<Eigen::Vector3d> voxel_normal;
  std::vector<int> voxel_of;  // per local point
};

/// What a caller of measure() reads: everything (fitPart), or only the area and the
/// geodesic length (measureShape), which needs voxel normals only where it estimates a
/// local density and no roughness, path or point-to-voxel map.
enum class MeasureNeeds { kAll, kAreaAndLength };

/// Voxel-grid measurements of a surface patch `pts` whose two largest principal extents
/// are e0 ≥ e1: local normals (toward the sensor), roughness, area, geodesic diameter.
/// `local_area` (optional): m² per point of `pts`. With kAreaAndLength, voxel_normal
/// holds only the normals the area needed (others zero) and roughness, voxel_of and the
/// geodesic path stay empty; area and length are the same as with kAll.
Measures measure(const std::vector<Eigen::Vector3d>& pts, double e0, double e1,
                 const Eigen::Vector3d& sensor_origin, const PartFitOptions& o,
                 const std::vector<double>& local_area, MeasureNeeds needs = MeasureNeeds::kAll) {
  Measures out;
  const bool all = needs == MeasureNeeds::kAll;
  // Voxel grid: local normals, roughness, area, geodesic length.
  const double spacing = std::sqrt(e0 * e1 / static_cast<double>(pts.size()));
  const double cell =
      std::max({o.voxel_spacing_factor * spacing, e0 / o.max_voxels_per_length, 1e-4});
  const PointGrid grid(pts, {}, cell);  // every point of pts
  const int nv = grid.voxelCount();
  const VoxelNeighbours nbr(grid);
  std::vector<Eigen::Vector3d>& voxel_normal = out.voxel_normal;
  voxel_normal.assign(nv, Eigen::Vector3d::Zero());
  std::vector<char> has_normal(nv, 0);
  std::vector<double> voxel_rough;
  // Each voxel's point sums once; a voxel's normal comes from its block's sums.
  std::vector<Moments3> voxel_moments(nv);
  for (int v = 0; v < nv; ++v)
    for (int i : grid.voxelPoints(v)) voxel_moments[v].add(pts[i]);
  // The normal of voxel v (and, with kAll, its roughness), computed once on first use.
  auto normalOf = [&](int v) -> const Eigen::Vector3d& {
    if (has_normal[v]) return voxel_normal[v];
    has_normal[v] = 1;
    Moments3 block = voxel_moments[v];
    int n = static_cast<int>(grid.voxelPoints(v).size());
    for (int w : nbr[v]) {
      block += voxel_moments[w];
      n += static_cast<int>(grid.voxelPoints(w).size());
    }
    const Eigen::Vector3d m = block.sum() / n;
    const Eigen::Matrix3d c = block.scatter().matrix() / n - m * m.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(c);  // closed form: several times faster than the QR iteration
    voxel_normal[v] = es.eigenvectors().col(0);
    if (voxel_normal[v].dot(sensor_origin - grid.voxelCentroid(v)) < 0) voxel_normal[v] *= -1;
    if (all && n >= 6 && nbr[v].size() >= 4)
      voxel_rough.push_back(std::sqrt(std::max(0.0, es.eigenvalues()[0])));
    return voxel_normal[v];
  };
  if (all) {
    for (int v = 0; v < nv; ++v) normalOf(v);  // in voxel order: the roughness median
  }
  if (!voxel_rough.empty()) {
    std::nth_element(voxel_rough.begin(), voxel_rough.begin() + voxel_rough.size() / 2,
                     voxel_rough.end());
    out.roughness = voxel_rough[voxel_rough.size() / 2];
  }

  if (!local_area.empty()) {
    for (double a : local_area) out.area += std::isfinite(a) ? a : 0.0;
  } else {
    // Local density: points per m² in a tangent disc of radius 1.5 cells around each
    // voxel centroid (within one cell of the tangent plane). Boundary voxels (fewer than
    // 8 occupied neighbours, or next to such a voxel) see a partly empty disc and use
    // the median density of the interior voxels instead.
    const double R = 1.5 * cell;
    std::vector<double> density(nv, 0.0);
    std::vector<char> interior(nv, 0);
    std::vector<double> interior_density;
    for (int v = 0; v < nv; ++v) {
      bool in = nbr[v].size() >= 8;
      for (int w : nbr[v]) in = in && nbr[w].size() >= 8;
      interior[v] = in;
      if (!in) continue;
      const Eigen::Vector3d& c = grid.voxelCentroid(v);
      const Eigen::Vector3d& n = normalOf(v);
      const int k = grid.countPointsWithin(c, R * 1.2, [&](const Eigen::Vector3d& d) {
        const double dn = d.dot(n);
        return static_cast<int>(std::abs(dn) <= cell) &
               static_cast<int>((d - dn * n).squaredNorm() <= R * R);
      });
      density[v] = k / (M_PI * R * R);
      interior_density.push_back(density[v]);
    }
    double median_density = 0;
    if (!interior_density.empty()) {
      std::nth_element(interior_density.begin(),
                       interior_density.begin() + interior_density.size() / 2,
                       interior_density.end());
      median_density = interior_density[interior_density.size() / 2];
    }
    for (int v = 0; v < nv; ++v) {
      const double rho = interior[v] ? density[v] : median_density;
      const double count = static_cast<double>(grid.voxelPoints(v).size());
      out.area += rho > 0 ? count / rho : cell * cell / std::max(1.0, normalOf(v).cwiseAbs().sum());
    }
  }

  out.geo = geodesicDiameter(grid, nbr, all);
  if (all) {
    out.voxel_of.assign(pts.size(), -1);
    for (int v = 0; v < nv; ++v)
      for (int i : grid.voxelPoints(v)) out.voxel_of[i] = v;
  }
  return out;
}

}  // namespace

PrincipalBox principalBox(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<int>& indices, double trim_fraction) {
  PrincipalBox box;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(indices.size());
  for (int i : indices) pts.push_back(points[i]);
  if (pts.empty()) return box;
  const Frame f = principalFrame(pts);
  const AxisRanges range = trimmedRanges(pts, f.mean, f.axes, trim_fraction);
  box.centroid = f.mean;
  box.axes = f.axes;
  box.extents = range.hi - range.lo;
  box.center = f.mean + f.axes * ((range.lo + range.hi) / 2);
  return box;
}

SurfaceShape measureShape(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<int>& indices, const Eigen::Vector3d& sensor_origin,
                          const PartFitOptions& o) {
  SurfaceShape sh;
  std::vector<Eigen::Vector3d> pts;
  for (int i : indices) pts.push_back(points[i]);
  if (pts.size() < 3) return sh;
  const Frame f = principalFrame(pts);
  const AxisRanges range = trimmedRanges(pts, f.mean, f.axes, o.trim_fraction);
  const Eigen::Vector3d ext = range.hi - range.lo;
  const double e0 = std::max(ext[0], 1e-9), e1 = std::max(ext[1], 1e-9);
  const Measures m = measure(pts, e0, e1, sensor_origin, o, {}, MeasureNeeds::kAreaAndLength);
  sh.area = m.area;
  sh.length = std::max(m.geo.length, 1e-9);
  sh.thickness = sh.area / sh.length;
  sh.elongation = std::max(e0 / e1, sh.area > 0 ? sh.length * sh.length / sh.area : e0 / e1);
  return sh;
}

PrimitivePart fitPart(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                      const Eigen::Vector3d& sensor_origin, const PartFitOptions& o,
                      const std::vector<Eigen::Vector3d>& normals,
                      const std::vector<double>& point_area) {
  PrimitivePart part;
  part.point_indices = indices;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(indices.size());
  for (int i : indices) pts.push_back(points[i]);
  if (pts.empty()) return part;

  // Principal frame and trimmed extents.
  const Frame f = principalFrame(pts);
  part.centroid = f.mean;
  Eigen::Matrix3d axes = f.axes;
  {
    const AxisRanges range = trimmedRanges(pts, f.mean, axes, o.trim_fraction);
    part.extents = range.hi - range.lo;
  }
  {
    std::vector<double> z;
    z.reserve(pts.size());
    for (const auto& p : pts) z.push_back(p.z());
    std::tie(part.min_z, part.max_z) = trimmedRange(z, o.trim_fraction);
  }
  const double e0 = std::max(part.extents[0], 1e-9), e1 = std::max(part.extents[1], 1e-9);

  std::vector<double> local_area;
  if (!point_area.empty())
    for (int i : indices) local_area.push_back(point_area[i]);
  const Measures ms = measure(pts, e0, e1, sensor_origin, o, local_area);
  part.area = ms.area;
  part.roughness = ms.roughness;
  const Geodesic& geo = ms.geo;
  const double L = std::max(geo.length, 1e-9);
  part.elongation = std::max(e0 / e1, part.area > 0 ? L * L / part.area : e0 / e1);
  part.kind = part.elongation >= o.stick_elongation ? PartKind::kStick : PartKind::kPlate;
  const Eigen::Vector3d ray = f.mean - sensor_origin;
  const double sigma = o.depth_noise.sigma(ray.norm());
  if (part.kind == PartKind::kPlate && sigma > 0) {
    // A plate only because the depth noise widened it: net of the noise (denoisedFrame)
    // its aspect is a stick's. It becomes a stick in the denoised frame, its width and
    // thickness those of a uniform strip of the remaining variance (sqrt(12 var)).
    const Frame g = denoisedFrame(f, ray.normalized(), sigma);
    const double aspect = std::sqrt(g.variance[0] / std::max(g.variance[1], 1e-18));
    if (aspect >= o.stick_elongation) {
      axes = g.axes;
      const AxisRanges range = trimmedRanges(pts, f.mean, axes, o.trim_fraction);
      part.extents = range.hi - range.lo;
      for (int k = 1; k < 3; ++k)
        part.extents[k] = std::min(part.extents[k], std::sqrt(12 * g.variance[k]));
      part.elongation = aspect;
      part.kind = PartKind::kStick;
    }
  }

  // Normals for the quadric fit: given ones, or the voxel estimates.
  std::vector<Eigen::Vector3d> fit_normals;
  fit_normals.reserve(pts.size());
  if (!normals.empty()) {
    for (int i : indices) fit_normals.push_back(normals[i]);
  } else {
    for (size_t i = 0; i < pts.size(); ++i) fit_normals.push_back(ms.voxel_normal[ms.voxel_of[i]]);
  }
  if (o.fit_quadric) part.quadric = fitBestQuadric(pts, fit_normals, o.quadric);

  const Eigen::Vector3d to_sensor = sensor_origin - f.mean;
  if (part.kind == PartKind::kPlate) {
    // Column 2 is the normal, toward the sensor; keep the frame right-handed.
    if (axes.col(2).dot(to_sensor) < 0) axes.col(2) *= -1;
    axes.col(1) = axes.col(2).cross(axes.col(0));
    part.direction = axes.col(2);
    const double rms = std::sqrt(f.variance[2]);
    // Net of the noise: the larger of the roughness measured round each voxel and the
    // sensor's depth noise along the normal (voxels a few noise deviations deep truncate
    // the scatter they hold, so at range the roughness reads less than the noise).
    const double along_normal = sigma * std::abs(ray.normalized().dot(axes.col(2)));
    const double noise = std::max(part.roughness, along_normal);
    const double excess = std::sqrt(std::max(0.0, rms * rms - noise * noise));
    part.deformation = excess / e0;
    part.deformed = part.deformation > o.plate_deformation;
    part.length = part.extents[0];
    part.thickness = part.extents[2];
    // Convexity: quadratic height field w(u, v) along the normal; the dominant principal
    // curvature's sign: negative (edges fall away from the sensor) = convex.
    if (part.deformed && pts.size() >= 6) {
      Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
      for (const auto& p : pts) {
        const Eigen::Vector3d d = p - f.mean;
        const double u = d.dot(axes.col(0)) / e0, v = d.dot(axes.col(1)) / e0,
                     w = d.dot(axes.col(2)) / e0;
        Eigen::Matrix<double, 6, 1> row;
        row << u * u, u * v, v * v, u, v, 1;
        A += row * row.transpose();
        b += row * w;
      }
      const Eigen::Matrix<double, 6, 1> s = A.ldlt().solve(b);
      Eigen::Matrix2d H;
      H << 2 * s[0], s[1], s[1], 2 * s[2];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
      const double k = std::abs(es.eigenvalues()[0]) > std::abs(es.eigenvalues()[1])
                           ? es.eigenvalues()[0]
                           : es.eigenvalues()[1];
      part.convexity = k < 0 ? 1 : -1;
    }
  } else {
    Eigen::Vector3d d = axes.col(0);
    if (d.z() < -1e-9 || (std::abs(d.z()) <= 1e-9 && d.x() < 0)) d = -d;
    axes.col(0) = d;
    if (axes.col(2).dot(to_sensor) < 0) axes.col(2) *= -1;
    axes.col(1) = axes.col(2).cross(axes.col(0));
    part.direction = d;
    // Skeleton straightness: rms distance of the geodesic path to its own line.
    double dev = 0;
    if (geo.path.size() >= 3) {
      const Frame pf = principalFrame(geo.path);
      double s = 0;
      for (const auto& q : geo.path) {
        const Eigen::Vector3d r = q - pf.mean;
        s += (r - r.dot(pf.axes.col(0)) * pf.axes.col(0)).squaredNorm();
      }
      dev = std::sqrt(s / geo.path.size());
    }
    part.deformation = dev / L;
    part.deformed = part.deformation > o.stick_deformation;
    part.length = part.deformed ? L : part.extents[0];
    part.thickness = part.deformed ? part.area / L : part.extents[1];
    if (part.deformed && geo.path.size() >= 3) {
      // Convex toward the sensor when the skeleton's middle is nearer than its chord's.
      const Eigen::Vector3d mid = alongPath(geo.path, 0.5);
      const Eigen::Vector3d chord = (geo.path.front() + geo.path.back()) / 2;
      part.convexity = (sensor_origin - mid).norm() < (sensor_origin - chord).norm() ? 1 : -1;
    }
  }
  part.axes = axes;
  // Box centre in the (re-oriented) frame: recompute the trimmed ranges' midpoints.
  {
    const AxisRanges range = trimmedRanges(pts, f.mean, axes, o.trim_fraction);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += (range.lo[k] + range.hi[k]) / 2 * axes.col(k);
    part.box_center = f.mean + c;
  }

  // Representative points.
  const Eigen::Vector3d a0 = axes.col(0) * part.extents[0] / 2;
  const Eigen::Vector3d a1 = axes.col(1) * part.extents[1] / 2;
  // Box centre projected onto the best plane through the centroid.
  const Eigen::Vector3d bc =
      part.box_center - (part.box_center - f.mean).dot(axes.col(2)) * axes.col(2);
  if (part.kind == PartKind::kStick) {
    if (part.deformed && geo.path.size() >= 2) {
      Eigen::Vector3d e_a = geo.path.front(), e_b = geo.path.back();
      if ((e_b - e_a).dot(part.direction) < 0) std::swap(e_a, e_b);
      const Eigen::Vector3d mid = alongPath(geo.path, 0.5);
      part.representative_points = {e_a, mid, e_b};
    } else {
      const Eigen::Vector3d c = part.box_center -
                                (part.box_center - f.mean).dot(axes.col(1)) * axes.col(1) -
                                (part.box_center - f.mean).dot(axes.col(2)) * axes.col(2);
      part.representative_points = {c - a0, c, c + a0};
    }
  } else if (!part.deformed) {
    part.representative_points = {bc - a0 - a1, bc + a0 - a1, bc - a0 + a1};
  } else {
    // 4 corners (on the surface: the part point nearest to each rectangle corner across
    // the plate), 4 edge midpoints (averages of adjacent corners), centre of mass.
    const Eigen::Vector3d rect[4] = {bc - a0 - a1, bc + a0 - a1, bc + a0 + a1, bc - a0 + a1};
    Eigen::Vector3d corner[4];
    for (int c = 0; c < 4; ++c) {
      double best = std::numeric_limits<double>::infinity();
      corner[c] = rect[c];
      for (const auto& p : pts) {
        const Eigen::Vector3d d = p - rect[c];
        const double in_plane = (d - d.dot(axes.col(2)) * axes.col(2)).squaredNorm();
        if (in_plane < best) {
          best = in_plane;
          corner[c] = p;
        }
      }
    }
    part.representative_points = {corner[0],
                                  corner[1],
                                  corner[2],
                                  corner[3],
                                  (corner[0] + corner[1]) / 2,
                                  (corner[1] + corner[2]) / 2,
                                  (corner[2] + corner[3]) / 2,
                                  (corner[3] + corner[0]) / 2,
                                  f.mean};
  }
  return part;
}

}  // namespace fclass
