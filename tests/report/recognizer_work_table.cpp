#include "engine/report/recognizer_work_table.h"

#include <catch2/catch.hpp>

#include "engine/report/batch_summary.h"

using nlohmann::json;

namespace {

json scan(double leg_ms, int leg_accepted) {
  return {{"expected", "chair"},
          {"classification", "chair"},
          {"correct", true},
          {"recognizer_work",
           {{"leg",
             {{"calls", 2},
              {"estimated_hypotheses", 6},
              {"hypotheses", 4},
              {"accepted", leg_accepted},
              {"estimated_work", 3},
              {"propose_ms", leg_ms}}}}}};
}

}  // namespace

TEST_CASE("the recognizer work table sets the estimates beside what the calls returned") {
  const json s = fclass::summarizeBatch({scan(0.5, 1), scan(1.5, 3)});
  CHECK(s["recognizer_work"]["leg"]["calls"] == 4);
  CHECK(s["recognizer_work"]["leg"]["accepted"] == 4);
  CHECK(s["recognizer_work"]["leg"]["propose_ms"] == 2);
  const std::string text = fclass::recognizerWorkText(s);
  // per call: n_h 12/4 = 3 estimated, 8/4 = 2 returned, 4/4 = 1 accepted; W_r 6/4 = 1.5;
  // 2 ms / 4 calls; 2 ms / 8 hypotheses = 0.25 ms, / 1.5 = 0.1667
  CHECK(text.find("leg                        4      3.00      2.00      1.00     1.50     "
                  "0.500     0.2500     0.1667\n") != std::string::npos);
}

TEST_CASE("without timings the recognizer work table has no times") {
  json line = scan(0, 0);
  line["recognizer_work"]["leg"].erase("propose_ms");
  const std::string text = fclass::recognizerWorkText(fclass::summarizeBatch({line}));
  CHECK(text.find("leg                        2      3.00      2.00      0.00     1.50         -"
                  "          -          -\n") != std::string::npos);
}
