#include "engine/report/batch_summary.h"

#include "engine/report/classification_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "engine/report/classification_json.h"

namespace fclass {

namespace {

/// `v` rounded to 1e-6, as an integer when it is one (counters stay counts).
nlohmann::json number(double v) {
  const double r = roundForJson(v);
  if (r == std::floor(r) && std::fabs(r) < 1e15) return static_cast<long long>(r);
  return r;
}

/// {"median", "max"} of `values` (not empty).
nlohmann::json medianAndMax(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  return {{"median", number(median)}, {"max", number(values.back())}};
}

/// For each key of the objects `lines[i][field]`: {"median", "max"} over the lines.
nlohmann::json fieldStatistics(const std::vector<nlohmann::json>& lines, const char* field) {
  std::map<std::string, std::vector<double>> values;
  for (const nlohmann::json& l : lines) {
    if (!l.contains(field) || !l[field].is_object()) continue;
    for (const auto& [key, v] : l[field].items())
      if (v.is_number()) values[key].push_back(v.get<double>());
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, v] : values) out[key] = medianAndMax(v);
  return out;
}

void count(nlohmann::json& group, bool correct) {
  if (group.is_null()) group = {{"scans", 0}, {"correct", 0}};
  group["scans"] = group["scans"].get<int>() + 1;
  group["correct"] = group["correct"].get<int>() + (correct ? 1 : 0);
  group["accuracy"] = roundForJson(group["correct"].get<double>() / group["scans"].get<double>());
}

}  // namespace

nlohmann::json summarizeBatch(const std::vector<nlohmann::json>& lines) {
  int correct = 0, unreadable = 0;
  nlohmann::json confusion = nlohmann::json::object();
  nlohmann::json per_class = nlohmann::json::object();
  nlohmann::json per_category = nlohmann::json::object();
  for (const nlohmann::json& l : lines) {
    const std::string expected = l.value("expected", "none");
    const std::string got = l.value("classification", "none");
    const bool ok = l.value("correct", false);
    correct += ok ? 1 : 0;
    unreadable += l.contains("error") ? 1 : 0;
    nlohmann::json& cell = confusion[expected][got];
    cell = cell.is_null() ? 1 : cell.get<int>() + 1;
    count(per_class[expected], ok);
    count(per_category[l.value("category", "uncategorized")], ok);
  }
  const size_t n = lines.size();
  nlohmann::json s = {{"scans", n},
                      {"correct", correct},
                      {"unreadable", unreadable},
                      {"accuracy", n ? roundForJson(double(correct) / n) : 0.0},
                      {"confusion", confusion},
                      {"per_class", per_class},
                      {"per_category", per_category},
                      {"search", fieldStatistics(lines, "search")}};
  const nlohmann::json timing = fieldStatistics(lines, "timing_ms");
  if (!timing.empty()) s["timing_ms"] = timing;
  // Per recognizer, every counter summed over the scans.
  std::map<std::string, std::map<std::string, double>> work;
  for (const nlohmann::json& l : lines) {
    if (!l.contains("recognizer_work") || !l["recognizer_work"].is_object()) continue;
    for (const auto& [id, counters] : l["recognizer_work"].items())
      for (const auto& [key, v] : counters.items())
        if (v.is_number()) work[id][key] += v.get<double>();
  }
  nlohmann::json w = nlohmann::json::object();
  for (const auto& [id, counters] : work)
    for (const auto& [key, v] : counters) w[id][key] = number(v);
  s["recognizer_work"] = w;
  return s;
}

std::string batchSummaryText(const nlohmann::json& summary) {
  const int n = summary.value("scans", 0), correct = summary.value("correct", 0);
  char line[160];
  std::snprintf(line, sizeof line, "accuracy: %d / %d = %.1f%%  (%d unreadable)\n", correct, n,
                n ? 100.0 * correct / n : 0.0, summary.value("unreadable", 0));
  std::string out = line;
  const nlohmann::json& confusion = summary.at("confusion");
  std::set<std::string> labels;
  for (const auto& [expected, row] : confusion.items()) {
    labels.insert(expected);
    for (const auto& cell : row.items()) labels.insert(cell.key());
  }
  std::snprintf(line, sizeof line, "\nconfusion (rows: expected, columns: classification)\n%-12s",
                "");
  out += line;
  for (const std::string& l : labels) {
    std::snprintf(line, sizeof line, " %8.8s", l.c_str());
    out += line;
  }
  out += "\n";
  for (const auto& [expected, row] : confusion.items()) {
    std::snprintf(line, sizeof line, "%-12.12s", expected.c_str());
    out += line;
    for (const std::string& l : labels) {
      std::snprintf(line, sizeof line, " %8d", row.value(l, 0));
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace fclass
