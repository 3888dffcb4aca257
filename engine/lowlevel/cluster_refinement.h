// Refining the isolated clusters with what the regions know: an object cut in two by an
// occluder is joined again, and objects that touch (one Euclidean cluster: a low box
// flush against a taller one) are parted where they meet in a concave fold.
#pragma once

#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"

namespace fclass {

/// On organized scans, first the seams: within each cluster, a pair of adjacent regions
/// is a *seam* when they meet in a concave fold of at least seam_min_fold_deg (region
/// centroids c and mean normals n, sensor frame: (n_a − n_b)·(c_a − c_b) < 0 and the normals
/// differ by that angle) along at least seam_min_links depth-continuous 4-neighbour links.
/// Without its seams a cluster falls into components of regions joined by at least
/// seam_min_links links; components of fewer than min_cluster_points points join the
/// neighbour they share most links with. A seat meets its back and legs in concave
/// folds too, so the cut stands only when every piece looks like an object of its own:
///  - a solid: its thinnest principal extent is at least seam_min_solid_extent (m) — no
///    plate, no stick;
///  - compact in the image: the object pixels (any cluster) inside the convex hull of its
///    pixels fill at least seam_min_outline_fill of it (the piece it touches and objects
///    in front count, gaps between slats do not);
///  - standing: its lowest point is within seam_max_ground_gap (m) of what was removed
///    with the plane, or in the lower half of its height (the rest hidden by the other
///    piece) — a lid on top is no object of its own;
///  - side by side: no two pieces' footprints on the plane (cells of seam_footprint_cell
///    m) overlap by more than seam_max_footprint_overlap of the smaller (a cabinet
///    under the top that rests on it stays with it);
/// and at least one piece reaches the support. Each piece beyond the largest becomes a
/// cluster of its own; points outside regions follow the nearest region (grid
/// breadth-first walk inside the old cluster). seam_cutting = false turns this off.
///
/// Then, on organized scans, occluded pieces are joined: along every grid row and column,
/// a run of at least one hole or nearer-than-both-ends pixel (an occluder) between a point
/// of cluster A and a point of cluster B ≠ A is a *bridge line* when the gap is at most
/// bridge_max_gap (m, 3D distance of the two ends), and the surface goes on across it: the
/// direction from the end of A to the end of B bends by at most bridge_max_bend_deg
/// against the last bridge_tangent_px points of each side (same cluster, no hole). Two
/// clusters with at least bridge_min_lines bridge lines become one.
///
/// Afterwards clusters are ordered largest first (ties: lowest first index), their
/// centroids and heights recomputed from `res->ground`, and cluster_of, regions'
/// `cluster` and object_indices updated. Deterministic.
ClusterRefinement refineClusters(const Scan& scan, const std::vector<float>& ranges,
                                 const LowLevelOptions& options, LowLevelResult* res);

}  // namespace fclass
