// Class indexing: a cheap pass over the primitive parts, before any search, that tells
// which classes cannot hold on a scan and in which order to try the others.
#pragma once

#include <string>
#include <vector>

#include "engine/model/component_spec.h"
#include "engine/model/model_library.h"
#include "engine/parts/segmented_scan.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

/// What the index says about one class.
struct ClassIndexEntry {
  const ClassModel* model = nullptr;
  /// Empty when the class may hold; otherwise why it cannot: a required part whose
  /// recognizer counts no candidate among the primitive parts.
  std::string impossible;
  /// The most functional parts a mapping of the class can realize (its parts, optional
  /// ones included) and its number of whole-object tests (0 when they are off): an
  /// accepted class outranks another only by these and its grade (classify).
  int max_parts = 0;
  int tests = 0;
};

/// One entry per class of `library` (only those named in `only`, when given), in the
/// order to try them: classes that could explain the object with more parts first (once
/// one of them is accepted, a class with fewer cannot win), then more whole-object
/// tests, then class-id order. A class is impossible when, for one of its required
/// parts, the recognizer's estimateCount without cues is 0: the count is one linear
/// pass over the primitive parts (sticks reaching the ground, plates, ...), and without
/// a candidate of that kind the recognizer accepts nothing, so the search would reject
/// the class anyway. With `find_impossible` false the counts are not run (every class
/// may hold): the order alone costs nothing per part.
std::vector<ClassIndexEntry> indexClasses(const ModelLibrary& library, const SegmentedScan& scan,
                                          const SpaceOracle* space, bool whole_object_tests,
                                          const std::vector<std::string>& only = {},
                                          bool find_impossible = true);

}  // namespace fclass
