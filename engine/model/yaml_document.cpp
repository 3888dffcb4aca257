#include "engine/model/yaml_document.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>

#include "engine/model/yaml_syntax_error.h"

namespace fclass {

namespace {

/// Records where documents start and ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

bool sameMark(const YAML::Mark& a, const YAML::Mark& b) {
  return a.pos == b.pos && a.line == b.line && a.column == b.column;
}

/// The last `---` line at or before 1-based `line`, else `line` itself.
int documentMarkerLine(const std::string& text, int line) {
  int l = 1, found = 0;
  for (size_t i = 0; i < text.size() && l <= line; ++i) {
    if ((i == 0 || text[i - 1] == '\n') && text.compare(i, 3, "---") == 0) found = l;
    if (text[i] == '\n') ++l;
  }
  return found > 0 ? found : line;
}

}  // namespace

std::optional<YAML::Node> parseYamlDocument(const std::string& file, const std::string& text,
                                            std::vector<Diagnostic>& diagnostics) {
  try {
    // Count documents, at most three: yaml-cpp starts document after document at the
    // same token when it cannot consume it, so the same start twice means "stuck".
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts events;
    while (events.starts.size() < 3 && parser.HandleNextDocument(events)) {
      const size_t n = events.starts.size();
      if (n >= 2 && sameMark(events.starts[n - 1], events.starts[n - 2])) {
        const YAML::Mark& m = events.starts[n - 1];
        const char c = m.pos >= 0 && static_cast<size_t>(m.pos) < text.size() ? text[m.pos] : '?';
        diagnostics.push_back({{file, m.line + 1, m.column + 1},
                               "",
                               std::string("invalid YAML: unexpected '") + c + "' here"});
        return std::nullopt;
      }
    }
    if (events.starts.size() >= 2) {
      const YAML::Mark& m = events.starts[1];
      const int line = documentMarkerLine(text, m.line + 1);
      diagnostics.push_back({{file, line, line == m.line + 1 ? m.column + 1 : 1},
                             "",
                             "a second YAML document starts here; a model file holds exactly one"});
      return std::nullopt;
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diagnostics.push_back(yamlSyntaxError(file, text, e));
    return std::nullopt;
  }
}

}  // namespace fclass
