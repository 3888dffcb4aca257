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

SearchStats& SearchStats::operator+=(const SearchStats& o) {
  expansions += o.expansions;
  recognizer_calls += o.recognizer_calls;
  memo_hits += o.memo_hits;
  hypotheses += o.hypotheses;
  relation_checks += o.relation_checks;
  whole_object_tests += o.whole_object_tests;
  return *this;
}

}  // namespace fclass
