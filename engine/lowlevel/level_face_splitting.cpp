#include "engine/lowlevel/level_face_splitting.h"

#include <algorithm>
#include <cmath>

#include "engine/lowlevel/region_members.h"

namespace fclass {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// Fewer level points than this fraction of the region: no face worth cutting (a leg,
/// an upright panel, a vessel's wall).
constexpr double kMinLevelFraction = 0.2;
/// More: the region is a level plate already (a few bent edge points do not make a
/// support).
constexpr double kMaxLevelFraction = 0.9;

/// The centre of the height window of width 2·half holding the most values of the
/// sorted `h`; ties keep the lowest window.
float densestBandCentre(const std::vector<float>& h, float half) {
  std::size_t best = 0, best_count = 0, hi = 0;
  for (std::size_t lo = 0; lo < h.size(); ++lo) {
    while (hi < h.size() && h[hi] <= h[lo] + 2 * half) ++hi;
    if (hi - lo > best_count) best_count = hi - lo, best = lo;
  }
  return h[best] + half;
}
}  // namespace

void splitLevelFaces(const Scan& scan, const std::vector<float>& ranges, const NormalField& field,
                     const Neighbourhood& neighbours, const LowLevelOptions& options,
                     const Eigen::Vector3f& up, std::vector<int>* label_io) {
  std::vector<int>& label = *label_io;
  const int n = static_cast<int>(label.size());
  RegionMembers regions = regionMembers(label);
  int next_id = regions.next_id;
  const float cos_level = static_cast<float>(std::cos(options.level_face_angle_deg * kPi / 180));
  std::vector<int> part_of;  // frame-sized scratch, -1 outside the region in hand
  std::vector<int> queue;    // the piece below the face in hand
  for (const auto& [id, pts] : regions.points) {
    if (static_cast<int>(pts.size()) < 2 * options.min_region_points) continue;
    std::vector<float> level_heights;
    double range_sum = 0;
    for (int i : pts) {
      range_sum += ranges[i];
      const Eigen::Vector3f& nv = field.normals[i];
      if (std::isfinite(nv.x()) && nv.dot(up) >= cos_level)
        level_heights.push_back(scan.points[i].dot(up));
    }
    const double level = static_cast<double>(level_heights.size()) / pts.size();
    if (level < kMinLevelFraction || level > kMaxLevelFraction) continue;
    const double sigma = options.level_face_noise.sigma(range_sum / pts.size());
    const float half = static_cast<float>(std::max(options.level_face_min_band, 2 * sigma));
    std::sort(level_heights.begin(), level_heights.end());
    const float centre = densestBandCentre(level_heights, half);
    if (part_of.empty()) part_of.assign(n, -1);
    // Band points: face-level normal and height within the band.
    auto inBand = [&](int i) {
      const Eigen::Vector3f& nv = field.normals[i];
      return std::isfinite(nv.x()) && nv.dot(up) >= cos_level &&
             std::abs(scan.points[i].dot(up) - centre) <= half;
    };
    // Components of the band points; the largest is the face.
    std::vector<std::vector<int>> band_comps;
    for (int s : pts) {
      if (part_of[s] >= 0 || !inBand(s)) continue;
      const int c = static_cast<int>(band_comps.size());
      part_of[s] = c;
      band_comps.emplace_back();
      growComponent(neighbours, s, &band_comps.back(), [&](int j, int) {
        if (label[j] != id || part_of[j] >= 0 || !inBand(j)) return false;
        part_of[j] = c;
        return true;
      });
    }
    for (int i : pts) part_of[i] = -1;
    std::size_t face = 0;
    for (std::size_t c = 1; c < band_comps.size(); ++c)
      if (band_comps[c].size() > band_comps[face].size()) face = c;
    if (band_comps.empty() || static_cast<int>(band_comps[face].size()) < options.min_region_points)
      continue;
    // Below the face's rim (half the drop: a board's thickness and rounded edge), the
    // grid-connected pieces are what hangs from it.
    const float drop = static_cast<float>(options.level_face_min_drop);
    const float rim = centre - half - 0.5f * drop;
    auto isLow = [&](int i) { return scan.points[i].dot(up) < rim; };
    for (int s : pts) {
      if (part_of[s] >= 0 || !isLow(s)) continue;
      part_of[s] = 1;
      growComponent(neighbours, s, &queue, [&](int j, int) {
        if (label[j] != id || part_of[j] >= 0 || !isLow(j)) return false;
        part_of[j] = 1;
        return true;
      });
      float lowest = INFINITY;
      for (int i : queue) lowest = std::min(lowest, scan.points[i].dot(up));
      if (static_cast<int>(queue.size()) < options.min_region_points ||
          lowest > centre - half - drop)
        continue;
      const int fresh = next_id++;
      for (int i : queue) label[i] = fresh;
    }
    for (int i : pts) part_of[i] = -1;
  }
}

}  // namespace fclass
