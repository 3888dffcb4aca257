#include "engine/io/xyz_reader.h"

#include <charconv>
#include <fstream>
#include <iterator>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

Scan readXyz(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open for reading");
  Scan scan;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const char* p = line.data();
    const char* end = p + line.size();
    auto skip = [&] {
      while (p < end && (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r')) ++p;
    };
    skip();
    if (p == end || *p == '#' || (end - p >= 2 && p[0] == '/' && p[1] == '/')) continue;
    float v[3];
    for (int k = 0; k < 3; ++k) {
      skip();
      auto [next, ec] = std::from_chars(p, end, v[k]);
      if (ec != std::errc() || p == end) {
        const char* q = p;
        while (q < end && *q != ' ' && *q != '\t' && *q != ',') ++q;
        const std::string tok(p, q);
        if (tok == "nan" || tok == "NaN" || tok == "-nan") {
          v[k] = std::numeric_limits<float>::quiet_NaN();
          p = q;
          continue;
        }
        throw InputError(SourceLocation{path, line_no, static_cast<int>(p - line.data()) + 1},
                         tok.empty() ? "expected 3 numbers (x y z), found " + std::to_string(k)
                                     : "'" + tok + "' is not a number");
      }
      p = next;
    }
    if (scan.points.size() >= options.max_points) {
      throw InputError(SourceLocation{path, line_no, 1},
                       "has more than " + std::to_string(options.max_points) +
                           " points; the limit is " + std::to_string(options.max_points));
    }
    scan.points.emplace_back(v[0], v[1], v[2]);
  }
  scan.width = static_cast<int>(scan.points.size());
  scan.height = 1;
  return scan;
}

}  // namespace fclass
