#include "engine/lowlevel/support_plane.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/scatter.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A small deterministic generator (SplitMix64): identical sequences on every platform,
/// unlike std::uniform_int_distribution.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0;
  double height(const Eigen::Vector3f& p) const { return n.dot(p.cast<double>()) + d; }
  double height(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

/// Least-squares plane through the points `idx` (PCA: normal = smallest eigenvector).
bool fitPlane(const Scan& scan, const std::vector<int>& idx, Plane* plane, double* rms) {
  if (idx.size() < 3) return false;
  // One pass: moments relative to the first point (well conditioned).
  const Eigen::Vector3d ref = scan.points[idx.front()].cast<double>();
  Moments3 moments;
  for (int i : idx) moments.add(scan.points[i].cast<double>() - ref);
  const double n = static_cast<double>(idx.size());
  const Eigen::Vector3d mean = moments.sum() / n;
  const Eigen::Matrix3d cov = moments.scatter().matrix() / n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Vector3d normal = es.eigenvectors().col(0).normalized();
  plane->n = plane->n.dot(normal) < 0 ? Eigen::Vector3d(-normal) : normal;
  plane->d = -plane->n.dot(mean + ref);
  if (rms) *rms = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  return true;
}

struct Candidate {
  Plane plane;
  int above = 0, below = 0;
  int support = 0;  ///< subsample inliers whose normals agree with the plane
  // above / below: subsample points off the plane on either side.
  double rms = 0;
  bool accepted = false;
  std::string why;
};

}  // namespace

double planeBand(const LowLevelOptions& options, double range) {
  return depthThreshold(options.plane_threshold_base, options.plane_threshold_factor, range);
}

std::vector<int> planeSample(const Scan& scan, const LowLevelOptions& options) {
  std::vector<int> valid;
  valid.reserve(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (!Scan::isHole(scan.points[i])) valid.push_back(static_cast<int>(i));
  const std::size_t n_valid = valid.size();
  const std::size_t m =
      std::min<std::size_t>(n_valid, static_cast<std::size_t>(options.ransac_sample_points));
  std::vector<int> sample(m);
  for (std::size_t k = 0; k < m; ++k) sample[k] = valid[k * n_valid / m];
  return sample;
}

SupportPlane findSupportPlane(const Scan& scan, const std::vector<float>& ranges,
                              const std::vector<Eigen::Vector3f>* normals,
                              const LowLevelOptions& options) {
  const float cos_normal =
      static_cast<float>(std::cos(options.plane_normal_tolerance_deg * kPi / 180));
  // A point supports a plane hypothesis when it lies in the band and, if normals are
  // given, its normal agrees with the plane's (either orientation). Points without a
  // normal count only when `unknown_ok` (least-squares refinement over all points).
  auto normalAgrees = [&](const Eigen::Vector3f& ni, const Eigen::Vector3d& n, bool unknown_ok) {
    if (!std::isfinite(ni.x())) return unknown_ok;
    return std::abs(ni.dot(n.cast<float>())) >= cos_normal;
  };
  auto agrees = [&](int i, const Eigen::Vector3d& n, bool unknown_ok = false) {
    return !normals || normalAgrees((*normals)[i], n, unknown_ok);
  };
  std::vector<int> valid;
  valid.reserve(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (!Scan::isHole(scan.points[i])) valid.push_back(static_cast<int>(i));
  const std::size_t n_valid = valid.size();
  if (n_valid < 3) throw InputError(SourceLocation{scan.source, 0, 0}, "fewer than 3 valid points");

  const bool given = options.up.has_value();
  const Eigen::Vector3d reference =
      given ? options.up->normalized() : options.expected_up.normalized();
  const double max_angle =
      (given ? options.given_up_tolerance_deg : options.max_tilt_from_expected_deg) * kPi / 180;
  const Eigen::Vector3d origin = scan.sensor_origin.cast<double>();

  const std::vector<int> sample = planeSample(scan, options);
  const std::size_t m = sample.size();
  std::vector<float> band(m);
  for (std::size_t k = 0; k < m; ++k)
    band[k] = static_cast<float>(planeBand(options, ranges[sample[k]]));
  // The subsample's points and normals side by side: hypotheses are scored by running
  // over them hundreds of times, and gathering them from the whole frame each time
  // missed the cache.
  std::vector<Eigen::Vector3d> sample_point(m);
  std::vector<Eigen::Vector3f> sample_normal(normals ? m : 0);
  for (std::size_t k = 0; k < m; ++k) {
    sample_point[k] = scan.points[sample[k]].cast<double>();
    if (normals) sample_normal[k] = (*normals)[sample[k]];
  }
  auto sampleAgrees = [&](std::size_t k, const Eigen::Vector3d& n) {
    return !normals || normalAgrees(sample_normal[k], n, false);
  };

  Rng rng(options.ransac_seed);
  std::vector<Candidate> candidates;
  std::vector<char> used(m, 0);
  for (int p = 0; p < options.max_planes; ++p) {
    std::vector<int> remaining;
    for (std::size_t k = 0; k < m; ++k)
      if (!used[k]) remaining.push_back(static_cast<int>(k));
    if (remaining.size() < 3 ||
        remaining.size() < options.min_plane_fraction * static_cast<double>(m))
      break;
    // The remaining points, normals and bands as plain arrays: each hypothesis counts its
    // support over them without branches (hundreds of hypotheses per plane).
    const std::size_t r = remaining.size();
    std::vector<double> rx(r), ry(r), rz(r), rband(r);
    std::vector<float> rnx(r), rny(r), rnz(r);
    for (std::size_t j = 0; j < r; ++j) {
      const auto k = static_cast<std::size_t>(remaining[j]);
      rx[j] = sample_point[k].x(), ry[j] = sample_point[k].y(), rz[j] = sample_point[k].z();
      rband[j] = band[k];
      if (normals)
        rnx[j] = sample_normal[k].x(), rny[j] = sample_normal[k].y(), rnz[j] = sample_normal[k].z();
    }
    // Points of `remaining` in h's band whose normal agrees (sampleAgrees, term by term:
    // a missing normal is NaN and agrees with nothing).
    auto support = [&](const Plane& h) {
      const double nx = h.n.x(), ny = h.n.y(), nz = h.n.z(), d = h.d;
      int count = 0;  // comparisons combined as integers: no branch to mispredict
      if (!normals) {
        for (std::size_t j = 0; j < r; ++j)
          count += static_cast<int>(std::abs(nx * rx[j] + ny * ry[j] + nz * rz[j] + d) <= rband[j]);
        return count;
      }
      const Eigen::Vector3f nf = h.n.cast<float>();
      const float fx = nf.x(), fy = nf.y(), fz = nf.z();
      for (std::size_t j = 0; j < r; ++j) {
        const int in_band =
            static_cast<int>(std::abs(nx * rx[j] + ny * ry[j] + nz * rz[j] + d) <= rband[j]);
        const int normal_ok =
            static_cast<int>(std::abs(rnx[j] * fx + rny[j] * fy + rnz[j] * fz) >= cos_normal);
        count += in_band & normal_ok;
      }
      return count;
    };
    Plane best;
    int best_count = 0;
    const double log_fail = std::log(1 - 0.999);
    int needed = options.ransac_iterations;
    for (int it = 0; it < needed && it < options.ransac_iterations; ++it) {
      const int a = remaining[rng.below(remaining.size())];
      const int b = remaining[rng.below(remaining.size())];
      const int c = remaining[rng.below(remaining.size())];
      if (a == b || b == c || a == c) continue;
      const Eigen::Vector3d pa = scan.points[sample[a]].cast<double>();
      const Eigen::Vector3d nrm = (scan.points[sample[b]].cast<double>() - pa)
                                      .cross(scan.points[sample[c]].cast<double>() - pa);
      if (nrm.norm() < 1e-12) continue;
      Plane h;
      h.n = nrm.normalized();
      h.d = -h.n.dot(pa);
      const int count = support(h);
      if (count > best_count) {
        best_count = count;
        best = h;
        const double w = static_cast<double>(count) / static_cast<double>(remaining.size());
        const double denom = std::log(std::max(1e-12, 1 - w * w * w));
        needed = std::max(50, static_cast<int>(std::ceil(log_fail / denom)));
      }
    }
    if (best_count < 3) break;
    // Refine by least squares on the subsample's supporting points, twice.
    Candidate cand;
    cand.plane = best;
    std::vector<int> inl;
    for (int pass = 0; pass < 2; ++pass) {
      inl.clear();
      for (std::size_t k = 0; k < m; ++k)
        if (std::abs(cand.plane.height(sample_point[k])) <= band[k] &&
            sampleAgrees(k, cand.plane.n))
          inl.push_back(sample[k]);
      if (!fitPlane(scan, inl, &cand.plane, &cand.rms)) break;
    }
    for (int k : remaining)
      if (std::abs(cand.plane.height(sample_point[k])) <= band[k]) used[k] = 1;

    // Orientation: toward the sensor, or along the given up.
    const bool flip =
        given ? cand.plane.n.dot(reference) < 0 : cand.plane.n.dot(origin) + cand.plane.d < 0;
    if (flip) {
      cand.plane.n = -cand.plane.n;
      cand.plane.d = -cand.plane.d;
    }
    // Judge the candidate on the subsample (scale-free ratios; counts scaled up).
    int in_band = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double h = cand.plane.height(sample_point[k]);
      const double t = band[k];
      if (std::abs(h) <= t) {
        ++in_band;
        cand.support += sampleAgrees(k, cand.plane.n);
      } else if (h > t) {
        ++cand.above;
      } else if (h < -2 * t) {
        ++cand.below;
      }
    }
    const double scale = static_cast<double>(n_valid) / static_cast<double>(m);
    // A small object far away (a cup at 2.5 m: a few hundred of 300 000 pixels) can fall
    // between the subsample's points: before calling the plane empty, count what lies
    // above it over every valid point.
    if (cand.above * scale < options.min_cluster_points) {
      double above_all = 0;
      for (int i : valid)
        above_all += cand.plane.height(scan.points[i]) > planeBand(options, ranges[i]) ? 1 : 0;
      cand.above = static_cast<int>(std::ceil(above_all / scale));
    }
    const double angle = std::acos(std::clamp(cand.plane.n.dot(reference), -1.0, 1.0));
    const double off_plane = static_cast<double>(m - in_band);
    std::ostringstream why;
    if (cand.support < options.min_plane_fraction * static_cast<double>(m))
      why << "too few inliers (" << cand.support << " of " << m << " sampled)";
    else if (angle > max_angle)
      why << "normal " << angle * 180 / kPi << " deg from the expected up";
    else if (cand.above * scale < options.min_cluster_points)
      why << "only ~" << cand.above * scale << " points above it";
    else if (cand.below > options.max_below_fraction * off_plane &&
             cand.below > options.max_below_to_above * cand.above)
      why << "~" << cand.below * scale << " points below it";
    cand.why = why.str();
    cand.accepted = cand.why.empty();
    candidates.push_back(std::move(cand));
  }

  SupportPlane out;
  const Candidate* chosen = nullptr;
  for (const Candidate& c : candidates)
    if (c.accepted && (!chosen || c.support > chosen->support)) chosen = &c;
  if (chosen) {
    // Final least squares on every valid point in the band (whose normal, if known,
    // agrees), then the inliers: every valid point in the band.
    Plane plane = chosen->plane;
    double rms = chosen->rms;
    std::vector<int> inliers;
    for (int pass = 0; pass < 2; ++pass) {
      inliers.clear();
      for (int i : valid)
        if (std::abs(plane.height(scan.points[i])) <= planeBand(options, ranges[i]) &&
            (pass == 1 || agrees(i, plane.n, true)))
          inliers.push_back(i);
      if (pass == 0 && !fitPlane(scan, inliers, &plane, &rms)) break;
    }
    out.found = true;
    out.source = given ? UpSource::kGivenPlane : UpSource::kSupportPlane;
    out.normal = plane.n;
    out.offset = plane.d;
    out.inlier_count = static_cast<int>(inliers.size());
    out.inliers = std::move(inliers);
    out.rms = rms;
    return out;
  }
  // Synthetic ground: normal = up through the lowest points.
  std::vector<double> heights;
  heights.reserve(n_valid);
  for (int i : valid) heights.push_back(reference.dot(scan.points[i].cast<double>()));
  const std::size_t k =
      std::min(n_valid - 1, static_cast<std::size_t>(options.synthetic_ground_percentile / 100 *
                                                     static_cast<double>(n_valid)));
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k),
                   heights.end());
  out.found = false;
  out.source = given ? UpSource::kGiven : UpSource::kAssumed;
  out.normal = reference;
  out.offset = -heights[k];
  return out;
}

}  // namespace fclass
