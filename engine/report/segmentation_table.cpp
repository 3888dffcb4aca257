#include "engine/report/segmentation_table.h"

#include <cstdio>
#include <string>

#include "engine/report/segmentation_png.h"

namespace fclass {

std::string segmentationTable(const SegmentedScan& s) {
  std::string out;
  char buf[1024];
  auto line = [&](const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    out += buf;
  };
  int obj = 0;
  for (int c : s.point_cluster) obj += c == 0 ? 1 : 0;
  std::string refined;
  if (s.clusters_parted > 0)
    refined += std::to_string(s.clusters_parted) + " touching neighbour(s) parted at a seam";
  if (s.clusters_joined > 0)
    refined += (refined.empty() ? "" : ", ") + std::to_string(s.clusters_joined) +
               " piece(s) cut off by an occluder joined";
  if (!refined.empty()) refined = " (" + refined + ")";
  const std::string at_stride = s.stride > 1 ? " at stride " + std::to_string(s.stride) : "";
  line("%s: ground %s, %d cluster(s)%s, %d object points%s, %zu parts\n",
       s.source.empty() ? "scan" : s.source.c_str(), s.ground.found ? "found" : "NOT found",
       s.cluster_count, refined.c_str(), obj, at_stride.c_str(), s.parts.size());
  line("%4s %-5s %3s %6s %20s %8s %7s %5s %-9s %7s %13s\n", "id", "label", "cl", "points",
       "extents cm", "area cm2", "deform", "conv", "quadric", "r cm", "z cm");
  for (size_t i = 0; i < s.parts.size(); ++i) {
    const PrimitivePart& p = s.parts[i];
    line("%4d %-5s %3d %6zu %6.1f %6.1f %6.1f %8.1f %7.3f %5d %-9s %7.2f %6.1f %6.1f\n", p.id,
         partLabel(p).c_str(), i < s.part_cluster.size() ? s.part_cluster[i] : 0,
         p.point_indices.size(), 100 * p.extents[0], 100 * p.extents[1], 100 * p.extents[2],
         1e4 * p.area, p.deformation, p.convexity, quadricTypeName(p.quadric.type),
         100 * p.quadric.radius, 100 * p.min_z, 100 * p.max_z);
  }
  int connected = 0, occluded = 0;
  for (const PartRelation& r : s.relations) {
    connected += r.connection == Connection::kConnected;
    occluded += r.connection == Connection::kOccluded;
  }
  line("relations: %zu (%d connected, %d occluded)\n", s.relations.size(), connected, occluded);
  for (const Container& c : s.containers) {
    std::string parts;
    for (int p : c.parts) parts += (parts.empty() ? "" : ",") + std::to_string(p);
    line(
        "container %d: parts %s, aperture %s, centre (%.1f %.1f %.1f) cm, radius %.1f cm, "
        "height %.1f cm\n",
        c.id, parts.c_str(), c.aperture_found ? "open" : "not found", 100 * c.aperture_center.x(),
        100 * c.aperture_center.y(), 100 * c.aperture_center.z(), 100 * c.aperture_radius,
        100 * c.height);
  }
  for (const Blob& b : s.blobs) {
    std::string parts;
    for (int p : b.parts) parts += (parts.empty() ? "" : ",") + std::to_string(p);
    line("blob %d: parts %s, extents %.1f x %.1f x %.1f cm\n", b.id, parts.c_str(),
         100 * b.extents.x(), 100 * b.extents.y(), 100 * b.extents.z());
  }
  return out;
}

}  // namespace fclass
