#include "engine/lowlevel/normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/lowlevel/jump_edges.h"

namespace fclass {
namespace {

/// Largest window radius (px) summed explicitly next to depth jumps: keeps the cost
/// of occlusion borders bounded whatever normal_max_window is.
constexpr int kMaxExplicitWindow = 6;

/// The 10 moments of a point set: count, Σx, Σy, Σz, Σxx, Σxy, Σxz, Σyy, Σyz, Σzz.
/// The same sums as Moments3 (engine/core/scatter.h) plus the count, laid out flat as one
/// integral-image pixel of `integral_` holds them, so that a window's moments (four
/// integral pixels combined channel by channel) and an explicit sum feed the same solve().
struct Moments {
  double m[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  void add(double x, double y, double z) {
    m[0] += 1;
    m[1] += x, m[2] += y, m[3] += z;
    m[4] += x * x, m[5] += x * y, m[6] += x * z;
    m[7] += y * y, m[8] += y * z, m[9] += z * z;
  }
};

/// Normal and surface variation from moments (coordinates relative to any reference).
bool solve(const double* m, Eigen::Vector3f* normal, float* curvature) {
  const double n = m[0];
  if (n < 5) return false;
  const double inv_n = 1.0 / n;
  const double mx = m[1] * inv_n, my = m[2] * inv_n, mz = m[3] * inv_n;
  double xx = m[4] * inv_n - mx * mx, xy = m[5] * inv_n - mx * my, xz = m[6] * inv_n - mx * mz;
  double yy = m[7] * inv_n - my * my, yz = m[8] * inv_n - my * mz, zz = m[9] * inv_n - mz * mz;
  const double trace = xx + yy + zz;
  if (!(trace > 0)) return false;
  const double s = 1.0 / trace;  // scale-free: the eigenvalues sum to 1
  xx *= s, xy *= s, xz *= s, yy *= s, yz *= s, zz *= s;
  // Smallest eigenvector by power iteration on the adjugate: adj(C) = det(C)·C⁻¹ has
  // the same eigenvectors with eigenvalues λ1λ2, λ0λ2, λ0λ1, so the normal dominates
  // by a factor λ1/λ0 per step (≫ 1 on surfaces). Its largest column is the start.
  const double a00 = yy * zz - yz * yz, a01 = xz * yz - xy * zz, a02 = xy * yz - xz * yy;
  const double a11 = xx * zz - xz * xz, a12 = xy * xz - xx * yz, a22 = xx * yy - xy * xy;
  const double n0 = a00 * a00 + a01 * a01 + a02 * a02;
  const double n1 = a01 * a01 + a11 * a11 + a12 * a12;
  const double n2 = a02 * a02 + a12 * a12 + a22 * a22;
  double x, y, z;
  if (n0 >= n1 && n0 >= n2) {
    x = a00, y = a01, z = a02;
  } else if (n1 >= n2) {
    x = a01, y = a11, z = a12;
  } else {
    x = a02, y = a12, z = a22;
  }
  const double start = std::max(n0, std::max(n1, n2));
  if (!(start > 1e-24)) {
    // Degenerate (collinear points): no plane.
    return false;
  }
  for (int it = 0; it < 2; ++it) {
    const double nx = a00 * x + a01 * y + a02 * z;
    const double ny = a01 * x + a11 * y + a12 * z;
    const double nz = a02 * x + a12 * y + a22 * z;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(len > 0)) return false;
    x = nx / len, y = ny / len, z = nz / len;
  }
  *normal = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  // Rayleigh quotient = λ0 (the trace is 1): the surface variation.
  const double l0 = x * (xx * x + xy * y + xz * z) + y * (xy * x + yy * y + yz * z) +
                    z * (xz * x + yz * y + zz * z);
  *curvature = static_cast<float>(std::clamp(l0, 0.0, 1.0));
  return true;
}

void orient(Eigen::Vector3f* n, const Eigen::Vector3f& p, const Eigen::Vector3f& origin) {
  if (n->dot(origin - p) < 0) *n = -*n;
}

}  // namespace

double angularPitch(const Scan& scan) {
  if (!scan.organized()) return 0;
  std::vector<double> angles;
  const int w = scan.width, h = scan.height;
  const std::size_t valid = scan.validCount();
  const int stride = std::max<int>(1, static_cast<int>(valid / 20000));
  int seen = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u + 1 < w; ++u) {
      const auto& a = scan.points[v * w + u];
      const auto& b = scan.points[v * w + u + 1];
      if (Scan::isHole(a) || Scan::isHole(b)) continue;
      if (seen++ % stride) continue;
      const Eigen::Vector3d ra = (a - scan.sensor_origin).cast<double>();
      const Eigen::Vector3d rb = (b - scan.sensor_origin).cast<double>();
      const double denom = ra.norm() * rb.norm();
      if (denom <= 0) continue;
      angles.push_back(std::atan2(ra.cross(rb).norm(), ra.dot(rb)));
    }
  }
  if (angles.empty()) return 0;
  std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2),
                   angles.end());
  return angles[angles.size() / 2];
}

NormalEstimator::NormalEstimator(const Scan& scan, const std::vector<float>& ranges,
                                 const Neighbourhood& neighbours, const LowLevelOptions& options)
    : scan_(scan), ranges_(ranges), neighbours_(neighbours), options_(options) {
  if (neighbours.organized()) pitch_ = angularPitch(scan);
}

void NormalEstimator::buildIntegral(int u0, int u1, int v0, int v1) {
  const Scan& scan = scan_;
  const std::vector<float>& ranges = ranges_;
  const LowLevelOptions& options = options_;
  const int w = scan.width, h = scan.height;
  const auto& valid = neighbours_.valid();
  u0_ = u0, u1_ = u1, v0_ = v0, v1_ = v1;
  const int bw = u1 - u0 + 1, bh = v1 - v0 + 1;
  bw_ = bw;
  ref_ = Eigen::Vector3d::Zero();
  for (int v = v0; v <= v1 && ref_.isZero(); ++v) {
    for (int u = u0; u <= u1; ++u) {
      if (valid[v * w + u]) {
        ref_ = scan.points[v * w + u].cast<double>();
        break;
      }
    }
  }
  // Only the first row and column need zeros: every other cell is written below.
  integral_.reset(new double[static_cast<std::size_t>(bw + 1) * (bh + 1) * 10]);
  std::fill(integral_.get(), integral_.get() + static_cast<std::size_t>(bw + 1) * 10, 0.0);
  for (int bv = 1; bv <= bh; ++bv)
    std::fill(integral_.get() + static_cast<std::size_t>(bv) * (bw + 1) * 10,
              integral_.get() + static_cast<std::size_t>(bv) * (bw + 1) * 10 + 10, 0.0);
  jump_integral_.assign(static_cast<std::size_t>(bw + 1) * (bh + 1), 0);
  for (int bv = 0; bv < bh; ++bv) {
    double row[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    int jrow = 0;
    const int v = v0 + bv;
    const double* above = integral_.get() + static_cast<std::size_t>(bv) * (bw + 1) * 10;
    double* cell = integral_.get() + static_cast<std::size_t>(bv + 1) * (bw + 1) * 10;
    const int* jabove = jump_integral_.data() + static_cast<std::size_t>(bv) * (bw + 1);
    int* jcell = jump_integral_.data() + static_cast<std::size_t>(bv + 1) * (bw + 1);
    jcell[0] = 0;
    for (int bu = 0; bu < bw; ++bu) {
      const int u = u0 + bu;
      const int i = v * w + u;
      if (valid[i]) {
        const Eigen::Vector3d q = scan.points[i].cast<double>() - ref_;
        row[0] += 1;
        row[1] += q.x(), row[2] += q.y(), row[3] += q.z();
        row[4] += q.x() * q.x(), row[5] += q.x() * q.y(), row[6] += q.x() * q.z();
        row[7] += q.y() * q.y(), row[8] += q.y() * q.z(), row[9] += q.z() * q.z();
        const float r = ranges[i];
        jrow += (u + 1 < w && valid[i + 1] && isDepthJump(options, r, ranges[i + 1])) ||
                (u > 0 && valid[i - 1] && isDepthJump(options, r, ranges[i - 1])) ||
                (v + 1 < h && valid[i + w] && isDepthJump(options, r, ranges[i + w])) ||
                (v > 0 && valid[i - w] && isDepthJump(options, r, ranges[i - w]));
      }
      for (int c = 0; c < 10; ++c) cell[(bu + 1) * 10 + c] = above[(bu + 1) * 10 + c] + row[c];
      jcell[bu + 1] = jabove[bu + 1] + jrow;
    }
  }
}

int NormalEstimator::windowRadius(double range) const {
  if (!neighbours_.organized()) return 0;
  const int wmin = options_.normal_min_window, wmax = options_.normal_max_window;
  if (!(pitch_ > 0)) return wmax;
  const double px = options_.normal_radius / (range * pitch_);
  return px <= wmin ? wmin : px >= wmax ? wmax : static_cast<int>(px + 0.5);
}

bool NormalEstimator::computeOne(int i, bool integral, Eigen::Vector3f* normal, float* curvature,
                                 int* window) const {
  *window = 0;
  const Eigen::Vector3f& p = scan_.points[i];
  if (Scan::isHole(p)) return false;
  if (!neighbours_.organized()) {
    Moments mo;
    mo.add(0, 0, 0);
    neighbours_.forEachNearest(i, options_.normal_k, [&](int j) {
      const Eigen::Vector3f q = scan_.points[j] - p;
      mo.add(q.x(), q.y(), q.z());
    });
    if (!solve(mo.m, normal, curvature)) return false;
    orient(normal, p, scan_.sensor_origin);
    return true;
  }
  const int w = scan_.width;
  const int u = i % w, v = i / w;
  const double r = ranges_[i];
  const int wmin = options_.normal_min_window;
  const int win = windowRadius(r);
  *window = win;
  const std::size_t stride = static_cast<std::size_t>(bw_ + 1);
  auto jat = [&](int bu, int bv) { return jump_integral_[bv * stride + bu]; };
  // Next to a depth jump, shrink the window (down to half its size) until it holds no
  // jump; only if that fails is the window summed explicitly.
  int a0 = 0, a1 = 0, b0 = 0, b1 = 0, jumps = 1;
  if (integral) {
    const int smallest = std::max(wmin, (win + 1) / 2);
    for (int rad = win; rad >= smallest; --rad) {
      a0 = std::max(u0_, u - rad) - u0_, a1 = std::min(u1_, u + rad) - u0_ + 1;
      b0 = std::max(v0_, v - rad) - v0_, b1 = std::min(v1_, v + rad) - v0_ + 1;
      jumps = jat(a1, b1) - jat(a0, b1) - jat(a1, b0) + jat(a0, b0);
      if (jumps == 0) break;
    }
  }
  double m[10];
  if (jumps == 0) {
    const double* p11 = integral_.get() + (b1 * stride + a1) * 10;
    const double* p01 = integral_.get() + (b1 * stride + a0) * 10;
    const double* p10 = integral_.get() + (b0 * stride + a1) * 10;
    const double* p00 = integral_.get() + (b0 * stride + a0) * 10;
    for (int c = 0; c < 10; ++c) m[c] = p11[c] - p01[c] - p10[c] + p00[c];
  } else {
    // The window straddles a depth jump: sum only the pixels within the jump threshold
    // of p's range (p's own surface; the far side of an occlusion is further away than
    // that by definition of a jump).
    Moments mo;
    const int e = std::min(integral ? (win + 1) / 2 : win, kMaxExplicitWindow);
    const double band =
        depthThreshold(options_.jump_threshold_base, options_.jump_threshold_factor, r);
    const auto& valid = neighbours_.valid();
    const Eigen::Vector3d ref = p.cast<double>();
    for (int vv = std::max(0, v - e); vv <= std::min(scan_.height - 1, v + e); ++vv) {
      for (int uu = std::max(0, u - e); uu <= std::min(w - 1, u + e); ++uu) {
        const int j = vv * w + uu;
        if (!valid[j] || std::abs(ranges_[j] - r) > band) continue;
        const Eigen::Vector3d q = scan_.points[j].cast<double>() - ref;
        mo.add(q.x(), q.y(), q.z());
      }
    }
    std::copy(mo.m, mo.m + 10, m);
  }
  if (!solve(m, normal, curvature)) return false;
  orient(normal, p, scan_.sensor_origin);
  return true;
}

void NormalEstimator::compute(const std::vector<int>& indices, NormalField* field) {
  if (neighbours_.organized() && !indices.empty()) {
    // Integral images over the bounding box of the points, grown by the largest window.
    const int w = scan_.width, h = scan_.height;
    int u0 = w, u1 = -1, v0 = h, v1 = -1;
    for (int i : indices) {
      const int u = i % w, v = i / w;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
    const int g = options_.normal_max_window + 1;
    buildIntegral(std::max(0, u0 - g), std::min(w - 1, u1 + g), std::max(0, v0 - g),
                  std::min(h - 1, v1 + g));
  }
  fill(indices, true, field);
}

void NormalEstimator::computeSparse(const std::vector<int>& indices, NormalField* field) const {
  fill(indices, false, field);
}

void NormalEstimator::fill(const std::vector<int>& indices, bool integral,
                           NormalField* field) const {
  const std::size_t n = scan_.points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (field->normals.size() != n) field->normals.assign(n, Eigen::Vector3f::Constant(nan));
  if (field->curvature.size() != n) field->curvature.assign(n, nan);
  if (field->window.size() != n) field->window.assign(n, 0);
  for (int i : indices) {
    Eigen::Vector3f normal;
    float curvature;
    int window;
    if (computeOne(i, integral, &normal, &curvature, &window)) {
      field->normals[i] = normal;
      field->curvature[i] = curvature;
      field->window[i] = static_cast<std::uint8_t>(std::min(window, 255));
    }
  }
}

NormalField estimateNormals(const Scan& scan, const std::vector<float>& ranges,
                            const std::vector<char>& mask, const Neighbourhood& neighbours,
                            const LowLevelOptions& options) {
  std::vector<int> indices;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) indices.push_back(static_cast<int>(i));
  NormalEstimator estimator(scan, ranges, neighbours, options);
  NormalField field;
  estimator.compute(indices, &field);
  return field;
}

}  // namespace fclass
