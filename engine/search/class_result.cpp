#include "engine/search/class_result.h"

namespace fclass {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kAccepted:
      return "accepted";
    case Verdict::kRejected:
      return "rejected";
    case Verdict::kUndecided:
      return "undecided";
  }
  return "rejected";
}

RecognizerWork& RecognizerWork::operator+=(const RecognizerWork& o) {
  calls += o.calls;
  estimated_hypotheses += o.estimated_hypotheses;
  hypotheses += o.hypotheses;
  accepted += o.accepted;
  estimated_work += o.estimated_work;
  seconds += o.seconds;
  return *this;
}

SearchStats& SearchStats::operator+=(const SearchStats& o) {
  expansions += o.expansions;
  recognizer_calls += o.recognizer_calls;
  memo_hits += o.memo_hits;
  hypotheses += o.hypotheses;
  relation_checks += o.relation_checks;
  whole_object_tests += o.whole_object_tests;
  for (const auto& [id, w] : o.recognizers) recognizers[id] += w;
  return *this;
}

}  // namespace fclass
