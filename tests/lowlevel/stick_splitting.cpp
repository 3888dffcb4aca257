// Stick splitting on hand-made labelled grids: an L of two flat bars is cut into the
// two bars; a square plate and a single bar stay whole.
#include "engine/lowlevel/stick_splitting.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace fclass;

namespace {

/// A 120 × 120 organized grid of a plane at depth 1 m, 2 mm pitch. `inside(u, v)` pixels
/// are valid and labelled 0, the others are holes (-1).
struct Grid {
  Scan scan;
  std::vector<int> label;
  template <typename F>
  explicit Grid(F&& inside) {
    scan.width = scan.height = 120;
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 120; ++u) {
        const bool in = inside(u, v);
        scan.points.push_back(in ? Eigen::Vector3f(0.002f * (u - 60), 0.002f * (v - 60), 1.0f)
                                 : Eigen::Vector3f::Constant(NAN));
        label.push_back(in ? 0 : -1);
      }
  }
  void split() {
    const Neighbourhood nb = Neighbourhood::grid(scan);
    NormalField field;  // no windows: the split window comes from normal_min_window
    splitStickRegions(scan, field, nb, LowLevelOptions{}, &label);
  }
  int at(int u, int v) const { return label[v * 120 + u]; }
  std::set<int> ids() const {
    std::set<int> s;
    for (int l : label)
      if (l >= 0) s.insert(l);
    return s;
  }
};

}  // namespace

TEST_CASE("stick splitting: an L of two flat bars becomes the two bars", "[lowlevel]") {
  // upright bar u in [20, 28), v in [10, 100); lying bar v in [92, 100), u in [20, 110)
  Grid g([](int u, int v) {
    return (u >= 20 && u < 28 && v >= 10 && v < 100) || (v >= 92 && v < 100 && u >= 20 && u < 110);
  });
  g.split();
  CHECK(g.ids() == std::set<int>{0, 1});
  // the far ends of the bars are in different regions, each bar is one region
  CHECK(g.at(24, 12) != g.at(108, 96));
  CHECK(g.at(24, 12) == g.at(24, 70));
  CHECK(g.at(108, 96) == g.at(60, 96));
}

TEST_CASE("stick splitting: a plate and a straight bar stay whole", "[lowlevel]") {
  Grid plate([](int u, int v) { return u >= 20 && u < 100 && v >= 20 && v < 100; });
  plate.split();
  CHECK(plate.ids() == std::set<int>{0});
  Grid bar([](int u, int v) { return u >= 56 && u < 64 && v >= 5 && v < 115; });
  bar.split();
  CHECK(bar.ids() == std::set<int>{0});
}

TEST_CASE("stick splitting options outside their ranges are named", "[lowlevel]") {
  LowLevelOptions o;
  std::string why;
  o.stick_linearity = 1;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "stick_linearity: 1 must be > 1");
  o = LowLevelOptions{};
  o.stick_split_angle_deg = 90;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "stick_split_angle_deg: 90 must be in (0, 90)");
}
