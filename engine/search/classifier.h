// Classification of one segmented scan against every known class (or some).
#pragma once

#include <string>
#include <vector>

#include "engine/model/component_spec.h"
#include "engine/model/model_library.h"
#include "engine/search/class_verifier.h"

namespace fclass {

struct Classification {
  /// One result per verified class (each variant its own), in id order.
  std::vector<ClassResult> classes;
  /// The accepted class that explains the object best, or empty when none is accepted:
  /// the one realizing the most functional parts (a handled container is a better
  /// explanation than a container alone), then the one with the most whole-object tests
  /// (a backless seat that is also a small top to place things on: the class that also
  /// found room to sit), then the highest grade, then the id ("name/variant") order.
  std::string best;
  std::string best_variant;  ///< the variant of `best` that was accepted ("" for the main one)
  SearchStats stats;         ///< summed over the classes

  /// True when `r` is the result `best` names (its class and variant).
  bool isBest(const ClassResult& r) const {
    return !best.empty() && r.class_name == best && r.variant == best_variant;
  }
};

/// Verifies each class of `library` in turn (only those named in `only`, when given:
/// unknown names are an InputError listing the known classes). With
/// SearchOptions::class_index the classes the index finds impossible are not searched
/// (verdict `rejected`, the index's reason); with SearchOptions::interleave the classes
/// are verified together and those that cannot outrank an accepted class are stopped
/// (verdict `undecided`, the reason says by which class). Either way `best` is the class
/// verifying every class to the end would choose.
Classification classify(const ModelLibrary& library, const Catalog& catalog,
                        const SegmentedScan& scan, const SpaceOracle* space,
                        const SearchOptions& options, const std::vector<std::string>& only = {});

}  // namespace fclass
