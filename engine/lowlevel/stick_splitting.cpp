#include "engine/lowlevel/stick_splitting.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/core/scatter.h"
#include "engine/lowlevel/point_spread.h"
#include "engine/lowlevel/region_members.h"

namespace fclass {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// Regions filling more of their principal rectangle than this are not examined.
constexpr double kMaxFillToSplit = 0.7;
/// Cells per side of the occupancy grid over a region's principal rectangle.
constexpr int kFillGrid = 32;

/// The fraction of the region's bounding rectangle in its principal plane (a
/// kFillGrid-cell grid over the longer side) that its points occupy: near 1 for a
/// plate or a straight stick, low for sticks meeting at an angle (an L, a Π).
double rectangleFill(const Scan& scan, const std::vector<int>& pts) {
  const PointSpread spread = pointSpread(scan, pts);
  const Eigen::Vector3d& mean = spread.mean;
  const Eigen::Vector3d a = spread.axes.col(2), b = spread.axes.col(1);
  double a0 = INFINITY, a1 = -INFINITY, b0 = INFINITY, b1 = -INFINITY;
  for (int i : pts) {
    const Eigen::Vector3d d = scan.points[i].cast<double>() - mean;
    a0 = std::min(a0, d.dot(a)), a1 = std::max(a1, d.dot(a));
    b0 = std::min(b0, d.dot(b)), b1 = std::max(b1, d.dot(b));
  }
  const double cell = std::max(a1 - a0, 1e-6) / kFillGrid;
  const int nb = std::max(1, static_cast<int>(std::ceil((b1 - b0) / cell)));
  std::vector<char> used(static_cast<std::size_t>(kFillGrid + 1) * (nb + 1), 0);
  int occupied = 0;
  for (int i : pts) {
    const Eigen::Vector3d d = scan.points[i].cast<double>() - mean;
    const int ia = std::min(kFillGrid, static_cast<int>((d.dot(a) - a0) / cell));
    const int ib = std::min(nb, static_cast<int>((d.dot(b) - b0) / cell));
    char& u = used[static_cast<std::size_t>(ib) * (kFillGrid + 1) + ia];
    if (!u) u = 1, ++occupied;
  }
  return static_cast<double>(occupied) / (static_cast<double>(kFillGrid) * nb);
}
}  // namespace

void splitStickRegions(const Scan& scan, const NormalField& field, const Neighbourhood& neighbours,
                       const LowLevelOptions& options, std::vector<int>* label_io) {
  if (!neighbours.organized() || !scan.organized()) return;
  std::vector<int>& label = *label_io;
  const int n = static_cast<int>(label.size());
  const int width = scan.width;
  RegionMembers regions = regionMembers(label);
  int next_id = regions.next_id;
  const double cos_split = std::cos(options.stick_split_angle_deg * kPi / 180);
  const int max_window = 3 * options.normal_max_window;
  // Frame-sized scratch, allocated when the first region needs it and reset per region.
  std::vector<Eigen::Vector3f> direction;
  std::vector<char> linear;
  std::vector<int> component, assigned;
  for (const auto& [id, pts] : regions.points) {
    if (static_cast<int>(pts.size()) < 2 * options.min_region_points) continue;
    // A region that fills its principal rectangle is one plate or one straight stick.
    if (rectangleFill(scan, pts) > kMaxFillToSplit) continue;
    if (linear.empty()) {
      direction.assign(n, Eigen::Vector3f::Zero());
      linear.assign(n, 0);
      component.assign(n, -1);
      assigned.assign(n, -1);
    }
    // Local scatter of the region's own points around each point.
    int linear_count = 0;
    for (int i : pts) {
      const int base = field.window.empty() || field.window[i] == 0 ? options.normal_min_window
                                                                    : field.window[i];
      const int w = std::clamp(
          static_cast<int>(std::lround(base * options.stick_split_radius / options.normal_radius)),
          1, max_window);
      const int step = std::max(1, w / 4);  // about 9 × 9 samples whatever the window
      const int u = i % width, v = i / width;
      Moments3 moments;
      int count = 0;
      for (int vv = std::max(0, v - w); vv <= std::min(scan.height - 1, v + w); vv += step)
        for (int uu = std::max(0, u - w); uu <= std::min(width - 1, u + w); uu += step) {
          const int j = vv * width + uu;
          if (label[j] != id) continue;
          moments.add(scan.points[j].cast<double>());
          ++count;
        }
      if (count < 6) continue;
      const Eigen::Vector3d mean = moments.sum() / count;
      const Eigen::Matrix3d cov = moments.scatter().matrix() / count - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(cov);  // closed form: several times faster than the QR iteration
      const double l1 = es.eigenvalues()(2), l2 = es.eigenvalues()(1);
      if (l1 >= options.stick_linearity * std::max(l2, 1e-12)) {
        linear[i] = 1;
        direction[i] = es.eigenvectors().col(2).cast<float>();
        ++linear_count;
      }
    }
    if (linear_count < options.stick_split_fraction * static_cast<double>(pts.size())) {
      for (int i : pts) linear[i] = 0;
      continue;
    }
    // Components of linear points with consistent directions.
    std::vector<std::vector<int>> comps;
    std::vector<int> queue;
    for (int seed : pts) {
      if (!linear[seed] || component[seed] >= 0) continue;
      const int c = static_cast<int>(comps.size());
      component[seed] = c;
      comps.emplace_back();
      growComponent(neighbours, seed, &comps.back(), [&](int j, int i) {
        if (label[j] != id || !linear[j] || component[j] >= 0) return false;
        if (std::abs(direction[i].dot(direction[j])) < cos_split) return false;
        component[j] = c;
        return true;
      });
    }
    std::vector<int> big;
    for (std::size_t c = 0; c < comps.size(); ++c)
      if (static_cast<int>(comps[c].size()) >= options.min_region_points)
        big.push_back(static_cast<int>(c));
    if (big.size() >= 2) {
      std::stable_sort(big.begin(), big.end(),
                       [&](int a, int b) { return comps[a].size() > comps[b].size(); });
      // New ids: the largest component keeps `id`; the others get fresh ones. Points of
      // small components and non-linear points join the nearest big one.
      std::vector<int> new_id(comps.size(), -1);
      for (std::size_t k = 0; k < big.size(); ++k) new_id[big[k]] = k == 0 ? id : next_id++;
      queue.clear();
      for (int c : big)
        for (int i : comps[c]) {
          assigned[i] = new_id[c];
          queue.push_back(i);
        }
      std::sort(queue.begin(), queue.end());
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        neighbours.forEachDirect(i, [&](int j, int) {
          if (label[j] != id || assigned[j] >= 0) return;
          assigned[j] = assigned[i];
          queue.push_back(j);
        });
      }
      for (int i : pts)
        if (assigned[i] >= 0) label[i] = assigned[i], assigned[i] = -1;
    }
    for (int i : pts) linear[i] = 0, component[i] = -1;
  }
}

}  // namespace fclass
