// Generating a folder of labelled scans from recipes.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/scan.h"
#include "engine/synth/manifest.h"
#include "engine/synth/recipe.h"

namespace fclass::synth {

/// m: the range of CorpusOptions::distance_m: nearer than 0.5 m a Kinect sees nothing
/// (its minimum range), farther than 10 m a piece of furniture is a few pixels.
constexpr double kMinCorpusDistance = 0.5, kMaxCorpusDistance = 10.0;

struct CorpusOptions {
  std::string out_dir;       ///< must exist
  std::optional<int> count;  ///< scans per recipe; default: each recipe's count
  std::uint64_t seed = 1;    ///< the whole corpus follows from it
  /// Sticks added around every object (clutter.h), where the sensor sees them; scan k
  /// of a recipe with N sticks is scan k with N - 1 sticks plus one more stick.
  int clutter = 0;
  std::optional<std::string> sensor;  ///< overrides the recipes' sensors
  /// m: the sensor's distance from the object's centre for every scan, in place of the
  /// recipes' framing (`fit`); azimuth and elevation are drawn as without it. Within
  /// [kMinCorpusDistance, kMaxCorpusDistance].
  std::optional<double> distance_m;
  bool labels = true;  ///< write the per-point part label field
  /// Called after each scan with (scans done, scans in total, file name).
  std::function<void(int, int, const std::string&)> progress;
  /// Called with each scan and its manifest row after it was written (e.g. to keep a
  /// small picture of it for a contact sheet).
  std::function<void(const ManifestRow&, const Scan&)> on_scan;
};

struct CorpusScan {
  ManifestRow row;
};

/// Makes options.count (or recipe.count) scans of each recipe, in order: draws the
/// parameters and view, builds and checks the mesh, stands it on the floor, adds the
/// clutter in view (the view is framed on the object alone), scans it and writes `<recipe>_<k>.pcd`
/// (k from 000) into out_dir. Scan k of a recipe depends only on (seed, recipe name, k), not on the
/// other recipes. Does not write the manifest (see writeManifest). Throws fclass::InputError for
/// bad options or a recipe whose parameters make no valid object.
std::vector<CorpusScan> generateCorpus(const std::vector<Recipe>& recipes,
                                       const CorpusOptions& options);

}  // namespace fclass::synth
