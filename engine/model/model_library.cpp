#include "engine/model/model_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "engine/model/param_reader.h"
#include "engine/model/text_guard.h"
#include "engine/model/yaml_document.h"
#include "engine/model/yaml_reader.h"

namespace fclass {

namespace fs = std::filesystem;

const PartModel* ClassModel::part(const std::string& part_name) const {
  for (const PartModel& p : parts)
    if (p.name == part_name) return &p;
  return nullptr;
}

bool ClassModel::selectedBy(const std::vector<std::string>& only) const {
  return only.empty() || std::find(only.begin(), only.end(), name) != only.end() ||
         (!variant.empty() && std::find(only.begin(), only.end(), id()) != only.end());
}

const DesignPattern* DesignPatternSet::find(const std::string& name) const {
  for (const DesignPattern& p : patterns)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> DesignPatternSet::names() const {
  std::vector<std::string> out;
  for (const DesignPattern& p : patterns) out.push_back(p.name);
  return out;
}

const ClassModel* ModelLibrary::findClass(const std::string& id) const {
  for (const ClassModel& c : classes)
    if (c.id() == id) return &c;
  for (const ClassModel& c : classes)
    if (c.name == id) return &c;
  return nullptr;
}

const DesignPatternSet* ModelLibrary::patternsFor(const std::string& generic_part) const {
  auto it = patterns.find(generic_part);
  return it == patterns.end() ? nullptr : &it->second;
}

namespace {

constexpr int kFormatVersion = 1;

std::string classLabel(const ClassModel& model) {
  return model.name.empty() ? std::string("this class") : "class '" + model.id() + "'";
}

/// A reference from a class part to a design pattern, checked once all files are read.
struct PatternReference {
  size_t class_index;
  std::string part;
  std::string recognizer;
  std::string pattern;  ///< empty: "all patterns" (only the set must exist)
  SourceLocation where;
  std::string path;
};

class Loader {
 public:
  Loader(const Catalog& catalog, std::vector<Diagnostic>& diagnostics)
      : catalog_(catalog), diagnostics_(diagnostics), first_diagnostic_(diagnostics.size()) {}

  void loadText(const std::string& file, const std::string& text, const LoadOptions& options) {
    file_rank_.emplace(file, file_rank_.size());
    loadTextUnsorted(file, text, options);
  }

 private:
  void loadTextUnsorted(const std::string& file, const std::string& text,
                        const LoadOptions& options) {
    std::vector<Diagnostic> guard =
        checkYamlText(file, text, {options.max_file_bytes, options.max_nesting_depth});
    if (!guard.empty()) {
      diagnostics_.insert(diagnostics_.end(), guard.begin(), guard.end());
      return;
    }
    std::optional<YAML::Node> document = parseYamlDocument(file, text, diagnostics_);
    if (!document) return;
    YamlReader reader(file, diagnostics_);
    const YAML::Node root = *document;
    if (root.IsNull()) {
      reader.error({file, 1, 1}, "",
                   "empty file: expected a class ('class:') or design-pattern ('generic_part:') "
                   "description");
      return;
    }
    if (!root.IsMap()) {
      reader.error(root, "", "expected a mapping with 'class:' or 'generic_part:' at the top");
      return;
    }
    if (root["class"]) {
      readClass(reader, root);
    } else if (root["generic_part"]) {
      readPatternSet(reader, root);
    } else {
      reader.error(root, "",
                   "neither a class file (needs 'class:') nor a design-pattern file (needs "
                   "'generic_part:')");
    }
  }

 public:
  /// Cross-file checks, then the result.
  ModelLibrary finish() {
    for (const PatternReference& ref : references_) {
      const ClassModel& model = library_.classes[ref.class_index];
      auto it = library_.patterns.find(ref.recognizer);
      if (it == library_.patterns.end()) {
        if (!missing_sets_reported_.insert(ref.recognizer + "@" + model.id() + ref.part).second)
          continue;
        diagnostics_.push_back({ref.where, ref.path,
                                "part '" + ref.part + "' uses recognizer '" + ref.recognizer +
                                    "', but no design-pattern file for '" + ref.recognizer +
                                    "' was loaded"});
        continue;
      }
      if (!ref.pattern.empty() && !it->second.find(ref.pattern))
        diagnostics_.push_back({ref.where, ref.path,
                                "'" + ref.recognizer + "' has no design pattern '" + ref.pattern +
                                    "'; its patterns: " + joinIds(it->second.names())});
    }
    // Fill "all patterns" defaults.
    for (ClassModel& c : library_.classes)
      for (PartModel& p : c.parts)
        if (p.design_patterns.empty())
          if (const DesignPatternSet* set = library_.patternsFor(p.recognizer))
            p.design_patterns = set->names();
    // Problems file by file (in loading order), each file's in reading order.
    auto rank = [this](const Diagnostic& d) {
      auto it = file_rank_.find(d.where.file);
      return it == file_rank_.end() ? file_rank_.size() : it->second;
    };
    std::stable_sort(diagnostics_.begin() + static_cast<std::ptrdiff_t>(first_diagnostic_),
                     diagnostics_.end(), [&](const Diagnostic& a, const Diagnostic& b) {
                       return std::make_tuple(rank(a), a.where.line, a.where.column) <
                              std::make_tuple(rank(b), b.where.line, b.where.column);
                     });
    std::sort(library_.classes.begin(), library_.classes.end(),
              [](const ClassModel& a, const ClassModel& b) { return a.id() < b.id(); });
    return std::move(library_);
  }

 private:
  void readClass(YamlReader& r, const YAML::Node& root) {
    std::optional<YamlFields> top =
        r.mapping(root, "",
                  {"format_version", "class", "variant", "primary_function", "description", "prior",
                   "threshold", "parts", "relations", "cues", "whole_object_tests"},
                  {"format_version", "class", "prior", "parts"});
    if (!top) return;
    checkFormatVersion(r, *top);
    ClassModel model;
    model.where = r.at(root);
    const YamlField* variant = top->get("variant");
    bool variant_read = true;  // an invalid variant is reported already: no duplicate check
    if (variant) {
      std::optional<std::string> v = r.identifier(variant->value, "variant");
      if (v) model.variant = *v;
      variant_read = v.has_value();
    }
    if (const YamlField* f = top->get("class")) {
      if (std::optional<std::string> name = r.identifier(f->value, "class")) {
        model.name = *name;
        model.where = r.at(f->value);
        // A variant is placed by its `variant:` line, the main description by `class:`.
        const YamlField& at = variant ? *variant : *f;
        const std::string what =
            model.variant.empty() ? "class '" + model.name + "'"
                                  : "variant '" + model.variant + "' of class '" + model.name + "'";
        auto seen = class_locations_.find(model.id());
        if (variant_read && seen != class_locations_.end()) {
          r.error(at.value, variant ? "variant" : "class",
                  what + " is also defined at " + seen->second.str());
        } else if (variant_read) {
          class_locations_[model.id()] = r.at(at.value);
        }
      }
    }
    if (const YamlField* f = top->get("primary_function"))
      if (auto t = r.text(f->value, "primary_function")) model.primary_function = *t;
    if (const YamlField* f = top->get("description"))
      if (auto t = r.text(f->value, "description")) model.description = *t;
    if (const YamlField* f = top->get("prior"))
      if (auto v = r.numberIn(f->value, "prior", 0.0, 1.0)) model.prior = *v;
    if (const YamlField* f = top->get("threshold"))
      if (auto v = r.numberIn(f->value, "threshold", 0.0, 1.0)) model.threshold = *v;

    const size_t class_index = library_.classes.size();
    if (const YamlField* f = top->get("parts")) readParts(r, f->value, model, class_index);
    if (const YamlField* f = top->get("relations")) readRelations(r, f->value, model);
    if (const YamlField* f = top->get("cues")) readCues(r, f->value, model);
    if (const YamlField* f = top->get("whole_object_tests")) readTests(r, f->value, model);
    library_.classes.push_back(std::move(model));
  }

  void checkFormatVersion(YamlReader& r, const YamlFields& top) {
    const YamlField* f = top.get("format_version");
    if (!f) return;
    std::optional<long long> v = r.integer(f->value, "format_version");
    if (v && *v != kFormatVersion)
      r.error(f->value, "format_version",
              "unsupported format_version " + std::to_string(*v) + "; this fclass reads " +
                  std::to_string(kFormatVersion));
  }

  const ComponentSpec* component(YamlReader& r, const YAML::Node& node, const std::string& path,
                                 ComponentKind kind, std::string* id_out) {
    std::optional<std::string> id = r.identifier(node, path);
    if (!id) return nullptr;
    *id_out = *id;
    const ComponentSpec* spec = catalog_.of(kind).find(*id);
    if (!spec)
      r.error(node, path,
              std::string("unknown ") + componentKindName(kind) + " '" + *id +
                  "'; known: " + joinIds(catalog_.of(kind).ids()));
    return spec;
  }

  void readParts(YamlReader& r, const YAML::Node& node, ClassModel& model, size_t class_index) {
    std::optional<YamlFields> parts = r.mapping(node, "parts", {}, {});
    if (!parts) return;
    if (parts->items.empty()) r.error(node, "parts", "a class needs at least one part");
    for (const YamlField& pf : parts->items) {
      const std::string path = joinPath("parts", pf.name);
      PartModel part;
      part.where = r.at(pf.key);
      if (auto name = r.identifier(pf.key, path)) part.name = *name;
      std::optional<YamlFields> fields = r.mapping(pf.value, path,
                                                   {"recognizer", "params", "design_patterns",
                                                    "optional", "p_given_not_class", "description"},
                                                   {"recognizer"});
      if (!fields) continue;
      const ComponentSpec* spec = nullptr;
      if (const YamlField* f = fields->get("recognizer"))
        spec = component(r, f->value, joinPath(path, "recognizer"), ComponentKind::kRecognizer,
                         &part.recognizer);
      if (spec) {
        const YamlField* params = fields->get("params");
        part.params = readParams(r, params ? &params->value : nullptr, joinPath(path, "params"),
                                 spec->params, "recognizer '" + spec->id + "'");
      }
      if (const YamlField* f = fields->get("design_patterns")) {
        const std::string dpath = joinPath(path, "design_patterns");
        if (auto list = r.identifierList(f->value, dpath)) {
          std::set<std::string> seen;
          for (size_t i = 0; i < list->size(); ++i) {
            const std::string& pat = (*list)[i];
            if (!seen.insert(pat).second) {
              r.error(f->value[i], indexPath(dpath, i),
                      "design pattern '" + pat + "' is listed twice");
              continue;
            }
            part.design_patterns.push_back(pat);
            if (spec)
              references_.push_back(
                  {class_index, part.name, spec->id, pat, r.at(f->value[i]), indexPath(dpath, i)});
          }
          if (list->empty()) r.error(f->value, dpath, "an empty list allows no design pattern");
        }
      } else if (spec && !spec->realizations.empty()) {
        references_.push_back(
            {class_index, part.name, spec->id, "", r.at(pf.key), joinPath(path, "recognizer")});
      }
      if (const YamlField* f = fields->get("optional"))
        if (auto b = r.boolean(f->value, joinPath(path, "optional"))) part.optional = *b;
      if (const YamlField* f = fields->get("p_given_not_class"))
        if (auto v = r.numberIn(f->value, joinPath(path, "p_given_not_class"), 0.0, 1.0))
          part.p_given_not_class = *v;
      if (const YamlField* f = fields->get("description"))
        if (auto t = r.text(f->value, joinPath(path, "description"))) part.description = *t;
      model.parts.push_back(std::move(part));
    }
  }

  /// Checks a list of part names against the class and the component's roles.
  bool readPartNames(YamlReader& r, const YAML::Node& node, const std::string& path,
                     const ClassModel& model, const ComponentSpec* spec,
                     std::vector<std::string>& out) {
    std::optional<std::vector<std::string>> names = r.identifierList(node, path);
    if (!names) return false;
    bool ok = true;
    for (size_t i = 0; i < names->size(); ++i) {
      if (!model.part((*names)[i])) {
        std::vector<std::string> have;
        for (const PartModel& p : model.parts) have.push_back(p.name);
        r.error(node[i], indexPath(path, i),
                "no part '" + (*names)[i] + "' in " + classLabel(model) +
                    "; its parts: " + (have.empty() ? std::string("(none)") : joinIds(have)));
        ok = false;
      }
    }
    if (spec && !spec->roles.empty()) {
      size_t required = 0;
      std::vector<std::string> roles;
      for (const RoleSpec& role : spec->roles) {
        required += role.optional ? 0 : 1;
        roles.push_back(role.optional ? role.name + "?" : role.name);
      }
      if (names->size() < required || names->size() > spec->roles.size()) {
        r.error(node, path,
                std::string(componentKindName(spec->kind)) + " '" + spec->id + "' takes " +
                    (required == spec->roles.size()
                         ? std::to_string(required)
                         : std::to_string(required) + " to " + std::to_string(spec->roles.size())) +
                    " parts (" + joinIds(roles) + "), got " + std::to_string(names->size()));
        ok = false;
      }
    }
    out = *names;
    return ok;
  }

  void readRelations(YamlReader& r, const YAML::Node& node, ClassModel& model) {
    if (!node.IsSequence()) {
      r.error(node, "relations", "expected a list of relations, got " + quoteNode(node));
      return;
    }
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string path = indexPath("relations", i);
      std::optional<YamlFields> fields = r.mapping(
          node[i], path, {"relation", "parts", "params", "p_given_class", "p_given_not_class"},
          {"relation", "parts"});
      if (!fields) continue;
      RelationModel rel;
      rel.where = r.at(node[i]);
      const ComponentSpec* spec = nullptr;
      if (const YamlField* f = fields->get("relation"))
        spec = component(r, f->value, joinPath(path, "relation"), ComponentKind::kRelation,
                         &rel.relation);
      if (const YamlField* f = fields->get("parts"))
        readPartNames(r, f->value, joinPath(path, "parts"), model, spec, rel.parts);
      if (spec) {
        const YamlField* params = fields->get("params");
        rel.params = readParams(r, params ? &params->value : nullptr, joinPath(path, "params"),
                                spec->params, "relation '" + spec->id + "'");
      }
      if (const YamlField* f = fields->get("p_given_class"))
        if (auto v = r.numberIn(f->value, joinPath(path, "p_given_class"), 0.0, 1.0))
          rel.p_given_class = *v;
      if (const YamlField* f = fields->get("p_given_not_class"))
        if (auto v = r.numberIn(f->value, joinPath(path, "p_given_not_class"), 0.0, 1.0))
          rel.p_given_not_class = *v;
      model.relations.push_back(std::move(rel));
    }
  }

  void readCues(YamlReader& r, const YAML::Node& node, ClassModel& model) {
    if (!node.IsSequence()) {
      r.error(node, "cues", "expected a list of cues, got " + quoteNode(node));
      return;
    }
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string path = indexPath("cues", i);
      std::optional<YamlFields> fields =
          r.mapping(node[i], path, {"from", "give", "to"}, {"from", "give", "to"});
      if (!fields || fields->items.size() != 3) continue;
      CueModel cue;
      cue.where = r.at(node[i]);
      std::vector<std::string> from;
      YAML::Node from_list(YAML::NodeType::Sequence);
      const YamlField* ff = fields->get("from");
      auto from_name = r.identifier(ff->value, joinPath(path, "from"));
      auto give = r.identifier(fields->get("give")->value, joinPath(path, "give"));
      std::vector<std::string> to;
      bool to_ok =
          readPartNames(r, fields->get("to")->value, joinPath(path, "to"), model, nullptr, to);
      if (!from_name || !give) continue;
      cue.from = *from_name;
      cue.give = *give;
      cue.to = to;
      const PartModel* source = model.part(cue.from);
      if (!source) {
        std::vector<std::string> have;
        for (const PartModel& p : model.parts) have.push_back(p.name);
        r.error(
            ff->value, joinPath(path, "from"),
            "no part '" + cue.from + "' in " + classLabel(model) + "; its parts: " + joinIds(have));
        continue;
      }
      if (const ComponentSpec* rs = catalog_.recognizers.find(source->recognizer)) {
        if (std::find(rs->cues_written.begin(), rs->cues_written.end(), cue.give) ==
            rs->cues_written.end())
          r.error(fields->get("give")->value, joinPath(path, "give"),
                  "recognizer '" + rs->id + "' of part '" + cue.from + "' does not publish cue '" +
                      cue.give + "'; it publishes: " +
                      (rs->cues_written.empty() ? std::string("(nothing)")
                                                : joinIds(rs->cues_written)));
      }
      if (to_ok) {
        const YAML::Node to_node = fields->get("to")->value;
        for (size_t k = 0; k < to.size(); ++k) {
          const PartModel* target = model.part(to[k]);
          const ComponentSpec* ts =
              target ? catalog_.recognizers.find(target->recognizer) : nullptr;
          if (ts && std::find(ts->cues_read.begin(), ts->cues_read.end(), cue.give) ==
                        ts->cues_read.end())
            r.error(
                to_node[k], indexPath(joinPath(path, "to"), k),
                "recognizer '" + ts->id + "' of part '" + to[k] + "' does not read cue '" +
                    cue.give + "'; it reads: " +
                    (ts->cues_read.empty() ? std::string("(nothing)") : joinIds(ts->cues_read)));
        }
      }
      model.cues.push_back(std::move(cue));
    }
  }

  void readTests(YamlReader& r, const YAML::Node& node, ClassModel& model) {
    if (!node.IsSequence()) {
      r.error(node, "whole_object_tests", "expected a list of tests, got " + quoteNode(node));
      return;
    }
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string path = indexPath("whole_object_tests", i);
      std::optional<YamlFields> fields =
          r.mapping(node[i], path, {"test", "parts", "params"}, {"test"});
      if (!fields) continue;
      WholeObjectTestModel test;
      test.where = r.at(node[i]);
      const ComponentSpec* spec = nullptr;
      if (const YamlField* f = fields->get("test"))
        spec = component(r, f->value, joinPath(path, "test"), ComponentKind::kWholeObjectTest,
                         &test.test);
      if (const YamlField* f = fields->get("parts")) {
        readPartNames(r, f->value, joinPath(path, "parts"), model, spec, test.parts);
      } else if (spec) {
        size_t required = 0;
        std::vector<std::string> roles;
        for (const RoleSpec& role : spec->roles) {
          required += role.optional ? 0 : 1;
          roles.push_back(role.optional ? role.name + "?" : role.name);
        }
        if (required > 0)
          r.error(node[i], path,
                  "whole-object test '" + spec->id + "' needs 'parts': the class's parts for " +
                      "its roles " + joinIds(roles) + " ('?': may be left out)");
      }
      if (spec) {
        const YamlField* params = fields->get("params");
        test.params = readParams(r, params ? &params->value : nullptr, joinPath(path, "params"),
                                 spec->params, "whole-object test '" + spec->id + "'");
      }
      model.whole_object_tests.push_back(std::move(test));
    }
  }

  void readPatternSet(YamlReader& r, const YAML::Node& root) {
    std::optional<YamlFields> top =
        r.mapping(root, "", {"format_version", "generic_part", "description", "patterns"},
                  {"format_version", "generic_part", "patterns"});
    if (!top) return;
    checkFormatVersion(r, *top);
    DesignPatternSet set;
    set.where = r.at(root);
    const ComponentSpec* spec = nullptr;
    if (const YamlField* f = top->get("generic_part")) {
      set.where = r.at(f->value);
      if (std::optional<std::string> id = r.identifier(f->value, "generic_part")) {
        set.generic_part = *id;
        spec = catalog_.recognizers.find(*id);
        if (!spec || spec->realizations.empty()) {
          std::vector<std::string> parts;
          for (const std::string& rid : catalog_.recognizers.ids())
            if (!catalog_.recognizers.find(rid)->realizations.empty()) parts.push_back(rid);
          r.error(f->value, "generic_part",
                  spec ? "recognizer '" + *id + "' has no realizations to make design patterns of"
                       : "unknown generic part '" + *id +
                             "'; design patterns can be given for: " + joinIds(parts));
          spec = nullptr;
        }
      }
    }
    if (const YamlField* f = top->get("description"))
      if (auto t = r.text(f->value, "description")) set.description = *t;
    const YamlField* pf = top->get("patterns");
    if (!pf) return;
    std::optional<YamlFields> patterns = r.mapping(pf->value, "patterns", {}, {});
    if (!patterns) return;
    if (patterns->items.empty())
      r.error(pf->value, "patterns", "a design-pattern file needs at least one pattern");
    double prior_sum = 0;
    bool priors_ok = true;
    for (const YamlField& item : patterns->items) {
      const std::string path = joinPath("patterns", item.name);
      DesignPattern pattern;
      pattern.where = r.at(item.key);
      if (auto name = r.identifier(item.key, path)) pattern.name = *name;
      std::optional<YamlFields> fields =
          r.mapping(item.value, path, {"realization", "prior", "params", "description"},
                    {"realization", "prior"});
      if (!fields) {
        priors_ok = false;
        continue;
      }
      const RealizationSpec* realization = nullptr;
      if (const YamlField* f = fields->get("realization")) {
        if (auto rid = r.identifier(f->value, joinPath(path, "realization"))) {
          pattern.realization = *rid;
          if (spec) {
            realization = spec->realization(*rid);
            if (!realization) {
              std::vector<std::string> ids;
              for (const RealizationSpec& rs : spec->realizations) ids.push_back(rs.id);
              r.error(f->value, joinPath(path, "realization"),
                      "recognizer '" + spec->id + "' has no realization '" + *rid +
                          "'; its realizations: " + joinIds(ids));
            }
          }
        }
      }
      if (const YamlField* f = fields->get("prior")) {
        if (auto v = r.numberIn(f->value, joinPath(path, "prior"), 0.0, 1.0)) {
          pattern.prior = *v;
          prior_sum += *v;
        } else {
          priors_ok = false;
        }
      } else {
        priors_ok = false;
      }
      if (realization) {
        const YamlField* params = fields->get("params");
        pattern.params = readParams(r, params ? &params->value : nullptr, joinPath(path, "params"),
                                    realization->params,
                                    "realization '" + realization->id + "' of '" + spec->id + "'");
      }
      if (const YamlField* f = fields->get("description"))
        if (auto t = r.text(f->value, joinPath(path, "description"))) pattern.description = *t;
      set.patterns.push_back(std::move(pattern));
    }
    if (priors_ok && !patterns->items.empty() && std::abs(prior_sum - 1.0) > 1e-6) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "the priors of the patterns of '%s' sum to %.10g; they must sum to 1 (within "
                    "1e-6)",
                    set.generic_part.c_str(), prior_sum);
      r.error(pf->key, "patterns", buf);
    }
    if (set.generic_part.empty() || !spec) return;
    auto seen = pattern_locations_.find(set.generic_part);
    if (seen != pattern_locations_.end()) {
      r.error(set.where, "generic_part",
              "design patterns of '" + set.generic_part + "' are also defined at " +
                  seen->second.str());
      return;
    }
    pattern_locations_[set.generic_part] = set.where;
    library_.patterns[set.generic_part] = std::move(set);
  }

  const Catalog& catalog_;
  std::vector<Diagnostic>& diagnostics_;
  ModelLibrary library_;
  std::vector<PatternReference> references_;
  std::map<std::string, SourceLocation> class_locations_;
  std::map<std::string, SourceLocation> pattern_locations_;
  std::set<std::string> missing_sets_reported_;
  size_t first_diagnostic_;
  std::map<std::string, size_t> file_rank_;
};

/// Files named by `paths`: files as given, folders expanded to their *.yaml / *.yml
/// files in name order.
std::vector<std::string> expandPaths(const std::vector<std::string>& paths,
                                     std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const fs::directory_entry& e : fs::directory_iterator(p, ec)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file(ec) && (ext == ".yaml" || ext == ".yml"))
          found.push_back(e.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      diagnostics.push_back({{p, 0, 0}, "", "no such file or folder"});
    }
  }
  return files;
}

bool readFile(const std::string& path, size_t limit, std::string& out,
              std::vector<Diagnostic>& diagnostics) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) {
    diagnostics.push_back({{path, 0, 0}, "", "cannot read: " + ec.message()});
    return false;
  }
  if (size > limit) {
    diagnostics.push_back({{path, 0, 0},
                           "",
                           "file is " + std::to_string(size) +
                               " bytes; model files are limited to " + std::to_string(limit) +
                               " bytes"});
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.push_back({{path, 0, 0}, "", "cannot open for reading"});
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

}  // namespace

ModelLibrary loadModelText(const std::vector<std::pair<std::string, std::string>>& files,
                           const Catalog& catalog, std::vector<Diagnostic>& diagnostics,
                           const LoadOptions& options) {
  Loader loader(catalog, diagnostics);
  for (const auto& [name, text] : files) loader.loadText(name, text, options);
  return loader.finish();
}

ModelLibrary loadModelLibrary(const std::vector<std::string>& paths, const Catalog& catalog,
                              std::vector<Diagnostic>& diagnostics, const LoadOptions& options) {
  Loader loader(catalog, diagnostics);
  for (const std::string& file : expandPaths(paths, diagnostics)) {
    std::string text;
    if (readFile(file, options.max_file_bytes, text, diagnostics))
      loader.loadText(file, text, options);
  }
  return loader.finish();
}

ModelLibrary loadModelLibrary(const std::vector<std::string>& paths, const Catalog& catalog,
                              const LoadOptions& options) {
  std::vector<Diagnostic> diagnostics;
  ModelLibrary library = loadModelLibrary(paths, catalog, diagnostics, options);
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  return library;
}

std::vector<Diagnostic> unimplementedComponents(const ClassModel& model, const Catalog& catalog) {
  std::vector<Diagnostic> out;
  auto check = [&](ComponentKind kind, const std::string& id, const SourceLocation& where,
                   const std::string& what) {
    const ComponentSpec* spec = catalog.of(kind).find(id);
    if (spec && !spec->implemented)
      out.push_back({where, what,
                     std::string(componentKindName(kind)) + " '" + id +
                         "' is declared but not implemented in this build; class '" + model.id() +
                         "' cannot run"});
  };
  for (const PartModel& p : model.parts)
    check(ComponentKind::kRecognizer, p.recognizer, p.where, "parts." + p.name);
  for (const RelationModel& r : model.relations)
    check(ComponentKind::kRelation, r.relation, r.where, "relations");
  for (const WholeObjectTestModel& t : model.whole_object_tests)
    check(ComponentKind::kWholeObjectTest, t.test, t.where, "whole_object_tests");
  return out;
}

}  // namespace fclass
