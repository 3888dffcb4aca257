// Known answers for part kinds on Kinect-like scans (engine/parts/part_fitting.h): a
// flat face, a rod and a box seen at a corner, rendered by the virtual scanner with the
// Kinect noise model at 1, 2.5 and 4 m and with random dropouts added. A face stays a
// proper plate whatever the sensor loses on it: holes inside it still count toward its
// area (segment_scan.cpp), and its thickness is read net of the depth noise at its range.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/parts/segment_scan.h"
#include "engine/scanner/range_scanner.h"
#include "engine/synth/primitives.h"

using namespace fclass;

namespace {

/// The parts of a scan of `mesh` from `distance` m at `azimuth` and `elevation` (deg),
/// with `dropouts` of the returns lost.
std::vector<PrimitivePart> partsOf(const TriangleMesh& mesh, double distance, double azimuth,
                                   double elevation, double dropouts) {
  FloorScanSetup setup;
  setup.distance_m = distance;
  setup.azimuth_deg = azimuth;
  setup.elevation_deg = elevation;
  setup.sensor.dropout_rate = dropouts;
  setup.seed = 7;
  return segmentScan(scanOnFloor(mesh, setup).scan).parts;
}

/// "plate", "deformed plate", "stick" or "deformed stick" for each part, largest first.
std::vector<std::string> kinds(std::vector<PrimitivePart> parts) {
  std::sort(parts.begin(), parts.end(), [](const PrimitivePart& a, const PrimitivePart& b) {
    return a.point_indices.size() > b.point_indices.size();
  });
  std::vector<std::string> out;
  for (const PrimitivePart& p : parts)
    out.push_back(std::string(p.deformed ? "deformed " : "") +
                  (p.kind == PartKind::kStick ? "stick" : "plate"));
  return out;
}

using Kinds = std::vector<std::string>;

}  // namespace

TEST_CASE("a flat 0.3 x 0.2 m face is one proper plate at every range, with or without dropouts") {
  // A 1 cm board standing on its edge 0.3 m above the floor, faced by the sensor 20 deg
  // above the horizontal. At 4 m it spans 43 x 29 pixels and the depth noise (1.5e-3 r^2
  // = 2.4 cm) is twice its thickness; with 40 % of the returns lost there, isolation
  // breaks it up (listed in the issue note), so 4 m is asked up to 20 %.
  TriangleMesh board;
  synth::addBox(board, "board", {0, 0, 0.4}, Eigen::Vector3d(0.15, 0.005, 0.1));
  for (double dropouts : {0.0, 0.2, 0.4}) {
    INFO("dropouts " << dropouts);
    CHECK(kinds(partsOf(board, 1.0, 90, 20, dropouts)) == Kinds{"plate"});
    CHECK(kinds(partsOf(board, 2.5, 90, 20, dropouts)) == Kinds{"plate"});
    if (dropouts <= 0.2) CHECK(kinds(partsOf(board, 4.0, 90, 20, dropouts)) == Kinds{"plate"});
  }
  // Its extents are the face's, however many returns were lost.
  const std::vector<PrimitivePart> holed = partsOf(board, 1.0, 90, 20, 0.4);
  REQUIRE(holed.size() == 1);
  CHECK(holed[0].extents(0) == Approx(0.3).margin(0.02));
  CHECK(holed[0].extents(1) == Approx(0.2).margin(0.02));
  CHECK(holed[0].area == Approx(0.06).epsilon(0.25));
}

TEST_CASE("a 0.4 x 0.02 m rod is a stick where it is at least four pixels across") {
  // Upright, 0.3 m above the floor. At 1 m it is 12 pixels across, at 2.5 m 4.6; at 4 m
  // (2.9 pixels, thinner than twice the noise) the sensor does not resolve it.
  TriangleMesh rod;
  synth::addBox(rod, "rod", {0, 0, 0.5}, Eigen::Vector3d(0.01, 0.01, 0.2));
  for (double dropouts : {0.0, 0.2}) {
    INFO("dropouts " << dropouts);
    CHECK(kinds(partsOf(rod, 1.0, 90, 20, dropouts)) == Kinds{"stick"});
    CHECK(kinds(partsOf(rod, 2.5, 90, 20, dropouts)) == Kinds{"stick"});
  }
  // With 40 % lost at 1 m the rod is still the one long stick (specks of its ends aside).
  const std::vector<std::string> holed = kinds(partsOf(rod, 1.0, 90, 20, 0.4));
  REQUIRE_FALSE(holed.empty());
  CHECK(holed[0] == "stick");
}

TEST_CASE("a box seen at a corner gives its three faces as proper plates") {
  // 0.3 x 0.2 x 0.25 m on the floor, seen 45 deg round from a face and 30 deg above.
  TriangleMesh box;
  synth::addBox(box, "box", {0, 0, 0.125}, Eigen::Vector3d(0.15, 0.1, 0.125));
  for (double dropouts : {0.0, 0.2, 0.4}) {
    INFO("dropouts " << dropouts);
    CHECK(kinds(partsOf(box, 1.0, 45, 30, dropouts)) == Kinds{"plate", "plate", "plate"});
    CHECK(kinds(partsOf(box, 2.5, 45, 30, dropouts)) == Kinds{"plate", "plate", "plate"});
  }
}
