#include "engine/lowlevel/normals.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace fclass {
namespace {

/// The 10 moments of a point set: count, Σx, Σy, Σz, Σxx, Σxy, Σxz, Σyy, Σyz, Σzz.
struct Moments {
  double m[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  void add(double x, double y, double z) {
    m[0] += 1;
    m[1] += x, m[2] += y, m[3] += z;
    m[4] += x * x, m[5] += x * y, m[6] += x * z;
    m[7] += y * y, m[8] += y * z, m[9] += z * z;
  }
};

/// Normal and surface variation from moments (coordinates relative to `ref`).
bool solve(const double* m, Eigen::Vector3f* normal, float* curvature) {
  const double n = m[0];
  if (n < 5) return false;
  const double mx = m[1] / n, my = m[2] / n, mz = m[3] / n;
  Eigen::Matrix3d c;
  c(0, 0) = m[4] / n - mx * mx;
  c(0, 1) = c(1, 0) = m[5] / n - mx * my;
  c(0, 2) = c(2, 0) = m[6] / n - mx * mz;
  c(1, 1) = m[7] / n - my * my;
  c(1, 2) = c(2, 1) = m[8] / n - my * mz;
  c(2, 2) = m[9] / n - mz * mz;
  const double trace = c.trace();
  if (!(trace > 0)) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(c / trace);  // scaled for conditioning
  const Eigen::Vector3d v = es.eigenvectors().col(0);
  if (!v.allFinite()) return false;
  *normal = v.normalized().cast<float>();
  *curvature = static_cast<float>(std::max(0.0, es.eigenvalues()(0)) / es.eigenvalues().sum());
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

NormalField estimateNormals(const Scan& scan, const std::vector<float>& ranges,
                            const std::vector<char>& mask, const Neighbourhood& neighbours,
                            const LowLevelOptions& options) {
  const std::size_t n = scan.points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  NormalField out;
  out.normals.assign(n, Eigen::Vector3f::Constant(nan));
  out.curvature.assign(n, nan);
  const Eigen::Vector3f origin = scan.sensor_origin;

  if (!neighbours.organized()) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!mask[i]) continue;
      const Eigen::Vector3f& p = scan.points[i];
      Moments mo;
      mo.add(0, 0, 0);
      neighbours.forEachNearest(static_cast<int>(i), options.normal_k, [&](int j) {
        const Eigen::Vector3f q = scan.points[j] - p;
        mo.add(q.x(), q.y(), q.z());
      });
      Eigen::Vector3f nrm;
      float curv;
      if (!solve(mo.m, &nrm, &curv)) continue;
      orient(&nrm, p, origin);
      out.normals[i] = nrm;
      out.curvature[i] = curv;
    }
    return out;
  }

  const int w = scan.width, h = scan.height;
  // Bounding box of the mask, grown by the largest window.
  int u0 = w, u1 = -1, v0 = h, v1 = -1;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (mask[v * w + u])
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  if (u1 < 0) return out;
  const int wmax = options.normal_max_window, wmin = options.normal_min_window;
  u0 = std::max(0, u0 - wmax), v0 = std::max(0, v0 - wmax);
  u1 = std::min(w - 1, u1 + wmax), v1 = std::min(h - 1, v1 + wmax);
  const int bw = u1 - u0 + 1, bh = v1 - v0 + 1;
  const double pitch = angularPitch(scan);
  const auto& valid = neighbours.valid();

  // Depth-jump flags inside the box (4-neighbours).
  auto jumpThreshold = [&](double r) {
    return depthThreshold(options.jump_threshold_base, options.jump_threshold_factor, r);
  };
  std::vector<int> jump_sum(static_cast<std::size_t>(bw + 1) * (bh + 1), 0);
  // Reference point for the moments: keeps the sums well conditioned.
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (int v = v0; v <= v1 && ref.isZero(); ++v)
    for (int u = u0; u <= u1; ++u)
      if (valid[v * w + u]) {
        ref = scan.points[v * w + u].cast<double>();
        break;
      }
  std::vector<double> integral(static_cast<std::size_t>(bw + 1) * (bh + 1) * 10, 0.0);
  auto at = [&](int bu, int bv) {
    return integral.data() + (static_cast<std::size_t>(bv) * (bw + 1) + bu) * 10;
  };
  auto jat = [&](int bu, int bv) -> int& {
    return jump_sum[static_cast<std::size_t>(bv) * (bw + 1) + bu];
  };
  for (int bv = 0; bv < bh; ++bv) {
    double row[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    int jrow = 0;
    const int v = v0 + bv;
    for (int bu = 0; bu < bw; ++bu) {
      const int u = u0 + bu;
      const int i = v * w + u;
      if (valid[i]) {
        const Eigen::Vector3d q = scan.points[i].cast<double>() - ref;
        row[0] += 1;
        row[1] += q.x(), row[2] += q.y(), row[3] += q.z();
        row[4] += q.x() * q.x(), row[5] += q.x() * q.y(), row[6] += q.x() * q.z();
        row[7] += q.y() * q.y(), row[8] += q.y() * q.z(), row[9] += q.z() * q.z();
        const double t = jumpThreshold(ranges[i]);
        bool jump = false;
        if (u + 1 < w && valid[i + 1] && std::abs(ranges[i + 1] - ranges[i]) > t) jump = true;
        if (u > 0 && valid[i - 1] && std::abs(ranges[i - 1] - ranges[i]) > t) jump = true;
        if (v + 1 < h && valid[i + w] && std::abs(ranges[i + w] - ranges[i]) > t) jump = true;
        if (v > 0 && valid[i - w] && std::abs(ranges[i - w] - ranges[i]) > t) jump = true;
        jrow += jump;
      }
      const double* above = at(bu + 1, bv);
      double* cell = at(bu + 1, bv + 1);
      for (int c = 0; c < 10; ++c) cell[c] = above[c] + row[c];
      jat(bu + 1, bv + 1) = jat(bu + 1, bv) + jrow;
    }
  }

  std::vector<char> stamp;
  std::vector<int> queue;
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const int i = v * w + u;
      if (!mask[i] || !valid[i]) continue;
      const double r = ranges[i];
      int win = wmax;
      if (pitch > 0) {
        const double px = options.normal_radius / (r * pitch);
        win = static_cast<int>(
            std::lround(std::clamp(px, static_cast<double>(wmin), static_cast<double>(wmax))));
      }
      const int a0 = std::max(u0, u - win) - u0, a1 = std::min(u1, u + win) - u0 + 1;
      const int b0 = std::max(v0, v - win) - v0, b1 = std::min(v1, v + win) - v0 + 1;
      const int jumps = jat(a1, b1) - jat(a0, b1) - jat(a1, b0) + jat(a0, b0);
      double m[10];
      if (jumps == 0) {
        const double *p11 = at(a1, b1), *p01 = at(a0, b1), *p10 = at(a1, b0), *p00 = at(a0, b0);
        for (int c = 0; c < 10; ++c) m[c] = p11[c] - p01[c] - p10[c] + p00[c];
      } else {
        // The window straddles a depth jump: flood-fill from p inside the window over
        // depth-continuous 4-neighbour links, so only p's own surface is summed.
        Moments mo;
        const int lw = a1 - a0;
        stamp.assign(static_cast<std::size_t>(lw) * (b1 - b0), 0);
        queue.clear();
        queue.push_back(i);
        stamp[static_cast<std::size_t>(v - v0 - b0) * lw + (u - u0 - a0)] = 1;
        for (std::size_t head = 0; head < queue.size(); ++head) {
          const int j = queue[head];
          const Eigen::Vector3d q = scan.points[j].cast<double>() - ref;
          mo.add(q.x(), q.y(), q.z());
          const int ju = j % w - u0, jv = j / w - v0;
          const double tj = jumpThreshold(ranges[j]);
          const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
          for (int k = 0; k < 4; ++k) {
            const int nu = ju + du[k], nv = jv + dv[k];
            if (nu < a0 || nu >= a1 || nv < b0 || nv >= b1) continue;
            const int jj = (nv + v0) * w + (nu + u0);
            char& seen = stamp[static_cast<std::size_t>(nv - b0) * lw + (nu - a0)];
            if (seen || !valid[jj]) continue;
            if (std::abs(ranges[jj] - ranges[j]) > tj) continue;
            seen = 1;
            queue.push_back(jj);
          }
        }
        std::copy(mo.m, mo.m + 10, m);
      }
      Eigen::Vector3f nrm;
      float curv;
      if (!solve(m, &nrm, &curv)) continue;
      orient(&nrm, scan.points[i], origin);
      out.normals[i] = nrm;
      out.curvature[i] = curv;
    }
  }
  return out;
}

}  // namespace fclass
