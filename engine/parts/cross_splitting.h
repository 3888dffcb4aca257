// Splitting a flat part shaped like a cross into its spine and the lobes on either side
// of it (a planform: a fuselage with its wings and tail planes, a post with its arms),
// where the segmentation found no crease between them: lying flat, seen from above,
// the pieces form one smooth surface.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/parts/primitive_part.h"

namespace fclass {

struct CrossSplitOptions {
  bool enabled = true;
  /// A part is examined when its thickness (extents 2) is at most this fraction of its
  /// width (extents 1): a planform, flat for its size (the fuselage of a model lying
  /// among its wings rises 2-5 cm over a planform 12-40 cm wide: 0.1-0.33 measured) ...
  double max_flatness = 0.35;
  /// ... and its visible area fills at most this fraction of its principal rectangle:
  /// two crossing bands fill half of it or less (a wing pair and a fuselage 0.25-0.45),
  /// a board or any surface to sit or put things on 0.7 or more.
  double max_fill = 0.6;
  /// Parts with fewer points are left whole (their planform is too coarse to read).
  int min_points = 100;
  /// Spine directions tried in the part's plane, every this many degrees; the spine's
  /// centre line is then fitted, which absorbs the step.
  double angle_step_deg = 3.0;
  /// A main lobe reaches at least this many spine widths out from the spine's edge: a
  /// wing spans 3-6 fuselage widths, a shoulder or a rounded corner less than one.
  double min_lobe_reach = 1.5;
  /// The two main lobes (one on each side) have point counts within this ratio: a pair
  /// on a symmetric object, allowing one lobe foreshortened or half hidden by the view.
  /// It also picks the spine: about the wings' axis the two sides (the fore- and the
  /// aft-body) differ more than two wings do.
  double min_lobe_symmetry = 0.4;
  /// A lobe becomes a piece of its own with at least this fraction of the part's points.
  double min_piece_fraction = 0.03;
};

/// Two pieces of a split part that touch: indices into CrossSplit::pieces (a < b) and
/// the length of their common boundary (points of `a` next to a cell of `b`).
struct PieceBoundary {
  int a = 0, b = 0, length = 0;
};

/// The pieces of a split part.
struct CrossSplit {
  /// Point index lists (into the caller's point set), sorted: the hub first (the spine
  /// where the main lobes stand), then the spine's arms beyond them (those with at least
  /// min_piece_fraction of the points; a smaller one stays with the hub), then the
  /// lobes. Empty when the part is no cross.
  std::vector<std::vector<int>> pieces;
  std::vector<PieceBoundary> boundaries;
};

/// Splits `part` (fitted from `points[idx]`, object frame, m) when its planform is a
/// cross: a narrow spine (the band about a fitted centre line whose width is the 40th
/// percentile of the part's width across it) that runs on past both ends of a pair of
/// lobes, one on each side, each reaching min_lobe_reach spine widths out and similar
/// in size (min_lobe_symmetry); the pieces are the hub, the spine's arms and the lobes
/// (see CrossSplit). The planform is rasterized in the part's plane at twice
/// its mean point spacing. Of the spine directions that pass, the one whose main lobes
/// are most alike wins. Deterministic.
CrossSplit splitCross(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& idx,
                      const PrimitivePart& part, const CrossSplitOptions& options = {});

}  // namespace fclass
