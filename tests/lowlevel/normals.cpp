#include "engine/lowlevel/normals.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/scenes.h"

using fclass::LowLevelOptions;

namespace {

/// Median angle (deg) between the computed normals of pixels that hit `what` within
/// `max_range` (m) of the sensor and `truth` (sensor frame); also returns how many of
/// them have a normal.
double medianError(const fclass::test::SyntheticScene& scene, const fclass::Scan& scan,
                   const fclass::NormalField& f, int what, const Eigen::Vector3d& truth,
                   int* with_normal, double max_range = 1e9) {
  std::vector<double> errors;
  *with_normal = 0;
  for (std::size_t i = 0; i < f.normals.size(); ++i) {
    if (scene.hit[i] != what || scan.points[i].norm() > max_range) continue;
    if (!std::isfinite(f.normals[i].x())) continue;
    ++*with_normal;
    errors.push_back(std::acos(std::clamp(f.normals[i].cast<double>().dot(truth), -1.0, 1.0)) *
                     180 / M_PI);
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

}  // namespace

TEST_CASE("normals of a noisy plane are within 1 degree, oriented to the sensor", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto ranges = fclass::pointRanges(scan);
  const auto nb = fclass::Neighbourhood::grid(scan);
  std::vector<char> mask(scan.points.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = !fclass::Scan::isHole(scan.points[i]);
  const auto field = fclass::estimateNormals(scan, ranges, mask, nb, LowLevelOptions{});
  int floor_n = 0;
  // Within 1.6 m (σ ≤ 3.8 mm); beyond, the Kinect-like noise grows with range².
  CHECK(medianError(scene, scan, field, 0, scene.upInSensor(), &floor_n, 1.6) < 1.0);
  const Eigen::Matrix3d rt = scene.rotation().transpose();
  // The box's front face looks at the camera (-y world), its top up; the faces share
  // the box's hit id, so select them by their world position (away from the edges).
  std::vector<double> front, top;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scene.hit[i] != 1 || !std::isfinite(field.normals[i].x())) continue;
    const Eigen::Vector3d pw = scene.rotation() * scan.points[i].cast<double>() + scene.eye;
    const Eigen::Vector3d n = field.normals[i].cast<double>();
    if (pw.y() < -0.045 && pw.z() < 0.17 && pw.z() > 0.03 && std::abs(pw.x()) < 0.07)
      front.push_back(std::acos(std::min(1.0, n.dot(rt * -Eigen::Vector3d::UnitY()))) * 180 / M_PI);
    if (pw.z() > 0.195 && pw.y() > -0.03 && std::abs(pw.x()) < 0.07)
      top.push_back(std::acos(std::min(1.0, n.dot(rt * Eigen::Vector3d::UnitZ()))) * 180 / M_PI);
  }
  REQUIRE(front.size() > 500);
  REQUIRE(top.size() > 200);
  std::nth_element(front.begin(), front.begin() + front.size() / 2, front.end());
  std::nth_element(top.begin(), top.begin() + top.size() / 2, top.end());
  CHECK(front[front.size() / 2] < 2.0);
  CHECK(top[top.size() / 2] < 2.0);
  // Curvature: flat floor low.
  std::vector<float> c;
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (scene.hit[i] == 0 && scan.points[i].norm() < 1.6 && std::isfinite(field.curvature[i]))
      c.push_back(field.curvature[i]);
  std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
  CHECK(c[c.size() / 2] < 0.01);
  int all_floor = 0;
  medianError(scene, scan, field, 0, scene.upInSensor(), &all_floor);
  CHECK(all_floor > 0.98 * std::count(scene.hit.begin(), scene.hit.end(), 0));
}

TEST_CASE("normals do not bleed across a depth jump", "[lowlevel]") {
  // Near the occluding top edge of the near plate, the far plate's normals must stay
  // those of the far plate (both face the camera, so compare the depth-jump side's
  // normals with the plate normal), and the near plate's edge normals its own.
  auto scene = fclass::test::plateInFrontOfPlate();
  const fclass::Scan scan = scene.render();
  const auto ranges = fclass::pointRanges(scan);
  const auto nb = fclass::Neighbourhood::grid(scan);
  std::vector<char> mask(scan.points.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = !fclass::Scan::isHole(scan.points[i]);
  const auto field = fclass::estimateNormals(scan, ranges, mask, nb, LowLevelOptions{});
  const Eigen::Vector3d facing = scene.rotation().transpose() * -Eigen::Vector3d::UnitY();
  int near_n = 0, far_n = 0;
  CHECK(medianError(scene, scan, field, 1, facing, &near_n) < 2.0);
  CHECK(medianError(scene, scan, field, 2, facing, &far_n) < 3.0);  // 1.6 m: σ = 3.8 mm
  // Worst pixel right at the silhouette (a pixel of the near plate with a far-plate
  // 4-neighbour): within 10 degrees.
  double worst = 0;
  for (int v = 1; v + 1 < scan.height; ++v)
    for (int u = 1; u + 1 < scan.width; ++u) {
      const int i = v * scan.width + u;
      if (scene.hit[i] != 1 || !std::isfinite(field.normals[i].x())) continue;
      const Eigen::Vector3d pw = scene.rotation() * scan.points[i].cast<double>() + scene.eye;
      // The near plate's front face below its top crease: its silhouette is a jump.
      if (pw.y() > -0.2995 || pw.z() > 0.205) continue;
      if (scene.hit[i - scan.width] != 2 && scene.hit[i + 1] != 2 && scene.hit[i - 1] != 2)
        continue;
      worst =
          std::max(worst, std::acos(std::min(1.0, field.normals[i].cast<double>().dot(facing))) *
                              180 / M_PI);
    }
  CHECK(worst < 10.0);
}

TEST_CASE("unorganized scans get k-NN normals", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  scene.noise_k = 5e-4;  // k-NN windows are small: a laser-scanner-like noise level
  const fclass::Scan grid = scene.render();
  fclass::Scan flat;
  std::vector<int> hit;
  for (std::size_t i = 0; i < grid.points.size(); ++i)
    if (!fclass::Scan::isHole(grid.points[i]))
      flat.points.push_back(grid.points[i]), hit.push_back(scene.hit[i]);
  flat.width = static_cast<int>(flat.points.size());
  flat.height = 1;
  const auto ranges = fclass::pointRanges(flat);
  const auto nb = fclass::Neighbourhood::knn(flat, LowLevelOptions{}.normal_k, 8);
  std::vector<char> mask(flat.points.size(), 1);
  const auto field = fclass::estimateNormals(flat, ranges, mask, nb, LowLevelOptions{});
  std::vector<double> err;
  for (std::size_t i = 0; i < flat.points.size(); ++i)
    if (hit[i] == 0 && flat.points[i].norm() < 1.6 && std::isfinite(field.normals[i].x()))
      err.push_back(
          std::acos(std::min(1.0, field.normals[i].cast<double>().dot(scene.upInSensor()))) * 180 /
          M_PI);
  REQUIRE(err.size() > 50000);
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  CHECK(err[err.size() / 2] < 2.0);
}
