#include "engine/parts/cross_splitting.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace fclass {

namespace {

/// One connected group of off-spine cells on one side of the spine.
struct Lobe {
  std::vector<int> members;   ///< indices into the part's point list
  double reach = 0;           ///< m, farthest point from the spine's edge
  double s_lo = 0, s_hi = 0;  ///< m, extent along the spine
};

/// The reading of the planform for one spine direction.
struct Reading {
  bool valid = false;
  double symmetry = 0;                ///< smaller / larger main lobe (points)
  double width = 0;                   ///< m, the spine's width
  double lobes_lo = 0, lobes_hi = 0;  ///< m, the main lobes' extent along the spine
  std::vector<int> spine;
  std::vector<Lobe> lobes;                 ///< those large enough to be pieces
  std::vector<Lobe> specks;                ///< the other off-spine components
  std::vector<double> s;                   ///< per point: its position along the spine (m)
  std::vector<std::pair<int, int>> cells;  ///< per point: its grid cell
};

/// Longest run of slices along the spine without spine points: two cells, a dropout
/// or a stripe the sensor missed across a fuselage.
constexpr int kMaxSpineGap = 2;
/// Points the spine's direction is looked for on (a planform's shape shows in a few
/// thousand of its points; a 0.3 m wing seen at 1.5 m has 2-5 thousand).
constexpr int kMaxSearchPoints = 4000;
/// Smallest share of the spine band's cells that hold points: the band is the spine's
/// width (the 40th percentile of the planform's) plus a cell each side, which a straight
/// body fills to 0.7-0.9 less the sensor's dropouts.
constexpr double kMinSpineFill = 0.6;

double percentile(std::vector<int> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

Reading readDirection(const std::vector<Eigen::Vector2d>& uv, double theta, double h,
                      const CrossSplitOptions& o) {
  Reading r;
  const Eigen::Vector2d d(std::cos(theta), std::sin(theta)), e(-d.y(), d.x());
  const int n = static_cast<int>(uv.size());
  std::vector<double> s(n), t(n);
  double s0 = 1e300, t0 = 1e300, s1 = -1e300;
  for (int i = 0; i < n; ++i) {
    s[i] = uv[i].dot(d);
    t[i] = uv[i].dot(e);
    s0 = std::min(s0, s[i]);
    s1 = std::max(s1, s[i]);
    t0 = std::min(t0, t[i]);
  }
  const int slices = static_cast<int>((s1 - s0) / h) + 1;
  if (slices < 5) return r;
  // Occupied cells per slice: the planform's width across the spine direction.
  std::vector<std::pair<int, int>> cells(n);
  for (int i = 0; i < n; ++i)
    cells[i] = {static_cast<int>((s[i] - s0) / h), static_cast<int>((t[i] - t0) / h)};
  std::vector<std::pair<int, int>> uniq = cells;
  std::sort(uniq.begin(), uniq.end());
  uniq.erase(std::unique(uniq.begin(), uniq.end()), uniq.end());
  std::vector<int> across(slices, 0);
  for (const auto& c : uniq) ++across[c.first];
  std::vector<int> occupied;
  for (int c : across)
    if (c > 0) occupied.push_back(c);
  const double width_cells = percentile(occupied, 0.4);
  const double width = width_cells * h;
  // The spine's centre line, fitted through the narrow slices' mean positions.
  std::vector<double> sum_t(slices, 0.0);
  std::vector<int> count(slices, 0);
  for (int i = 0; i < n; ++i) {
    sum_t[cells[i].first] += t[i];
    ++count[cells[i].first];
  }
  double sw = 0, ss = 0, st = 0, sss = 0, sst = 0;
  for (int k = 0; k < slices; ++k) {
    if (count[k] == 0 || across[k] > 1.5 * width_cells + 1) continue;
    const double sk = s0 + (k + 0.5) * h, tk = sum_t[k] / count[k];
    sw += 1;
    ss += sk;
    st += tk;
    sss += sk * sk;
    sst += sk * tk;
  }
  if (sw < 4) return r;
  const double det = sw * sss - ss * ss;
  const double b = std::abs(det) > 1e-18 ? (sw * sst - ss * st) / det : 0.0;
  const double a = (st - b * ss) / sw;
  const double half = 0.5 * width + h;
  // Off-spine points, grouped into 8-connected components of cells on each side.
  std::vector<signed char> side_of(n, -1);  // -1: on the spine
  int off_count[2] = {0, 0};
  double spine_lo = 1e300, spine_hi = -1e300;
  for (int i = 0; i < n; ++i) {
    const double off_line = t[i] - (a + b * s[i]);
    if (std::abs(off_line) <= half) {
      r.spine.push_back(i);
      spine_lo = std::min(spine_lo, s[i]);
      spine_hi = std::max(spine_hi, s[i]);
    } else {
      side_of[i] = off_line > 0 ? 1 : 0;
      ++off_count[side_of[i]];
    }
  }
  const size_t min_piece = static_cast<size_t>(std::ceil(o.min_piece_fraction * n));
  if (r.spine.empty() || off_count[0] < static_cast<int>(min_piece) ||
      off_count[1] < static_cast<int>(min_piece))
    return r;  // no lobe on one side
  // The spine is one band, filled: at least kMinSpineFill of its cells hold points, and
  // no run of more than kMaxSpineGap slices lacks them (a diagonal through an H or a
  // frame crosses empty space).
  {
    std::vector<std::pair<int, int>> spine_cells;
    for (int i : r.spine) spine_cells.push_back(cells[i]);
    std::sort(spine_cells.begin(), spine_cells.end());
    spine_cells.erase(std::unique(spine_cells.begin(), spine_cells.end()), spine_cells.end());
    const double band_cells = std::max(1.0, (spine_hi - spine_lo) / h) * (2 * half / h);
    if (static_cast<double>(spine_cells.size()) < kMinSpineFill * band_cells) return r;
  }
  std::vector<char> has_spine(slices, 0);
  for (int i : r.spine) has_spine[cells[i].first] = 1;
  int gap = 0;
  bool started = false;
  for (int k = 0; k < slices; ++k) {
    if (has_spine[k]) {
      started = true;
      gap = 0;
    } else if (started && ++gap > kMaxSpineGap) {
      bool more = false;
      for (int m = k; m < slices && !more; ++m) more = has_spine[m];
      if (more) return r;
    }
  }
  std::map<std::pair<int, int>, std::vector<int>> off[2];
  for (int i = 0; i < n; ++i)
    if (side_of[i] >= 0) off[side_of[i]][cells[i]].push_back(i);
  std::vector<Lobe> side_lobes[2];
  for (int side = 0; side < 2; ++side) {
    std::map<std::pair<int, int>, int> seen;
    for (const auto& kv : off[side]) {
      if (seen.count(kv.first)) continue;
      Lobe lobe;
      lobe.s_lo = 1e300;
      lobe.s_hi = -1e300;
      std::vector<std::pair<int, int>> stack = {kv.first};
      seen[kv.first] = 1;
      while (!stack.empty()) {
        const std::pair<int, int> c = stack.back();
        stack.pop_back();
        for (int i : off[side].at(c)) {
          lobe.members.push_back(i);
          const double dist = std::abs(t[i] - (a + b * s[i])) - 0.5 * width;
          lobe.reach = std::max(lobe.reach, dist);
          lobe.s_lo = std::min(lobe.s_lo, s[i]);
          lobe.s_hi = std::max(lobe.s_hi, s[i]);
        }
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy) {
            const std::pair<int, int> nb{c.first + dx, c.second + dy};
            if (off[side].count(nb) && !seen.count(nb)) {
              seen[nb] = 1;
              stack.push_back(nb);
            }
          }
      }
      side_lobes[side].push_back(std::move(lobe));
    }
  }
  const Lobe* main[2] = {nullptr, nullptr};
  for (int side = 0; side < 2; ++side)
    for (const Lobe& l : side_lobes[side])
      if (!main[side] || l.members.size() > main[side]->members.size()) main[side] = &l;
  for (const Lobe* l : main)  // a branch off a stem stays whole (a leg with a stretcher)
    if (!l || l->members.size() < min_piece || l->reach < o.min_lobe_reach * width) return r;
  const double n0 = static_cast<double>(main[0]->members.size());
  const double n1 = static_cast<double>(main[1]->members.size());
  r.symmetry = std::min(n0, n1) / std::max(n0, n1);
  if (r.symmetry < o.min_lobe_symmetry) return r;
  // The two main lobes stand at the same station along the spine ...
  const double overlap =
      std::min(main[0]->s_hi, main[1]->s_hi) - std::max(main[0]->s_lo, main[1]->s_lo);
  const double shorter = std::min(main[0]->s_hi - main[0]->s_lo, main[1]->s_hi - main[1]->s_lo);
  if (overlap < 0.3 * shorter) return r;
  // ... and the spine runs on past them at both ends (a cross, not a T or an H).
  const double lobes_lo = std::min(main[0]->s_lo, main[1]->s_lo);
  const double lobes_hi = std::max(main[0]->s_hi, main[1]->s_hi);
  if (spine_lo > lobes_lo - width || spine_hi < lobes_hi + width) return r;
  r.valid = true;
  r.width = width;
  r.lobes_lo = lobes_lo;
  r.lobes_hi = lobes_hi;
  r.s = s;
  r.cells = cells;
  for (int side = 0; side < 2; ++side)
    for (Lobe& l : side_lobes[side]) {
      if (l.members.size() >= min_piece && l.reach >= width) {
        r.lobes.push_back(std::move(l));
      } else {
        r.specks.push_back(std::move(l));
      }
    }
  return r;
}

}  // namespace

CrossSplit splitCross(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& idx,
                      const PrimitivePart& part, const CrossSplitOptions& o) {
  CrossSplit out;
  const int n = static_cast<int>(idx.size());
  if (!o.enabled || n < o.min_points || !(part.area > 0)) return out;
  if (part.extents(2) > o.max_flatness * part.extents(1)) return out;
  if (part.area > o.max_fill * part.extents(0) * part.extents(1)) return out;
  const Eigen::Vector3d a0 = part.axes.col(0), a1 = part.axes.col(1);
  std::vector<Eigen::Vector2d> uv(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = points[idx[i]] - part.centroid;
    uv[i] = {q.dot(a0), q.dot(a1)};
  }
  // Twice the mean point spacing: cells the planform fills without holes.
  const double h = std::max(0.002, 2.0 * std::sqrt(part.area / n));
  // The spine's direction is looked for on at most kMaxSearchPoints of the points (every
  // k-th, at the coarser cells their spacing needs), then read on all of them.
  const int every = (n + kMaxSearchPoints - 1) / kMaxSearchPoints;
  std::vector<Eigen::Vector2d> sample;
  for (int i = 0; i < n; i += every) sample.push_back(uv[i]);
  const double h_sample = h * std::sqrt(static_cast<double>(every));
  Reading best;
  double best_theta = 0;
  const int steps = std::max(1, static_cast<int>(std::lround(180.0 / o.angle_step_deg)));
  for (int k = 0; k < steps; ++k) {
    const double theta = M_PI * k / steps;
    Reading r = readDirection(sample, theta, h_sample, o);
    if (!r.valid) continue;
    const bool better = !best.valid || r.symmetry > best.symmetry + 1e-9 ||
                        (std::abs(r.symmetry - best.symmetry) <= 1e-9 && r.width < best.width);
    if (better) {
      best = std::move(r);
      best_theta = theta;
    }
  }
  if (best.valid && every > 1) best = readDirection(uv, best_theta, h, o);
  if (!best.valid || best.lobes.empty()) return out;
  // Pieces: the hub (the spine where the main lobes stand), the spine's two arms beyond
  // them, the lobes. Which band is the spine the planform alone cannot always tell (two
  // wings and a fuselage's fore- and aft-body are four arms alike): hub and arms leave
  // it to the recognizers.
  std::vector<std::vector<int>> local(3);
  for (int i : best.spine)
    local[best.s[i] < best.lobes_lo ? 1 : best.s[i] > best.lobes_hi ? 2 : 0].push_back(i);
  if (local[0].empty()) return out;  // no hub: the lobes do not meet the spine
  for (const Lobe& l : best.lobes) local.push_back(l.members);
  const size_t min_piece = static_cast<size_t>(std::ceil(o.min_piece_fraction * n));
  for (size_t k = 1; k < 3; ++k)  // an arm too small is part of the hub
    if (local[k].size() < min_piece) {
      local[0].insert(local[0].end(), local[k].begin(), local[k].end());
      local[k].clear();
    }
  local.erase(std::remove_if(local.begin() + 1, local.end(),
                             [](const std::vector<int>& v) { return v.empty(); }),
              local.end());
  // Common boundaries: points with a cell of another piece among their 8 neighbours.
  std::vector<int> piece_of(n, -1);
  for (size_t k = 0; k < local.size(); ++k)
    for (int i : local[k]) piece_of[i] = static_cast<int>(k);
  std::map<std::pair<int, int>, std::vector<int>> cell_pieces;
  auto mark = [&](int i) {
    std::vector<int>& v = cell_pieces[best.cells[i]];
    if (std::find(v.begin(), v.end(), piece_of[i]) == v.end()) v.push_back(piece_of[i]);
  };
  for (int i = 0; i < n; ++i)
    if (piece_of[i] >= 0) mark(i);
  // An off-spine speck too small for a piece joins the piece it touches most, or, touching
  // none, the piece of the point nearest to it in the plane.
  for (const Lobe& speck : best.specks) {
    std::map<int, int> touches;
    for (int i : speck.members)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          auto it = cell_pieces.find({best.cells[i].first + dx, best.cells[i].second + dy});
          if (it != cell_pieces.end())
            for (int k : it->second) ++touches[k];
        }
    int to = 0, most = 0;
    for (const auto& kv : touches)
      if (kv.second > most) to = kv.first, most = kv.second;
    if (most == 0) {
      double nearest = 1e300;
      const Eigen::Vector2d& q = uv[speck.members.front()];
      for (int i = 0; i < n; ++i)
        if (piece_of[i] >= 0 && (uv[i] - q).squaredNorm() < nearest) {
          nearest = (uv[i] - q).squaredNorm();
          to = piece_of[i];
        }
    }
    for (int i : speck.members) {
      piece_of[i] = to;
      local[to].push_back(i);
      mark(i);
    }
  }
  std::map<std::pair<int, int>, int> boundary;
  for (int i = 0; i < n; ++i) {
    std::vector<int> touched;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        auto it = cell_pieces.find({best.cells[i].first + dx, best.cells[i].second + dy});
        if (it == cell_pieces.end()) continue;
        for (int k : it->second)
          if (k > piece_of[i] && std::find(touched.begin(), touched.end(), k) == touched.end())
            touched.push_back(k);
      }
    for (int k : touched) ++boundary[{piece_of[i], k}];
  }
  for (const std::vector<int>& piece : local) {
    std::vector<int> g;
    g.reserve(piece.size());
    for (int i : piece) g.push_back(idx[i]);
    std::sort(g.begin(), g.end());
    out.pieces.push_back(std::move(g));
  }
  for (const auto& kv : boundary)
    out.boundaries.push_back({kv.first.first, kv.first.second, kv.second});
  return out;
}

}  // namespace fclass
