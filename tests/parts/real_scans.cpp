// The pipeline on every real scan of ../shared/data/real (and the mug-like CAD renders
// of ../shared/data/cad): no crash, the ground found, the object isolated, and for mugs
// whose handle is visible: the body one deformed plate (or a container) and the handle
// a part of its own.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "engine/io/manifest_reader.h"
#include "engine/io/scan_reader.h"
#include "engine/parts/segment_scan.h"

using namespace fclass;

namespace {

struct Row {
  std::string file, category, handle_visible, units, up, notes;
};

std::vector<Row> manifest(const std::string& dir) {
  const Manifest m = readManifest(dir + "/manifest.csv", {"file"});
  std::vector<Row> rows;
  for (const ManifestRow& r : m.rows)
    rows.push_back({dir + "/" + r.get("file"), r.get("category"), r.get("handle_visible"),
                    r.get("units"), r.get("up"), r.get("notes")});
  return rows;
}

SegmentedScan segmentRow(const Row& r) {
  ReadOptions ro;
  ro.units = r.units.empty() ? "m" : r.units;
  SegmentOptions so;
  so.lowlevel.up = parseUpVector(r.up.empty() ? "ground" : r.up);
  return segmentScan(readScan(r.file, ro), so);
}

int objectPoints(const SegmentedScan& s) {
  int n = 0;
  for (int c : s.point_cluster) n += c == 0 ? 1 : 0;
  return n;
}

/// The handle test: the body is the largest part of the object cluster that is a deformed
/// plate or in a container; some other part (not in the body's container) lies
/// outside the body's cylinder and within 1.5 cm of it; those parts are the handle.
struct HandleCheck {
  std::string problem;       ///< empty when a body and at least one handle part exist
  std::vector<int> handles;  ///< parts that may be the handle
};

HandleCheck checkHandle(const SegmentedScan& s) {
  auto containerOf = [&](int part) -> const Container* {
    for (const Container& c : s.containers)
      if (std::find(c.parts.begin(), c.parts.end(), part) != c.parts.end()) return &c;
    return nullptr;
  };
  int body = -1;
  for (const PrimitivePart& p : s.parts) {
    const bool candidate = (p.kind == PartKind::kPlate && p.deformed) || containerOf(p.id);
    if (s.part_cluster[p.id] == 0 && candidate &&
        (body < 0 || p.point_indices.size() > s.parts[body].point_indices.size()))
      body = p.id;
  }
  if (body < 0) return {"no deformed plate or container in the object", {}};
  const Container* bc = containerOf(body);
  const std::vector<int> with_body = bc ? bc->parts : std::vector<int>{body};
  const PrimitivePart& b = s.parts[body];
  const bool axial =
      b.quadric.type == QuadricType::kCylinder || b.quadric.type == QuadricType::kCone;
  const Eigen::Vector3d axis = axial ? b.quadric.axis.normalized() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d center = axial ? b.quadric.center : b.centroid;
  const double radius = axial ? b.quadric.radius : 0.5 * b.extents[1];
  // Any cluster: a depth gap at the handle's roots may put it in a cluster of its own.
  HandleCheck out;
  for (const PrimitivePart& p : s.parts) {
    if (std::find(with_body.begin(), with_body.end(), p.id) != with_body.end()) continue;
    Eigen::Vector3d d = p.centroid - center;
    d -= d.dot(axis) * axis;
    const PartRelation* r = s.relation(body, p.id);
    if (d.norm() > 1.15 * radius && r && r->min_distance < 0.015 && p.point_indices.size() >= 40)
      out.handles.push_back(p.id);
  }
  if (out.handles.empty())
    out.problem = "no separate handle part next to body " + std::to_string(body);
  return out;
}

std::string handleProblem(const SegmentedScan& s) { return checkHandle(s).problem; }

const std::string kData = std::string(FCLASS_SOURCE_DIR) + "/../shared/data";

}  // namespace

TEST_CASE("every real scan: no crash, ground found, an object with parts") {
  const std::vector<Row> rows = manifest(kData + "/real");
  REQUIRE(rows.size() >= 60);
  for (const Row& r : rows) {
    INFO(r.file);
    SegmentedScan s;
    REQUIRE_NOTHROW(s = segmentRow(r));
    if (r.up == "ground" || r.up.empty()) CHECK(s.ground.found);
    CHECK(objectPoints(s) >= 200);
    int object_parts = 0;
    for (int c : s.part_cluster) object_parts += c == 0 ? 1 : 0;
    CHECK(object_parts >= 1);
  }
}

// The isolated object against the MOSD label's point count (notes: object_pts=N): within
// [0.5, 1.6] N on all but a few scans. Known deviations come from the low level's
// clustering, not from the parts: occluded objects split in two by their occluder
// (learn28_o3, learn31_o3: the largest piece is ~0.49 N) and objects touching a neighbour
// (learn17_o3, learn23_o4, learn25_o3: ~1.6-1.7 N). They are listed in the output; a
// sixth deviating scan fails the case.
TEST_CASE("every real scan: the object cluster matches the labelled object") {
  const std::regex object_pts("object_pts=([0-9]+)");
  int labelled = 0;
  std::vector<std::string> off;
  for (const Row& r : manifest(kData + "/real")) {
    std::smatch m;
    if (!std::regex_search(r.notes, m, object_pts)) continue;
    ++labelled;
    const double expected = std::stod(m[1]);
    const int n = objectPoints(segmentRow(r));
    if (n < 0.5 * expected || n > 1.6 * expected)
      off.push_back(r.file + ": " + std::to_string(n) + " object points, label " + m[1].str());
  }
  // Touching neighbours are parted at concave seams and occluded halves bridged
  // (cluster_refinement.h): no labelled scan is left off.
  for (const std::string& o : off) WARN(o);
  CHECK(labelled >= 50);
  CHECK(off.empty());
}

TEST_CASE("mugs with a visible handle: body one deformed plate or container, handle its own part") {
  int mugs = 0;
  for (const std::string dir : {"/real", "/cad"}) {
    for (const Row& r : manifest(kData + dir)) {
      if ((r.category != "mug" && r.category != "cup") || r.handle_visible != "yes") continue;
      INFO(r.file);
      ++mugs;
      const SegmentedScan s = segmentRow(r);
      CHECK(handleProblem(s) == "");
    }
  }
  CHECK(mugs >= 4);
}

TEST_CASE("a handle that region growing cut in two is one part: real stereo and CAD mugs") {
  // tsm_mug: the stereo mug's handle, cut across its bend; mug_coffee_v1: a handle of
  // square section, cut along its edge into two faces.
  for (const std::string file : {"/real/pcl/tsm_mug.pcd", "/cad/mug_coffee_v1.pcd"}) {
    INFO(file);
    const HandleCheck h = checkHandle(segmentRow({kData + file, "mug", "yes", "m", "ground", ""}));
    CHECK(h.problem == "");
    CHECK(h.handles.size() == 1);
  }
}
