// Runs the reader and the low level over every scan of a manifest and prints one row
// per scan: ground found, angle and offset error against the manifest's table_n / d
// (when its notes give them), object points against object_pts, clusters, regions,
// graph edges by kind and time. Optionally writes a picture per scan (--png DIR):
// regions in colours (crease-edge points darker), ground grey, clutter dark, jump edges
// white, cropped to the regions and enlarged.
//
// Usage: fclass-lowlevel-sweep MANIFEST.csv [--png DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "engine/io/scan_reader.h"
#include "engine/lowlevel/low_level.h"
#include "engine/report/image.h"

namespace {

void picture(const fclass::Scan& scan, const fclass::LowLevelResult& r, const std::string& path) {
  if (!scan.organized()) return;
  fclass::RgbImage img(scan.width, scan.height, {0, 0, 40});
  for (int i = 0; i < static_cast<int>(scan.points.size()); ++i) {
    const int x = i % scan.width, y = i / scan.width;
    if (fclass::Scan::isHole(scan.points[i])) continue;
    img.set(x, y, 90, 90, 90);
  }
  for (int i : r.ground.inliers) img.set(i % scan.width, i / scan.width, 150, 150, 150);
  for (int i = 0; i < static_cast<int>(scan.points.size()); ++i) {
    const int x = i % scan.width, y = i / scan.width;
    if (r.cluster_of[i] > 0) img.set(x, y, 120, 60, 20);
    const int reg = r.region_of[i];
    if (reg >= 0) {
      const unsigned h = static_cast<unsigned>(reg + 1) * 2654435761u;
      // Crease-edge points at half brightness: where region growing saw a fold.
      const int shift = (r.edge_flags[i] & fclass::kCreaseEdge) ? 1 : 0;
      img.set(x, y, static_cast<std::uint8_t>((60 + (h >> 8) % 196) >> shift),
              static_cast<std::uint8_t>((60 + (h >> 16) % 196) >> shift),
              static_cast<std::uint8_t>((60 + (h >> 24) % 196) >> shift));
    }
    if (r.edge_flags[i] & fclass::kJumpEdge) img.set(x, y, 255, 255, 255);
  }
  // Cropped to the regions (10 px margin) and enlarged to about 640 px: thin legs
  // and rim strips are a few pixels wide in the full frame.
  int x0 = scan.width, y0 = scan.height, x1 = -1, y1 = -1;
  for (int i = 0; i < static_cast<int>(scan.points.size()); ++i)
    if (r.region_of[i] >= 0) {
      x0 = std::min(x0, i % scan.width), x1 = std::max(x1, i % scan.width);
      y0 = std::min(y0, i / scan.width), y1 = std::max(y1, i / scan.width);
    }
  if (x1 < 0) return fclass::writePng(img, path);
  x0 = std::max(0, x0 - 10), y0 = std::max(0, y0 - 10);
  x1 = std::min(scan.width - 1, x1 + 10), y1 = std::min(scan.height - 1, y1 + 10);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  const int scale = std::max(1, 640 / std::max(w, h));
  fclass::RgbImage out(w * scale, h * scale);
  for (int y = 0; y < h * scale; ++y)
    for (int x = 0; x < w * scale; ++x) out.set(x, y, img.at(x0 + x / scale, y0 + y / scale));
  fclass::writePng(out, path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: fclass-lowlevel-sweep MANIFEST.csv [--png DIR]\n";
    return 2;
  }
  const std::string manifest = argv[1];
  std::string png_dir;
  if (argc >= 4 && std::string(argv[2]) == "--png") png_dir = argv[3];
  if (!png_dir.empty()) std::filesystem::create_directories(png_dir);
  fclass::Manifest rows;
  try {
    rows = fclass::readManifest(manifest, {"file"});
  } catch (const fclass::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path base = rows.folder;
  const std::regex table_re(
      R"((table_n|floor_n)=\(([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\)( d=([-0-9.]+))?)");
  const std::regex pts_re(R"(object_pts=(\d+))");
  // Renders give the camera elevation (no roll): up = (0, -cos e, -sin e) in the sensor frame.
  const std::regex elevation_re(R"(elevation=([-0-9.]+))");
  std::printf("%-34s %7s %6s %7s %7s %7s %7s %6s %4s %5s %12s %7s\n", "file", "valid", "ground",
              "ang°", "d_err", "obj", "ref", "ratio", "clu", "reg", "con/occ/dis", "ms");
  int n = 0, found = 0, failed = 0, angle_bad = 0;
  double total_ms = 0;
  for (const fclass::ManifestRow& row : rows.rows) {
    const std::string file = row.get("file"), units = row.get("units", "m"),
                      up = row.get("up", "ground"), notes = row.get("notes");
    ++n;
    try {
      fclass::ReadOptions ro;
      ro.units = units;
      const fclass::Scan scan = fclass::readScan((base / file).string(), ro);
      fclass::LowLevelOptions lo;
      if (up != "ground") {
        std::stringstream ss(up);
        double v[3];
        char c;
        ss >> v[0] >> c >> v[1] >> c >> v[2];
        lo.up = Eigen::Vector3d(v[0], v[1], v[2]);
      }
      const fclass::LowLevelResult r = fclass::runLowLevel(scan, lo);
      total_ms += r.timing.total_ms;
      std::smatch m;
      double angle = NAN, derr = NAN;
      if (std::regex_search(notes, m, table_re)) {
        const Eigen::Vector3d ref(std::stod(m[2]), std::stod(m[3]), std::stod(m[4]));
        angle =
            std::acos(std::min(1.0, std::abs(ref.normalized().dot(r.ground.normal)))) * 180 / M_PI;
        if (m[6].matched) derr = std::abs(std::stod(m[6])) - std::abs(r.ground.offset);
        if (angle > 5) ++angle_bad;
      } else if (std::regex_search(notes, m, elevation_re)) {
        const double e = std::stod(m[1]) * M_PI / 180;
        const Eigen::Vector3d ref(0, -std::cos(e), -std::sin(e));
        angle = std::acos(std::min(1.0, ref.dot(r.ground.normal))) * 180 / M_PI;
        if (angle > 5) ++angle_bad;
      }
      long ref_pts = -1;
      if (std::regex_search(notes, m, pts_re)) ref_pts = std::stol(m[1]);
      int con = 0, occ = 0, dis = 0;
      for (const auto& e : r.graph) {
        con += e.connection == fclass::RegionConnection::kConnected;
        occ += e.connection == fclass::RegionConnection::kOccluded;
        dis += e.connection == fclass::RegionConnection::kDisconnected;
      }
      found += r.ground.found;
      char edges[48];
      std::snprintf(edges, sizeof edges, "%d/%d/%d", con, occ, dis);
      std::printf("%-34s %7zu %6s %7.2f %7.3f %7zu %7ld %6.2f %4zu %5zu %12s %7.1f\n", file.c_str(),
                  scan.validCount(), r.ground.found ? "yes" : "no", angle, derr,
                  r.object_indices.size(), ref_pts,
                  ref_pts > 0 ? static_cast<double>(r.object_indices.size()) / ref_pts : NAN,
                  r.clusters.size(), r.regions.size(), edges, r.timing.total_ms);
      if (!png_dir.empty()) {
        std::string name = file;
        for (char& c : name)
          if (c == '/') c = '_';
        picture(scan, r, (std::filesystem::path(png_dir) / (name + ".png")).string());
      }
    } catch (const fclass::InputError& e) {
      ++failed;
      std::printf("%-34s ERROR %s\n", file.c_str(), e.what());
    }
  }
  std::printf("scans %d, ground found %d, errors %d, ground >5° off %d, mean %.1f ms\n", n, found,
              failed, angle_bad, n > failed ? total_ms / (n - failed) : 0.0);
  return failed ? 1 : 0;
}
