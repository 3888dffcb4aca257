// A functional class graph as loaded from classes.d/<class>.yaml (paper section 3.4):
// nodes are functional parts realized by generic recognizers, edges are relations
// with their likelihoods, cues flow from part to part, whole-object tests close it.
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/model/parameter.h"

namespace fclass {

/// A node of the class graph: one functional part (a seat, a handle, …).
struct PartModel {
  std::string name;        ///< unique within the class, e.g. "seat"
  std::string recognizer;  ///< id of the generic part's recognizer, e.g. "placeable"
  ParamSet params;         ///< every declared parameter, defaults filled in
  /// Allowed design patterns (names in the recognizer's pattern set), in file order;
  /// all patterns of the set when the file gives none.
  std::vector<std::string> design_patterns;
  bool optional = false;  ///< the class is verified without it when no hypothesis fits
  /// P(V_h | R−): how likely a hypothesis for this part is on an object not of the class.
  double p_given_not_class = 0.5;
  std::string description;
  SourceLocation where;
};

/// An edge of the class graph: a relation between parts with its likelihoods.
struct RelationModel {
  std::string relation;            ///< relation id
  std::vector<std::string> parts;  ///< part names, in the relation's role order
  ParamSet params;
  double p_given_class = 0.9;      ///< P(V_e | R+)
  double p_given_not_class = 0.5;  ///< P(V_e | R−)
  SourceLocation where;
};

/// Knowledge a part's hypothesis puts into the repository for other parts' recognizers.
struct CueModel {
  std::string from;             ///< part whose hypothesis publishes the cue
  std::string give;             ///< cue id (declared in `from`'s recognizer's cues_written)
  std::vector<std::string> to;  ///< parts whose recognizers read it
  SourceLocation where;
};

/// A test run once every part has a hypothesis (paper: "whole object test").
struct WholeObjectTestModel {
  std::string test;                ///< test id
  std::vector<std::string> parts;  ///< part names, in the test's role order
  ParamSet params;
  SourceLocation where;
};

struct ClassModel {
  std::string name;  ///< the class name from the file (`class:`)
  /// One of several functional descriptions of the same class, e.g. a seat for several
  /// people beside the one-person seat; empty for the class's main description. Results
  /// report `name`; the variant says which description was verified.
  std::string variant;
  std::string primary_function;  ///< e.g. "sittability"
  std::string description;
  double prior = 0.1;            ///< P(R+)
  double threshold = 0.5;        ///< grade threshold of the verification search
  std::vector<PartModel> parts;  ///< in file order
  std::vector<RelationModel> relations;
  std::vector<CueModel> cues;
  std::vector<WholeObjectTestModel> whole_object_tests;
  SourceLocation where;  ///< the file and the position of `class:`

  const PartModel* part(const std::string& part_name) const;
  /// "name" or "name/variant": unique in a library.
  std::string id() const { return variant.empty() ? name : name + "/" + variant; }
  /// True when `only` is empty or names this class (every variant) or this id.
  bool selectedBy(const std::vector<std::string>& only) const;
};

}  // namespace fclass
