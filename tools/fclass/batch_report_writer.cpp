#include "tools/fclass/batch_report_writer.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "engine/core/error.h"
#include "engine/report/classification_json.h"
#include "engine/report/scan_page_names.h"
#include "engine/report/segmentation_png.h"
#include "engine/report/trace_tree_text.h"
#include "tools/fclass/graphviz_svg.h"

namespace fclass::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kThumbnailWidth = 192;  ///< px, the index page's pictures

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw InputError(SourceLocation{path, 0, 0}, "cannot write");
}

}  // namespace

BatchReportWriter::BatchReportWriter(std::string dir,
                                     const std::vector<std::string>& manifest_files,
                                     std::string index_file)
    : dir_(std::move(dir)),
      names_(scanPageNames(manifest_files)),
      index_file_(std::move(index_file)) {
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / "scans", ec);
  const std::string probe = (fs::path(dir_) / "scans" / ".writable").string();
  if (!ec) {
    std::ofstream f(probe, std::ios::binary);
    if (!f) ec = std::make_error_code(std::errc::permission_denied);
  }
  if (ec)
    throw InputError(SourceLocation{dir_, 0, 0},
                     "--report folder cannot be created or written: " + ec.message());
  fs::remove(probe, ec);
}

std::string BatchReportWriter::nameOf(const nlohmann::json& line) const {
  const size_t row = line.value("row", size_t{0});
  if (row >= names_.size())
    throw InputError("row " + std::to_string(row) + " (" + line.value("file", "") +
                     ") is beyond the manifest's " + std::to_string(names_.size()) + " rows");
  return names_[row];
}

void BatchReportWriter::writeScan(const nlohmann::json& line, const PipelineResult* result,
                                  const nlohmann::json& classification_json) const {
  const std::string name = nameOf(line);
  const fs::path base = fs::path(dir_) / "scans" / name;
  ScanPageContent page;
  page.line = &line;
  page.index = "../" + index_file_;
  if (result) {
    SegmentationImageOptions full;
    full.title = line.value("file", "");
    writeSegmentationPng(result->segmented, result->scan, base.string() + ".png", full);
    SegmentationImageOptions small = full;
    small.target_width = kThumbnailWidth;
    small.margin = 8;
    writeSegmentationPng(result->segmented, result->scan, base.string() + ".thumb.png", small);
    page.picture = name + ".png";
    page.trace_tree = traceToTree(result->classification);
    writeText(base.string() + ".trace.json", traceToJson(result->classification).dump(2) + "\n");
    page.trace_json_file = name + ".trace.json";
    if (graphvizAvailable()) {
      writeText(base.string() + ".trace.dot", traceToDot(result->classification));
      if (dotFileToSvg(base.string() + ".trace.dot", base.string() + ".trace.svg"))
        page.trace_svg = name + ".trace.svg";
    }
  }
  page.json = (classification_json.is_null() ? line : classification_json).dump(2) + "\n";
  writeText(base.string() + ".json", page.json);
  page.json_file = name + ".json";
  writeText(base.string() + ".html", scanPageHtml(page));
}

void BatchReportWriter::writeIndex(const std::vector<nlohmann::json>& lines,
                                   const nlohmann::json& summary,
                                   const BatchReportComparison& compared) const {
  std::vector<BatchReportRow> rows;
  for (const nlohmann::json& line : lines) {
    BatchReportRow r;
    r.line = &line;
    const std::string name = nameOf(line);
    const fs::path scans = fs::path(dir_) / "scans";
    if (fs::exists(scans / (name + ".html"))) r.page = "scans/" + name + ".html";
    if (fs::exists(scans / (name + ".thumb.png"))) r.thumbnail = "scans/" + name + ".thumb.png";
    rows.push_back(r);
  }
  writeText((fs::path(dir_) / index_file_).string(), batchIndexHtml(rows, summary, compared));
}

}  // namespace fclass::cli
