#include "engine/parts/segmentation_score.h"

#include <catch2/catch.hpp>

#include "engine/parts/segment_scan.h"
#include "tests/parts/mug_scene.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

// n points of truth label t predicted as part p, appended.
void add(std::vector<std::int32_t>& truth, std::vector<int>& pred, int n, int t, int p) {
  for (int i = 0; i < n; ++i) {
    truth.push_back(t);
    pred.push_back(p);
  }
}

}  // namespace

TEST_CASE("Hoover categories on a hand-made labelling") {
  std::vector<std::int32_t> truth;
  std::vector<int> pred;
  add(truth, pred, 100, 0, 0);  // segment 0: correct
  add(truth, pred, 60, 1, 1);   // segment 1: split into parts 1 and 2 -> over
  add(truth, pred, 40, 1, 2);
  add(truth, pred, 100, 2, 3);  // segments 2 and 3 both in part 3 -> under
  add(truth, pred, 100, 3, 3);
  add(truth, pred, 30, 4, 4);  // segment 4 scattered over parts 4, 5, 6 -> missed
  add(truth, pred, 30, 4, 5);
  add(truth, pred, 40, 4, -1);
  add(truth, pred, 20, 5, 7);    // segment 5: too small to judge
  add(truth, pred, 500, -1, 8);  // unlabelled: ignored
  const SegmentationScore s = scoreSegmentation(truth, pred);
  CHECK(s.truth_segments == 5);
  CHECK(s.correct == 1);
  CHECK(s.over == 1);
  CHECK(s.under == 2);
  CHECK(s.missed == 1);
  CHECK(s.overRate() == Approx(0.2));
  CHECK(s.underRate() == Approx(0.4));
  CHECK(s.parts == 6);
}

TEST_CASE("the segmentation of a labelled ray-cast mug scores every part correct") {
  MugScene m;
  m.width = 640;
  m.height_px = 480;
  m.fx = m.fy = 525;
  std::vector<int> labels;
  const Scan scan = renderMug(m, &labels);
  const SegmentedScan seg = segmentScan(scan);
  std::vector<std::int32_t> truth;
  for (int i : seg.scan_index) truth.push_back(labels[i] == kGround ? -1 : labels[i]);
  const SegmentationScore s = scoreSegmentation(truth, seg.point_part);
  CHECK(s.truth_segments == 3);  // outer wall, inner wall, handle
  CHECK(s.correct == 3);
  CHECK(s.over == 0);
  CHECK(s.under == 0);
}
