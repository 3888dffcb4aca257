// The segmentation pipeline: low level (support plane, isolation, normals, edges,
// regions, region graph) then parts (merging, fitting, relations) and mid level (blobs,
// containers). This is the entry point `fclass segment` and the classifier call.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/parts/blobs.h"
#include "engine/parts/containers.h"
#include "engine/parts/cross_splitting.h"
#include "engine/parts/part_fitting.h"
#include "engine/parts/part_relations.h"
#include "engine/parts/region_merging.h"
#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

struct SegmentOptions {
  LowLevelOptions lowlevel;
  MergeOptions merge;
  PartFitOptions fit;
  CrossSplitOptions cross;
  RelationOptions relations;
  BlobOptions blobs;
  ContainerOptions containers;
  SpaceOracleOptions oracle;
  /// Parts are fitted for clutter clusters too (their `part_cluster` is > 0).
  bool clutter_parts = true;

  /// False with a one-line reason naming the field, its value and the bound.
  bool IsValid(std::string* why) const;
  /// These options for a scan read at `stride` (Scan::stride): the point-count
  /// thresholds lowlevel.min_cluster_points, lowlevel.min_region_points and
  /// merge.min_part_points, which are for the sensor's resolution, divided by the stride
  /// (rounded, at least 1): a stick a few pixels wide keeps about 1/stride of its points,
  /// a compact speck of noise 1/stride². Unchanged for stride ≤ 1.
  SegmentOptions forStride(int stride) const;
};

/// Segments `scan` (sensor frame, metres) into primitive parts in the object frame.
/// On a scan read at a stride (Scan::stride > 1) it uses options.forStride(scan.stride).
/// Throws InputError for invalid options or a scan with no object. Deterministic: the
/// same scan and options give the same result (timing aside).
SegmentedScan segmentScan(const Scan& scan, const SegmentOptions& options = {});

/// `--up` values: "ground" (nullopt: find the support plane) or "X,Y,Z" (sensor frame,
/// non-zero). Throws InputError naming the value otherwise.
std::optional<Eigen::Vector3d> parseUpVector(const std::string& text);

}  // namespace fclass
