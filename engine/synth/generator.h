// Procedural object generators: declared parameters in, a part-labelled mesh out.
//
// A generator is registered under a generic shape id ("legged_platform",
// "revolved_vessel", ...) and knows nothing of object classes; recipes in
// tools/recipes/*.yaml give it a class name and parameter distributions.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/scanner/triangle_mesh.h"
#include "engine/synth/distribution.h"

namespace fclass::synth {

enum class ParamKind { kNumber, kFlag, kText };

/// One parameter a generator declares: its name, kind, default, units and meaning.
struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  double number_default = 0.0;
  bool flag_default = false;
  std::string text_default;
  std::vector<std::string> text_choices;  ///< allowed values of a text parameter
  std::string units;                      ///< "m", "deg", "count", "1"
  std::string doc;

  static ParamSpec number(std::string name, double def, std::string units, std::string doc);
  static ParamSpec flag(std::string name, bool def, std::string doc);
  static ParamSpec text(std::string name, std::string def, std::vector<std::string> choices,
                        std::string doc);
};

/// Parameter values drawn for one object. Accessors throw std::logic_error for a name the
/// generator did not declare (a programming error).
class ParamSet {
 public:
  void setNumber(const std::string& name, double v) { numbers_[name] = v; }
  void setFlag(const std::string& name, bool v) { flags_[name] = v; }
  void setText(const std::string& name, std::string v) { texts_[name] = std::move(v); }
  double number(const std::string& name) const;
  /// number() rounded to the nearest integer.
  int count(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  /// "name=value" pairs in name order, for manifest notes.
  std::string str() const;

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, bool> flags_;
  std::map<std::string, std::string> texts_;
};

struct Generator {
  std::string description;
  std::vector<ParamSpec> params;
  /// Builds the object in the world frame (z up) standing on z = 0. May throw
  /// fclass::InputError for parameter combinations that make no object.
  std::function<TriangleMesh(const ParamSet&)> build;

  const ParamSpec* findParam(const std::string& name) const;
};

/// All built-in generators, by id.
const Registry<Generator>& generators();

// The registration functions of the built-in generators (one file each).
Generator leggedPlatformGenerator();
Generator upholsteredBlockGenerator();
Generator revolvedVesselGenerator();
Generator revolvedDishGenerator();
Generator wingedFuselageGenerator();
Generator handledRollerGenerator();
Generator canopyShaftGenerator();
Generator hookFrameGenerator();
Generator strapBoxGenerator();

}  // namespace fclass::synth
