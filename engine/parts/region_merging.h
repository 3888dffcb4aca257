// Merging low-level regions into primitive parts along the region connectivity graph
// (paper section 4.1: "we traverse the connectivity graph and collect connected regions
// into individual primitive parts").
//
// Two groups of regions merge only when a *connected* edge joins them and their union is
// still one smooth surface seen from one side: a plane, sphere or cylinder fits the union
// about as well as it fits each group, and the union's normals do not face both away
// from and toward its axis (the two sides of a thin wall) — or their union is one bent
// stick: elongated, of the thickness of both pieces, which meet at a shallow angle (a
// handle that region growing cut at its crease-like rim) or two faces of one stick side
// by side (a square-section leg seen across its edge). Occluded and disconnected
// edges are never merged across, nor a level face and what hangs below it, nor, as one
// smooth surface, a stick and a wide surface it stands out of (a strap on a bag).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/parts/primitive_part.h"

namespace fclass {

/// One edge of the region graph, with region ids into the `regions` argument.
struct RegionLink {
  int a = -1, b = -1;  ///< a < b
  Connection connection = Connection::kDisconnected;
  int boundary_length = 0;  ///< links across the shared boundary (≈ pixels)
  int occluder = -1;        ///< kOccluded: the nearer region (a or b), else -1
};

struct MergeOptions {
  /// Union rms may exceed the groups' own smoothness by this factor (dimensionless):
  /// the points-weighted rms of every original region's own fit, so that a merge
  /// that was allowed to be loose does not loosen the next one...
  double rms_growth = 1.6;
  /// ... or be up to this (m) whatever the groups' own rms: sensor noise level.
  double noise_rms = 0.0025;
  /// Fits use at most this many points per group (deterministic stride).
  int max_fit_points = 300;
  /// The union's cylinder fit tries this many start axes (QuadricFitOptions::
  /// cylinder_starts): the normals' axis and the principal one. The two minor principal
  /// axes, which the final part fits still try, cost as much again and changed 4 of the
  /// 120 real and CAD segmentations, none for the better on the labelled corpus.
  int cylinder_starts = 2;
  /// A union whose normals face both outward (≥ this fraction) and inward (≥ this
  /// fraction) of its fitted cylinder/sphere is two sides of a wall: not merged.
  double two_sided_fraction = 0.15;
  /// Groups with fewer points join their connected neighbour with the longest shared
  /// boundary (or are dropped when they have none).
  int min_part_points = 40;
  /// Bent-stick continuation: the union's elongation (length²/area) must reach this...
  double tube_elongation = 4.0;
  /// ... the pieces' thicknesses (area / geodesic length) differ by at most this factor,
  /// the union is at most `tube_thickness_growth` times thicker than the thicker piece...
  double tube_thickness_ratio = 2.0;
  double tube_thickness_growth = 1.3;
  /// ... and the pieces leave their junction in directions at most this far from
  /// opposite (deg).
  double tube_junction_deg = 45;
  /// ... or at most this (deg) when the union's normals face both away from and toward
  /// its fitted axis: a handle bent round, seen from outside, looks so, and so do a
  /// wall's two sides, which must stay apart.
  double tube_two_sided_junction_deg = 40;
  /// ... and, near the junction, neither piece spreads sideways more than this many times
  /// the junction cut does (plus `noise_rms`): the cut is a cross-section of both.
  double tube_cut_spread = 1.6;
  /// Two faces of one stick (split at its crease, side by side along their length) merge
  /// when the shorter is at least `faces_length_ratio` of the longer, their principal
  /// axes differ by at most `faces_angle_deg` (deg), the union is still
  /// `tube_elongation` elongated, at most `faces_length_growth` times longer than the
  /// longer face and at most `tube_thickness_growth` times as thick as both together.
  double faces_length_ratio = 0.6;
  double faces_length_growth = 1.15;
  double faces_angle_deg = 30;
  /// Two groups that are both `tube_elongation` elongated merge only as one bent stick
  /// (the tests above), never as one smooth surface, when their principal axes differ
  /// by more than this (deg) or their union is not `tube_elongation` elongated: a leg
  /// flush with a seat's rim strip, or two legs whose faces are coplanar within the
  /// noise, are two parts.
  double stick_corner_deg = 40;
  /// A stick standing out of a surface (a strap or a handle on a bag's or a cup's body,
  /// a leg or a post under or over a board: 1-5 cm thick on bodies and boards 8-50 cm
  /// across) merges with it only as one bent stick, never as one smooth surface: the
  /// stick is `tube_elongation` elongated; the surface is not, fills at least
  /// `appendage_min_fill` of its principal rectangle (a board or a body 0.7-0.9; a
  /// star's hub and arms, an H or a frame of sticks 0.2-0.4: sticks among sticks) and is
  /// at least `appendage_width_ratio` times as thick (area / length); and they share a
  /// boundary shorter than `appendage_max_contact` of the stick's length (it touches
  /// with its ends; a strip of a face cut off along a crease lies along it). The stick is
  /// the group with fewer points. A rounded body's loose fit hides the small stick's
  /// points among its own, which no union rms shows.
  double appendage_width_ratio = 3.0;
  double appendage_max_contact = 0.5;
  double appendage_min_fill = 0.5;
  /// Points a RegionLink's boundary_length counts per pixel of the boundary: those of
  /// both regions within the region graph's window of it (segmentScan sets 2 ×
  /// LowLevelOptions::graph_window).
  double boundary_points_per_pixel = 4.0;
  /// A level face never merges with a group hanging below it (a seat moulded into its
  /// legs, a top rounding into its apron, a cushion into the front of its base): a group is
  /// level when at least `level_fraction` of its normals lie within `level_angle_deg`
  /// of +z (a seat's or top's tilt tolerance, 12 deg, plus normal noise), and the other
  /// hangs when its lowest point lies `hanging_drop` (m) below the level group's median
  /// height (more than a board's thickness and rounded edge, 2-5 cm; less than the
  /// legs of low furniture, 25 cm). What rises above a face (a back, a vessel's wall)
  /// is not affected.
  double level_angle_deg = 20;
  double level_fraction = 0.6;
  double hanging_drop = 0.1;

  bool IsValid(std::string* why) const;
};

/// Groups of region ids, one per part, each sorted ascending; groups are ordered by
/// their smallest region id. `points`/`normals` (object frame; normals unit or NaN, may
/// be empty) are indexed by the regions' point indices. Deterministic.
std::vector<std::vector<int>> mergeRegions(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<Eigen::Vector3d>& normals,
                                           const std::vector<std::vector<int>>& regions,
                                           const std::vector<RegionLink>& links,
                                           const MergeOptions& options = {});

/// The connection between two groups of regions: connected if any member link is
/// connected, else occluded if any is occluded, else disconnected; with the summed
/// boundary length.
struct GroupLink {
  Connection connection = Connection::kDisconnected;
  int boundary_length = 0;
};
GroupLink linkBetween(const std::vector<int>& group_a, const std::vector<int>& group_b,
                      const std::vector<RegionLink>& links);

}  // namespace fclass
