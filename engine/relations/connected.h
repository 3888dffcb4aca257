// connected: two parts that touch; an occluded adjacency counts as the hypothesis that they touch
// unseen (paper 4.1, 5.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec connectedSpec();

/// The geometry, registered under the spec's id.
RelationImpl connectedImpl();

/// Whether the part sets `a` and `b` touch: they share a part (grade 1); two of their
/// parts are recorded as connected (grade 1); an occluded adjacency, when
/// `accept_occluded`, is the hypothesis that they touch unseen (grade 0.8); or their
/// closest points are within `max_gap` m and no recorded relation shows a real gap
/// between them (grade 1 − 0.5·gap/max_gap). `value` is the smallest gap (m).
RelationResult connectedSets(const SegmentedScan& scan, const std::vector<int>& a,
                             const std::vector<int>& b, double max_gap, bool accept_occluded);

}  // namespace fclass
