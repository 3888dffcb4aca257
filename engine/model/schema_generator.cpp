#include "engine/model/schema_generator.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/model/distribution.h"

namespace fclass {

namespace {

using Json = nlohmann::ordered_json;

const char* kIdentifierPattern = "^[a-z][a-z0-9_]*$";
const Dimension kDimensions[] = {Dimension::kNone, Dimension::kLength, Dimension::kArea,
                                 Dimension::kVolume, Dimension::kAngle};

Json identifier() { return {{"type", "string"}, {"pattern", kIdentifierPattern}}; }
Json probability(const std::string& doc) {
  return {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"description", doc}};
}
Json identifierList(const std::string& doc) {
  return {{"type", "array"}, {"items", identifier()}, {"description", doc}};
}

/// One distribution kind written with units of dimension `d`.
Json kindSchema(const DistributionKind& kind, Dimension d) {
  Json value;
  switch (kind.form) {
    case DistributionForm::kScalar:
      value = {{"type", "number"}};
      break;
    case DistributionForm::kList:
      value = {{"type", "array"},
               {"items", {{"type", "number"}}},
               {"minItems", kind.param_names.size()},
               {"maxItems", kind.param_names.size()}};
      break;
    case DistributionForm::kMap: {
      Json props = Json::object();
      for (const std::string& n : kind.param_names) props[n] = {{"type", "number"}};
      // The one per-parameter bound a schema can say (orderings such as min < max it cannot).
      if (kind.id == "gaussian") props["sigma"]["exclusiveMinimum"] = 0;
      value = {{"type", "object"},
               {"additionalProperties", false},
               {"required", kind.param_names},
               {"properties", props}};
      break;
    }
  }
  value["description"] = kind.doc;
  Json units = {{"enum", unitSymbols(d)}};
  Json s = {{"type", "object"}, {"additionalProperties", false}};
  s["required"] = d == Dimension::kNone ? Json::array({kind.id}) : Json::array({kind.id, "units"});
  s["properties"] = {{kind.id, value}, {"units", units}};
  return s;
}

std::string defName(const char* what, Dimension d) {
  return std::string(what) + "_" + dimensionName(d);
}

Json paramSchema(const ParamSpec& p) {
  Json s;
  switch (p.type) {
    case ParamType::kDistribution:
      s = {{"$ref", "#/definitions/" + defName("distribution", p.dimension)}};
      break;
    case ParamType::kQuantity:
      s = {{"$ref", "#/definitions/" + defName("quantity", p.dimension)}};
      break;
    case ParamType::kNumber:
      s = {{"type", "number"}, {"minimum", p.min}, {"maximum", p.max}};
      break;
    case ParamType::kInteger:
      s = {{"type", "integer"},
           {"minimum", static_cast<long long>(p.min)},
           {"maximum", static_cast<long long>(p.max)}};
      break;
    case ParamType::kBoolean:
      s = {{"type", "boolean"}};
      break;
    case ParamType::kString:
      s = {{"type", "string"}};
      if (!p.choices.empty()) s["enum"] = p.choices;
      break;
  }
  // A $ref ignores siblings in draft-07: wrap it so the description shows in editors.
  if (s.contains("$ref")) s = {{"allOf", Json::array({s})}};
  s["description"] = p.doc;
  return s;
}

Json paramsSchema(const std::vector<ParamSpec>& params) {
  Json props = Json::object();
  Json required = Json::array();
  for (const ParamSpec& p : params) {
    props[p.name] = paramSchema(p);
    if (!p.hasDefault()) required.push_back(p.name);
  }
  Json s = {{"type", "object"}, {"additionalProperties", false}, {"properties", props}};
  if (!required.empty()) s["required"] = required;
  return s;
}

void addValueDefinitions(Json& defs) {
  for (Dimension d : kDimensions) {
    Json any = Json::array();
    for (const auto& [id, kind] : distributionKinds()) any.push_back(kindSchema(kind, d));
    defs[defName("distribution", d)] = {{"oneOf", any}};
    defs[defName("quantity", d)] = kindSchema(*distributionKinds().find("value"), d);
  }
}

/// `{"if": {key == id}, "then": {params: …}}` for every component of a registry.
Json paramsByComponent(const Registry<ComponentSpec>& registry, const std::string& key,
                       const std::string& prefix, Json& defs) {
  Json all = Json::array();
  for (const auto& [id, spec] : registry) {
    const std::string def = prefix + "_" + id;
    defs[def] = paramsSchema(spec.params);
    all.push_back({{"if", {{"properties", {{key, {{"const", id}}}}}, {"required", {key}}}},
                   {"then", {{"properties", {{"params", {{"$ref", "#/definitions/" + def}}}}}}}});
  }
  return all;
}

std::string componentDoc(const Registry<ComponentSpec>& registry) {
  std::string out;
  for (const auto& [id, spec] : registry) out += id + ": " + spec.doc + "\n";
  return out;
}

std::string dump(const Json& j) { return j.dump(2) + "\n"; }

}  // namespace

std::string classFileSchema(const Catalog& catalog) {
  Json defs = Json::object();
  addValueDefinitions(defs);

  Json part = {{"type", "object"}, {"additionalProperties", false}, {"required", {"recognizer"}}};
  part["properties"] = {
      {"recognizer",
       {{"enum", catalog.recognizers.ids()},
        {"description",
         "generic functional part recognizer:\n" + componentDoc(catalog.recognizers)}}},
      {"params", {{"type", "object"}, {"description", "the recognizer's constraint parameters"}}},
      {"design_patterns",
       identifierList("allowed design patterns of this generic part, in priority order "
                      "(default: all of design_patterns/<recognizer>.yaml)")},
      {"optional", {{"type", "boolean"}, {"description", "the class may lack this part"}}},
      {"p_given_not_class", probability("P(V_h|R-): chance of such a hypothesis on other objects")},
      {"description", {{"type", "string"}}}};
  part["allOf"] = paramsByComponent(catalog.recognizers, "recognizer", "recognizer_params", defs);
  defs["part"] = part;

  Json relation = {
      {"type", "object"}, {"additionalProperties", false}, {"required", {"relation", "parts"}}};
  relation["properties"] = {
      {"relation",
       {{"enum", catalog.relations.ids()},
        {"description", "relation between parts:\n" + componentDoc(catalog.relations)}}},
      {"parts", identifierList("part names, in the relation's role order")},
      {"params", {{"type", "object"}}},
      {"p_given_class", probability("P(V_e|R+): chance the relation holds on a class instance")},
      {"p_given_not_class", probability("P(V_e|R-): chance it holds on other objects")}};
  relation["allOf"] = paramsByComponent(catalog.relations, "relation", "relation_params", defs);
  defs["relation"] = relation;

  Json test = {{"type", "object"}, {"additionalProperties", false}, {"required", {"test"}}};
  test["properties"] = {{"test",
                         {{"enum", catalog.tests.ids()},
                          {"description", "whole-object test:\n" + componentDoc(catalog.tests)}}},
                        {"parts", identifierList("part names, in the test's role order")},
                        {"params", {{"type", "object"}}}};
  test["allOf"] = paramsByComponent(catalog.tests, "test", "test_params", defs);
  defs["whole_object_test"] = test;

  defs["cue"] = {{"type", "object"},
                 {"additionalProperties", false},
                 {"required", {"from", "give", "to"}},
                 {"properties",
                  {{"from", identifier()},
                   {"give", identifier()},
                   {"to", identifierList("parts whose recognizers read the cue")}}}};

  Json s = {{"$schema", "http://json-schema.org/draft-07/schema#"},
            {"title", "fclass functional class graph (classes.d/<class>.yaml)"},
            {"type", "object"},
            {"additionalProperties", false},
            {"required", {"format_version", "class", "prior", "parts"}}};
  s["properties"] = {
      {"format_version", {{"const", 1}}},
      {"class", identifier()},
      {"variant",
       {{"type", "string"},
        {"pattern", kIdentifierPattern},
        {"description",
         "one of several functional descriptions of the class (e.g. a seat for several "
         "people beside the one-person seat); results report the class and this variant"}}},
      {"primary_function", {{"type", "string"}}},
      {"description", {{"type", "string"}}},
      {"prior", probability("P(R+): prior probability that an imaged object is of this class")},
      {"threshold", probability("grade threshold of the verification search (default 0.5)")},
      {"parts",
       {{"type", "object"},
        {"minProperties", 1},
        {"propertyNames", {{"pattern", kIdentifierPattern}}},
        {"additionalProperties", {{"$ref", "#/definitions/part"}}}}},
      {"relations", {{"type", "array"}, {"items", {{"$ref", "#/definitions/relation"}}}}},
      {"cues", {{"type", "array"}, {"items", {{"$ref", "#/definitions/cue"}}}}},
      {"whole_object_tests",
       {{"type", "array"}, {"items", {{"$ref", "#/definitions/whole_object_test"}}}}}};
  s["definitions"] = defs;
  return dump(s);
}

std::string designPatternFileSchema(const Catalog& catalog) {
  Json defs = Json::object();
  addValueDefinitions(defs);
  Json by_part = Json::array();
  for (const auto& [id, spec] : catalog.recognizers) {
    if (spec.realizations.empty()) continue;
    Json realizations = Json::array();
    Json ids = Json::array();
    for (const RealizationSpec& r : spec.realizations) {
      ids.push_back(r.id);
      const std::string def = "realization_params_" + id + "_" + r.id;
      defs[def] = paramsSchema(r.params);
      realizations.push_back(
          {{"if",
            {{"properties", {{"realization", {{"const", r.id}}}}}, {"required", {"realization"}}}},
           {"then", {{"properties", {{"params", {{"$ref", "#/definitions/" + def}}}}}}}});
    }
    Json pattern = {{"type", "object"},
                    {"additionalProperties", false},
                    {"required", {"realization", "prior"}},
                    {"properties",
                     {{"realization", {{"enum", ids}}},
                      {"prior", probability("prior of this pattern; a file's priors sum to 1")},
                      {"params", {{"type", "object"}}},
                      {"description", {{"type", "string"}}}}},
                    {"allOf", realizations}};
    defs["pattern_" + id] = pattern;
    by_part.push_back(
        {{"if",
          {{"properties", {{"generic_part", {{"const", id}}}}}, {"required", {"generic_part"}}}},
         {"then",
          {{"properties",
            {{"patterns",
              {{"additionalProperties", {{"$ref", "#/definitions/pattern_" + id}}}}}}}}}});
  }
  Json generic_parts = Json::array();
  for (const auto& [id, spec] : catalog.recognizers)
    if (!spec.realizations.empty()) generic_parts.push_back(id);
  Json s = {{"$schema", "http://json-schema.org/draft-07/schema#"},
            {"title", "fclass design patterns of one generic part (design_patterns/<part>.yaml)"},
            {"type", "object"},
            {"additionalProperties", false},
            {"required", {"format_version", "generic_part", "patterns"}}};
  s["properties"] = {{"format_version", {{"const", 1}}},
                     {"generic_part", {{"enum", generic_parts}}},
                     {"description", {{"type", "string"}}},
                     {"patterns",
                      {{"type", "object"},
                       {"minProperties", 1},
                       {"propertyNames", {{"pattern", kIdentifierPattern}}}}}};
  s["allOf"] = by_part;
  s["definitions"] = defs;
  return dump(s);
}

std::vector<std::string> schemaFileNames() {
  return {"class.schema.json", "design_pattern.schema.json"};
}

std::string schemaText(const std::string& file_name, const Catalog& catalog) {
  if (file_name == "class.schema.json") return classFileSchema(catalog);
  if (file_name == "design_pattern.schema.json") return designPatternFileSchema(catalog);
  throw std::logic_error("no schema named '" + file_name + "'");
}

}  // namespace fclass
