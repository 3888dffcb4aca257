// The broken corpus (tests/data/model/broken/): one file per rule of the declarative
// model (DESIGN.md, "The declarative model"), each rejected with its exact list of
// problems `file:line:column: key.path: message`. Each file is checked the way
// fclass-check checks it when given alone: a class file resolves its design patterns
// against the bundled design_patterns/, a pattern file stands alone, and a folder is
// checked as one set of files (for the cross-file rules).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/model/model_library.h"
#include "engine/recognizers/builtin_catalog.h"
#include "tests/fuzz/split_input.h"

namespace fs = std::filesystem;

namespace {

const fclass::Catalog& catalog() { return fclass::builtinCatalog(); }

/// Tests run from the repository root (ctest's working directory); so do these paths.
const std::string kBroken = "tests/data/model/broken";

void enterSourceDir() {
  if (!fs::is_directory(kBroken)) fs::current_path(FCLASS_SOURCE_DIR);
}

std::vector<std::string> strings(const std::vector<fclass::Diagnostic>& diagnostics) {
  std::vector<std::string> out;
  for (const fclass::Diagnostic& d : diagnostics) out.push_back(d.str());
  return out;
}

/// What fclass-check reports for `paths`.
std::vector<std::string> check(std::vector<std::string> paths) {
  std::vector<fclass::Diagnostic> d;
  fclass::ModelLibrary lib = fclass::loadModelLibrary(paths, catalog(), d);
  if (lib.patterns.empty() && !lib.classes.empty()) {
    d.clear();
    paths.push_back("design_patterns");
    fclass::loadModelLibrary(paths, catalog(), d);
  }
  return strings(d);
}

/// Lists the messages take from the component declarations, so that a new recognizer
/// or parameter does not invalidate the corpus; everything else is literal.
std::string expand(std::string line, const std::string& path) {
  std::vector<std::string> generic_parts;
  for (const std::string& id : catalog().recognizers.ids())
    if (!catalog().recognizers.find(id)->realizations.empty()) generic_parts.push_back(id);
  const std::map<std::string, std::string> lists = {
      {"{recognizers}", fclass::joinIds(catalog().recognizers.ids())},
      {"{generic_parts}", fclass::joinIds(generic_parts)},
      {"{relations}", fclass::joinIds(catalog().relations.ids())},
      {"{tests}", fclass::joinIds(catalog().tests.ids())},
      {"{placeable.params}",
       fclass::joinIds(catalog().recognizers.find("placeable")->paramNames())},
  };
  for (const auto& [token, text] : lists)
    if (size_t at = line.find(token); at != std::string::npos) line.replace(at, token.size(), text);
  for (size_t at = line.find('@'); at != std::string::npos; at = line.find('@', at + path.size()))
    line.replace(at, 1, path);
  return line;
}

struct Case {
  std::string entry;                  ///< file or folder under kBroken
  std::vector<std::string> expected;  ///< '@' stands for the entry's path
};

// clang-format off
const std::vector<Case> kCorpus = {
    {"01_unknown_key.yaml",
     {
         "@:5:1: colour: unknown key 'colour'; expected one of: format_version, class, variant, primary_function, description, prior, threshold, parts, relations, cues, whole_object_tests",
         "@:9:5: parts.seat.optinal: unknown key 'optinal'; expected one of: recognizer, params, design_patterns, optional, p_given_not_class, description",
     }},
    {"02_wrong_type.yaml",
     {
         "@:4:8: prior: expected a number, got 'high'",
         "@:8:15: parts.seat.optional: expected true or false, got 'maybe'",
         "@:9:12: relations: expected a list of relations, got a mapping",
     }},
    {"03_unknown_recognizer.yaml",
     {
         "@:7:17: parts.seat.recognizer: unknown recognizer 'sittable'; known: {recognizers}",
     }},
    {"04_unknown_relation.yaml",
     {
         "@:9:16: relations[0].relation: unknown relation 'glued_to'; known: {relations}",
     }},
    {"05_unknown_test.yaml",
     {
         "@:8:12: whole_object_tests[0].test: unknown whole-object test 'room_for_sleeper'; known: {tests}",
     }},
    {"06_unknown_pattern.yaml",
     {
         "@:8:34: parts.support_to_ground.design_patterns[1]: 'support_to_ground' has no design pattern 'ten_legs'; its patterns: four_legs, three_legs, one_leg_with_base, blob, body",
     }},
    {"07_undeclared_parameter.yaml",
     {
         "@:9:7: parts.seat.params.colour: recognizer 'placeable' has no parameter 'colour'; its parameters: {placeable.params}",
     }},
    {"08_relation_unknown_part.yaml",
     {
         "@:8:45: relations[0].parts[1]: no part 'back_support' in class 'relation_unknown_part'; its parts: seat",
     }},
    {"09_unit_mismatch.yaml",
     {
         "@:9:55: parts.seat.params.height_above_ground.units: unit 'deg' measures angle, but 'height_above_ground' is a length (units: m, cm, mm)",
     }},
    {"10_sigma_not_positive.yaml",
     {
         "@:9:41: parts.seat.params.tilt.gaussian.sigma: sigma must be > 0, got 0",
         "@:10:44: parts.seat.params.area.gaussian.sigma: sigma must be > 0, got -0.06",
     }},
    {"11_empty_range.yaml",
     {
         "@:9:38: parts.seat.params.height_above_ground.uniform: range [0.4, 0.4] is empty or inverted (min must be < max)",
     }},
    {"12_inverted_range.yaml",
     {
         "@:9:38: parts.seat.params.height_above_ground.uniform: range [65, 30] is empty or inverted (min must be < max)",
     }},
    {"13_prior_out_of_range.yaml",
     {
         "@:4:8: prior: must be within [0, 1], got 1.5",
         "@:6:52: parts.seat.p_given_not_class: must be within [0, 1], got -0.2",
     }},
    {"14_pattern_prior_out_of_range.yaml",
     {
         "@:5:46: patterns.two_sided.prior: must be within [0, 1], got 1.3",
         "@:6:46: patterns.one_sided.prior: must be within [0, 1], got -0.3",
     }},
    {"15_pattern_priors_sum.yaml",
     {
         "@:4:1: patterns: the priors of the patterns of 'handle' sum to 0.9; they must sum to 1 (within 1e-6)",
     }},
    {"16_duplicate_class",
     {
         "@/b_stool.yaml:3:8: class: class 'stool' is also defined at @/a_stool.yaml:3:8",
     }},
    {"17_duplicate_key.yaml",
     {
         "@:8:5: parts.seat.recognizer: duplicate key 'recognizer' (first at line 7)",
     }},
    {"18_missing_required_key.yaml",
     {
         "@:2:1: missing required key 'prior'",
         "@:2:1: missing required key 'parts'",
     }},
    {"19_unknown_distribution.yaml",
     {
         "@:9:14: parts.seat.params.tilt.normal: unknown distribution 'normal'; expected one of: gaussian, trapezoid, uniform, value (and units)",
     }},
    {"20_trapezoid_order.yaml",
     {
         "@:9:40: parts.seat.params.height_above_ground.trapezoid: trapezoid [0.25, 0.62, 0.35, 0.85] must satisfy z1 <= n1 <= n2 <= z2 with z1 < z2",
     }},
    {"21_unknown_unit.yaml",
     {
         "@:9:53: parts.seat.params.height_above_ground.units: unknown unit 'ft'; known units: m, cm, mm, m2, cm2, mm2, m3, cm3, l, ml, rad, deg, 1",
     }},
    {"22_quantity_as_distribution.yaml",
     {
         "@:9:25: parts.seat.params.clearance_above: 'clearance_above' is a quantity (a threshold): write {value: 0, units: m}",
     }},
    {"23_format_version.yaml",
     {
         "@:2:17: format_version: unsupported format_version 2; this fclass reads 1",
     }},
    {"24_empty_file.yaml",
     {
         "@:1:1: empty file: expected a class ('class:') or design-pattern ('generic_part:') description",
     }},
    {"25_neither_class_nor_pattern.yaml",
     {
         "@:2:1: neither a class file (needs 'class:') nor a design-pattern file (needs 'generic_part:')",
     }},
    {"26_cue_not_published.yaml",
     {
         "@:9:24: cues[0].give: recognizer 'placeable' of part 'seat' does not publish cue 'wing_normal'; it publishes: supported_surface, attachment",
         "@:9:42: cues[0].to[0]: recognizer 'support_to_ground' of part 'support_to_ground' does not read cue 'wing_normal'; it reads: supported_surface",
     }},
    {"27_cue_not_read.yaml",
     {
         "@:9:41: cues[0].to[0]: recognizer 'support_to_ground' of part 'support_to_ground' does not read cue 'attachment'; it reads: supported_surface",
     }},
    {"28_relation_arity.yaml",
     {
         "@:9:38: relations[0].parts: relation 'perpendicular' takes 2 parts (a, b), got 1",
         "@:10:40: relations[1].parts: relation 'supports_stably' takes 2 parts (support, supported), got 3",
     }},
    {"29_unknown_realization.yaml",
     {
         "@:6:25: patterns.tripod.realization: recognizer 'support_to_ground' has no realization 'tripod'; its realizations: legs, leg_with_base, blob, body",
     }},
    {"30_unknown_generic_part.yaml",
     {
         "@:3:15: generic_part: unknown generic part 'armrest'; design patterns can be given for: {generic_parts}",
     }},
    {"31_pattern_param_not_declared.yaml",
     {
         "@:8:24: patterns.four_legs.params.leg_colour: realization 'legs' of 'support_to_ground' has no parameter 'leg_colour'; its parameters: count, max_hidden, max_seen_free_fraction, hidden_leg_grade",
     }},
    {"32_integer_out_of_range.yaml",
     {
         "@:8:21: patterns.many_legs.params.count: must be within [1, 12], got 20",
         "@:12:21: patterns.some_legs.params.count: expected a whole number, got '2.5'",
     }},
    {"33_string_not_a_choice.yaml",
     {
         "@:8:23: patterns.side_by_side_planks.params.members: 'planks' is not one of: plates, sticks, any",
     }},
    {"34_duplicate_pattern_set",
     {
         "@/b_handle.yaml:3:15: generic_part: design patterns of 'handle' are also defined at @/a_handle.yaml:3:15",
     }},
    {"35_tabs.yaml",
     {
         "@:6:1: tab character in indentation; YAML indents with spaces",
     }},
    {"36_unclosed_bracket.yaml",
     {
         "@:6:9: invalid YAML: '{' is never closed by '}' (the parser gave up at line 7, column 10)",
     }},
    {"37_deep_nesting.yaml",
     {
         "@:2:64: nesting deeper than 64 levels",
     }},
    {"38_binary_garbage.yaml",
     {
         "@:2:8: not a UTF-8 text file (byte 0x00)",
     }},
    {"39_missing_units.yaml",
     {
         "@:9:28: parts.seat.params.height_above_ground: missing 'units' (a length: m, cm, mm)",
     }},
    {"40_wrong_list_length.yaml",
     {
         "@:9:38: parts.seat.params.height_above_ground.uniform: uniform takes 2 numbers [min, max], got 1",
         "@:10:25: parts.seat.params.area.trapezoid: trapezoid takes 4 numbers [z1, n1, n2, z2], got 3",
     }},
    {"41_bad_name.yaml",
     {
         "@:3:8: class: expected a name of lower-case letters, digits and '_' (starting with a letter), got 'Bad Name'",
         "@:6:3: parts.Seat: expected a name of lower-case letters, digits and '_' (starting with a letter), got 'Seat'",
     }},
    {"42_cue_unknown_part.yaml",
     {
         "@:8:12: cues[0].from: no part 'armrest' in class 'cue_unknown_part'; its parts: seat",
         "@:9:48: cues[1].to[0]: no part 'legs' in class 'cue_unknown_part'; its parts: seat",
     }},
    {"43_number_out_of_range.yaml",
     {
         "@:4:8: prior: number out of range: '1e999'",
         "@:6:52: parts.seat.p_given_not_class: expected a number, got the quoted text '0.3'",
     }},
    {"44_pattern_listed_twice.yaml",
     {
         "@:8:40: parts.support_to_ground.design_patterns[2]: design pattern 'four_legs' is listed twice",
     }},
    {"45_test_without_parts.yaml",
     {
         "@:8:5: whole_object_tests[0]: whole-object test 'room_for_sitter' needs 'parts': the class's parts for its roles seat, back?, support? ('?': may be left out)",
         "@:9:43: whole_object_tests[1].parts[1]: no part 'legs' in class 'test_without_parts'; its parts: seat",
     }},
    {"46_two_documents.yaml",
     {
         "@:7:1: a second YAML document starts here; a model file holds exactly one",
     }},
    {"47_mismatched_bracket.yaml",
     {
         "@:6:63: invalid YAML: '}' does not close the '[' at line 6, column 50",
     }},
    {"48_bad_indentation.yaml",
     {
         "@:8:4: invalid YAML: this line does not fit the indentation of the mapping above it (indent each entry of a block by the same number of spaces)",
     }},
    {"49_stray_comma.yaml",
     {
         "@:1:1: invalid YAML: unexpected ',' here",
     }},
    {"50_duplicate_variant",
     {
         "@/b_seat.yaml:4:10: variant: variant 'long' of class 'seat' is also defined at @/a_seat.yaml:5:10",
     }},
};
// clang-format on

}  // namespace

TEST_CASE("every file of the broken corpus is rejected with its exact problems") {
  enterSourceDir();
  for (const Case& c : kCorpus) {
    const std::string path = kBroken + "/" + c.entry;
    std::vector<std::string> expected;
    for (const std::string& line : c.expected) expected.push_back(expand(line, path));
    INFO(path);
    CHECK(check({path}) == expected);
  }
}

TEST_CASE("the broken corpus has an expectation for every entry, and one rule per entry") {
  enterSourceDir();
  std::set<std::string> on_disk, listed;
  for (const fs::directory_entry& e : fs::directory_iterator(kBroken))
    on_disk.insert(e.path().filename().string());
  for (const Case& c : kCorpus) {
    CHECK(listed.insert(c.entry).second);
    CHECK_FALSE(c.expected.empty());
  }
  CHECK(on_disk == listed);
  CHECK(kCorpus.size() >= 30);
}

TEST_CASE("the problems of several broken files are all reported, file by file") {
  enterSourceDir();
  const std::string a = kBroken + "/01_unknown_key.yaml";
  const std::string b = kBroken + "/13_prior_out_of_range.yaml";
  const std::string c = kBroken + "/35_tabs.yaml";
  CHECK(check({c, a, b}) ==
        std::vector<std::string>{
            c + ":6:1: tab character in indentation; YAML indents with spaces",
            a + ":5:1: colour: unknown key 'colour'; expected one of: format_version, class, "
                "variant, primary_function, description, prior, threshold, parts, relations, "
                "cues, whole_object_tests",
            a + ":9:5: parts.seat.optinal: unknown key 'optinal'; expected one of: recognizer, "
                "params, design_patterns, optional, p_given_not_class, description",
            b + ":4:8: prior: must be within [0, 1], got 1.5",
            b + ":6:52: parts.seat.p_given_not_class: must be within [0, 1], got -0.2",
        });
}

TEST_CASE("a 50 MB model file is refused by its size, before it is read") {
  const fs::path dir = fs::temp_directory_path() / "fclass_test_broken_corpus_huge";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path huge = dir / "huge.yaml";
  {
    std::ofstream out(huge, std::ios::binary);
    const std::string line(1023, '#');
    for (int i = 0; i < 50 * 1024; ++i) out << line << '\n';
  }
  REQUIRE(fs::file_size(huge) == 52428800u);
  std::vector<fclass::Diagnostic> d;
  fclass::loadModelLibrary({huge.string()}, catalog(), d);
  CHECK(strings(d) ==
        std::vector<std::string>{
            huge.string() + ": file is 52428800 bytes; model files are limited to 1048576 bytes"});
  fs::remove_all(dir);
}

TEST_CASE("text loaded from memory is held to the same size limit") {
  std::vector<fclass::Diagnostic> d;
  fclass::loadModelText({{"big.yaml", std::string(52428800, ' ')}}, catalog(), d);
  CHECK(strings(d) == std::vector<std::string>{
                          "big.yaml: file is 52428800 bytes; model files are limited to 1048576 "
                          "bytes"});
}

TEST_CASE("inputs the fuzzer found (tests/fuzz/regressions/) give clear errors") {
  enterSourceDir();
  const std::map<std::string, std::vector<std::string>> expected = {
      // YAML::LoadAll never returned on a stray ',' at the top of a document.
      {"timeout-loadall-stray-comma", {"fuzz_0.yaml:1:1: invalid YAML: unexpected ',' here"}},
  };
  std::set<std::string> seen;
  for (const fs::directory_entry& e : fs::directory_iterator("tests/fuzz/regressions")) {
    const std::string name = e.path().filename().string();
    seen.insert(name);
    std::ifstream in(e.path(), std::ios::binary);
    const std::string input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<fclass::Diagnostic> d;
    fclass::loadModelText(fclass::fuzz::splitInput(input), catalog(), d);
    INFO(name);
    REQUIRE(expected.count(name) == 1);
    CHECK(strings(d) == expected.at(name));
  }
  CHECK(seen.size() == expected.size());
}
