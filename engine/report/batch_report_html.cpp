#include "engine/report/batch_report_html.h"

#include <cstdio>
#include <map>
#include <set>

#include "engine/report/html_text.h"

namespace fclass {

namespace {

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222}
.grid{display:inline-block;margin:0.5em 0 1.5em 0;border-top:1px solid #ccc;border-left:1px solid #ccc}
.row{display:flex}
.cell{flex:0 0 auto;width:84px;box-sizing:border-box;padding:3px 6px;font-size:13px;
border-right:1px solid #ccc;border-bottom:1px solid #ccc;overflow-wrap:anywhere}
.head{background:#eee;font-weight:bold}
.num{text-align:right}
#per-class .cell:first-child,#per-category .cell:first-child,#work .cell:first-child{width:150px}
#scans .cell{width:84px}
#scans .cell:nth-child(1){width:144px}
#scans .cell:nth-child(2){width:230px}
#scans .cell:nth-child(6){width:230px}
#scans .cell:nth-child(7){width:380px}
.facts .cell:first-child{width:150px}
.facts .cell:nth-child(2){width:560px}
.row.wrong .got{color:#b00020;font-weight:bold}
.row.right .got{color:#1b5e20}
.zero{color:#bbb}
.diagonal{background:#e8f5e9}
.broken{color:#b00020;font-weight:bold}
.fixed{color:#1b5e20;font-weight:bold}
img.thumb{width:128px;border:1px solid #ddd}
pre{background:#f6f6f6;padding:8px;overflow:auto;font-size:12px}
.filters{margin:0.5em 0}
)";

// Hides the scan rows that the filters exclude: "wrong only", one class (expected or
// got) and the confusion cell named by the URL fragment.
const char* kFilterScript = R"(function applyFilters(){
var wrongOnly=document.getElementById('wrong-only').checked;
var cls=document.getElementById('class-filter').value;
var cell=location.hash.indexOf('#cell-')===0?location.hash.substring(1):'';
var shown=0;var rows=document.querySelectorAll('div.scan');
for(var i=0;i!==rows.length;i++){var r=rows[i];
var show=!(wrongOnly&&r.getAttribute('data-correct')==='true');
if(cls&&r.getAttribute('data-expected')!==cls&&r.getAttribute('data-got')!==cls)show=false;
if(cell&&r.getAttribute('data-cell')!==cell)show=false;
r.style.display=show?'':'none';if(show)shown++;}
document.getElementById('shown').textContent=shown;
document.getElementById('cell-filter').textContent=cell?'confusion cell '+cell.substring(5)+' only (clear: click here)':'';}
document.getElementById('wrong-only').addEventListener('change',applyFilters);
document.getElementById('class-filter').addEventListener('change',applyFilters);
document.getElementById('cell-filter').addEventListener('click',function(){location.hash='';});
window.addEventListener('hashchange',applyFilters);
applyFilters();
)";

std::string percent(int correct, int scans) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f%%", scans ? 100.0 * correct / scans : 0.0);
  return s;
}

std::string number(double v, const char* format) {
  char s[32];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

std::string cellId(const std::string& expected, const std::string& got) {
  return "cell-" + htmlIdSafe(expected) + "-" + htmlIdSafe(got);
}

std::string pageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>" +
         htmlEscape(title) + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n<body>\n";
}

/// The line's entry in "classes" for class `name`: of its variants (entries of the same
/// class), the one the line's "variant" names when it is the classification, else the
/// accepted one, else the first; null when there is none.
const nlohmann::json* classEntry(const nlohmann::json& line, const std::string& name) {
  if (!line.contains("classes")) return nullptr;
  const bool classified = line.value("classification", "") == name;
  const nlohmann::json* first = nullptr;
  const nlohmann::json* accepted = nullptr;
  for (const nlohmann::json& c : line["classes"]) {
    if (c.value("class", "") != name) continue;
    if (classified && c.value("variant", "") == line.value("variant", "")) return &c;
    if (!first) first = &c;
    if (!accepted && c.value("verdict", "") == "accepted") accepted = &c;
  }
  return accepted ? accepted : first;
}

std::string gradeOfClassification(const nlohmann::json& line) {
  const nlohmann::json* c = classEntry(line, line.value("classification", ""));
  return c && c->contains("grade") ? number((*c)["grade"].get<double>(), "%.2f") : "";
}

/// "part: labels (pattern)" per functional part of the accepted class, one per line.
std::string partsHtml(const nlohmann::json& line) {
  const nlohmann::json* c = classEntry(line, line.value("classification", ""));
  if (!c || !c->contains("parts")) return "";
  std::string out;
  for (const auto& [part, a] : (*c)["parts"].items()) {
    out += "<div>" + htmlEscape(part) + ": ";
    if (a.is_null()) {
      out += "(left out)</div>";
      continue;
    }
    std::string labels;
    const nlohmann::json& ids =
        a.contains("labels") ? a["labels"] : a.value("primitives", nlohmann::json::array());
    for (const nlohmann::json& l : ids)
      labels += (labels.empty() ? "" : ", ") + (l.is_string() ? l.get<std::string>() : l.dump());
    out +=
        htmlEscape(labels) + " <small>(" + htmlEscape(a.value("pattern", "")) + ")</small></div>";
  }
  return out;
}

std::string countsTable(const char* id, const char* what, const nlohmann::json& groups) {
  std::string out = std::string("<div class=\"grid\" id=\"") + id +
                    "\">\n<div class=\"row\"><div class=\"cell head\">" + what +
                    "</div><div class=\"cell head\">correct</div><div class=\"cell "
                    "head\">scans</div><div class=\"cell head\">accuracy</div></div>\n";
  for (const auto& [name, g] : groups.items()) {
    const int correct = g.value("correct", 0), scans = g.value("scans", 0);
    const std::string cell = std::string(id) + "-" + htmlIdSafe(name);
    out += "<div class=\"row\"><div class=\"cell\">" + htmlEscape(name) +
           "</div><div class=\"cell num\" id=\"" + cell + "-correct\">" + std::to_string(correct) +
           "</div><div class=\"cell num\" id=\"" + cell + "-scans\">" + std::to_string(scans) +
           "</div><div class=\"cell num\">" + percent(correct, scans) + "</div></div>\n";
  }
  return out + "</div>\n";
}

std::string confusionHtml(const nlohmann::json& confusion,
                          const std::map<std::string, std::vector<const BatchReportRow*>>& cells) {
  std::set<std::string> labels;
  for (const auto& [expected, row] : confusion.items()) {
    labels.insert(expected);
    for (const auto& cell : row.items()) labels.insert(cell.key());
  }
  std::string out =
      "<p>Rows: expected, columns: classification. A cell links to its scans.</p>\n"
      "<div class=\"grid\" id=\"confusion\">\n<div class=\"row\"><div class=\"cell head\"></div>";
  for (const std::string& l : labels) out += "<div class=\"cell head\">" + htmlEscape(l) + "</div>";
  out += "</div>\n";
  for (const auto& [expected, row] : confusion.items()) {
    out += "<div class=\"row\"><div class=\"cell head\">" + htmlEscape(expected) + "</div>";
    for (const std::string& got : labels) {
      const int n = row.value(got, 0);
      const std::string diagonal = got == expected ? " diagonal" : "";
      if (n == 0) {
        out += "<div class=\"cell num zero" + diagonal + "\">0</div>";
      } else {
        out += "<div class=\"cell num" + diagonal + "\"><a href=\"#" + cellId(expected, got) +
               "\">" + std::to_string(n) + "</a></div>";
      }
    }
    out += "</div>\n";
  }
  out += "</div>\n<details><summary>scans by confusion cell</summary>\n";
  for (const auto& [id, members] : cells) {
    const nlohmann::json& first = *members.front()->line;
    out += "<div id=\"" + id + "\"><h3>expected " + htmlEscape(first.value("expected", "")) +
           ", got " + htmlEscape(first.value("classification", "")) + "</h3>\n<ul>\n";
    for (const BatchReportRow* r : members) {
      const std::string row = std::to_string(r->line->value("row", 0));
      out += "<li><a href=\"#scan-" + row + "\">" + htmlEscape(r->line->value("file", "")) +
             "</a></li>\n";
    }
    out += "</ul></div>\n";
  }
  return out + "</details>\n";
}

std::string statisticsHtml(const nlohmann::json& summary) {
  std::string out =
      "<div class=\"grid\" id=\"work\">\n<div class=\"row\"><div class=\"cell head\">per "
      "scan</div><div class=\"cell head\">median</div><div class=\"cell "
      "head\">maximum</div></div>\n";
  auto rows = [&out](const nlohmann::json& stats, const std::string& unit) {
    for (const auto& [name, s] : stats.items())
      out += "<div class=\"row\"><div class=\"cell\">" + htmlEscape(name + unit) +
             "</div><div class=\"cell num\">" + number(s.value("median", 0.0), "%g") +
             "</div><div class=\"cell num\">" + number(s.value("max", 0.0), "%g") +
             "</div></div>\n";
  };
  rows(summary.value("search", nlohmann::json::object()), "");
  rows(summary.value("timing_ms", nlohmann::json::object()), " (ms)");
  return out + "</div>\n";
}

std::string comparisonHtml(const std::vector<BatchReportRow>& rows,
                           const BatchReportComparison& compared) {
  const RunComparison& c = *compared.comparison;
  std::string out = "<h2>Compared with " + htmlEscape(compared.earlier) + "</h2>\n<p>" +
                    "<span class=\"fixed\" id=\"count-fixed\">" + std::to_string(c.fixed) +
                    "</span> fixed, <span class=\"broken\" id=\"count-broken\">" +
                    std::to_string(c.broken) + "</span> broken, <span id=\"count-unchanged\">" +
                    std::to_string(c.unchanged) + "</span> unchanged, <span id=\"count-new\">" +
                    std::to_string(c.added) + "</span> not in the earlier run</p>\n";
  for (RunChange change : {RunChange::kBroken, RunChange::kFixed}) {
    const std::string name = runChangeName(change);
    out += "<ul id=\"list-" + name + "\">\n";
    for (const BatchReportRow& r : rows) {
      const std::string file = r.line->value("file", "");
      const auto it = c.by_file.find(file);
      if (it == c.by_file.end() || it->second != change) continue;
      out += "<li class=\"" + name + "\"><a href=\"#scan-" +
             std::to_string(r.line->value("row", 0)) + "\">" + htmlEscape(file) + "</a> " + name +
             ": now " + htmlEscape(r.line->value("classification", "")) + "</li>\n";
    }
    out += "</ul>\n";
  }
  return out;
}

int changeRank(const BatchReportRow& r, const BatchReportComparison& compared) {
  if (!compared.comparison) return 0;
  const auto it = compared.comparison->by_file.find(r.line->value("file", ""));
  if (it == compared.comparison->by_file.end()) return 2;
  return it->second == RunChange::kBroken ? 0 : it->second == RunChange::kFixed ? 1 : 2;
}

std::string scanRowHtml(const BatchReportRow& r, const BatchReportComparison& compared) {
  const nlohmann::json& l = *r.line;
  const std::string expected = l.value("expected", ""), got = l.value("classification", "");
  const bool correct = l.value("correct", false);
  const std::string row = std::to_string(l.value("row", 0));
  std::string out = "<div class=\"row scan " + std::string(correct ? "right" : "wrong") +
                    "\" id=\"scan-" + row + "\" data-expected=\"" + htmlEscape(expected) +
                    "\" data-got=\"" + htmlEscape(got) + "\" data-correct=\"" +
                    (correct ? "true" : "false") + "\" data-cell=\"" + cellId(expected, got) +
                    "\">";
  out += "<div class=\"cell\">";
  if (!r.thumbnail.empty()) {
    const std::string img = "<img class=\"thumb\" src=\"" + htmlEscape(r.thumbnail) + "\" alt=\"" +
                            htmlEscape(l.value("file", "")) + "\"/>";
    out += r.page.empty() ? img : "<a href=\"" + htmlEscape(r.page) + "\">" + img + "</a>";
  }
  out += "</div><div class=\"cell\">";
  const std::string file = htmlEscape(l.value("file", ""));
  out += r.page.empty() ? file : "<a href=\"" + htmlEscape(r.page) + "\">" + file + "</a>";
  out += "<br/><small>" + htmlEscape(l.value("category", "")) + "</small></div>";
  out += "<div class=\"cell\">" + htmlEscape(expected) + "</div><div class=\"cell got\">" +
         htmlEscape(got) + "</div>";
  out += "<div class=\"cell num\">" + gradeOfClassification(l) + "</div>";
  out += "<div class=\"cell\">" + partsHtml(l) + "</div><div class=\"cell\">" +
         htmlEscape(missReason(l)) + "</div>";
  if (compared.comparison) {
    const auto it = compared.comparison->by_file.find(l.value("file", ""));
    const std::string change =
        it == compared.comparison->by_file.end() ? "" : runChangeName(it->second);
    out += "<div class=\"cell " + change + "\">" + change + "</div>";
  }
  return out + "</div>\n";
}

}  // namespace

std::string missReason(const nlohmann::json& line) {
  if (line.contains("error")) return "unreadable: " + line.value("error", "");
  if (line.value("correct", false)) return "";
  const std::string expected = line.value("expected", "none");
  const std::string got = line.value("classification", "none");
  if (expected == "none") return "no class expected, but " + got + " was accepted";
  const nlohmann::json* c = classEntry(line, expected);
  if (!c) return expected + " was not verified (not among the classes run)";
  const std::string verdict = c->value("verdict", "");
  if (verdict == "accepted")
    return expected + " was accepted (grade " + number(c->value("grade", 0.0), "%.2f") + "), but " +
           got + " explains the object better";
  return expected + " " + verdict + ": " + c->value("reason", "no reason given");
}

std::string batchIndexHtml(const std::vector<BatchReportRow>& rows, const nlohmann::json& summary,
                           const BatchReportComparison& compared) {
  std::string out = pageStart("fclass batch report");
  const std::string manifest = summary.value("manifest", "");
  out +=
      "<h1>fclass batch report" + (manifest.empty() ? "" : ": " + htmlEscape(manifest)) + "</h1>\n";
  const int scans = summary.value("scans", 0), correct = summary.value("correct", 0);
  out += "<p><span id=\"count-correct\">" + std::to_string(correct) +
         "</span> of <span id=\"count-scans\">" + std::to_string(scans) +
         "</span> scans correct (" + percent(correct, scans) + "), <span id=\"count-unreadable\">" +
         std::to_string(summary.value("unreadable", 0)) + "</span> unreadable.</p>\n";
  if (compared.comparison) out += comparisonHtml(rows, compared);
  out += "<h2>Accuracy per expected class</h2>\n" +
         countsTable("per-class", "expected", summary.value("per_class", nlohmann::json::object()));
  out += "<h2>Accuracy per category</h2>\n" +
         countsTable("per-category", "category",
                     summary.value("per_category", nlohmann::json::object()));
  std::map<std::string, std::vector<const BatchReportRow*>> cells;
  for (const BatchReportRow& r : rows)
    cells[cellId(r.line->value("expected", ""), r.line->value("classification", ""))].push_back(&r);
  out += "<h2>Confusion matrix</h2>\n" +
         confusionHtml(summary.value("confusion", nlohmann::json::object()), cells);
  out += "<h2>Work and time per scan</h2>\n" + statisticsHtml(summary);

  std::set<std::string> classes;
  for (const BatchReportRow& r : rows) {
    classes.insert(r.line->value("expected", ""));
    classes.insert(r.line->value("classification", ""));
  }
  out +=
      "<h2>Scans</h2>\n<div class=\"filters\"><label><input type=\"checkbox\" "
      "id=\"wrong-only\"/> wrong only</label> &#160; class <select id=\"class-filter\">"
      "<option value=\"\">all</option>";
  for (const std::string& c : classes)
    out += "<option value=\"" + htmlEscape(c) + "\">" + htmlEscape(c) + "</option>";
  out += "</select> &#160; <span id=\"shown\">" + std::to_string(rows.size()) +
         "</span> shown <a id=\"cell-filter\" href=\"#scans\"></a></div>\n";
  out +=
      "<div class=\"grid\" id=\"scans\">\n<div class=\"row\"><div class=\"cell "
      "head\">segmentation</div><div class=\"cell head\">scan</div><div class=\"cell "
      "head\">expected</div>"
      "<div class=\"cell head\">got</div><div class=\"cell head\">grade</div><div class=\"cell "
      "head\">functional parts: primitive parts</div>"
      "<div class=\"cell head\">why the expected class was missed</div>";
  if (compared.comparison) out += "<div class=\"cell head\">change</div>";
  out += "</div>\n";
  for (int rank = 0; rank < 3; ++rank)
    for (const BatchReportRow& r : rows)
      if (changeRank(r, compared) == rank) out += scanRowHtml(r, compared);
  out += "</div>\n<script>\n" + std::string(kFilterScript) + "</script>\n</body>\n</html>\n";
  return out;
}

std::string scanPageHtml(const ScanPageContent& content) {
  const nlohmann::json& l = *content.line;
  const std::string file = l.value("file", "");
  std::string out = pageStart(file);
  out += "<p><a href=\"" + htmlEscape(content.index) + "\">all scans</a></p>\n";
  out += "<h1>" + htmlEscape(file) +
         "</h1>\n<div class=\"grid facts\">\n<div class=\"row\"><div class=\"cell "
         "head\">expected</div><div class=\"cell\">" +
         htmlEscape(l.value("expected", "")) +
         "</div></div>\n<div class=\"row\"><div class=\"cell head\">got</div><div class=\"cell\">" +
         htmlEscape(l.value("classification", "")) + " " + gradeOfClassification(l) +
         "</div></div>\n<div class=\"row\"><div class=\"cell head\">functional parts</div><div "
         "class=\"cell\">" +
         partsHtml(l) + "</div></div>\n";
  const std::string why = missReason(l);
  if (!why.empty())
    out += "<div class=\"row\"><div class=\"cell head\">why</div><div class=\"cell\">" +
           htmlEscape(why) + "</div></div>\n";
  out += "</div>\n";
  if (!content.picture.empty())
    out += "<h2>Segmentation</h2>\n<img src=\"" + htmlEscape(content.picture) +
           "\" alt=\"segmentation of " + htmlEscape(file) + "\"/>\n";
  if (!content.trace_svg.empty() || !content.trace_tree.empty()) {
    out += "<h2>Verification trees</h2>\n";
    if (!content.trace_svg.empty())
      out += "<p><img src=\"" + htmlEscape(content.trace_svg) +
             "\" alt=\"verification trees\"/></p>\n";
    if (!content.trace_tree.empty()) out += "<pre>" + htmlEscape(content.trace_tree) + "</pre>\n";
    if (!content.trace_json_file.empty())
      out += "<p><a href=\"" + htmlEscape(content.trace_json_file) + "\">trace JSON</a></p>\n";
  }
  if (!content.json.empty()) {
    out += "<h2>JSON</h2>\n";
    if (!content.json_file.empty())
      out += "<p><a href=\"" + htmlEscape(content.json_file) + "\">" +
             htmlEscape(content.json_file) + "</a></p>\n";
    out +=
        "<details><summary>show</summary><pre>" + htmlEscape(content.json) + "</pre></details>\n";
  }
  return out + "</body>\n</html>\n";
}

}  // namespace fclass
