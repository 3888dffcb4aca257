#include "engine/search/classifier.h"

#include <algorithm>
#include <tuple>

#include "engine/core/error.h"
#include "engine/core/registry.h"
#include "engine/search/class_index.h"

namespace fclass {

namespace {

/// How well an accepted class explains the object: the functional parts found, then the
/// whole-object tests (all passed when accepted), then the grade. A handled container
/// explains more than a container; a backless seat that is also a small top to place
/// things on: both classes found the surface and the support, the one that also found
/// room to sit established more. Equal ranks go to the class first in id order.
using Rank = std::tuple<int, int, double>;

Rank rankOf(const ClassResult& r, const ClassIndexEntry& e) {
  int found = 0;
  for (const PartAssignment& a : r.parts) found += a.found ? 1 : 0;
  return {found, e.tests, r.grade};
}

/// The best rank any mapping of the class could reach.
Rank bestPossibleRank(const ClassIndexEntry& e) { return {e.max_parts, e.tests, 1.0}; }

/// True when `rank` of class id `name` beats the current best (id order breaks ties).
bool outranks(const Rank& rank, const std::string& name, const Rank& best,
              const std::string& best_name) {
  return rank > best || (rank == best && name < best_name);
}

ClassResult skippedByIndex(const ClassIndexEntry& e) {
  ClassResult r;
  r.class_name = e.model->name;
  r.variant = e.model->variant;
  r.threshold = e.model->threshold;
  r.verdict = Verdict::kRejected;
  r.reason = e.impossible;
  return r;
}

std::string partsAndTests(int parts, int tests) {
  return std::to_string(parts) + " functional part" + (parts == 1 ? "" : "s") + " and " +
         std::to_string(tests) + " whole-object test" + (tests == 1 ? "" : "s");
}

/// The classes of `entries` verified together: each expansion goes to the unfinished
/// class whose next node has the highest P+ (equal P+: `entries` order). Whenever a class
/// is accepted, every unfinished class that cannot outrank the best accepted one is
/// stopped, so the best class is the one verifying them one after another would find.
std::vector<ClassResult> interleave(const std::vector<const ClassIndexEntry*>& entries,
                                    const ModelLibrary& library, const Catalog& catalog,
                                    const SegmentedScan& scan, const SpaceOracle* space,
                                    const SearchOptions& options) {
  std::vector<ClassVerification> running;
  for (const ClassIndexEntry* e : entries)
    running.emplace_back(*e->model, library, catalog, scan, space, options);
  std::vector<ClassResult> results(entries.size());
  std::vector<bool> done(entries.size(), false);
  const ClassIndexEntry* best = nullptr;
  Rank best_rank;
  for (;;) {
    size_t next = entries.size();
    for (size_t i = 0; i < entries.size(); ++i)
      if (!done[i] &&
          (next == entries.size() || running[i].nextPosterior() > running[next].nextPosterior()))
        next = i;
    if (next == entries.size()) break;
    running[next].step();
    if (!running[next].finished()) continue;
    done[next] = true;
    results[next] = running[next].result();
    if (results[next].verdict != Verdict::kAccepted) continue;
    const Rank rank = rankOf(results[next], *entries[next]);
    if (best && !outranks(rank, entries[next]->model->id(), best_rank, best->model->id())) continue;
    best = entries[next];
    best_rank = rank;
    for (size_t i = 0; i < entries.size(); ++i) {
      if (done[i] || outranks(bestPossibleRank(*entries[i]), entries[i]->model->id(), best_rank,
                              best->model->id()))
        continue;
      done[i] = true;
      results[i] = running[i].stopped(
          "interleaving stopped it after " + std::to_string(running[i].expansions()) +
          " expansions: " + best->model->id() + " is accepted with " +
          partsAndTests(std::get<0>(best_rank), std::get<1>(best_rank)) +
          ", at least as much as this class can explain with " +
          partsAndTests(entries[i]->max_parts, entries[i]->tests));
    }
  }
  return results;
}

}  // namespace

Classification classify(const ModelLibrary& library, const Catalog& catalog,
                        const SegmentedScan& scan, const SpaceOracle* space,
                        const SearchOptions& options, const std::vector<std::string>& only) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("search options: " + why);
  std::vector<std::string> known;
  for (const ClassModel& c : library.classes) known.push_back(c.id());
  for (const std::string& name : only)
    if (!library.findClass(name))
      throw InputError("unknown class '" + name + "'; known classes: " + joinIds(known));

  // The index's order is the order to try; results are reported in class-id order.
  // Its counts run only when impossible classes are to be skipped.
  const std::vector<ClassIndexEntry> index =
      indexClasses(library, scan, space, options.whole_object_tests, only, options.class_index);
  std::vector<const ClassIndexEntry*> to_verify;
  std::vector<ClassResult> results;
  for (const ClassIndexEntry& e : index) {
    if (options.class_index && !e.impossible.empty())
      results.push_back(skippedByIndex(e));
    else
      to_verify.push_back(&e);
  }
  if (options.interleave) {
    std::vector<ClassResult> r = interleave(to_verify, library, catalog, scan, space, options);
    results.insert(results.end(), std::make_move_iterator(r.begin()),
                   std::make_move_iterator(r.end()));
  } else {
    for (const ClassIndexEntry* e : to_verify)
      results.push_back(verifyClass(*e->model, library, catalog, scan, space, options));
  }
  std::sort(results.begin(), results.end(),
            [](const ClassResult& a, const ClassResult& b) { return a.id() < b.id(); });

  Classification out;
  out.classes = std::move(results);
  const ClassResult* best = nullptr;
  Rank best_rank;
  for (const ClassResult& r : out.classes) {
    out.stats += r.stats;
    if (r.verdict != Verdict::kAccepted) continue;
    const auto e = std::find_if(index.begin(), index.end(),
                                [&](const ClassIndexEntry& x) { return x.model->id() == r.id(); });
    const Rank rank = rankOf(r, *e);
    if (!best || outranks(rank, r.id(), best_rank, best->id())) {
      best = &r;
      best_rank = rank;
    }
  }
  if (best) {
    out.best = best->class_name;
    out.best_variant = best->variant;
  }
  return out;
}

}  // namespace fclass
