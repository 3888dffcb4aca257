// Level-face splitting on hand-made labelled grids: a level face with two legs flowing
// out of it below becomes the face and the two legs; a face with walls rising above it
// (a vessel's inside) and a level plate alone stay whole.
#include "engine/lowlevel/level_face_splitting.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace fclass;

namespace {

/// A 120 × 120 organized grid, 5 mm pitch, one region (label 0). Rows v < 60 are a level
/// face at height 0.45 m (+z is up, normals +z). Rows v >= 60 exist only in the columns
/// where `column(u)` holds: there the surface bends to vertical (normal +y) and runs
/// `sign` × 5 mm per row from the face's height: down (-1, legs) or up (+1, walls).
struct Grid {
  Scan scan;
  NormalField field;
  std::vector<float> ranges;
  std::vector<int> label;
  template <typename F>
  Grid(F&& column, int sign) {
    scan.width = scan.height = 120;
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 120; ++u) {
        const bool face = v < 60, side = !face && column(u);
        Eigen::Vector3f p = Eigen::Vector3f::Constant(NAN), n = p;
        if (face) {
          p = {0.005f * u, 0.005f * v, 0.45f};
          n = Eigen::Vector3f::UnitZ();
        } else if (side) {
          p = {0.005f * u, 0.3f, 0.45f + sign * 0.005f * (v - 59)};
          n = Eigen::Vector3f::UnitY();
        }
        scan.points.push_back(p);
        field.normals.push_back(n);
        ranges.push_back(1.0f);
        label.push_back(face || side ? 0 : -1);
      }
  }
  void split() {
    const Neighbourhood nb = Neighbourhood::grid(scan);
    splitLevelFaces(scan, ranges, field, nb, LowLevelOptions{}, Eigen::Vector3f::UnitZ(), &label);
  }
  int at(int u, int v) const { return label[v * 120 + u]; }
  std::set<int> ids() const {
    std::set<int> s;
    for (int l : label)
      if (l >= 0) s.insert(l);
    return s;
  }
};

bool twoLegs(int u) { return (u >= 10 && u < 25) || (u >= 95 && u < 110); }

}  // namespace

TEST_CASE("level-face splitting: a face with two legs below becomes the face and the legs",
          "[lowlevel]") {
  Grid g(twoLegs, -1);  // the legs drop 0.3 m
  g.split();
  CHECK(g.ids() == std::set<int>{0, 1, 2});
  CHECK(g.at(60, 30) == 0);  // the face keeps the region's id
  CHECK(g.at(15, 110) != 0);
  CHECK(g.at(100, 110) != 0);
  CHECK(g.at(15, 110) != g.at(100, 110));  // each leg is its own region
  // the rim (within half the 10 cm drop under the face) stays with the face
  CHECK(g.at(15, 62) == 0);
  CHECK(g.at(15, 75) != 0);
}

TEST_CASE("level-face splitting: walls rising above a face and a plate alone stay whole",
          "[lowlevel]") {
  Grid walls(twoLegs, +1);  // the same shape upside down: a vessel's bottom and walls
  walls.split();
  CHECK(walls.ids() == std::set<int>{0});
  Grid plate([](int) { return false; }, -1);
  plate.split();
  CHECK(plate.ids() == std::set<int>{0});
  // legs shorter than the drop (a thick rounded edge, 6 cm) are no support
  Grid edge([](int u) { return u < 120; }, -1);
  for (int v = 72; v < 120; ++v)
    for (int u = 0; u < 120; ++u) edge.label[v * 120 + u] = -1;
  edge.split();
  CHECK(edge.ids() == std::set<int>{0});
}

TEST_CASE("level-face options outside their ranges are named", "[lowlevel]") {
  std::string why;
  LowLevelOptions o;
  o.level_face_angle_deg = 90;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "level_face_angle_deg: 90 must be in (0, 90)");
  o = LowLevelOptions{};
  o.level_face_min_drop = 0;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "level_face_min_drop: 0 must be > 0 m");
}
