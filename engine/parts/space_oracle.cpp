#include "engine/parts/space_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fclass {

const char* spaceStateName(SpaceState s) {
  switch (s) {
    case SpaceState::kFree:
      return "free";
    case SpaceState::kOccupied:
      return "occupied";
    case SpaceState::kUnknown:
      break;
  }
  return "unknown";
}

namespace {

/// Least squares a·t + b = y; returns false when t has no spread.
bool lineFit(const std::vector<double>& t, const std::vector<double>& y, double& a, double& b) {
  const double n = static_cast<double>(t.size());
  if (n < 2) return false;
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  const double den = n * stt - st * st;
  if (std::abs(den) < 1e-18) return false;
  a = (n * sty - st * sy) / den;
  b = (sy - a * st) / n;
  return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

SpaceOracle::SpaceOracle(const Scan& scan, const Eigen::Isometry3d& sensor_to_object,
                         SpaceOracleOptions options)
    : options_(options), object_to_sensor_(sensor_to_object.inverse()) {
  const size_t n_valid = scan.validCount();
  if (n_valid == 0) return;
  // 1. Organized grid: try a pinhole camera.
  if (scan.organized()) {
    std::vector<double> tx, ty, us, vs;
    for (auto* column : {&tx, &ty, &us, &vs}) column->reserve(n_valid);
    bool all_front = true;
    for (int v = 0; v < scan.height; ++v)
      for (int u = 0; u < scan.width; ++u) {
        const Eigen::Vector3f& p = scan.points[static_cast<size_t>(v) * scan.width + u];
        if (Scan::isHole(p)) continue;
        if (!(p.z() > 1e-6f)) {
          all_front = false;
          continue;
        }
        tx.push_back(p.x() / p.z());
        ty.push_back(p.y() / p.z());
        us.push_back(u);
        vs.push_back(v);
      }
    PinholeIntrinsics k;
    if (all_front && tx.size() >= 10 && lineFit(tx, us, k.fx, k.cx) &&
        lineFit(ty, vs, k.fy, k.cy)) {
      double s = 0;
      for (size_t i = 0; i < tx.size(); ++i) {
        const double du = k.fx * tx[i] + k.cx - us[i], dv = k.fy * ty[i] + k.cy - vs[i];
        s += du * du + dv * dv;
      }
      k.rms_px = std::sqrt(s / tx.size());
      intrinsics_ = k;
      if (k.rms_px <= options_.max_pinhole_rms_px && k.fx > 0 && k.fy > 0) {
        mode_ = SpaceOracleMode::kPinhole;
        width_ = scan.width;
        height_ = scan.height;
        depth_.assign(scan.points.size(), std::numeric_limits<float>::quiet_NaN());
        for (size_t i = 0; i < scan.points.size(); ++i)
          if (!Scan::isHole(scan.points[i]) && scan.points[i].z() > 0)
            depth_[i] = scan.points[i].z();
        return;
      }
    }
  }
  // 2. Angular grid about the sensor origin, z along the mean viewing direction.
  origin_ = scan.sensor_origin.cast<double>();
  Eigen::Vector3d mean_dir = Eigen::Vector3d::Zero();
  for (const auto& p : scan.points)
    if (!Scan::isHole(p)) {
      const Eigen::Vector3d d = p.cast<double>() - origin_;
      if (d.norm() > 1e-9) mean_dir += d.normalized();
    }
  if (mean_dir.norm() < 1e-9) return;
  const Eigen::Vector3d zdir = mean_dir.normalized();
  const Eigen::Vector3d t =
      std::abs(zdir.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d xdir = t.cross(zdir).normalized();
  const Eigen::Vector3d ydir = zdir.cross(xdir);
  view_.row(0) = xdir.transpose();
  view_.row(1) = ydir.transpose();
  view_.row(2) = zdir.transpose();
  std::vector<Eigen::Vector3d> ang;  // az, el, range
  ang.reserve(n_valid);
  double az_lo = INFINITY, az_hi = -INFINITY, el_lo = INFINITY, el_hi = -INFINITY;
  for (const auto& p : scan.points) {
    if (Scan::isHole(p)) continue;
    const Eigen::Vector3d d = view_ * (p.cast<double>() - origin_);
    const double r = d.norm();
    if (r < 1e-9) continue;
    const double az = std::atan2(d.x(), d.z()), el = std::atan2(d.y(), std::hypot(d.x(), d.z()));
    ang.emplace_back(az, el, r);
    az_lo = std::min(az_lo, az);
    az_hi = std::max(az_hi, az);
    el_lo = std::min(el_lo, el);
    el_hi = std::max(el_hi, el);
  }
  if (ang.empty()) return;
  const double area = std::max(1e-12, (az_hi - az_lo) * (el_hi - el_lo));
  // Bin pitch: start from the bounding box, then correct by the occupied fraction so
  // that a scan covering part of its angular box keeps ~1.5 points per bin side.
  double bin = 1.5 * std::sqrt(area / ang.size());
  for (int iter = 0; iter < 2; ++iter) {
    const int w = std::max(1, static_cast<int>(std::ceil((az_hi - az_lo) / bin)) + 1);
    const int h = std::max(1, static_cast<int>(std::ceil((el_hi - el_lo) / bin)) + 1);
    std::vector<char> occ(static_cast<size_t>(w) * h, 0);
    size_t k = 0;
    for (const auto& a : ang) {
      char& c = occ[static_cast<size_t>((a.y() - el_lo) / bin) * w +
                    static_cast<size_t>((a.x() - az_lo) / bin)];
      k += c ? 0 : 1;
      c = 1;
    }
    const double fill = std::min(1.0, k * bin * bin / area);
    bin = std::max(1e-6, 1.5 * std::sqrt(fill * area / ang.size()));
  }
  bin_ = bin;
  az0_ = az_lo;
  el0_ = el_lo;
  width_ = std::max(1, static_cast<int>(std::ceil((az_hi - az_lo) / bin_)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil((el_hi - el_lo) / bin_)) + 1);
  depth_.assign(static_cast<size_t>(width_) * height_, std::numeric_limits<float>::quiet_NaN());
  for (const auto& a : ang) {
    float& d = depth_[static_cast<size_t>((a.y() - el0_) / bin_) * width_ +
                      static_cast<size_t>((a.x() - az0_) / bin_)];
    if (!(d <= a.z())) d = static_cast<float>(a.z());  // nearest surface per bin
  }
  mode_ = SpaceOracleMode::kAngular;
}

SpaceState SpaceOracle::classify(double measured, double depth) const {
  const double tol = options_.tolerance_abs + options_.tolerance_rel * depth;
  if (measured > depth + tol) return SpaceState::kFree;
  if (measured >= depth - tol) return SpaceState::kOccupied;
  return SpaceState::kUnknown;  // behind the measured surface
}

SpaceState SpaceOracle::query(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d ps = object_to_sensor_ * p;
  switch (mode_) {
    case SpaceOracleMode::kPinhole:
      return queryPinhole(ps);
    case SpaceOracleMode::kAngular:
      return queryAngular(ps);
    case SpaceOracleMode::kEmpty:
      break;
  }
  return SpaceState::kUnknown;
}

namespace {

/// Centre cell decides free/unknown; any cell of the window at the query's depth makes
/// it occupied.
template <class Classify>
SpaceState windowState(const std::vector<float>& depth, int w, int h, int cu, int cv, int win,
                       double qdepth, Classify classify) {
  if (cu < 0 || cv < 0 || cu >= w || cv >= h) return SpaceState::kUnknown;
  for (int dv = -win; dv <= win; ++dv)
    for (int du = -win; du <= win; ++du) {
      const int u = cu + du, v = cv + dv;
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      const float m = depth[static_cast<size_t>(v) * w + u];
      if (std::isfinite(m) && classify(m, qdepth) == SpaceState::kOccupied)
        return SpaceState::kOccupied;
    }
  const float m = depth[static_cast<size_t>(cv) * w + cu];
  if (!std::isfinite(m)) return SpaceState::kUnknown;
  return classify(m, qdepth);
}

}  // namespace

SpaceState SpaceOracle::queryPinhole(const Eigen::Vector3d& ps) const {
  if (!(ps.z() > 1e-6)) return SpaceState::kUnknown;
  const double u = intrinsics_.fx * ps.x() / ps.z() + intrinsics_.cx;
  const double v = intrinsics_.fy * ps.y() / ps.z() + intrinsics_.cy;
  if (!std::isfinite(u) || !std::isfinite(v) || std::abs(u) > 1e7 || std::abs(v) > 1e7)
    return SpaceState::kUnknown;
  return windowState(depth_, width_, height_, static_cast<int>(std::lround(u)),
                     static_cast<int>(std::lround(v)), options_.window, ps.z(),
                     [this](double m, double d) { return classify(m, d); });
}

SpaceState SpaceOracle::queryAngular(const Eigen::Vector3d& ps) const {
  const Eigen::Vector3d d = view_ * (ps - origin_);
  const double r = d.norm();
  if (r < 1e-9) return SpaceState::kUnknown;
  const double az = std::atan2(d.x(), d.z()), el = std::atan2(d.y(), std::hypot(d.x(), d.z()));
  const double fu = std::floor((az - az0_) / bin_), fv = std::floor((el - el0_) / bin_);
  if (fu < 0 || fv < 0 || fu >= width_ || fv >= height_) return SpaceState::kUnknown;
  return windowState(depth_, width_, height_, static_cast<int>(fu), static_cast<int>(fv),
                     options_.window, r, [this](double m, double dd) { return classify(m, dd); });
}

SpaceCensus SpaceOracle::censusBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& axes,
                                   const Eigen::Vector3d& extents, double step) const {
  SpaceCensus c;
  if (!(step > 0)) step = 0.01;
  int n[3];
  for (int k = 0; k < 3; ++k)
    n[k] = std::clamp(static_cast<int>(std::lround(std::abs(extents[k]) / step)), 1, 400);
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Eigen::Vector3d f((i + 0.5) / n[0] - 0.5, (j + 0.5) / n[1] - 0.5,
                                (k + 0.5) / n[2] - 0.5);
        const Eigen::Vector3d p = center + axes * f.cwiseProduct(extents);
        c.add(query(p));
      }
  return c;
}

SpaceCensus SpaceOracle::censusCylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis,
                                        double radius, double height, double step) const {
  SpaceCensus c;
  if (!(step > 0)) step = 0.01;
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d t =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = a.cross(t).normalized(), v = a.cross(u);
  const int nr = std::clamp(static_cast<int>(std::lround(2 * radius / step)), 1, 400);
  const int nh = std::clamp(static_cast<int>(std::lround(std::abs(height) / step)), 1, 400);
  auto add = [&](const Eigen::Vector3d& p) { c.add(query(p)); };
  for (int k = 0; k < nh; ++k) {
    const Eigen::Vector3d level = base + a * (height * (k + 0.5) / nh);
    int in_disc = 0;
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nr; ++j) {
        const double x = ((i + 0.5) / nr - 0.5) * 2 * radius,
                     y = ((j + 0.5) / nr - 0.5) * 2 * radius;
        if (x * x + y * y > radius * radius) continue;
        ++in_disc;
        add(level + x * u + y * v);
      }
    if (in_disc == 0) add(level);
  }
  return c;
}

}  // namespace fclass
