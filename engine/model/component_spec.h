// Declarations of the built-in components a model file can name: recognizers of
// generic functional parts, relations between parts, and whole-object tests.
//
// The declarations are the single source of truth: the loader validates files
// against them and the JSON Schemas in schemas/ are generated from them.
#pragma once

#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/model/parameter.h"

namespace fclass {

enum class ComponentKind { kRecognizer, kRelation, kWholeObjectTest };

/// "recognizer", "relation" or "whole-object test".
const char* componentKindName(ComponentKind k);

/// One way a recognizer can realize its generic part (paper section 3.3); design
/// patterns name a realization and set its parameters and prior.
struct RealizationSpec {
  std::string id;
  std::string doc;
  std::vector<ParamSpec> params;
};

/// A role a relation or test gives to the parts it is applied to, in order.
struct RoleSpec {
  std::string name;
  std::string doc;
  bool optional = false;  ///< may be left out when the class lacks (or skipped) that part
};

struct ComponentSpec {
  std::string id;
  ComponentKind kind = ComponentKind::kRecognizer;
  std::string doc;
  std::vector<ParamSpec> params;

  // Recognizers only.
  std::vector<RealizationSpec> realizations;
  std::vector<std::string> cues_read;     ///< cue ids it restricts its search with
  std::vector<std::string> cues_written;  ///< cue ids its hypotheses publish
  double cost = 1.0;  ///< relative work per proposed hypothesis (W_r base, paper 3.5)

  // Relations and tests: the parts they are applied to, in order.
  std::vector<RoleSpec> roles;

  /// False while the geometry is declared but not built: a class that needs it cannot
  /// run (a load error for classify), though fclass-check validates it.
  bool implemented = false;

  const ParamSpec* param(const std::string& name) const;
  const RealizationSpec* realization(const std::string& rid) const;
  std::vector<std::string> paramNames() const;
};

/// Every built-in component, by kind and id.
struct Catalog {
  Registry<ComponentSpec> recognizers;
  Registry<ComponentSpec> relations;
  Registry<ComponentSpec> tests;

  const Registry<ComponentSpec>& of(ComponentKind k) const;
  Registry<ComponentSpec>& of(ComponentKind k);
  /// Adds `spec` to the registry of its kind.
  void add(ComponentSpec spec);
};

}  // namespace fclass
