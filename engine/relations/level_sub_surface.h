// The level sub-surface of a primitive part: the part of a merged surface that faces up
// (a seat moulded in one piece with its back and arms, a seat the segmentation joined to
// its back or its legs). Read from a height map of the part's points in the object frame
// (origin on the support plane, +z up, metres).
#pragma once

#include <vector>

#include "engine/parts/segmented_scan.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

struct LevelSubSurfaceOptions {
  /// Steepest slope (rad) of a level surface, within a height-map cell and from cell to
  /// cell: 20 deg. Seats slope back 0-7 deg and cushions crown by a few more; a back
  /// (75-110 deg from level) or an arm's inner face is far steeper.
  double max_slope = 20 * M_PI / 180;
  /// Height-map cell side: the part's length / cells_per_length, or the side that holds
  /// points_per_cell of the binned points on average (from the part's area) where that
  /// is larger, within [min_cell, max_cell] (m). 24 cells put 10 across a 0.3 m seat on a
  /// 0.7 m shell; a median of 8 points is within half a sigma of noise.
  double cells_per_length = 24;
  double points_per_cell = 8;
  double min_cell = 0.01, max_cell = 0.04;
  /// Most of the part's points binned (an even stride over them): 6000 leave 5 or more
  /// to each 4 cm cell of a 1.9 x 0.9 m mattress, and the cost of a part of 40 000
  /// points a seventh.
  int max_points = 6000;
  /// Fewest points in a cell for its height to count (a median of fewer is noise).
  int min_cell_points = 3;
  /// Fewest cells in a sub-surface (smaller: a ledge, not a surface).
  int min_cells = 8;
  /// The surface's own relief within a cell beyond noise and slope (m): stitching,
  /// piping and cushion seams, 5 mm.
  double relief = 0.005;
};

struct LevelSubSurface {
  bool found = false;
  /// Scan point indices of the sub-surface: its cells' points (of those binned) within two
  /// sigma of noise, half the slope's rise and the relief of the cell's median height.
  std::vector<int> points;
  /// The share of the part's (binned) points that are the sub-surface's, in [0, 1].
  double share = 0;
  int cells = 0;    ///< height-map cells in it
  double cell = 0;  ///< m, the cell side
  double area = 0;  ///< m², cells × cell² (the projected area of a level surface)
  /// Its shape (describePoints): centre, rectangle, upward normal, heights.
  PartSetShape shape;
  /// sqrt(max(0, rms² − σ²)) / extents(0): the rms distance of its points to their plane
  /// net of the depth noise σ at its centre, over its length (PrimitivePart::deformation's
  /// measure for a plate).
  double deformation = 0;
  /// The share of the height-map cells whose centres lie in the middle half of its
  /// rectangle (half its length by half its width, about its box centre, seen from
  /// above) that belong to it: 1 for a filled surface, near 0 for a ring or a frame of
  /// bars round an empty middle.
  double middle_fill = 0;
};

/// The largest level sub-surface of part `part` of `scan`: the part's points binned in
/// horizontal cells; a cell is level when the middle half of its heights (25th to 75th
/// percentile) spans no more than depth noise does (1.35 σ at the cell's range) plus half
/// the slope's rise over the cell and the relief; two side-neighbouring level cells join when their
/// median heights differ by at most the slope over a cell plus two sigma of the medians' noise; the
/// largest group of joined cells (the first by cell order among equals), when it has at least
/// min_cells. `found` is false otherwise.
LevelSubSurface levelSubSurface(const SegmentedScan& scan, int part,
                                const LevelSubSurfaceOptions& options = {});

}  // namespace fclass
