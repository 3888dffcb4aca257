#include "engine/parts/blobs.h"

#include <catch2/catch.hpp>

#include "engine/parts/part_fitting.h"
#include "tests/parts/synthetic_shapes.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

PrimitivePart addPlate(std::vector<Eigen::Vector3d>& pts, const std::vector<Eigen::Vector3d>& p,
                       int id, const Eigen::Vector3d& sensor) {
  std::vector<int> idx;
  for (const auto& q : p) {
    idx.push_back(static_cast<int>(pts.size()));
    pts.push_back(q);
  }
  PrimitivePart part = fitPart(pts, idx, sensor);
  part.id = id;
  return part;
}

}  // namespace

TEST_CASE("three connected faces of a cube are one blob with the cube's dimensions") {
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d sensor(1, 0.8, 1.2);
  const double s = 0.2;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d toX =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d toY =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<PrimitivePart> parts = {
      addPlate(pts, rectangle(s, s, 0.004, I, {0, 0, s}), 0, sensor),             // top
      addPlate(pts, rectangle(s, s, 0.004, toX, {s / 2, 0, s / 2}), 1, sensor),   // +x face
      addPlate(pts, rectangle(s, s, 0.004, toY, {0, s / 2, s / 2}), 2, sensor)};  // +y face
  std::vector<PartRelation> rel;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      PartRelation r;
      r.a = a;
      r.b = b;
      r.connection = Connection::kConnected;
      rel.push_back(r);
    }
  const std::vector<Blob> blobs = findBlobs(parts, rel, pts);
  REQUIRE(blobs.size() == 1);
  CHECK(blobs[0].parts == std::vector<int>{0, 1, 2});
  CHECK(blobs[0].extents[2] == Approx(s).epsilon(0.03));
  CHECK(blobs[0].extents.minCoeff() > 0.18);
  CHECK(blobs[0].max_z == Approx(s).margin(0.002));
  // Disconnected, the same faces are no blob (single proper plates never are).
  for (auto& r : rel) r.connection = Connection::kOccluded;
  CHECK(findBlobs(parts, rel, pts).empty());
}

TEST_CASE("connected flat plates spanning a thin slab are no blob") {
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d sensor(0, 0, 1);
  std::vector<PrimitivePart> parts = {
      addPlate(pts, rectangle(0.3, 0.3, 0.005, Eigen::Matrix3d::Identity(), {-0.15, 0, 0.4}), 0,
               sensor),
      addPlate(pts, rectangle(0.3, 0.3, 0.005, Eigen::Matrix3d::Identity(), {0.15, 0, 0.41}), 1,
               sensor)};
  PartRelation r;
  r.a = 0;
  r.b = 1;
  r.connection = Connection::kConnected;
  CHECK(findBlobs(parts, {r}, pts).empty());
}
