// What `fclass batch --recognizer-work` prints: per recognizer, the hypothesis
// counts and work Algorithm 2 estimated (n_h, W_r; paper 3.5) beside what the calls
// returned and cost, so that a wrong estimate is visible.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fclass {

/// From summarizeBatch's "recognizer_work": one row per recognizer with its calls, n_h
/// estimated per call against hypotheses returned and accepted per call, W_r per call,
/// and, when the run was timed ("propose_ms"), ms per call, ms per returned hypothesis
/// and that divided by W_r (equal across recognizers when W_r is right); "-" where
/// there is no time.
std::string recognizerWorkText(const nlohmann::json& summary);

}  // namespace fclass
