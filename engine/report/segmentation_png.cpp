#include "engine/report/segmentation_png.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/parts/space_oracle.h"
#include "engine/report/part_colors.h"

namespace fclass {
namespace {

/// Maps object-frame points to picture coordinates (before cropping/scaling).
struct Projector {
  bool grid = false;  // organized: pixel of the scan index
  // Pinhole (grid with fitted intrinsics, or the virtual view).
  bool pinhole = false;
  Eigen::Isometry3d object_to_camera = Eigen::Isometry3d::Identity();
  double fx = 1, fy = 1, cx = 0, cy = 0;
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_object) const {
    if (!pinhole) return std::nullopt;
    const Eigen::Vector3d c = object_to_camera * p_object;
    if (c.z() <= 1e-6) return std::nullopt;
    return Eigen::Vector2d(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
  }
};

void outlinedText(RgbImage& img, int x, int y, const std::string& s, int scale) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx || dy) img.drawText(x + dx * scale, y + dy * scale, s, {0, 0, 0}, scale);
  img.drawText(x, y, s, {255, 255, 255}, scale);
}

}  // namespace

std::string partLabel(const PrimitivePart& p) {
  const char* k = p.kind == PartKind::kStick ? (p.deformed ? "B" : "S") : (p.deformed ? "D" : "P");
  return k + std::to_string(p.id);
}

RgbImage renderSegmentation(const SegmentedScan& seg, const Scan& scan,
                            const SegmentationImageOptions& o) {
  // 1. A base picture (colour per picture pixel) and the picture position of every
  //    segmented point.
  int W, H;
  std::vector<Rgb> base;
  std::vector<Eigen::Vector2d> pos(seg.points.size(), Eigen::Vector2d(-1, -1));
  Projector proj;
  const bool organized = scan.organized();
  if (organized) {
    W = scan.width;
    H = scan.height;
    base.assign(static_cast<size_t>(W) * H, kHoleColor);
    for (size_t i = 0; i < scan.points.size(); ++i)
      if (!Scan::isHole(scan.points[i])) base[i] = kBackgroundColor;
    for (int i : seg.ground.scan_indices)
      if (i >= 0 && static_cast<size_t>(i) < base.size()) base[i] = kGroundColor;
    for (size_t k = 0; k < seg.points.size(); ++k) {
      const int i = seg.scan_index[k];
      base[i] = partColor(seg.point_part[k]);
      pos[k] = Eigen::Vector2d(i % W, i / W);
    }
    const SpaceOracle oracle(scan, seg.sensor_to_object);
    if (oracle.mode() == SpaceOracleMode::kPinhole) {
      proj.pinhole = true;
      proj.object_to_camera = seg.sensor_to_object.inverse();
      proj.fx = oracle.intrinsics().fx;
      proj.fy = oracle.intrinsics().fy;
      proj.cx = oracle.intrinsics().cx;
      proj.cy = oracle.intrinsics().cy;
    }
  } else {
    // Virtual camera at the sensor, looking at the object's centroid, +z up.
    W = std::max(64, o.target_width);
    H = W * 3 / 4;
    base.assign(static_cast<size_t>(W) * H, kHoleColor);
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    int n = 0;
    for (size_t k = 0; k < seg.points.size(); ++k)
      if (seg.point_cluster[k] == 0) {
        target += seg.points[k];
        ++n;
      }
    if (n) target /= n;
    Eigen::Vector3d eye = seg.sensor_origin;
    if ((target - eye).norm() < 1e-6) eye = target + Eigen::Vector3d(-1, 0, 0.5);
    const Eigen::Vector3d f = (target - eye).normalized();
    Eigen::Vector3d x = f.cross(Eigen::Vector3d::UnitZ());
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
    x.normalize();
    const Eigen::Vector3d y = f.cross(x);
    Eigen::Matrix3d R;
    R.row(0) = x.transpose();
    R.row(1) = y.transpose();
    R.row(2) = f.transpose();
    proj.pinhole = true;
    proj.object_to_camera.linear() = R;
    proj.object_to_camera.translation() = -R * eye;
    double tmax = 1e-6;
    for (const auto& p : seg.points) {
      const Eigen::Vector3d c = proj.object_to_camera * p;
      if (c.z() > 1e-6) tmax = std::max({tmax, std::abs(c.x() / c.z()), std::abs(c.y() / c.z())});
    }
    proj.fx = proj.fy = 0.45 * H / tmax;
    proj.cx = W / 2.0;
    proj.cy = H / 2.0;
    std::vector<float> zbuf(base.size(), std::numeric_limits<float>::infinity());
    auto splat = [&](const Eigen::Vector3d& p, Rgb c, Eigen::Vector2d* where) {
      const Eigen::Vector3d cam = proj.object_to_camera * p;
      const auto uv = proj.project(p);
      if (!uv) return;
      if (where) *where = *uv;
      const int u0 = static_cast<int>(std::lround(uv->x())),
                v0 = static_cast<int>(std::lround(uv->y()));
      for (int dv = 0; dv <= 1; ++dv)
        for (int du = 0; du <= 1; ++du) {
          const int u = u0 + du, v = v0 + dv;
          if (u < 0 || v < 0 || u >= W || v >= H) continue;
          const size_t idx = static_cast<size_t>(v) * W + u;
          if (cam.z() < zbuf[idx]) {
            zbuf[idx] = static_cast<float>(cam.z());
            base[idx] = c;
          }
        }
    };
    for (int i : seg.ground.scan_indices)
      if (i >= 0 && static_cast<size_t>(i) < scan.points.size())
        splat(seg.sensor_to_object * scan.points[i].cast<double>(), kGroundColor, nullptr);
    for (size_t k = 0; k < seg.points.size(); ++k)
      splat(seg.points[k], partColor(seg.point_part[k]), &pos[k]);
  }

  // 2. Crop to the segmented points and scale.
  int x0 = 0, y0 = 0, x1 = W - 1, y1 = H - 1;
  if (organized && !seg.points.empty()) {
    x0 = W;
    y0 = H;
    x1 = y1 = 0;
    for (const auto& p : pos) {
      x0 = std::min(x0, static_cast<int>(p.x()));
      y0 = std::min(y0, static_cast<int>(p.y()));
      x1 = std::max(x1, static_cast<int>(p.x()));
      y1 = std::max(y1, static_cast<int>(p.y()));
    }
    x0 = std::max(0, x0 - o.margin);
    y0 = std::max(0, y0 - o.margin);
    x1 = std::min(W - 1, x1 + o.margin);
    y1 = std::min(H - 1, y1 + o.margin);
  }
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1;
  const int scale = std::clamp(o.target_width / std::max(1, cw), 1, 6);
  const int text_scale = cw * scale >= 480 ? 2 : 1;
  // Title: file name and counts on one line, or on two when that is too wide.
  int sticks = 0, plates = 0, deformed = 0;
  for (const PrimitivePart& p : seg.parts) {
    if (p.kind == PartKind::kStick)
      ++sticks;
    else
      ++plates;
    if (p.deformed) ++deformed;
  }
  std::ostringstream counts;
  counts << seg.parts.size() << " parts: " << sticks << " stick " << plates << " plate ("
         << deformed << " deformed), " << seg.containers.size() << " container " << seg.blobs.size()
         << " blob" << (seg.ground.found ? "" : "  NO GROUND");
  std::string title = o.title.empty() ? counts.str() : o.title + "  " + counts.str();
  if (!o.title.empty() && textWidth(title, text_scale) + 6 > cw * scale)
    title = o.title + "\n" + counts.str();
  const int title_lines = title.find('\n') == std::string::npos ? 1 : 2;
  const int bar = 9 * text_scale * title_lines + 6;
  RgbImage img(cw * scale, ch * scale + bar, {0, 0, 0});
  for (int y = 0; y < ch; ++y)
    for (int x = 0; x < cw; ++x)
      img.fillRect(x * scale, bar + y * scale, scale, scale,
                   base[static_cast<size_t>(y + y0) * W + (x + x0)]);
  auto toImage = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p.x() - x0 + 0.5) * scale, bar + (p.y() - y0 + 0.5) * scale);
  };

  // 3. Container apertures.
  for (const Container& c : seg.containers) {
    if (!(c.aperture_radius > 0)) continue;
    const Eigen::Vector3d n = c.aperture_normal.normalized();
    const Eigen::Vector3d t =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = n.cross(t).normalized(), v = n.cross(u);
    for (int k = 0; k < 360; ++k) {
      const double a = k * M_PI / 180;
      const auto uv =
          proj.project(c.aperture_center + c.aperture_radius * (std::cos(a) * u + std::sin(a) * v));
      if (!uv) continue;
      const Eigen::Vector2d q = toImage(*uv);
      const Rgb col = c.aperture_found ? Rgb{255, 255, 255} : Rgb{255, 255, 0};
      img.fillRect(static_cast<int>(q.x()) - 1, static_cast<int>(q.y()) - 1, 2, 2, col);
    }
  }

  // 4. Labels at the parts' mean picture positions.
  for (const PrimitivePart& p : seg.parts) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    int n = 0;
    for (int i : p.point_indices)
      if (pos[i].x() >= 0) {
        m += pos[i];
        ++n;
      }
    if (!n) continue;
    const Eigen::Vector2d q = toImage(m / n);
    const std::string label = partLabel(p);
    outlinedText(img, static_cast<int>(q.x()) - textWidth(label, text_scale) / 2,
                 static_cast<int>(q.y()) - 4 * text_scale, label, text_scale);
  }
  img.drawText(3, 3, title, {255, 255, 255}, text_scale);
  return img;
}

void writeSegmentationPng(const SegmentedScan& seg, const Scan& scan, const std::string& path,
                          const SegmentationImageOptions& options) {
  writePng(renderSegmentation(seg, scan, options), path);
}

}  // namespace fclass
