#include "engine/relations/free_space.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace fclass {

namespace {

VolumeCensus census(const SegmentedScan& scan, const SpaceOracle* space,
                    const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                    const Eigen::Vector3d& extents, double step,
                    const std::function<bool(const Eigen::Vector3d&)>& keep,
                    const std::vector<int>* candidates) {
  VolumeCensus c;
  if (!(extents.minCoeff() > 0)) return c;
  step = std::max(step, 1e-4);
  int n[3];
  for (;;) {
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, int(std::ceil(extents(k) / step)));
    if (double(n[0]) * n[1] * n[2] <= kMaxVolumeSamples) break;
    step *= 1.25;
  }
  const Eigen::Vector3d half = extents / 2;
  const size_t cells = static_cast<size_t>(n[0]) * n[1] * n[2];
  std::vector<char> hit(cells, 0);
  const size_t count = candidates ? candidates->size() : scan.points.size();
  for (size_t at = 0; at < count; ++at) {
    const size_t i = candidates ? size_t((*candidates)[at]) : at;
    const Eigen::Vector3d q = axes.transpose() * (scan.points[i] - center);
    if (std::abs(q.x()) > half.x() || std::abs(q.y()) > half.y() || std::abs(q.z()) > half.z())
      continue;
    ++c.points_inside;
    ++c.points_by_part[i < scan.point_part.size() ? scan.point_part[i] : -1];
    int idx[3];
    for (int k = 0; k < 3; ++k)
      idx[k] = std::clamp(int((q(k) + half(k)) / extents(k) * n[k]), 0, n[k] - 1);
    hit[(size_t(idx[0]) * n[1] + idx[1]) * n[2] + idx[2]] = 1;
  }
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j) {
      bool in_column = false, blocked = false;
      for (int k = 0; k < n[2]; ++k) {
        const Eigen::Vector3d q((i + 0.5) / n[0] * extents.x() - half.x(),
                                (j + 0.5) / n[1] * extents.y() - half.y(),
                                (k + 0.5) / n[2] * extents.z() - half.z());
        if (keep && !keep(q)) continue;
        ++c.samples;
        in_column = true;
        if (hit[(size_t(i) * n[1] + j) * n[2] + k]) {
          ++c.occupied;
          blocked = true;
          continue;
        }
        if (!space) {
          ++c.unknown;
          continue;
        }
        if (space->query(center + axes * q) == SpaceState::kFree)
          ++c.free;
        else
          ++c.unknown;
      }
      c.columns += in_column ? 1 : 0;
      c.blocked_columns += blocked ? 1 : 0;
    }
  return c;
}

}  // namespace

VolumeCensus censusBox(const SegmentedScan& scan, const SpaceOracle* space,
                       const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                       const Eigen::Vector3d& extents, double step,
                       const std::function<bool(const Eigen::Vector3d&)>& keep) {
  return census(scan, space, center, axes, extents, step, keep, nullptr);
}

VolumeCensus censusBoxAmong(const SegmentedScan& scan, const SpaceOracle* space,
                            const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                            const Eigen::Vector3d& extents, double step,
                            const std::vector<int>& candidates) {
  return census(scan, space, center, axes, extents, step, nullptr, &candidates);
}

double clearanceGrade(const VolumeCensus& c, double max_blocked_fraction) {
  if (c.samples == 0) return 0.5;
  if (c.blockedFraction() > max_blocked_fraction) return 0.0;
  return 1.0 - 0.5 * c.unknownFraction();
}

std::string describeCensus(const VolumeCensus& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "scan points block %d of %d columns (%.1f%%), %.0f%% unseen",
                c.blocked_columns, c.columns, 100.0 * c.blockedFraction(),
                100.0 * c.unknownFraction());
  std::string out = buf;
  if (c.blocked_columns == 0 || c.points_by_part.empty()) return out;
  // whose points they are, most first (at most three)
  std::vector<std::pair<int, int>> by(c.points_by_part.begin(), c.points_by_part.end());
  std::stable_sort(by.begin(), by.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  out += " (points of ";
  for (size_t k = 0; k < by.size() && k < 3; ++k) {
    if (k) out += ", ";
    out += by[k].first >= 0 ? "part " + std::to_string(by[k].first) : std::string("no part");
    out += ": " + std::to_string(by[k].second);
  }
  return out + ")";
}

Box boxAboveSurface(const PartSetShape& s, double height, double margin, double shrink) {
  Box b;
  Eigen::Vector3d n = s.normal.normalized();
  Eigen::Vector3d u = s.axes.col(0) - s.axes.col(0).dot(n) * n;
  if (u.norm() < 1e-6) u = n.unitOrthogonal();
  u.normalize();
  const Eigen::Vector3d v = n.cross(u);
  // the rectangle's extents along u and v from the shape's principal extents
  const double eu = s.extents(0), ev = s.extents(1);
  b.axes.col(0) = u;
  b.axes.col(1) = v;
  b.axes.col(2) = n;
  const double top_of_surface = 0.5 * s.extents(2);
  b.extents = Eigen::Vector3d(eu * shrink, ev * shrink, std::max(height - margin, 1e-3));
  b.center = s.box_center + n * (top_of_surface + margin + b.extents.z() / 2);
  return b;
}

VolumeCensus censusBox(const SegmentedScan& scan, const SpaceOracle* space, const Box& box,
                       double step, const std::function<bool(const Eigen::Vector3d&)>& keep) {
  return censusBox(scan, space, box.center, box.axes, box.extents, step, keep);
}

}  // namespace fclass
