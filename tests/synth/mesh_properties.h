// Topology and volume of generated meshes, for synth tests.
#pragma once

#include <map>
#include <utility>

#include "engine/scanner/triangle_mesh.h"

namespace fclass::test {

/// True when every edge of the triangles of `part` (or of all, if part < 0) is used by
/// exactly two of them: a closed surface.
inline bool isClosed(const TriangleMesh& m, std::int32_t part = -1) {
  std::map<std::pair<int, int>, int> use;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (part >= 0 && m.triangle_parts[t] != part) continue;
    for (int k = 0; k < 3; ++k) {
      int a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++use[{a, b}];
    }
  }
  for (const auto& [edge, n] : use) {
    if (n != 2) return false;
  }
  return !use.empty();
}

/// Signed volume enclosed by the triangles (positive when they face outwards), m³.
inline double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  }
  return v;
}

}  // namespace fclass::test
