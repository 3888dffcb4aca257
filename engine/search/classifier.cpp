#include "engine/search/classifier.h"

#include <algorithm>
#include <tuple>

#include "engine/core/error.h"
#include "engine/core/registry.h"

namespace fclass {

Classification classify(const ModelLibrary& library, const Catalog& catalog,
                        const SegmentedScan& scan, const SpaceOracle* space,
                        const SearchOptions& options, const std::vector<std::string>& only) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("search options: " + why);
  std::vector<std::string> known;
  for (const ClassModel& c : library.classes) known.push_back(c.name);
  for (const std::string& name : only)
    if (!library.findClass(name))
      throw InputError("unknown class '" + name + "'; known classes: " + joinIds(known));

  Classification out;
  for (const ClassModel& model : library.classes) {
    if (!only.empty() && std::find(only.begin(), only.end(), model.name) == only.end()) continue;
    out.classes.push_back(verifyClass(model, library, catalog, scan, space, options));
    out.stats += out.classes.back().stats;
  }
  const ClassResult* best = nullptr;
  // Among accepted classes the one with the most functional parts found wins; then the
  // one with the most whole-object tests (all passed when accepted); then the grade. A
  // backless seat that is also a small top to place things on: both classes found the
  // surface and the support, the one that also found room to sit established more.
  auto rank = [&](const ClassResult& r) {
    int found = 0, tests = 0;
    for (const PartAssignment& a : r.parts) found += a.found ? 1 : 0;
    if (const ClassModel* m = library.findClass(r.class_name))
      if (options.whole_object_tests) tests = static_cast<int>(m->whole_object_tests.size());
    return std::make_tuple(found, tests, r.grade);
  };
  for (const ClassResult& r : out.classes) {
    if (r.verdict != Verdict::kAccepted) continue;
    if (!best || rank(r) > rank(*best)) best = &r;  // name order breaks ties
  }
  if (best) out.best = best->class_name;
  return out;
}

}  // namespace fclass
