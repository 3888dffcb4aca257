#include "engine/search/search_options.h"

#include <cstdio>

namespace fclass {

const char* partOrderingName(PartOrdering o) {
  return o == PartOrdering::kProbabilistic ? "probabilistic" : "arbitrary";
}

bool SearchOptions::IsValid(std::string* why) const {
  char buf[160];
  if (!(min_posterior >= 0.0 && min_posterior < 1.0)) {
    std::snprintf(buf, sizeof buf, "min_posterior is %g; it must be in [0, 1)", min_posterior);
    if (why) *why = buf;
    return false;
  }
  if (max_expansions < 1) {
    if (why) *why = "max_expansions is 0; it must be at least 1";
    return false;
  }
  return true;
}

}  // namespace fclass
