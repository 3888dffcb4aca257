#include "engine/report/segmentation_ply.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "engine/core/error.h"
#include "engine/report/part_colors.h"

namespace fclass {

void writeSegmentationPly(const SegmentedScan& seg, const Scan& scan, const std::string& path,
                          bool with_ground) {
  struct Vertex {
    float x, y, z;
    Rgb c;
    std::int32_t part;
  };
  std::vector<Vertex> v;
  if (with_ground)
    for (int i : seg.ground.scan_indices) {
      if (i < 0 || static_cast<size_t>(i) >= scan.points.size() || Scan::isHole(scan.points[i]))
        continue;
      const Eigen::Vector3d p = seg.sensor_to_object * scan.points[i].cast<double>();
      v.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                   kGroundColor, -2});
    }
  for (size_t i = 0; i < seg.points.size(); ++i) {
    const int part = i < seg.point_part.size() ? seg.point_part[i] : -1;
    const Eigen::Vector3d& p = seg.points[i];
    v.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                 partColor(part), part});
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot create the PLY file");
  // The vertex bytes are written in host order; the header says which one that is.
  const std::uint16_t probe = 1;
  const bool little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  out << "ply\nformat " << (little ? "binary_little_endian" : "binary_big_endian") << " 1.0\n"
      << "comment fclass segmentation, object frame (m, +z up); part -1 none, -2 ground\n"
      << "element vertex " << v.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "property int part\nend_header\n";
  std::vector<char> buf(v.size() * 19);
  char* b = buf.data();
  auto put = [&](const void* src, size_t n) {
    std::memcpy(b, src, n);
    b += n;
  };
  for (const Vertex& w : v) {
    put(&w.x, 4);
    put(&w.y, 4);
    put(&w.z, 4);
    put(&w.c.r, 1);
    put(&w.c.g, 1);
    put(&w.c.b, 1);
    put(&w.part, 4);
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace fclass
