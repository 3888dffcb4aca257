#include "engine/synth/primitives.h"

#include <cmath>
#include <stdexcept>

namespace fclass::synth {

void addBox(TriangleMesh& mesh, const std::string& part, const Eigen::Vector3d& center,
            const Eigen::Vector3d& half, const Eigen::Matrix3d& rotation) {
  const std::int32_t id = mesh.partId(part);
  int v[8];
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d local((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                                (k & 4) ? half.z() : -half.z());
    v[k] = mesh.addVertex(center + rotation * local);
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.addTriangle(v[f[0]], v[f[1]], v[f[2]], id);
    mesh.addTriangle(v[f[0]], v[f[2]], v[f[3]], id);
  }
}

namespace {

double signedPow(double x, double e) { return std::copysign(std::pow(std::abs(x), e), x); }

}  // namespace

void addSuperellipsoid(TriangleMesh& mesh, const std::string& part, const Eigen::Vector3d& center,
                       const Eigen::Vector3d& half, double exponent, int rings, int sectors,
                       const Eigen::Matrix3d& rotation) {
  if (rings < 2 || sectors < 3) throw std::invalid_argument("addSuperellipsoid: too few facets");
  const std::int32_t id = mesh.partId(part);
  const int south = mesh.addVertex(center + rotation * Eigen::Vector3d(0, 0, -half.z()));
  std::vector<int> ring_start;
  for (int i = 1; i < rings; ++i) {
    const double lat = -M_PI / 2 + M_PI * i / rings;
    ring_start.push_back(static_cast<int>(mesh.vertices.size()));
    for (int j = 0; j < sectors; ++j) {
      const double lon = 2 * M_PI * j / sectors;
      const double cl = signedPow(std::cos(lat), exponent);
      const Eigen::Vector3d local(half.x() * cl * signedPow(std::cos(lon), exponent),
                                  half.y() * cl * signedPow(std::sin(lon), exponent),
                                  half.z() * signedPow(std::sin(lat), exponent));
      mesh.addVertex(center + rotation * local);
    }
  }
  const int north = mesh.addVertex(center + rotation * Eigen::Vector3d(0, 0, half.z()));
  for (int j = 0; j < sectors; ++j) {
    const int k = (j + 1) % sectors;
    mesh.addTriangle(south, ring_start.front() + k, ring_start.front() + j, id);
    mesh.addTriangle(north, ring_start.back() + j, ring_start.back() + k, id);
  }
  for (size_t r = 0; r + 1 < ring_start.size(); ++r) {
    for (int j = 0; j < sectors; ++j) {
      const int k = (j + 1) % sectors;
      const int a = ring_start[r] + j, b = ring_start[r] + k;
      const int c = ring_start[r + 1] + k, d = ring_start[r + 1] + j;
      mesh.addTriangle(a, b, c, id);
      mesh.addTriangle(a, c, d, id);
    }
  }
}

void addTube(TriangleMesh& mesh, const std::string& part, const std::vector<Eigen::Vector3d>& path,
             double radius, int sides) {
  std::vector<Eigen::Vector3d> pts;
  for (const Eigen::Vector3d& p : path) {
    if (pts.empty() || (p - pts.back()).norm() > 1e-12) pts.push_back(p);
  }
  if (pts.size() < 2 || sides < 3 || !(radius > 0)) {
    throw std::invalid_argument("addTube: needs two distinct points, 3 sides, radius > 0");
  }
  const std::int32_t id = mesh.partId(part);
  const size_t n = pts.size();
  // Tangents (averaged at inner points) and parallel-transported normals.
  std::vector<Eigen::Vector3d> tangent(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = i > 0 ? (pts[i] - pts[i - 1]).normalized() : Eigen::Vector3d::Zero();
    const Eigen::Vector3d b =
        i + 1 < n ? (pts[i + 1] - pts[i]).normalized() : Eigen::Vector3d::Zero();
    tangent[i] = (a + b).normalized();
  }
  Eigen::Vector3d normal = tangent[0].unitOrthogonal();
  std::vector<int> ring(n);
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {
      normal = normal - normal.dot(tangent[i]) * tangent[i];
      normal.normalize();
    }
    const Eigen::Vector3d binormal = tangent[i].cross(normal);
    ring[i] = static_cast<int>(mesh.vertices.size());
    for (int s = 0; s < sides; ++s) {
      const double a = 2 * M_PI * s / sides;
      mesh.addVertex(pts[i] + radius * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    for (int s = 0; s < sides; ++s) {
      const int t = (s + 1) % sides;
      mesh.addTriangle(ring[i] + s, ring[i] + t, ring[i + 1] + t, id);
      mesh.addTriangle(ring[i] + s, ring[i + 1] + t, ring[i + 1] + s, id);
    }
  }
  const int c0 = mesh.addVertex(pts.front());
  const int c1 = mesh.addVertex(pts.back());
  for (int s = 0; s < sides; ++s) {
    const int t = (s + 1) % sides;
    mesh.addTriangle(c0, ring.front() + t, ring.front() + s, id);
    mesh.addTriangle(c1, ring.back() + s, ring.back() + t, id);
  }
}

void addLathe(TriangleMesh& mesh, const std::string& part,
              const std::vector<Eigen::Vector2d>& profile, int segments,
              const Eigen::Affine3d& pose) {
  if (profile.size() < 3 || segments < 3) {
    throw std::invalid_argument("addLathe: needs 3 profile points and 3 segments");
  }
  const std::int32_t id = mesh.partId(part);
  const size_t n = profile.size();
  // For each profile point: the index of its ring (segments vertices) or of its pole.
  std::vector<int> start(n);
  std::vector<bool> pole(n);
  for (size_t i = 0; i < n; ++i) {
    const double r = profile[i].x();
    const double z = profile[i].y();
    if (r < 0) throw std::invalid_argument("addLathe: negative radius in profile");
    pole[i] = r < 1e-12;
    start[i] = static_cast<int>(mesh.vertices.size());
    if (pole[i]) {
      mesh.addVertex(pose * Eigen::Vector3d(0, 0, z));
      continue;
    }
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      mesh.addVertex(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
    }
  }
  auto vert = [&](size_t i, int s) { return pole[i] ? start[i] : start[i] + s % segments; };
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    if (pole[i] && pole[j]) continue;  // a segment along the axis sweeps no surface
    for (int s = 0; s < segments; ++s) {
      const int a = vert(i, s), b = vert(i, s + 1), c = vert(j, s + 1), d = vert(j, s);
      // The profile runs counter-clockwise in (r, z), so (i, s) -> (i, s + 1) -> (j, s + 1)
      // faces outwards.
      if (!pole[i] && !pole[j]) {
        mesh.addTriangle(a, b, c, id);
        mesh.addTriangle(a, c, d, id);
      } else if (pole[i]) {
        mesh.addTriangle(a, c, d, id);
      } else {
        mesh.addTriangle(a, b, d, id);
      }
    }
  }
}

std::vector<Eigen::Vector3d> arcPoints(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                       const Eigen::Vector3d& v, double radius, double a0,
                                       double a1, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    out.push_back(center + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return out;
}

}  // namespace fclass::synth
