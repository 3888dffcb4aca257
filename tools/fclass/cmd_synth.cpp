// `fclass synth [RECIPE ...] --out DIR`: a folder of labelled scans of procedural objects
// plus manifest.csv, optionally a PNG contact sheet of all of them.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/report/contact_sheet.h"
#include "engine/report/depth_image.h"
#include "engine/synth/corpus.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/scanner_commands.h"

#ifndef FCLASS_RECIPES_DIR
#define FCLASS_RECIPES_DIR "tools/recipes"
#endif

namespace fclass::cli {

namespace {

struct SynthArgs {
  std::vector<std::string> recipes;
  std::string out;
  std::optional<int> count;
  std::uint64_t seed = 1;
  int clutter = 0;
  std::optional<std::string> sensor;
  std::optional<double> distance;
  bool no_labels = false;
  std::string contact_sheet;
  int columns = 8;
  bool quiet = false;
};

// Recipe files named on the command line; directories stand for their *.yaml files.
std::vector<std::string> recipeFiles(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args.empty() ? std::vector<std::string>{FCLASS_RECIPES_DIR} : args) {
    std::error_code ec;
    if (std::filesystem::is_directory(a, ec)) {
      std::vector<std::string> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(a)) {
        if (e.path().extension() == ".yaml") in_dir.push_back(e.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw InputError(a + ": no *.yaml recipes in this directory");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.push_back(a);
    }
  }
  return files;
}

void runSynth(const SynthArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  // Load and check every recipe before making anything.
  std::vector<synth::Recipe> recipes;
  std::vector<Diagnostic> problems;
  for (const std::string& f : recipeFiles(a.recipes)) {
    try {
      recipes.push_back(synth::loadRecipe(f));
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  for (size_t i = 0; i < recipes.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (recipes[i].name == recipes[j].name) {
        throw InputError(recipes[i].file + ": recipe name '" + recipes[i].name +
                         "' is also used by " + recipes[j].file);
      }
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (!std::filesystem::is_directory(a.out, ec)) {
    throw InputError(a.out + ": cannot create the output directory");
  }

  synth::CorpusOptions options;
  options.out_dir = a.out;
  options.count = a.count;
  options.seed = a.seed;
  options.clutter = a.clutter;
  options.sensor = a.sensor;
  options.distance_m = a.distance;
  options.labels = !a.no_labels;
  std::vector<RgbImage> thumbnails;
  if (!a.contact_sheet.empty()) {
    options.on_scan = [&thumbnails](const synth::ManifestRow&, const Scan& scan) {
      thumbnails.push_back(depthImage(scan, 160));
    };
  }
  if (!a.quiet) {
    options.progress = [](int done, int total, const std::string& file) {
      std::cerr << "\r[" << done << "/" << total << "] " << file << "        " << std::flush;
      if (done == total) std::cerr << "\n";
    };
  }
  const std::vector<synth::CorpusScan> scans = synth::generateCorpus(recipes, options);
  std::vector<synth::ManifestRow> rows;
  for (const auto& s : scans) rows.push_back(s.row);
  const std::string manifest = (std::filesystem::path(a.out) / "manifest.csv").string();
  synth::writeManifest(rows, manifest);

  if (!a.contact_sheet.empty()) {
    std::vector<ContactSheetItem> items;
    for (size_t i = 0; i < scans.size(); ++i) {
      const synth::CorpusScan& s = scans[i];
      items.push_back(
          {thumbnails.at(i),
           s.row.file + "\n" + s.row.category + " -> " + s.row.expected +
               (s.row.handle_visible == "na" ? std::string() : " handle:" + s.row.handle_visible)});
    }
    const std::string title = "fclass synth: " + std::to_string(scans.size()) + " scans in " +
                              a.out + " (seed " + std::to_string(a.seed) + ", clutter " +
                              std::to_string(a.clutter) + ")";
    writePng(contactSheet(items, a.columns, title), a.contact_sheet);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << scans.size() << " scans from " << recipes.size() << " recipes and "
            << manifest << (a.contact_sheet.empty() ? "" : " and " + a.contact_sheet) << " in "
            << seconds << " s\n";
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  const ScannerCommand& command = scannerCommand("synth");
  CLI::App* cmd = app.add_subcommand(command.name, command.description);
  cmd->add_option("RECIPE", args->recipes,
                  "recipe files or directories of them (default: the bundled tools/recipes)");
  cmd->add_option("--out", args->out, "output directory (created if missing)")->required();
  cmd->add_option("--count", args->count, "scans per recipe (default: each recipe's count)");
  cmd->add_option("--seed", args->seed, "corpus seed; the same seed gives the same files");
  cmd->add_option("--clutter", args->clutter, "sticks lying around every object (default 0)");
  cmd->add_option("--sensor", args->sensor, "override the recipes' sensor: kinect or laser");
  cmd->add_option("--distance", args->distance,
                  "sensor distance from each object's centre in m (0.5-10), in place of the "
                  "recipes' framing; the same views otherwise");
  cmd->add_flag("--no-labels", args->no_labels, "leave out the per-point part label field");
  cmd->add_option("--contact-sheet", args->contact_sheet,
                  "also write a PNG of all depth images with their file names");
  cmd->add_option("--columns", args->columns, "contact sheet columns (default 8)");
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  cmd->callback([args] { runSynth(*args); });
}

}  // namespace fclass::cli
