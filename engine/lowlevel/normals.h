// Surface normals and surface variation per point.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {

struct NormalField {
  /// Per scan point: unit normal oriented toward the sensor origin (sensor frame), NaN
  /// where not computed (not asked for, holes, too few neighbours).
  std::vector<Eigen::Vector3f> normals;
  /// Per scan point: surface variation λ0 / (λ0 + λ1 + λ2) of the neighbourhood
  /// covariance (0 on a plane, up to 1/3); NaN where no normal.
  std::vector<float> curvature;
  /// Per scan point: radius (px) of the grid window the normal was estimated over on
  /// organized scans (0 where no normal, and on unorganized scans). Normals are smoothed
  /// over this scale, so it is also the half-width of the band a crease smears into.
  std::vector<std::uint8_t> window;
};

/// Angular spacing (rad) between the rays of horizontally adjacent valid pixels of an
/// organized scan (median over a subsample); 0 when it cannot be measured.
double angularPitch(const Scan& scan);

/// Normals by PCA of each point's neighbourhood (the neighbours may be any valid
/// points). Build once per scan, then compute() or computeSparse() for sets of points.
///
/// Organized scans: a square window whose radius (px) is normal_radius / (range ·
/// pitch), clamped to [normal_min_window, normal_max_window]. Window sums of the 10
/// moments come from integral images over the valid pixels, so holes just drop out.
/// A window containing a depth jump (isDepthJump between 4-neighbours) shrinks, down
/// to half its radius, until it holds none; failing that, half the window (at most
/// 6 px) is summed explicitly, keeping the pixels whose range is within the jump
/// threshold of p's (the depth-relative window): normals do not mix surfaces across an
/// occlusion. Unorganized scans: the normal_k nearest neighbours.
/// The smallest eigenvector comes from a power iteration on the covariance's adjugate
/// (closed form, no general eigensolver in the loop).
class NormalEstimator {
 public:
  /// Keeps references to all arguments; they must outlive the estimator.
  NormalEstimator(const Scan& scan, const std::vector<float>& ranges,
                  const Neighbourhood& neighbours, const LowLevelOptions& options);

  /// Fills `field` (resized to the scan on first use) for the points `indices`, with
  /// integral images over their bounding box (grown by normal_max_window).
  void compute(const std::vector<int>& indices, NormalField* field);

  /// Same for a few scattered points: every window is summed explicitly (at most
  /// 6 px, depth band), with no integral image.
  void computeSparse(const std::vector<int>& indices, NormalField* field) const;

  /// Organized scans: the window radius (px) at `range` (m); 0 on unorganized scans.
  int windowRadius(double range) const;

 private:
  void buildIntegral(int u0, int u1, int v0, int v1);
  void fill(const std::vector<int>& indices, bool integral, NormalField* field) const;
  bool computeOne(int i, bool integral, Eigen::Vector3f* normal, float* curvature,
                  int* window) const;

  const Scan& scan_;
  const std::vector<float>& ranges_;
  const Neighbourhood& neighbours_;
  const LowLevelOptions& options_;
  // Organized scans: integral images over the box [u0_, u1_] × [v0_, v1_].
  int u0_ = 0, u1_ = -1, v0_ = 0, v1_ = -1, bw_ = 0;
  double pitch_ = 0;
  Eigen::Vector3d ref_ = Eigen::Vector3d::Zero();  ///< moments are taken relative to it
  std::unique_ptr<double[]> integral_;             ///< (bw+1)·(bh+1) cells of 10 moments
  std::vector<int> jump_integral_;                 ///< (bw+1)·(bh+1) jump-pixel counts
};

/// Convenience: normals of the points with mask[i] != 0.
NormalField estimateNormals(const Scan& scan, const std::vector<float>& ranges,
                            const std::vector<char>& mask, const Neighbourhood& neighbours,
                            const LowLevelOptions& options);

}  // namespace fclass
