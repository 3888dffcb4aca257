#include "engine/io/pcd_writer.h"

#define PCL_NO_PRECOMPILE
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "engine/core/error.h"

namespace fclass {

/// x, y, z and a signed 32-bit label (PCL's PointXYZL has an unsigned one, which cannot
/// say "no part" as -1).
struct EIGEN_ALIGN16 PointXYZSignedLabel {
  PCL_ADD_POINT4D;
  std::int32_t label;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace fclass

POINT_CLOUD_REGISTER_POINT_STRUCT(fclass::PointXYZSignedLabel,
                                  (float, x, x)(float, y, y)(float, z, z)(std::int32_t, label,
                                                                          label))

namespace fclass {

namespace {

template <typename Point>
void save(pcl::PointCloud<Point>& cloud, const Scan& scan, const std::string& path) {
  cloud.width = static_cast<std::uint32_t>(scan.width);
  cloud.height = static_cast<std::uint32_t>(scan.height);
  cloud.is_dense = scan.validCount() == scan.points.size();
  cloud.sensor_origin_ =
      Eigen::Vector4f(scan.sensor_origin.x(), scan.sensor_origin.y(), scan.sensor_origin.z(), 0.0f);
  cloud.sensor_orientation_ = Eigen::Quaternionf::Identity();
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw InputError(path + ": cannot write PCD file: directory " + parent.string() +
                     " does not exist");
  }
  if (pcl::io::savePCDFileBinaryCompressed(path, cloud) != 0) {
    throw InputError(path + ": cannot write PCD file");
  }
}

}  // namespace

void writePcd(const Scan& scan, const std::string& path, bool with_labels) {
  const size_t n = scan.points.size();
  if (scan.width < 0 || scan.height < 0 ||
      static_cast<size_t>(scan.width) * static_cast<size_t>(scan.height) != n || n == 0) {
    throw std::invalid_argument("writePcd: scan of " + std::to_string(n) + " points is not " +
                                std::to_string(scan.width) + "x" + std::to_string(scan.height));
  }
  const bool labels = with_labels && !scan.labels.empty();
  if (labels && scan.labels.size() != n) {
    throw std::invalid_argument("writePcd: " + std::to_string(scan.labels.size()) + " labels for " +
                                std::to_string(n) + " points");
  }
  if (labels) {
    pcl::PointCloud<PointXYZSignedLabel> cloud;
    cloud.resize(n);
    for (size_t i = 0; i < n; ++i) {
      cloud[i].x = scan.points[i].x();
      cloud[i].y = scan.points[i].y();
      cloud[i].z = scan.points[i].z();
      cloud[i].data[3] = 1.0f;
      cloud[i].label = scan.labels[i];
    }
    save(cloud, scan, path);
  } else {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.resize(n);
    for (size_t i = 0; i < n; ++i) {
      cloud[i].x = scan.points[i].x();
      cloud[i].y = scan.points[i].y();
      cloud[i].z = scan.points[i].z();
      cloud[i].data[3] = 1.0f;
    }
    save(cloud, scan, path);
  }
}

}  // namespace fclass
