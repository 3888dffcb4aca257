#include "engine/search/class_index.h"

#include <algorithm>
#include <tuple>

#include "engine/recognizers/recognizer.h"

namespace fclass {

std::vector<ClassIndexEntry> indexClasses(const ModelLibrary& library, const SegmentedScan& scan,
                                          const SpaceOracle* space, bool whole_object_tests,
                                          const std::vector<std::string>& only,
                                          bool find_impossible) {
  std::vector<ClassIndexEntry> out;
  const CueSet no_cues;
  for (const ClassModel& model : library.classes) {
    if (!model.selectedBy(only)) continue;
    ClassIndexEntry e;
    e.model = &model;
    e.max_parts = static_cast<int>(model.parts.size());
    e.tests = whole_object_tests ? static_cast<int>(model.whole_object_tests.size()) : 0;
    for (const PartModel& part : model.parts) {
      if (!find_impossible) break;
      if (part.optional) continue;
      const RecognizerImpl* impl = recognizerImpls().find(part.recognizer);
      if (!impl || !impl->estimateCount) continue;
      std::vector<const DesignPattern*> patterns;
      if (const DesignPatternSet* set = library.patternsFor(part.recognizer))
        patterns = selectPatterns(*set, part.design_patterns);
      const RecognizerCall call{scan, part.params, patterns, no_cues, space};
      if (impl->estimateCount(call) > 0) continue;
      e.impossible = "skipped by the class index: " + part.name + " has no candidate (the " +
                     part.recognizer + " recognizer counts " + impl->counted + ": none)";
      break;
    }
    out.push_back(std::move(e));
  }
  std::stable_sort(out.begin(), out.end(), [](const ClassIndexEntry& a, const ClassIndexEntry& b) {
    return std::make_tuple(a.max_parts, a.tests) > std::make_tuple(b.max_parts, b.tests);
  });
  return out;
}

}  // namespace fclass
