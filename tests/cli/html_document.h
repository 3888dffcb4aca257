// A strict reader of the HTML that fclass writes, for end-to-end tests: checks that it
// is well formed (every element closed in order, attributes double-quoted, '&' only in
// entities) and collects its links, ids and the text of elements with an id.
#pragma once

#include <cctype>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fclass::test {

struct HtmlDocument {
  bool well_formed = true;
  std::string problem;                           ///< the first problem found
  std::vector<std::string> links;                ///< href and src values, unescaped
  std::vector<std::string> ids;                  ///< in document order
  std::map<std::string, std::string> id_text;    ///< text content of elements with an id
  std::map<std::string, int> elements_of_class;  ///< number of elements per class name
};

namespace html_detail {

inline bool validEntity(const std::string& s, size_t amp) {
  const size_t semi = s.find(';', amp);
  if (semi == std::string::npos || semi - amp > 8 || semi == amp + 1) return false;
  const std::string e = s.substr(amp + 1, semi - amp - 1);
  if (e[0] == '#') {
    for (size_t i = 1; i < e.size(); ++i)
      if (!std::isdigit(static_cast<unsigned char>(e[i]))) return false;
    return e.size() > 1;
  }
  return e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos";
}

inline std::string unescape(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string(from).size(), to);
  return s;
}

inline std::string textOf(const std::string& html) {
  std::string out;
  bool in_tag = false;
  for (char c : html) {
    if (c == '<') in_tag = true;
    if (!in_tag) out += c;
    if (c == '>') in_tag = false;
  }
  return unescape(out);
}

}  // namespace html_detail

inline HtmlDocument parseHtml(const std::string& s) {
  HtmlDocument doc;
  auto fail = [&doc](const std::string& why) {
    if (doc.well_formed) doc.problem = why;
    doc.well_formed = false;
  };
  struct Open {
    std::string name, id;
    size_t content_start;
  };
  std::vector<Open> stack;
  const std::set<std::string> void_elements = {"meta", "img", "input", "br", "hr", "link"};
  size_t i = 0;
  while (i < s.size() && doc.well_formed) {
    if (s[i] != '<') {
      if (s[i] == '&' && !html_detail::validEntity(s, i)) fail("bare & at " + std::to_string(i));
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const size_t end = s.find("-->", i);
      if (end == std::string::npos) fail("unterminated comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<!") == 0) {  // <!DOCTYPE html>
      const size_t end = s.find('>', i);
      if (end == std::string::npos) fail("unterminated <!");
      i = end == std::string::npos ? s.size() : end + 1;
      continue;
    }
    const size_t tag_start = i, end = s.find('>', i);
    if (end == std::string::npos) {
      fail("unterminated tag at " + std::to_string(i));
      break;
    }
    std::string tag = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back().name != name) {
        fail("</" + name + "> closes <" + (stack.empty() ? "" : stack.back().name) + ">");
        break;
      }
      if (!stack.back().id.empty())
        doc.id_text[stack.back().id] = html_detail::textOf(
            s.substr(stack.back().content_start, tag_start - stack.back().content_start));
      stack.pop_back();
      continue;
    }
    const bool self_closed = !tag.empty() && tag.back() == '/';
    if (self_closed) tag.pop_back();
    size_t p = 0;
    while (p < tag.size() && !std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
    const std::string name = tag.substr(0, p);
    if (name.empty()) fail("empty tag name");
    std::string id;
    while (p < tag.size() && doc.well_formed) {
      while (p < tag.size() && std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
      if (p >= tag.size()) break;
      size_t q = p;
      while (q < tag.size() && tag[q] != '=' && !std::isspace(static_cast<unsigned char>(tag[q])))
        ++q;
      const std::string attribute = tag.substr(p, q - p);
      if (q >= tag.size() || tag[q] != '=') {  // a boolean attribute
        p = q;
        continue;
      }
      if (q + 1 >= tag.size() || tag[q + 1] != '"') {
        fail("attribute " + attribute + " of <" + name + "> not double-quoted");
        break;
      }
      const size_t close = tag.find('"', q + 2);
      if (close == std::string::npos) {
        fail("unterminated attribute " + attribute);
        break;
      }
      const std::string raw = tag.substr(q + 2, close - q - 2);
      for (size_t a = raw.find('&'); a != std::string::npos; a = raw.find('&', a + 1))
        if (!html_detail::validEntity(raw, a)) fail("bare & in attribute " + attribute);
      const std::string value = html_detail::unescape(raw);
      if (attribute == "href" || attribute == "src") doc.links.push_back(value);
      if (attribute == "id") {
        id = value;
        doc.ids.push_back(value);
      }
      if (attribute == "class") {
        size_t from = 0;
        while (from < value.size()) {
          size_t to = value.find(' ', from);
          if (to == std::string::npos) to = value.size();
          if (to > from) ++doc.elements_of_class[value.substr(from, to - from)];
          from = to + 1;
        }
      }
      p = close + 1;
    }
    if (void_elements.count(name) || self_closed) continue;
    if (name == "script" || name == "style") {  // raw text up to the closing tag
      const size_t close = s.find("</" + name + ">", i);
      if (close == std::string::npos) fail("unterminated <" + name + ">");
      i = close;
    }
    stack.push_back({name, id, i});
  }
  if (doc.well_formed && !stack.empty()) fail("<" + stack.back().name + "> never closed");
  return doc;
}

}  // namespace fclass::test
