// A flat range image seen by the space oracle: a board in front of a scene (everything
// behind it unseen) or a wall far behind it (everything in front seen free).
#pragma once

#include <Eigen/Geometry>

#include "engine/io/scan.h"

namespace fclass::test {

/// A 64 × 48 pinhole range image (f = 50 px) from a sensor at object (0, −1.5, 0.3)
/// looking along +y, every pixel at `depth` (m): a wall (depth 3.5: the space under the
/// seat is seen through) or a board just in front of the chair (depth 1: all behind it
/// is hidden). Sensor frame: x = object x, y = object −z, z = object y.
struct OracleScene {
  Scan scan;
  Eigen::Isometry3d sensor_to_object = Eigen::Isometry3d::Identity();
  explicit OracleScene(double depth) {
    scan.width = 64;
    scan.height = 48;
    for (int v = 0; v < scan.height; ++v)
      for (int u = 0; u < scan.width; ++u)
        scan.points.push_back(Eigen::Vector3f(float((u - 31.5) / 50.0 * depth),
                                              float((v - 23.5) / 50.0 * depth), float(depth)));
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d::UnitX();
    R.col(1) = -Eigen::Vector3d::UnitZ();
    R.col(2) = Eigen::Vector3d::UnitY();
    sensor_to_object.linear() = R;
    sensor_to_object.translation() = Eigen::Vector3d(0, -1.5, 0.3);
  }

  /// Puts a board 1 m away in front of pixel (u, v): what lies behind it is unseen.
  void boardAt(int u, int v) {
    scan.points[v * scan.width + u] =
        Eigen::Vector3f(float((u - 31.5) / 50.0), float((v - 23.5) / 50.0), 1.0f);
  }
};

}  // namespace fclass::test
