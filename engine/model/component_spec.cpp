#include "engine/model/component_spec.h"

namespace fclass {

const char* componentKindName(ComponentKind k) {
  switch (k) {
    case ComponentKind::kRecognizer:
      return "recognizer";
    case ComponentKind::kRelation:
      return "relation";
    case ComponentKind::kWholeObjectTest:
      return "whole-object test";
  }
  return "recognizer";
}

const ParamSpec* ComponentSpec::param(const std::string& name) const {
  for (const ParamSpec& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

const RealizationSpec* ComponentSpec::realization(const std::string& rid) const {
  for (const RealizationSpec& r : realizations)
    if (r.id == rid) return &r;
  return nullptr;
}

std::vector<std::string> ComponentSpec::paramNames() const {
  std::vector<std::string> out;
  for (const ParamSpec& p : params) out.push_back(p.name);
  return out;
}

const Registry<ComponentSpec>& Catalog::of(ComponentKind k) const {
  switch (k) {
    case ComponentKind::kRecognizer:
      return recognizers;
    case ComponentKind::kRelation:
      return relations;
    case ComponentKind::kWholeObjectTest:
      return tests;
  }
  return recognizers;
}

Registry<ComponentSpec>& Catalog::of(ComponentKind k) {
  return const_cast<Registry<ComponentSpec>&>(static_cast<const Catalog&>(*this).of(k));
}

void Catalog::add(ComponentSpec spec) {
  std::string id = spec.id;
  of(spec.kind).add(id, std::move(spec));
}

}  // namespace fclass
