// The run-time interface of relations between functional parts and of whole-object
// tests (paper 3.4): predicates over the primitive parts bound to each role.
//
// Failure is a plain result (holds = false with a reason), never an exception: in the
// search a failed relation is normal.
#pragma once

#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/model/parameter.h"
#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

struct RelationCall {
  const SegmentedScan& scan;
  const ParamSet& params;  ///< every declared parameter, defaults filled in
  /// Primitive part ids bound to each role, in the spec's role order. An optional role
  /// whose functional part was not found is an empty list.
  std::vector<std::vector<int>> roles;
  /// Free-space queries; nullptr: space without scan points is unknown, never free.
  const SpaceOracle* space = nullptr;
  /// Whole-object tests: the primitive parts of every other functional part of the
  /// mapping (not bound to a role).
  std::vector<std::vector<int>> others = {};
  /// Per role (or empty): the points where the role's hypothesis says it meets what it
  /// holds (object frame, m) — the tops of a support's legs, including legs the sensor
  /// could not see. Empty for a role: derive them from its primitive parts.
  std::vector<std::vector<Eigen::Vector3d>> role_contacts = {};
  /// Per role (or empty): where the role's hypothesis says it stands on the ground
  /// (object frame, m; z unused) beyond its primitive parts' own footprint — a base
  /// the sensor could not see. Empty for a role: its primitive parts' footprint alone.
  std::vector<std::vector<Eigen::Vector3d>> role_footprints = {};
};

struct RelationResult {
  bool holds = false;
  double grade = 0;    ///< [0, 1]; 0 when it does not hold
  double value = 0;    ///< the main measured quantity (SI), e.g. an angle or a gap
  std::string reason;  ///< why it failed, or how it held (e.g. "occluded: assumed touching")
};

struct RelationImpl {
  std::string id;
  RelationResult (*evaluate)(const RelationCall& call) = nullptr;
};

/// Built-in relation implementations by id (the ids of the catalog's relation specs).
const Registry<RelationImpl>& relationImpls();
/// Built-in whole-object test implementations by id (the catalog's test specs).
const Registry<RelationImpl>& wholeObjectTestImpls();

/// A holding result with `grade`; a failing one with `reason`.
RelationResult holds(double grade, double value, std::string how = {});
RelationResult fails(double value, std::string reason);

/// The grade of a deviation `dev` within tolerance `tol` (same units): 1 at 0, e^-2
/// (0.135) at the tolerance: exp(-2 (dev/tol)^2).
double toleranceGrade(double dev, double tol);

}  // namespace fclass
