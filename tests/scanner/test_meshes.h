// Known meshes for scanner tests, built in code (no files from outside the repository).
#pragma once

#include <cmath>
#include <fstream>
#include <string>

#include "engine/scanner/triangle_mesh.h"

namespace fclass::test {

/// Closed axis-aligned box [lo, hi] as one part `name`, 12 outward triangles.
inline void addBox(TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   const std::string& name) {
  const std::int32_t part = m.partId(name);
  int v[8];
  for (int k = 0; k < 8; ++k) {
    v[k] = m.addVertex(
        {(k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z()});
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.addTriangle(v[f[0]], v[f[1]], v[f[2]], part);
    m.addTriangle(v[f[0]], v[f[2]], v[f[3]], part);
  }
}

/// Closed cylinder of `segments` sides around the axis parallel to y through (cx, ·, cz),
/// from y = y0 to y = y1, radius r.
inline void addCylinderAlongY(TriangleMesh& m, double cx, double cz, double r, double y0, double y1,
                              int segments, const std::string& name) {
  const std::int32_t part = m.partId(name);
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    m.addVertex({cx + r * std::cos(a), y0, cz + r * std::sin(a)});
    m.addVertex({cx + r * std::cos(a), y1, cz + r * std::sin(a)});
  }
  const int c0 = m.addVertex({cx, y0, cz});
  const int c1 = m.addVertex({cx, y1, cz});
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int a0 = base + 2 * i, a1 = base + 2 * i + 1, b0 = base + 2 * j, b1 = base + 2 * j + 1;
    m.addTriangle(a0, b0, b1, part);
    m.addTriangle(a0, b1, a1, part);
    m.addTriangle(c0, b0, a0, part);
    m.addTriangle(c1, a1, b1, part);
  }
}

/// Writes `m` as an OBJ file with one `o <part>` block per part.
inline void writeObj(const TriangleMesh& m, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (const auto& v : m.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (size_t p = 0; p < m.part_names.size(); ++p) {
    out << "o " << m.part_names[p] << "\n";
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.triangle_parts[t] != static_cast<std::int32_t>(p)) continue;
      out << "f " << m.triangles[t][0] + 1 << " " << m.triangles[t][1] + 1 << " "
          << m.triangles[t][2] + 1 << "\n";
    }
  }
}

}  // namespace fclass::test
