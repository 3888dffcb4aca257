#include "engine/lowlevel/object_frame.h"

namespace fclass {

ObjectFrame makeObjectFrame(const SupportPlane& ground, const Eigen::Vector3d& object_centroid) {
  const Eigen::Vector3d z = ground.normal.normalized();
  const Eigen::Vector3d origin = object_centroid - ground.height(object_centroid) * z;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 0.15) x = Eigen::Vector3d::UnitZ() - z.z() * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;  // rows: object axes in sensor coordinates
  r.row(0) = x.transpose();
  r.row(1) = y.transpose();
  r.row(2) = z.transpose();
  ObjectFrame f;
  f.sensor_to_object.linear() = r;
  f.sensor_to_object.translation() = -r * origin;
  return f;
}

}  // namespace fclass
