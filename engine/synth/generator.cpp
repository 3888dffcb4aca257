#include "engine/synth/generator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fclass::synth {

ParamSpec ParamSpec::number(std::string name, double def, std::string units, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kNumber;
  p.number_default = def;
  p.units = std::move(units);
  p.doc = std::move(doc);
  return p;
}

ParamSpec ParamSpec::flag(std::string name, bool def, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kFlag;
  p.flag_default = def;
  p.units = "1";
  p.doc = std::move(doc);
  return p;
}

ParamSpec ParamSpec::text(std::string name, std::string def, std::vector<std::string> choices,
                          std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kText;
  p.text_default = std::move(def);
  p.text_choices = std::move(choices);
  p.units = "1";
  p.doc = std::move(doc);
  return p;
}

double ParamSet::number(const std::string& name) const {
  auto it = numbers_.find(name);
  if (it == numbers_.end()) throw std::logic_error("undeclared number parameter '" + name + "'");
  return it->second;
}

int ParamSet::count(const std::string& name) const {
  return static_cast<int>(std::lround(number(name)));
}

bool ParamSet::flag(const std::string& name) const {
  auto it = flags_.find(name);
  if (it == flags_.end()) throw std::logic_error("undeclared flag parameter '" + name + "'");
  return it->second;
}

const std::string& ParamSet::text(const std::string& name) const {
  auto it = texts_.find(name);
  if (it == texts_.end()) throw std::logic_error("undeclared text parameter '" + name + "'");
  return it->second;
}

std::string ParamSet::str() const {
  std::map<std::string, std::string> all;
  for (const auto& [k, v] : numbers_) {
    std::ostringstream os;
    os.precision(4);
    os << v;
    all[k] = os.str();
  }
  for (const auto& [k, v] : flags_) all[k] = v ? "true" : "false";
  for (const auto& [k, v] : texts_) all[k] = v;
  std::string out;
  for (const auto& [k, v] : all) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

const ParamSpec* Generator::findParam(const std::string& name) const {
  for (const ParamSpec& p : params) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Registry<Generator>& generators() {
  static const Registry<Generator> registry = [] {
    Registry<Generator> r;
    r.add("legged_platform", leggedPlatformGenerator());
    r.add("upholstered_block", upholsteredBlockGenerator());
    r.add("revolved_vessel", revolvedVesselGenerator());
    r.add("revolved_dish", revolvedDishGenerator());
    r.add("winged_fuselage", wingedFuselageGenerator());
    r.add("handled_roller", handledRollerGenerator());
    r.add("canopy_shaft", canopyShaftGenerator());
    r.add("hook_frame", hookFrameGenerator());
    r.add("strap_box", strapBoxGenerator());
    return r;
  }();
  return registry;
}

}  // namespace fclass::synth
