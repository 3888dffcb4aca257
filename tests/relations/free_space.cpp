// Free-space census against a synthetic organized range image with a space oracle:
// space seen through is free, space behind a surface is unknown, space holding scan
// points is occupied (blocked).
#include "engine/relations/free_space.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "engine/io/scan.h"

using Catch::Detail::Approx;
using namespace fclass;

namespace {

/// A 64 × 48 pinhole image (f = 50 px): a wall at depth 2 m, and a board at depth 1 m
/// over the left quarter of the image. Sensor frame = query frame.
struct Scene {
  Scan scan;
  SegmentedScan seg;
  Scene() {
    scan.width = 64;
    scan.height = 48;
    for (int v = 0; v < scan.height; ++v)
      for (int u = 0; u < scan.width; ++u) {
        const double depth = u < 16 ? 1.0 : 2.0;
        const Eigen::Vector3d p((u - 31.5) / 50.0 * depth, (v - 23.5) / 50.0 * depth, depth);
        scan.points.push_back(p.cast<float>());
        seg.points.push_back(p);
        seg.point_part.push_back(-1);
      }
  }
};

}  // namespace

TEST_CASE("free_space: seen-through space is free, hidden space unknown, surfaces block") {
  Scene s;
  const SpaceOracle oracle(s.scan, Eigen::Isometry3d::Identity());
  REQUIRE(oracle.mode() == SpaceOracleMode::kPinhole);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // in front of the wall, in the open right half: free
  VolumeCensus c = censusBox(s.seg, &oracle, {0.3, 0, 1.5}, I, {0.2, 0.2, 0.2}, 0.02);
  CHECK(c.samples == 1000);
  CHECK(c.occupied == 0);
  CHECK(c.freeFraction() == Approx(1.0));
  CHECK(clearanceGrade(c, 0.05) == Approx(1.0));
  // the same without an oracle: nothing is known to be free
  c = censusBox(s.seg, nullptr, {0.3, 0, 1.5}, I, {0.2, 0.2, 0.2}, 0.02);
  CHECK(c.unknownFraction() == Approx(1.0));
  CHECK(clearanceGrade(c, 0.05) == Approx(0.5));
  // behind the board (far left, depth 1.4 to 1.6): unknown, not free
  c = censusBox(s.seg, &oracle, {-0.6, 0, 1.5}, I, {0.1, 0.2, 0.2}, 0.02);
  CHECK(c.occupied == 0);
  CHECK(c.unknownFraction() == Approx(1.0));
  CHECK(clearanceGrade(c, 0.05) == Approx(0.5));
  // around the wall (pixels 4 cm apart there, cells 5 cm): its points block every column
  c = censusBox(s.seg, &oracle, {0.3, 0, 2.0}, I, {0.2, 0.2, 0.1}, 0.05);
  CHECK(c.columns == 16);
  CHECK(c.blocked_columns == 16);
  CHECK(c.points_inside > 0);
  CHECK(clearanceGrade(c, 0.05) == 0.0);
  CHECK(describeCensus(c).rfind("scan points block 16 of 16 columns (100.0%)", 0) == 0);
  // whose points: the wall's belong to no part; labelled, the message names the part
  CHECK(c.points_by_part.size() == 1);
  CHECK(c.points_by_part.at(-1) == c.points_inside);
  const std::string unlabelled = describeCensus(c);
  CHECK(unlabelled.substr(unlabelled.find(" (points")) ==
        " (points of no part: " + std::to_string(c.points_inside) + ")");
  std::fill(s.seg.point_part.begin(), s.seg.point_part.end(), 7);
  c = censusBox(s.seg, &oracle, {0.3, 0, 2.0}, I, {0.2, 0.2, 0.1}, 0.05);
  const std::string labelled = describeCensus(c);
  CHECK(labelled.substr(labelled.find(" (points")) ==
        " (points of part 7: " + std::to_string(c.points_inside) + ")");
}
