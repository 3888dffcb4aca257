#include "engine/synth/recipe.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/core/error.h"
#include "engine/scanner/sensor_model.h"

namespace fclass::synth {

namespace {

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  void add(const YAML::Node& node, const std::string& key, const std::string& message) {
    const YAML::Mark m = node.Mark();
    diagnostics_.push_back(
        {{file_, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1}, key, message});
  }
  // Runs `f`, turning an InputError it throws into diagnostics.
  template <typename F>
  void guard(F&& f) {
    try {
      f();
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics()) diagnostics_.push_back(d);
    }
  }
  std::string text(const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) {
      add(node, key, "expected a text");
      return {};
    }
    return node.Scalar();
  }
  void finish() const {
    if (!diagnostics_.empty()) throw InputError(diagnostics_);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

bool isIdentifier(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

Recipe loadRecipe(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": recipe not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(
        {path, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1},
        "invalid YAML: " + e.msg);
  }
  Checker c(path);
  Recipe r;
  r.file = path;
  r.name = std::filesystem::path(path).stem().string();
  if (!root.IsMap()) {
    c.add(root, "", "a recipe must be a mapping");
    c.finish();
  }
  static const std::set<std::string> known = {"format_version", "generator",    "category",
                                              "expected",       "visible_part", "count",
                                              "notes",          "params",       "view"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) c.add(kv.first, key, "unknown key");
  }
  for (const char* required : {"format_version", "generator", "category", "expected"}) {
    if (!root[required]) c.add(root, required, "missing required key");
  }
  if (root["format_version"]) {
    const YAML::Node v = root["format_version"];
    if (!v.IsScalar() || v.Scalar() != "1") {
      c.add(v, "format_version", "unsupported format version (expected 1)");
    }
  }
  if (root["category"]) r.category = c.text(root["category"], "category");
  if (root["expected"]) r.expected = c.text(root["expected"], "expected");
  if (root["category"] && !isIdentifier(r.category)) {
    c.add(root["category"], "category", "must be a lower-case identifier");
  }
  if (root["expected"] && !isIdentifier(r.expected)) {
    c.add(root["expected"], "expected", "must be a lower-case identifier or none");
  }
  if (root["visible_part"]) r.visible_part = c.text(root["visible_part"], "visible_part");
  if (root["notes"]) r.notes = c.text(root["notes"], "notes");
  if (root["count"]) {
    const YAML::Node v = root["count"];
    try {
      r.count = v.as<int>();
      if (r.count < 1 || r.count > 100000) c.add(v, "count", "must be in [1, 100000]");
    } catch (const YAML::Exception&) {
      c.add(v, "count", "expected an integer");
    }
  }
  const Generator* gen = nullptr;
  if (root["generator"]) {
    r.generator = c.text(root["generator"], "generator");
    gen = generators().find(r.generator);
    if (gen == nullptr) {
      c.add(root["generator"], "generator",
            "unknown generator '" + r.generator + "' (known: " + joinIds(generators().ids()) + ")");
    }
  }
  if (const YAML::Node params = root["params"]) {
    if (!params.IsMap()) {
      c.add(params, "params", "expected a mapping of parameter values");
    } else {
      for (const auto& kv : params) {
        const std::string name = kv.first.as<std::string>();
        const std::string key = "params." + name;
        if (gen == nullptr) continue;
        const ParamSpec* spec = gen->findParam(name);
        if (spec == nullptr) {
          std::vector<std::string> names;
          for (const ParamSpec& p : gen->params) names.push_back(p.name);
          std::sort(names.begin(), names.end());
          c.add(kv.first, key,
                "unknown parameter of " + r.generator + " (known: " + joinIds(names) + ")");
          continue;
        }
        RecipeValue value;
        value.kind = spec->kind;
        const YAML::Node& v = kv.second;
        if (spec->kind == ParamKind::kNumber) {
          c.guard([&] { value.number = Distribution::parse(v, path, key); });
        } else if (spec->kind == ParamKind::kFlag) {
          try {
            value.flag = v.as<bool>();
          } catch (const YAML::Exception&) {
            c.add(v, key, "expected true or false");
          }
        } else {
          if (v.IsScalar()) {
            value.texts = {v.Scalar()};
          } else if (v.IsMap() && v.size() == 1 && v["choice"] && v["choice"].IsSequence()) {
            for (const auto& t : v["choice"]) value.texts.push_back(c.text(t, key + ".choice"));
          } else {
            c.add(v, key, "expected a text or {choice: [...]}");
          }
          for (const std::string& t : value.texts) {
            if (std::find(spec->text_choices.begin(), spec->text_choices.end(), t) ==
                spec->text_choices.end()) {
              c.add(v, key, "'" + t + "' is not one of " + joinIds(spec->text_choices));
            }
          }
          if (value.texts.empty()) c.add(v, key, "needs at least one text");
        }
        r.params[name] = value;
      }
    }
  }
  if (const YAML::Node view = root["view"]) {
    if (!view.IsMap()) {
      c.add(view, "view", "expected a mapping");
    } else {
      for (const auto& kv : view) {
        const std::string k = kv.first.as<std::string>();
        const std::string key = "view." + k;
        if (k == "azimuth") {
          c.guard([&] { r.azimuth_deg = Distribution::parse(kv.second, path, key); });
        } else if (k == "elevation") {
          c.guard([&] {
            r.elevation_deg = Distribution::parse(kv.second, path, key);
            if (r.elevation_deg.lowest() < 0 || r.elevation_deg.highest() > 89) {
              c.add(kv.second, key, "elevation must stay within [0, 89] degrees");
            }
          });
        } else if (k == "fit") {
          c.guard([&] {
            r.fit = Distribution::parse(kv.second, path, key);
            if (r.fit.lowest() <= 0 || r.fit.highest() > 1) {
              c.add(kv.second, key, "fit must stay within (0, 1]");
            }
          });
        } else if (k == "sensor") {
          r.sensor = c.text(kv.second, key);
          if (!sensorModels().contains(r.sensor)) {
            c.add(
                kv.second, key,
                "unknown sensor '" + r.sensor + "' (known: " + joinIds(sensorModels().ids()) + ")");
          }
        } else {
          c.add(kv.first, key, "unknown key (expected azimuth, elevation, fit, sensor)");
        }
      }
    }
  }
  c.finish();
  return r;
}

ParamSet sampleParams(const Recipe& recipe, const Generator& generator, Rng& rng) {
  ParamSet set;
  for (const ParamSpec& spec : generator.params) {
    auto it = recipe.params.find(spec.name);
    const RecipeValue* v = it == recipe.params.end() ? nullptr : &it->second;
    // Two draws per parameter whatever its kind (see Distribution::sample).
    switch (spec.kind) {
      case ParamKind::kNumber:
        set.setNumber(spec.name, v ? v->number.sample(rng)
                                   : Distribution::constant(spec.number_default).sample(rng));
        break;
      case ParamKind::kFlag:
        rng.uniform01();
        rng.uniform01();
        set.setFlag(spec.name, v ? v->flag : spec.flag_default);
        break;
      case ParamKind::kText: {
        const double u = rng.uniform01();
        rng.uniform01();
        if (v) {
          const size_t i = std::min(v->texts.size() - 1, static_cast<size_t>(u * v->texts.size()));
          set.setText(spec.name, v->texts[i]);
        } else {
          set.setText(spec.name, spec.text_default);
        }
        break;
      }
    }
  }
  return set;
}

}  // namespace fclass::synth
