// Known answers for container evidence on Kinect-like scans (engine/parts/containers.h):
// a closed can and an open cup, rendered by the virtual scanner on the floor with the
// Kinect noise model at several ranges and with random dropouts added.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/parts/segment_scan.h"
#include "engine/scanner/range_scanner.h"
#include "engine/synth/primitives.h"

using namespace fclass;

namespace {

/// A closed cylinder of `radius` and `height` (m).
TriangleMesh closedCan(double radius, double height) {
  TriangleMesh mesh;
  synth::addLathe(mesh, "can", {{0, 0}, {radius, 0}, {radius, height}, {0, height}});
  return mesh;
}

/// An open vessel of outer `radius` and `height` with a `wall` thick side and base (m).
TriangleMesh openVessel(double radius, double height, double wall) {
  TriangleMesh mesh;
  synth::addLathe(mesh, "vessel",
                  {{0, 0},
                   {radius, 0},
                   {radius, height},
                   {radius - wall, height},
                   {radius - wall, 2 * wall},
                   {0, 2 * wall}});
  return mesh;
}

/// Containers whose aperture was found in a scan of `mesh` from `distance` m, 45° above
/// the horizontal (so an open top is seen into), with `dropouts` of the returns lost.
int openContainers(const TriangleMesh& mesh, double distance, double dropouts, std::uint64_t seed) {
  FloorScanSetup setup;
  setup.distance_m = distance;
  setup.elevation_deg = 45;
  setup.sensor.dropout_rate = dropouts;
  setup.seed = seed;
  const SegmentedScan s = segmentScan(scanOnFloor(mesh, setup).scan);
  int open = 0;
  for (const Container& c : s.containers) open += c.aperture_found ? 1 : 0;
  return open;
}

}  // namespace

TEST_CASE("a closed can has no open container at any range, with or without dropouts") {
  // A 330 ml drinks can (6.6 cm across, 12 cm tall) at 1 and 2.5 m. At 4 m it rises only
  // a few centimetres above the floor's noise band, so there a 4 l paint tin (17 x 19 cm).
  for (double dropouts : {0.0, 0.2, 0.4}) {
    INFO("dropouts " << dropouts);
    CHECK(openContainers(closedCan(0.033, 0.12), 1.0, dropouts, 7) == 0);
    CHECK(openContainers(closedCan(0.033, 0.12), 2.5, dropouts, 7) == 0);
    CHECK(openContainers(closedCan(0.085, 0.19), 4.0, dropouts, 7) == 0);
  }
}

TEST_CASE("an open vessel is one open container where the sensor resolves its inside") {
  // A coffee cup (8 cm across, 10 cm tall) at 1 m, where the depth noise (1.5e-3 r^2 =
  // 1.5 mm) is a twentieth of its radius; a 12 x 15 cm pot at 2.5 m (noise 9 mm, a
  // sixth of its radius). At 4 m (noise 2.4 cm, as much as such a radius) the inside is
  // not resolved and only the absence of false openings is asked, above.
  for (double dropouts : {0.0, 0.2, 0.4}) {
    INFO("dropouts " << dropouts);
    CHECK(openContainers(openVessel(0.04, 0.10, 0.004), 1.0, dropouts, 7) == 1);
    CHECK(openContainers(openVessel(0.06, 0.15, 0.004), 2.5, dropouts, 7) == 1);
  }
}
