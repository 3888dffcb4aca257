#include "engine/scanner/ray_caster.h"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fclass {

struct RayCaster::Impl {
  TriangleMesh mesh;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

[[noreturn]] void fail(RTCDevice device, const char* what) {
  const RTCError err = device != nullptr ? rtcGetDeviceError(device) : RTC_ERROR_UNKNOWN;
  throw std::runtime_error(std::string("embree: ") + what + " failed (error " +
                           std::to_string(static_cast<int>(err)) + ")");
}

// Möller–Trumbore in double precision; nullopt when the ray misses the triangle's plane
// or is parallel to it.
std::optional<double> intersectTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                        const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const Eigen::Vector3d s = o - a;
  const Eigen::Vector3d q = s.cross(e1);
  return e2.dot(q) / det;
}

}  // namespace

RayCaster::RayCaster(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.triangles.empty()) throw std::invalid_argument("RayCaster: mesh has no triangles");
  impl_->mesh = mesh;
  // One build thread: the scanner runs beside compilers and other scans on small machines,
  // and the structure is small.
  impl_->device = rtcNewDevice("threads=1");
  if (impl_->device == nullptr) fail(nullptr, "rtcNewDevice");
  impl_->scene = rtcNewScene(impl_->device);
  if (impl_->scene == nullptr) fail(impl_->device, "rtcNewScene");
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) fail(impl_->device, "rtcNewGeometry");
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                            RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                            mesh.triangles.size()));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    fail(impl_->device, "rtcSetNewGeometryBuffer");
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) ib[3 * t + k] = static_cast<unsigned>(mesh.triangles[t][k]);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) fail(impl_->device, "rtcCommitScene");
}

RayCaster::~RayCaster() = default;

const TriangleMesh& RayCaster::mesh() const { return impl_->mesh; }

std::optional<RayHit> RayCaster::cast(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double max_distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(direction.x());
  rh.ray.dir_y = static_cast<float>(direction.y());
  rh.ray.dir_z = static_cast<float>(direction.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isfinite(max_distance) ? static_cast<float>(max_distance)
                                            : std::numeric_limits<float>::infinity();
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  const TriangleMesh& m = impl_->mesh;
  const auto t = static_cast<size_t>(rh.hit.primID);
  const Eigen::Vector3i& tri = m.triangles[t];
  const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(tri[0])];
  const Eigen::Vector3d& b = m.vertices[static_cast<size_t>(tri[1])];
  const Eigen::Vector3d& c = m.vertices[static_cast<size_t>(tri[2])];
  RayHit hit;
  const std::optional<double> exact = intersectTriangle(origin, direction, a, b, c);
  // The double-precision distance replaces Embree's float one unless they disagree by more
  // than float rounding could explain (which would mean a numerically degenerate case).
  const double t_float = rh.ray.tfar;
  hit.distance =
      (exact && std::abs(*exact - t_float) <= 1e-4 * std::max(1.0, t_float)) ? *exact : t_float;
  if (hit.distance > max_distance) return std::nullopt;
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  hit.normal = len > 0.0 ? Eigen::Vector3d(n / len)
                         : Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  hit.triangle = static_cast<std::int32_t>(t);
  hit.part = m.triangle_parts[t];
  return hit;
}

}  // namespace fclass
