#include "engine/lowlevel/low_level_options.h"

#include <cmath>
#include <sstream>

namespace fclass {
namespace {

template <typename T>
bool check(bool ok, const char* field, T value, const char* bound, std::string* why) {
  if (!ok && why) {
    std::ostringstream s;
    s << field << ": " << value << " " << bound;
    *why = s.str();
  }
  return ok;
}

}  // namespace

bool LowLevelOptions::IsValid(std::string* why) const {
  if (up && !(up->allFinite() && up->norm() > 1e-9)) {
    if (why) *why = "up: must be a finite non-zero vector";
    return false;
  }
  if (!(expected_up.allFinite() && expected_up.norm() > 1e-9)) {
    if (why) *why = "expected_up: must be a finite non-zero vector";
    return false;
  }
  return check(given_up_tolerance_deg > 0 && given_up_tolerance_deg < 90, "given_up_tolerance_deg",
               given_up_tolerance_deg, "must be in (0, 90)", why) &&
         check(max_tilt_from_expected_deg > 0 && max_tilt_from_expected_deg <= 90,
               "max_tilt_from_expected_deg", max_tilt_from_expected_deg, "must be in (0, 90]",
               why) &&
         check(plane_threshold_base > 0, "plane_threshold_base", plane_threshold_base,
               "must be > 0 m", why) &&
         check(plane_threshold_factor >= 0, "plane_threshold_factor", plane_threshold_factor,
               "must be >= 0 1/m", why) &&
         check(ransac_iterations >= 1, "ransac_iterations", ransac_iterations, "must be >= 1",
               why) &&
         check(ransac_sample_points >= 3, "ransac_sample_points", ransac_sample_points,
               "must be >= 3", why) &&
         check(max_planes >= 1, "max_planes", max_planes, "must be >= 1", why) &&
         check(max_below_fraction >= 0 && max_below_fraction <= 1, "max_below_fraction",
               max_below_fraction, "must be in [0, 1]", why) &&
         check(max_below_to_above >= 0, "max_below_to_above", max_below_to_above, "must be >= 0",
               why) &&
         check(plane_normal_tolerance_deg > 0 && plane_normal_tolerance_deg <= 90,
               "plane_normal_tolerance_deg", plane_normal_tolerance_deg, "must be in (0, 90]",
               why) &&
         check(min_plane_fraction > 0 && min_plane_fraction <= 1, "min_plane_fraction",
               min_plane_fraction, "must be in (0, 1]", why) &&
         check(synthetic_ground_percentile >= 0 && synthetic_ground_percentile <= 100,
               "synthetic_ground_percentile", synthetic_ground_percentile, "must be in [0, 100]",
               why) &&
         check(min_height_above_plane >= 0, "min_height_above_plane", min_height_above_plane,
               "must be >= 0 m", why) &&
         check(cluster_tolerance_base > 0, "cluster_tolerance_base", cluster_tolerance_base,
               "must be > 0 m", why) &&
         check(cluster_tolerance_factor >= 0, "cluster_tolerance_factor", cluster_tolerance_factor,
               "must be >= 0 1/m", why) &&
         check(cluster_window >= 1 && cluster_window <= 10, "cluster_window", cluster_window,
               "must be in [1, 10] px", why) &&
         check(min_cluster_points >= 1, "min_cluster_points", min_cluster_points, "must be >= 1",
               why) &&
         check(enclosed_ground_fraction > 0 && enclosed_ground_fraction <= 1,
               "enclosed_ground_fraction", enclosed_ground_fraction, "must be in (0, 1]", why) &&
         check(enclosed_continuous_fraction >= 0 && enclosed_continuous_fraction <= 1,
               "enclosed_continuous_fraction", enclosed_continuous_fraction, "must be in [0, 1]",
               why) &&
         check(seam_min_fold_deg > 0 && seam_min_fold_deg < 180, "seam_min_fold_deg",
               seam_min_fold_deg, "must be in (0, 180)", why) &&
         check(seam_min_links >= 1, "seam_min_links", seam_min_links, "must be >= 1", why) &&
         check(seam_min_solid_extent >= 0, "seam_min_solid_extent", seam_min_solid_extent,
               "must be >= 0 m", why) &&
         check(seam_min_outline_fill >= 0 && seam_min_outline_fill <= 1, "seam_min_outline_fill",
               seam_min_outline_fill, "must be in [0, 1]", why) &&
         check(seam_max_ground_gap >= 0, "seam_max_ground_gap", seam_max_ground_gap,
               "must be >= 0 m", why) &&
         check(seam_footprint_cell > 0, "seam_footprint_cell", seam_footprint_cell, "must be > 0 m",
               why) &&
         check(seam_max_footprint_overlap >= 0 && seam_max_footprint_overlap <= 1,
               "seam_max_footprint_overlap", seam_max_footprint_overlap, "must be in [0, 1]",
               why) &&
         check(bridge_min_lines >= 0, "bridge_min_lines", bridge_min_lines, "must be >= 0", why) &&
         check(bridge_max_gap > 0, "bridge_max_gap", bridge_max_gap, "must be > 0 m", why) &&
         check(bridge_max_bend_deg > 0 && bridge_max_bend_deg < 90, "bridge_max_bend_deg",
               bridge_max_bend_deg, "must be in (0, 90)", why) &&
         check(bridge_tangent_px >= 1 && bridge_tangent_px <= 50, "bridge_tangent_px",
               bridge_tangent_px, "must be in [1, 50] px", why) &&
         check(normal_radius > 0, "normal_radius", normal_radius, "must be > 0 m", why) &&
         check(normal_min_window >= 1, "normal_min_window", normal_min_window, "must be >= 1 px",
               why) &&
         check(normal_max_window >= normal_min_window && normal_max_window <= 50,
               "normal_max_window", normal_max_window, "must be in [normal_min_window, 50] px",
               why) &&
         check(normal_k >= 3, "normal_k", normal_k, "must be >= 3", why) &&
         check(jump_threshold_base > 0, "jump_threshold_base", jump_threshold_base, "must be > 0 m",
               why) &&
         check(jump_threshold_factor >= 0, "jump_threshold_factor", jump_threshold_factor,
               "must be >= 0 1/m", why) &&
         check(crease_curvature > 0 && crease_curvature < 1.0 / 3, "crease_curvature",
               crease_curvature, "must be in (0, 1/3)", why) &&
         check(smooth_angle_deg > 0 && smooth_angle_deg < 90, "smooth_angle_deg", smooth_angle_deg,
               "must be in (0, 90)", why) &&
         check(crease_angle_deg >= smooth_angle_deg && crease_angle_deg < 90, "crease_angle_deg",
               crease_angle_deg, "must be in [smooth_angle_deg, 90)", why) &&
         check(min_region_points >= 1, "min_region_points", min_region_points, "must be >= 1",
               why) &&
         check(unorganized_k >= 1, "unorganized_k", unorganized_k, "must be >= 1", why) &&
         check(stick_split_radius > 0, "stick_split_radius", stick_split_radius, "must be > 0 m",
               why) &&
         check(stick_linearity > 1, "stick_linearity", stick_linearity, "must be > 1", why) &&
         check(stick_split_fraction > 0 && stick_split_fraction <= 1, "stick_split_fraction",
               stick_split_fraction, "must be in (0, 1]", why) &&
         check(stick_split_angle_deg > 0 && stick_split_angle_deg < 90, "stick_split_angle_deg",
               stick_split_angle_deg, "must be in (0, 90)", why) &&
         check(level_face_angle_deg > 0 && level_face_angle_deg < 90, "level_face_angle_deg",
               level_face_angle_deg, "must be in (0, 90)", why) &&
         check(level_face_min_band > 0, "level_face_min_band", level_face_min_band, "must be > 0 m",
               why) &&
         check(level_face_min_drop > 0, "level_face_min_drop", level_face_min_drop, "must be > 0 m",
               why) &&
         level_face_noise.IsValid(why) &&
         check(attached_min_sigmas >= 0, "attached_min_sigmas", attached_min_sigmas, "must be >= 0",
               why) &&
         attached_noise.IsValid(why) &&
         check(graph_window >= 1 && graph_window <= 10, "graph_window", graph_window,
               "must be in [1, 10] px", why) &&
         check(min_boundary_links >= 1, "min_boundary_links", min_boundary_links, "must be >= 1",
               why) &&
         check(connected_fraction > 0 && connected_fraction <= 1, "connected_fraction",
               connected_fraction, "must be in (0, 1]", why) &&
         check(occlusion_consistency > 0.5 && occlusion_consistency <= 1, "occlusion_consistency",
               occlusion_consistency, "must be in (0.5, 1]", why);
}

}  // namespace fclass
