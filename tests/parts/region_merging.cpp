#include "engine/parts/region_merging.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/parts/synthetic_shapes.h"

using namespace fclass;
using namespace fclass::test;

namespace {

struct Scene {
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<std::vector<int>> regions;
  int add(const std::vector<Eigen::Vector3d>& pts, const std::vector<Eigen::Vector3d>& nrm) {
    std::vector<int> idx;
    for (size_t i = 0; i < pts.size(); ++i) {
      idx.push_back(static_cast<int>(points.size()));
      points.push_back(pts[i]);
      normals.push_back(nrm[i]);
    }
    regions.push_back(idx);
    return static_cast<int>(regions.size()) - 1;
  }
};

// Patch of the cylinder r about z over angles [a0, a1]; normals outward (sign +1) or
// inward (-1).
void arc(Scene& s, double r, double a0, double a1, double sign, Noise& n) {
  std::vector<Eigen::Vector3d> p, q;
  for (double a = a0; a <= a1 + 1e-9; a += 0.002 / r)
    for (double z = 0; z <= 0.1 + 1e-9; z += 0.002) {
      p.push_back(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z) + 0.3 * n());
      q.push_back(sign * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    }
  s.add(p, q);
}

}  // namespace

TEST_CASE("connected regions of one cylinder merge; a crease and an occlusion do not") {
  Scene s;
  Noise n(3, 0.001);
  arc(s, 0.04, -1.2, -0.4, 1, n);  // 0
  arc(s, 0.04, -0.4, 0.4, 1, n);   // 1
  arc(s, 0.04, 0.4, 1.2, 1, n);    // 2
  // 3: a plane tangent-crossing at the edge of region 2 (a crease of ~60°).
  {
    std::vector<Eigen::Vector3d> p, q;
    const Eigen::Vector3d e(0.04 * std::cos(1.2), 0.04 * std::sin(1.2), 0);
    const Eigen::Vector3d dir = Eigen::Vector3d(-1, 0.2, 0).normalized();
    for (double t = 0.002; t <= 0.06; t += 0.002)
      for (double z = 0; z <= 0.1 + 1e-9; z += 0.002) {
        p.push_back(e + t * dir + Eigen::Vector3d(0, 0, z));
        q.push_back(dir.cross(Eigen::Vector3d::UnitZ()).normalized());
      }
    s.add(p, q);
  }
  arc(s, 0.04, 1.2, 2.0, 1, n);  // 4: same cylinder but behind an occlusion edge
  const std::vector<RegionLink> links = {{0, 1, Connection::kConnected, 50, -1},
                                         {1, 2, Connection::kConnected, 50, -1},
                                         {2, 3, Connection::kConnected, 50, -1},
                                         {2, 4, Connection::kOccluded, 50, 2}};
  const auto groups = mergeRegions(s.points, s.normals, s.regions, links);
  REQUIRE(groups.size() == 3);
  CHECK(groups[0] == std::vector<int>{0, 1, 2});
  CHECK(groups[1] == std::vector<int>{3});
  CHECK(groups[2] == std::vector<int>{4});
  const GroupLink gl = linkBetween(groups[0], groups[2], links);
  CHECK(gl.connection == Connection::kOccluded);
  CHECK(gl.boundary_length == 50);
  CHECK(linkBetween(groups[0], groups[1], links).connection == Connection::kConnected);
}

TEST_CASE("the two sides of a thin wall are never merged") {
  Scene s;
  Noise n(4, 0.0005);
  arc(s, 0.040, -1.0, 1.0, 1, n);  // outside, normals outward
  arc(s, 0.038, 2.0, 4.2, -1, n);  // inside of the back wall, normals inward
  const std::vector<RegionLink> links = {{0, 1, Connection::kConnected, 30, -1}};
  MergeOptions o;
  o.noise_rms = 0.01;  // even when the rms test alone would let them merge
  const auto groups = mergeRegions(s.points, s.normals, s.regions, links, o);
  CHECK(groups.size() == 2);
}

TEST_CASE("small regions join their connected neighbour, isolated ones are dropped") {
  Scene s;
  Noise n(5, 0.0005);
  s.add(rectangle(0.2, 0.2, 0.004, Eigen::Matrix3d::Identity(), {0, 0, 0}),
        std::vector<Eigen::Vector3d>(51 * 51, Eigen::Vector3d::UnitZ()));
  s.add({{0.11, 0, 0.01}, {0.11, 0.01, 0.01}},
        {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()});
  s.add({{0.5, 0, 0}}, {Eigen::Vector3d::UnitZ()});
  const std::vector<RegionLink> links = {{0, 1, Connection::kConnected, 2, -1}};
  const auto groups = mergeRegions(s.points, s.normals, s.regions, links);
  REQUIRE(groups.size() == 1);
  CHECK(groups[0] == std::vector<int>{0, 1});
  std::string why;
  MergeOptions bad;
  bad.rms_growth = 0.5;
  CHECK_FALSE(bad.IsValid(&why));
  CHECK(why.find("merge.rms_growth") != std::string::npos);
}
