// Segments scans and prints one row per scan: ground found, clusters, object points,
// parts by kind (S stick, B bent stick, P plate, D deformed plate), containers (open
// ones), blobs, time; and, on scans with truth labels (`fclass scan --labels`,
// `fclass synth`), the over- and under-segmentation of the labelled parts
// (engine/parts/segmentation_score.h) with totals over all labelled scans.
//
// Usage: fclass-segbench [SCAN ...] [--manifest MANIFEST.csv] [--png DIR] [--ply DIR]
//                        [--tolerance T] [--json OUT.json] [--stride N]
// --stride N segments every N-th row and column of each scan (`fclass segment --stride`),
// scored against the labels of the pixels it keeps.
// Manifest columns used: file (relative to the manifest), units, up (ground | X,Y,Z),
// notes (labels named "floor" in `parts=` are no object part and are not scored).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "engine/io/scan_reader.h"
#include "engine/parts/segment_scan.h"
#include "engine/parts/segmentation_score.h"
#include "engine/report/segmentation_ply.h"
#include "engine/report/segmentation_png.h"

namespace {

struct Job {
  std::string path, units = "m", up = "ground";
  std::set<int> ignored_labels;  ///< truth labels that are no object part (the floor)
};

std::vector<Job> readManifest(const std::string& path) {
  const fclass::Manifest m = fclass::readManifest(path, {"file"});
  std::vector<Job> jobs;
  for (const fclass::ManifestRow& row : m.rows) {
    Job job{(std::filesystem::path(m.folder) / row.get("file")).string(),
            row.get("units", "m"),
            row.get("up", "ground"),
            {}};
    // `fclass synth` notes list the label names: "parts=0:seat 1:leg ... 6:floor".
    const std::string notes = row.get("notes");
    static const std::regex floor_label("([0-9]+):floor\\b");
    for (auto it = std::sregex_iterator(notes.begin(), notes.end(), floor_label);
         it != std::sregex_iterator(); ++it)
      job.ignored_labels.insert(std::stoi((*it)[1]));
    jobs.push_back(job);
  }
  return jobs;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Job> jobs;
  std::string png_dir, ply_dir, json_out;
  fclass::ReadOptions read_options;  // --stride; units come from each job
  fclass::SegmentationScoreOptions score_opt;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw fclass::InputError(a + " needs a value");
        return argv[++i];
      };
      if (a == "--manifest") {
        for (const Job& j : readManifest(next())) jobs.push_back(j);
      } else if (a == "--png") {
        png_dir = next();
      } else if (a == "--ply") {
        ply_dir = next();
      } else if (a == "--json") {
        json_out = next();
      } else if (a == "--stride") {
        read_options.stride = std::stoi(next());
      } else if (a == "--tolerance") {
        score_opt.tolerance = std::stod(next());
      } else if (!a.empty() && a[0] == '-') {
        throw fclass::InputError("unknown option " + a);
      } else {
        jobs.push_back({a, "m", "ground", {}});
      }
    }
    if (jobs.empty())
      throw fclass::InputError("usage: fclass-segbench [SCAN ...] [--manifest CSV]");
    std::string why;
    if (!read_options.IsValid(&why)) throw fclass::InputError(why);
  } catch (const std::exception& e) {
    std::cerr << "fclass-segbench: " << e.what() << "\n";
    return 2;
  }
  std::printf("%-34s %6s %4s %7s %5s %3s %3s %3s %3s %5s %4s %7s | %5s %4s %4s %4s %4s\n", "scan",
              "ground", "clus", "objpts", "parts", "S", "B", "P", "D", "cont", "blob", "ms",
              "truth", "ok", "over", "undr", "miss");
  fclass::SegmentationScore total;
  nlohmann::json results = nlohmann::json::array();
  int failures = 0;
  for (const Job& job : jobs) {
    const std::string name = std::filesystem::path(job.path).filename().string();
    try {
      fclass::ReadOptions ro = read_options;
      ro.units = job.units;
      const fclass::Scan scan = fclass::readScan(job.path, ro);
      fclass::SegmentOptions so;
      so.lowlevel.up = fclass::parseUpVector(job.up);
      const fclass::SegmentedScan seg = fclass::segmentScan(scan, so);
      int k[4] = {0, 0, 0, 0};
      for (const auto& p : seg.parts)
        ++k[(p.kind == fclass::PartKind::kStick ? 0 : 2) + (p.deformed ? 1 : 0)];
      int open = 0;
      for (const auto& c : seg.containers) open += c.aperture_found ? 1 : 0;
      int obj = 0;
      for (int c : seg.point_cluster) obj += c == 0 ? 1 : 0;
      nlohmann::json row = {{"scan", job.path},
                            {"ground", seg.ground.found},
                            {"clusters", seg.cluster_count},
                            {"object_points", obj},
                            {"parts", seg.parts.size()},
                            {"sticks", k[0]},
                            {"bent_sticks", k[1]},
                            {"plates", k[2]},
                            {"deformed_plates", k[3]},
                            {"containers", seg.containers.size()},
                            {"open_containers", open},
                            {"blobs", seg.blobs.size()}};
      std::string score_txt = "    -    -    -    -    -";
      if (!scan.labels.empty()) {
        std::vector<std::int32_t> truth;
        for (int i : seg.scan_index)
          truth.push_back(job.ignored_labels.count(scan.labels[i]) ? -1 : scan.labels[i]);
        const fclass::SegmentationScore s =
            fclass::scoreSegmentation(truth, seg.point_part, score_opt);
        char buf[80];
        std::snprintf(buf, sizeof buf, "%5d %4d %4d %4d %4d", s.truth_segments, s.correct, s.over,
                      s.under, s.missed);
        score_txt = buf;
        total.truth_segments += s.truth_segments;
        total.correct += s.correct;
        total.over += s.over;
        total.under += s.under;
        total.missed += s.missed;
        row["score"] = {{"truth_segments", s.truth_segments},
                        {"correct", s.correct},
                        {"over", s.over},
                        {"under", s.under},
                        {"missed", s.missed}};
      }
      std::printf("%-34s %6s %4d %7d %5zu %3d %3d %3d %3d %2zu/%-2d %4zu %7.0f | %s\n",
                  name.substr(0, 34).c_str(), seg.ground.found ? "yes" : "NO", seg.cluster_count,
                  obj, seg.parts.size(), k[0], k[1], k[2], k[3], seg.containers.size(), open,
                  seg.blobs.size(), seg.timing.total, score_txt.c_str());
      const std::string stem = std::filesystem::path(job.path).stem().string();
      if (!png_dir.empty()) {
        fclass::SegmentationImageOptions io;
        io.title = name;
        fclass::writeSegmentationPng(seg, scan, png_dir + "/" + stem + ".png", io);
      }
      if (!ply_dir.empty()) fclass::writeSegmentationPly(seg, scan, ply_dir + "/" + stem + ".ply");
      results.push_back(row);
    } catch (const std::exception& e) {
      ++failures;
      std::printf("%-34s FAILED: %s\n", name.substr(0, 34).c_str(), e.what());
      results.push_back({{"scan", job.path}, {"error", e.what()}});
    }
  }
  if (total.truth_segments > 0)
    std::printf(
        "labelled parts %d: correct %.1f%%  over-segmented %.1f%%  under-segmented %.1f%%  "
        "missed %.1f%%  (tolerance %.2f)\n",
        total.truth_segments, 100 * total.correctRate(), 100 * total.overRate(),
        100 * total.underRate(), 100 * total.missedRate(), score_opt.tolerance);
  if (!json_out.empty()) {
    std::ofstream out(json_out);
    out << results.dump(2) << "\n";
  }
  return failures ? 1 : 0;
}
