// Checks the part kinds and containers the segmentation gives against what each scan's
// category says they must be (issue 17's checks) and prints, for each manifest, how
// many scans pass each check and all that apply:
//  - faces: a box or carton's parts holding at least 5 % of its points are proper plates,
//    or proper sticks at least 2.5 times as long as wide (a narrow face);
//  - closed: a can, bottle or closed glass has no open container;
//  - open: a mug, cup or glass has one;
//  - floor: on scans with truth labels (`fclass synth`), no part has more than half of
//    its points on the floor.
// Categories are the manifest's `category` column; scans of other categories (furniture,
// airplanes, ...) have only the floor check, when labelled.
//
// Usage: fclass-kindbench --manifest MANIFEST.csv [--manifest ...] [--verbose]
// --verbose lists every scan that fails a check, with the parts that fail it.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "engine/io/scan_reader.h"
#include "engine/parts/segment_scan.h"

namespace {

/// Smallest share of the object's points of a part the faces check looks at.
constexpr double kMinFaceShare = 0.05;
/// A face this many times as long as wide may be a stick (a box's narrow side).
constexpr double kNarrowFaceRatio = 2.5;
/// Largest share of a part's points on the floor (labelled scans).
constexpr double kMaxFloorShare = 0.5;

const std::set<std::string> kBoxes = {"box", "carton"};
const std::set<std::string> kClosed = {"can", "bottle", "glass_no_aperture"};
const std::set<std::string> kOpen = {"mug", "cup", "glass", "cup_no_handle"};
const char* const kChecks[] = {"faces", "closed", "open", "floor"};

struct Tally {
  int scans = 0, passed = 0;
};

/// The parts that fail the faces check, described, or "" when every one passes.
std::string badFaces(const fclass::SegmentedScan& seg) {
  size_t total = 0;
  for (const fclass::PrimitivePart& p : seg.parts) total += p.point_indices.size();
  std::string out;
  for (const fclass::PrimitivePart& p : seg.parts) {
    if (p.point_indices.size() < kMinFaceShare * double(total)) continue;
    const double ratio = p.extents(0) / std::max(p.extents(1), 1e-9);
    const bool stick = p.kind == fclass::PartKind::kStick;
    if (!p.deformed && (!stick || ratio >= kNarrowFaceRatio)) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, " part %d: %s%s %.2f x %.2f x %.3f m;", p.id,
                  p.deformed ? "deformed " : "", stick ? "stick" : "plate", p.extents(0),
                  p.extents(1), p.extents(2));
    out += buf;
  }
  return out;
}

/// The parts with more than kMaxFloorShare of their points labelled `floor`, described.
std::string floorParts(const fclass::Scan& scan, const fclass::SegmentedScan& seg,
                       const std::set<int>& floor) {
  std::string out;
  for (const fclass::PrimitivePart& p : seg.parts) {
    size_t on = 0;
    for (int i : p.point_indices) on += floor.count(scan.labels[seg.scan_index[i]]) ? 1 : 0;
    if (on <= kMaxFloorShare * double(p.point_indices.size())) continue;
    out += " part " + std::to_string(p.id) + ": " +
           std::to_string(100 * on / std::max<size_t>(1, p.point_indices.size())) + " % floor;";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> manifests;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--manifest" && i + 1 < argc) {
      manifests.push_back(argv[++i]);
    } else if (a == "--verbose") {
      verbose = true;
    } else {
      std::cerr << "fclass-kindbench: unknown argument " << a
                << " (usage: fclass-kindbench --manifest MANIFEST.csv [...] [--verbose])\n";
      return 2;
    }
  }
  if (manifests.empty()) {
    std::cerr << "fclass-kindbench: no --manifest given\n";
    return 2;
  }
  std::printf("%-28s %-14s %-14s %-14s %-14s %-14s\n", "set", "faces", "closed", "open", "floor",
              "all that apply");
  int failures = 0;
  for (const std::string& path : manifests) {
    fclass::Manifest m;
    try {
      m = fclass::readManifest(path, {"file"});
    } catch (const std::exception& e) {
      std::cerr << "fclass-kindbench: " << e.what() << "\n";
      return 2;
    }
    std::map<std::string, Tally> tally;
    Tally all;
    std::vector<std::string> failed;
    for (const fclass::ManifestRow& row : m.rows) {
      const std::string file = (std::filesystem::path(m.folder) / row.get("file")).string();
      const std::string category = row.get("category");
      try {
        fclass::ReadOptions ro;
        ro.units = row.get("units", "m");
        const fclass::Scan scan = fclass::readScan(file, ro);
        fclass::SegmentOptions so;
        so.lowlevel.up = fclass::parseUpVector(row.get("up", "ground"));
        const fclass::SegmentedScan seg = fclass::segmentScan(scan, so);
        std::map<std::string, std::string> why;  // check -> failure ("" passed)
        if (kBoxes.count(category)) why["faces"] = badFaces(seg);
        int open = 0;
        for (const fclass::Container& c : seg.containers) open += c.aperture_found ? 1 : 0;
        if (kClosed.count(category))
          why["closed"] = open ? " " + std::to_string(open) + " open container(s);" : "";
        if (kOpen.count(category)) why["open"] = open ? "" : " no open container;";
        // `fclass synth` notes name the floor's label: "parts=0:seat ... 6:floor".
        const std::string notes = row.get("notes");
        static const std::regex floor_label("([0-9]+):floor\\b");
        std::set<int> floor;
        for (auto it = std::sregex_iterator(notes.begin(), notes.end(), floor_label);
             it != std::sregex_iterator(); ++it)
          floor.insert(std::stoi((*it)[1]));
        if (!scan.labels.empty() && !floor.empty()) why["floor"] = floorParts(scan, seg, floor);
        if (why.empty()) continue;
        bool ok = true;
        std::string reasons;
        for (const auto& [check, reason] : why) {
          ++tally[check].scans;
          tally[check].passed += reason.empty() ? 1 : 0;
          if (!reason.empty()) reasons += " " + check + ":" + reason;
          ok = ok && reason.empty();
        }
        ++all.scans;
        all.passed += ok ? 1 : 0;
        if (!ok) failed.push_back(row.get("file") + " (" + category + ")" + reasons);
      } catch (const std::exception& e) {
        ++failures;
        failed.push_back(row.get("file") + ": " + e.what());
      }
    }
    auto cell = [](const Tally& t) {
      if (t.scans == 0) return std::string("-");
      char buf[40];
      std::snprintf(buf, sizeof buf, "%d/%d %.0f%%", t.passed, t.scans, 100.0 * t.passed / t.scans);
      return std::string(buf);
    };
    const std::string set = std::filesystem::path(m.folder).filename().string();
    std::printf("%-28s", set.substr(0, 28).c_str());
    for (const char* check : kChecks) std::printf(" %-14s", cell(tally[check]).c_str());
    std::printf(" %-14s\n", cell(all).c_str());
    if (verbose)
      for (const std::string& f : failed) std::printf("    %s\n", f.c_str());
  }
  return failures ? 1 : 0;
}
