// Recipes: YAML files that turn a generic generator into a class of objects.
//
// ```yaml
// format_version: 1
// generator: legged_platform      # a generator id
// category: chair_missing_leg     # written to the manifest
// expected: none                  # the class a correct classifier outputs
// visible_part: handle            # optional: handle_visible = yes/no from this part's points
// count: 10                       # scans per run unless --count says otherwise
// notes: one leg removed          # optional, copied into the manifest notes
// params:                         # generator parameters; numbers may be distributions
//   top_height: {uniform: [0.42, 0.48]}
//   missing_legs: 1
// view:                           # optional camera distributions (defaults shown)
//   azimuth: {uniform: [0, 360]}  # deg
//   elevation: {uniform: [20, 40]} # deg
//   fit: {uniform: [0.45, 0.65]}  # share of the image the object spans
//   sensor: kinect
// ```
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/synth/distribution.h"
#include "engine/synth/generator.h"

namespace fclass::synth {

/// A recipe value: a number distribution, a flag or a text (with choices).
struct RecipeValue {
  ParamKind kind = ParamKind::kNumber;
  Distribution number;
  bool flag = false;
  std::vector<std::string> texts;  ///< one text, or several to choose from
};

struct Recipe {
  std::string name;  ///< file stem, used in scan file names
  std::string file;  ///< path it was loaded from
  std::string generator;
  std::string category;
  std::string expected;
  std::string visible_part;  ///< empty: handle_visible is "na"
  std::string notes;
  int count = 10;
  std::map<std::string, RecipeValue> params;
  Distribution azimuth_deg = Distribution::uniform(0, 360);
  Distribution elevation_deg = Distribution::uniform(20, 40);
  Distribution fit = Distribution::uniform(0.45, 0.65);
  std::string sensor = "kinect";
};

/// Loads and fully checks a recipe: required keys, unknown keys, the generator id, each
/// parameter against the generator's declarations, text choices, the sensor id and the
/// view ranges. All problems are reported at once as "file:line:col: key: message".
Recipe loadRecipe(const std::string& path);

/// Draws one object's parameters: every declared parameter, in declaration order, from
/// the recipe's value or the generator's default.
ParamSet sampleParams(const Recipe& recipe, const Generator& generator, Rng& rng);

}  // namespace fclass::synth
