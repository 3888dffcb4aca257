#include "engine/relations/level_sub_surface.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/parts/strided_sample.h"

namespace fclass {
namespace {

/// One height-map cell: its grid key, its points and what their heights say.
struct Cell {
  std::pair<int, int> key;
  std::vector<int> points;
  double median = 0;        ///< m, median height
  double median_sigma = 0;  ///< m, the median's noise (1.2533 σ / sqrt(n))
  double band = 0;          ///< m, how far from the median a point of the surface lies
  bool level = false;
};

/// The value at fraction `q` of the sorted `v` (nearest rank).
double rankValue(const std::vector<double>& v, double q) {
  const double at = q * static_cast<double>(v.size() - 1);
  return v[static_cast<size_t>(std::lround(at))];
}

}  // namespace

LevelSubSurface levelSubSurface(const SegmentedScan& scan, int part,
                                const LevelSubSurfaceOptions& o) {
  LevelSubSurface out;
  if (part < 0 || part >= static_cast<int>(scan.parts.size())) return out;
  const PrimitivePart& p = scan.parts[part];
  if (p.point_indices.empty()) return out;
  const std::vector<int> binned = stridedSample(p.point_indices, o.max_points);
  const double dense =
      p.area > 0 ? std::sqrt(o.points_per_cell * p.area / static_cast<double>(binned.size())) : 0;
  const double cell =
      std::clamp(std::max(p.extents(0) / o.cells_per_length, dense), o.min_cell, o.max_cell);
  out.cell = cell;
  const double slope_rise = cell * std::tan(o.max_slope);

  // Bin the points by (x, y) cell, in key order.
  std::vector<std::pair<std::pair<int, int>, int>> keyed;
  keyed.reserve(binned.size());
  for (int i : binned) {
    const Eigen::Vector3d& q = scan.points[i];
    keyed.push_back(
        {{static_cast<int>(std::floor(q.x() / cell)), static_cast<int>(std::floor(q.y() / cell))},
         i});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Cell> cells;
  for (size_t k = 0; k < keyed.size();) {
    Cell c;
    c.key = keyed[k].first;
    for (; k < keyed.size() && keyed[k].first == c.key; ++k) c.points.push_back(keyed[k].second);
    cells.push_back(std::move(c));
  }

  // Each cell's heights: level when their spread is what noise, slope and relief make.
  std::vector<double> z;
  for (Cell& c : cells) {
    if (static_cast<int>(c.points.size()) < o.min_cell_points) continue;
    z.clear();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : c.points) {
      z.push_back(scan.points[i].z());
      mean += scan.points[i];
    }
    mean /= static_cast<double>(c.points.size());
    std::sort(z.begin(), z.end());
    const double sigma = scan.noiseAt(mean);
    c.median = rankValue(z, 0.5);
    c.median_sigma = 1.2533 * sigma / std::sqrt(static_cast<double>(z.size()));
    // The middle half of the heights: a cell where the surface meets an upright (an arm,
    // the back's foot) is level when the surface holds most of it.
    const double spread = rankValue(z, 0.75) - rankValue(z, 0.25);
    c.level = spread <= 1.35 * sigma + 0.5 * slope_rise + o.relief;
    // Two sigma of noise, half the slope's rise over the cell and the relief either side
    // of the median: the cell's points on the surface (not a back's foot in the cell).
    c.band = 2 * sigma + 0.5 * slope_rise + o.relief;
  }

  // Groups of side-neighbouring level cells whose heights join.
  auto find = [&](std::pair<int, int> key) -> int {
    const auto it =
        std::lower_bound(cells.begin(), cells.end(), key,
                         [](const Cell& c, const std::pair<int, int>& k) { return c.key < k; });
    return it != cells.end() && it->key == key ? static_cast<int>(it - cells.begin()) : -1;
  };
  std::vector<char> grouped(cells.size(), 0);
  std::vector<int> best;
  std::vector<int> stack, members;
  for (size_t start = 0; start < cells.size(); ++start) {
    if (!cells[start].level || grouped[start]) continue;
    members.clear();
    stack = {static_cast<int>(start)};
    grouped[start] = 1;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      members.push_back(at);
      const Cell& c = cells[at];
      const std::pair<int, int> sides[4] = {{c.key.first + 1, c.key.second},
                                            {c.key.first - 1, c.key.second},
                                            {c.key.first, c.key.second + 1},
                                            {c.key.first, c.key.second - 1}};
      for (const auto& key : sides) {
        const int nb = find(key);
        if (nb < 0 || grouped[nb] || !cells[nb].level) continue;
        const double step = std::abs(cells[nb].median - c.median);
        const double allowed =
            slope_rise + o.relief + 2 * std::hypot(c.median_sigma, cells[nb].median_sigma);
        if (step > allowed) continue;
        grouped[nb] = 1;
        stack.push_back(nb);
      }
    }
    if (members.size() > best.size()) best = members;
  }
  if (static_cast<int>(best.size()) < o.min_cells) return out;

  std::sort(best.begin(), best.end());
  for (int c : best)
    for (int i : cells[c].points)
      if (std::abs(scan.points[i].z() - cells[c].median) <= cells[c].band) out.points.push_back(i);
  std::sort(out.points.begin(), out.points.end());
  out.share = static_cast<double>(out.points.size()) / static_cast<double>(binned.size());
  out.cells = static_cast<int>(best.size());
  out.area = out.cells * cell * cell;
  out.shape = describePoints(scan, out.points, out.area);
  double sq = 0;
  for (int i : out.points) {
    const double d = (scan.points[i] - out.shape.centroid).dot(out.shape.axes.col(2));
    sq += d * d;
  }
  const double rms2 = sq / static_cast<double>(out.points.size());
  const double sigma = scan.noiseAt(out.shape.centroid);
  out.deformation =
      std::sqrt(std::max(0.0, rms2 - sigma * sigma)) / std::max(out.shape.extents(0), 1e-9);
  // The middle half of the rectangle, seen from above: which grid cells' centres it
  // holds, and how many of those are the sub-surface's.
  Eigen::Vector2d u(out.shape.axes(0, 0), out.shape.axes(1, 0));
  if (u.norm() < 1e-9) u = Eigen::Vector2d::UnitX();
  u.normalize();
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d centre(out.shape.box_center.x(), out.shape.box_center.y());
  // Half the rectangle's sides projected on the floor, halved again for the middle.
  const Eigen::Vector3d a0 = out.shape.axes.col(0), a1 = out.shape.axes.col(1);
  const double half_u = 0.25 * out.shape.extents(0) * Eigen::Vector2d(a0.x(), a0.y()).norm();
  const double half_v = 0.25 * out.shape.extents(1) * Eigen::Vector2d(a1.x(), a1.y()).norm();
  const double reach = std::hypot(half_u, half_v);
  std::vector<char> mine(cells.size(), 0);
  for (int c : best) mine[c] = 1;
  int inside = 0, held = 0;
  const int i0 = static_cast<int>(std::floor((centre.x() - reach) / cell));
  const int i1 = static_cast<int>(std::floor((centre.x() + reach) / cell));
  const int j0 = static_cast<int>(std::floor((centre.y() - reach) / cell));
  const int j1 = static_cast<int>(std::floor((centre.y() + reach) / cell));
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) {
      const Eigen::Vector2d d = Eigen::Vector2d((i + 0.5) * cell, (j + 0.5) * cell) - centre;
      if (std::abs(d.dot(u)) > half_u || std::abs(d.dot(v)) > half_v) continue;
      ++inside;
      const int c = find({i, j});
      held += c >= 0 && mine[c];
    }
  out.middle_fill = inside > 0 ? static_cast<double>(held) / inside : 1.0;
  out.found = true;
  return out;
}

}  // namespace fclass
