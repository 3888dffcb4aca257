#include "engine/report/batch_summary.h"

#include <catch2/catch.hpp>

using fclass::batchSummaryText;
using fclass::summarizeBatch;
using nlohmann::json;

namespace {

json line(const std::string& expected, const std::string& got, const std::string& category,
          int expansions, double segment_ms) {
  return {{"expected", expected},
          {"classification", got},
          {"correct", expected == got},
          {"category", category},
          {"search", {{"expansions", expansions}}},
          {"timing_ms", {{"segment", segment_ms}}}};
}

}  // namespace

TEST_CASE("the batch summary counts per class and category, medians and maxima of work") {
  const json s = summarizeBatch({line("mug", "mug", "mug", 4, 10),
                                 line("mug", "glass", "cup", 8, 30),
                                 line("none", "none", "box", 1, 20),
                                 {{"expected", "mug"},
                                  {"classification", "error"},
                                  {"correct", false},
                                  {"error", "x.pcd: cannot read"}}});
  CHECK(s["scans"] == 4);
  CHECK(s["correct"] == 2);
  CHECK(s["unreadable"] == 1);
  CHECK(s["accuracy"] == 0.5);
  CHECK(s["confusion"]["mug"]["glass"] == 1);
  CHECK(s["per_class"]["mug"]["scans"] == 3);
  CHECK(s["per_class"]["mug"]["correct"] == 1);
  CHECK(s["per_category"]["uncategorized"]["scans"] == 1);
  CHECK(s["search"]["expansions"]["median"] == 4);
  CHECK(s["search"]["expansions"]["max"] == 8);
  CHECK(s["timing_ms"]["segment"]["median"] == 20);
  const std::string text = batchSummaryText(s);
  CHECK(text.rfind("accuracy: 2 / 4 = 50.0%  (1 unreadable)\n", 0) == 0);
  CHECK(text.find("confusion (rows: expected, columns: classification)") != std::string::npos);
}

TEST_CASE("the batch summary has no timing when the lines have none") {
  const json s =
      summarizeBatch({{{"expected", "none"}, {"classification", "none"}, {"correct", true}}});
  CHECK_FALSE(s.contains("timing_ms"));
  CHECK(s["search"].empty());
}
