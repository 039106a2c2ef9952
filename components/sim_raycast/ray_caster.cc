#include "components/sim_raycast/ray_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "components/sim_raycast/dynamic_intersect.h"

namespace flisp::sim {

namespace {

// Rays go to Embree 16 at a time: a LiDAR column is a fan of nearly parallel
// rays, which Embree's packet traversal handles faster than single rays.
constexpr std::size_t kPacket = 16;
// Below this many packets a worker thread costs more than it saves.
constexpr std::size_t kMinPacketsPerWorker = 64;

void record_error(void* user, RTCError code, const char* text) {
  auto* message = static_cast<std::string*>(user);
  if (message->empty()) {
    *message = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
               (text != nullptr ? text : "(no text)");
  }
}

void check_mesh(const TriangleMesh& mesh) {
  if (mesh.surfaces.size() != mesh.triangles.size()) {
    throw std::invalid_argument("RayCaster: mesh has " + std::to_string(mesh.triangles.size()) +
                                " triangles but " + std::to_string(mesh.surfaces.size()) +
                                " surfaces (one per triangle expected)");
  }
  const int vertices = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    if (t.minCoeff() < 0 || t.maxCoeff() >= vertices) {
      throw std::invalid_argument("RayCaster: triangle " + std::to_string(i) +
                                  " indexes a vertex outside 0.." + std::to_string(vertices - 1));
    }
  }
}

}  // namespace

struct RayCaster::Impl {
  std::string error;  // first message of Embree's error callback
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Surface> surfaces;  // by Embree primID

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  void throw_if_failed(const char* what) const {
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE || !error.empty()) {
      throw std::runtime_error(std::string("RayCaster: ") + what + " failed: " + error);
    }
  }
};

RayCaster::RayCaster(const TriangleMesh& mesh, std::size_t threads)
    : impl_(std::make_unique<Impl>()), threads_(std::max<std::size_t>(1, threads)) {
  check_mesh(mesh);
  impl_->surfaces = mesh.surfaces;
  impl_->device = rtcNewDevice(nullptr);
  if (impl_->device == nullptr) {
    throw std::runtime_error("RayCaster: rtcNewDevice failed (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  }
  rtcSetDeviceErrorFunction(impl_->device, record_error, &impl_->error);

  impl_->scene = rtcNewScene(impl_->device);
  // Robust: rays along the lining's edges (a beam grazing the floor) must not
  // slip between two triangles sharing an edge.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  // The world is static: a slower, better tree pays back over every scan.
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  if (!mesh.triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.vertices.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        mesh.triangles.size()));
    impl_->throw_if_failed("allocating the mesh buffers");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.vertices[i][k];
    }
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  impl_->throw_if_failed("building the scene");
}

RayCaster::~RayCaster() = default;

void RayCaster::cast(const std::vector<Ray>& rays, float min_m, float max_m,
                     const DynamicScene& scene, std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  // Whole packets per worker, and no worker for fewer than kMinPacketsPerWorker.
  const std::size_t packets = (rays.size() + kPacket - 1) / kPacket;
  const std::size_t workers =
      std::clamp<std::size_t>(packets / kMinPacketsPerWorker, 1, threads_);
  const std::size_t packets_per_worker = (packets + workers - 1) / workers;
  std::vector<std::thread> helpers;
  helpers.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    const std::size_t begin = std::min(rays.size(), w * packets_per_worker * kPacket);
    const std::size_t end = std::min(rays.size(), (w + 1) * packets_per_worker * kPacket);
    helpers.emplace_back([&, begin, end] { cast_range(rays, begin, end, min_m, max_m, scene, hits); });
  }
  cast_range(rays, 0, std::min(rays.size(), packets_per_worker * kPacket), min_m, max_m, scene,
             hits);
  for (std::thread& helper : helpers) helper.join();
}

void RayCaster::cast_range(const std::vector<Ray>& rays, std::size_t begin, std::size_t end,
                           float min_m, float max_m, const DynamicScene& scene,
                           std::vector<RayHit>& hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Callers pass fans of neighbouring rays (a LiDAR's columns): coherent
  // traversal was 30-40 % faster than incoherent in `flisp bench sim`.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacket];

  for (std::size_t start = begin; start < end; start += kPacket) {
    const std::size_t count = std::min(kPacket, end - start);
    for (std::size_t i = 0; i < kPacket; ++i) {
      valid[i] = i < count ? -1 : 0;
      if (i >= count) continue;
      const Ray& ray = rays[start + i];
      packet.ray.org_x[i] = ray.origin.x();
      packet.ray.org_y[i] = ray.origin.y();
      packet.ray.org_z[i] = ray.origin.z();
      packet.ray.dir_x[i] = ray.direction.x();
      packet.ray.dir_y[i] = ray.direction.y();
      packet.ray.dir_z[i] = ray.direction.z();
      packet.ray.tnear[i] = min_m;
      packet.ray.tfar[i] = max_m;
      packet.ray.time[i] = 0.0f;
      packet.ray.mask[i] = 0xFFFFFFFFu;
      packet.ray.id[i] = static_cast<unsigned>(i);
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &context, &packet);

    for (std::size_t i = 0; i < count; ++i) {
      const Ray& ray = rays[start + i];
      RayHit& hit = hits[start + i];
      if (packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) {
        hit.distance_m = packet.ray.tfar[i];
        hit.surface = impl_->surfaces[packet.hit.primID[i]];
        Eigen::Vector3f normal(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
        normal.normalize();
        hit.normal = normal.dot(ray.direction) > 0.0f ? -normal : normal;
      } else {
        hit = RayHit{};
        hit.distance_m = max_m;  // bound for the moving bodies; reset below if none is nearer
      }
      intersect_scene(ray, scene, min_m, hit);
      if (hit.surface == Surface::kNone) hit.distance_m = std::numeric_limits<float>::infinity();
    }
  }
}

}  // namespace flisp::sim
