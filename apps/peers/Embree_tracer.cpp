// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "Embree_tracer.h"

#include <stdexcept>

#ifdef STAIRCAST_HAVE_EMBREE
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <limits>
#include <vector>

namespace staircast_peers {

struct Embree_tracer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::atomic<long long> bytes{0};
  std::vector<std::array<float, 4>> boxes;  // xmin, ymin, xmax, ymax per rectangle (Geometry::boxes)
  ~Impl()
  {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
  static bool monitor(void* self, ssize_t bytes, bool)
  {
    static_cast<Impl*>(self)->bytes += bytes;
    return true;
  }
  static void bounds(const RTCBoundsFunctionArguments* a)
  {
    const auto& b = static_cast<const Impl*>(a->geometryUserPtr)->boxes[a->primID];
    *a->bounds_o = RTCBounds{b[0], b[1], -1.0f, 0.0f, b[2], b[3], 1.0f, 0.0f};
  }
  // The slab test of one box against one ray (rtcIntersect1: N = 1), t clamped to tnear = 0 inside.
  static void intersect(const RTCIntersectFunctionNArguments* a)
  {
    if (!a->valid[0]) return;
    const auto& b = static_cast<const Impl*>(a->geometryUserPtr)->boxes[a->primID];
    RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(a->rayhit);
    RTCRay& ray = rh->ray;
    const float inv_x = 1.0f / ray.dir_x, inv_y = 1.0f / ray.dir_y;
    float t0 = ray.tnear, t1 = ray.tfar;
    if (ray.dir_x != 0.0f) {
      const float u = (b[0] - ray.org_x) * inv_x, v = (b[2] - ray.org_x) * inv_x;
      t0 = std::max(t0, std::min(u, v));
      t1 = std::min(t1, std::max(u, v));
    } else if (ray.org_x < b[0] || ray.org_x > b[2]) {
      return;
    }
    if (ray.dir_y != 0.0f) {
      const float u = (b[1] - ray.org_y) * inv_y, v = (b[3] - ray.org_y) * inv_y;
      t0 = std::max(t0, std::min(u, v));
      t1 = std::min(t1, std::max(u, v));
    } else if (ray.org_y < b[1] || ray.org_y > b[3]) {
      return;
    }
    if (!(t0 <= t1) || !(t0 < ray.tfar)) return;
    ray.tfar = t0;
    rh->hit.u = rh->hit.v = 0.0f;
    rh->hit.Ng_x = rh->hit.Ng_y = 0.0f;
    rh->hit.Ng_z = 1.0f;
    rh->hit.primID = a->primID;
    rh->hit.geomID = a->geomID;
    rh->hit.instID[0] = a->context->instID[0];
  }
};

bool Embree_tracer::available() { return true; }

namespace {

// Each rectangle's four sides as quads standing in z = 0, from z = -1 to z = 1.
void add_quads(RTCGeometry geometry, const staircast::Scene_2<double>& scene)
{
  const std::size_t n = scene.size();
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8 * n));
  auto* q = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 4 * n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& r = scene.rectangle(i);
    const float xs[4] = {float(r.xmin), float(r.xmax), float(r.xmax), float(r.xmin)};
    const float ys[4] = {float(r.ymin), float(r.ymin), float(r.ymax), float(r.ymax)};
    for (int c = 0; c < 4; ++c)
      for (int level = 0; level < 2; ++level) {
        float* p = v + 3 * (8 * i + 2 * c + level);
        p[0] = xs[c];
        p[1] = ys[c];
        p[2] = level ? 1.0f : -1.0f;
      }
    for (unsigned side = 0; side < 4; ++side) {  // corner c to corner c + 1, both levels
      const unsigned a = static_cast<unsigned>(8 * i + 2 * side), b = static_cast<unsigned>(8 * i + 2 * ((side + 1) % 4));
      unsigned* quad = q + 4 * (4 * i + side);
      quad[0] = a;
      quad[1] = b;
      quad[2] = b + 1;
      quad[3] = a + 1;
    }
  }
}

}  // namespace

Embree_tracer::Embree_tracer(const staircast::Scene_2<double>& scene, Geometry kind) : impl_(std::make_unique<Impl>()), per_rectangle_(kind == Geometry::quads ? 4 : 1)
{
  // One build thread, like every other method in the report's single-thread tables.
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw std::runtime_error("embree: rtcNewDevice failed");
  rtcSetDeviceMemoryMonitorFunction(impl_->device, &Impl::monitor, impl_.get());
  impl_->scene = rtcNewScene(impl_->device);
  const std::size_t n = scene.size();
  RTCGeometry geometry;
  if (kind == Geometry::boxes) {
    impl_->boxes.reserve(n);
    for (const auto& r : scene.rectangles()) impl_->boxes.push_back({float(r.xmin), float(r.ymin), float(r.xmax), float(r.ymax)});
    geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(n));
    rtcSetGeometryUserData(geometry, impl_.get());
    rtcSetGeometryBoundsFunction(geometry, &Impl::bounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, &Impl::intersect);
  } else {
    geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_QUAD);
    add_quads(geometry, scene);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
}

Embree_tracer::~Embree_tracer() = default;

std::size_t Embree_tracer::bytes() const { return static_cast<std::size_t>(std::max(0LL, impl_->bytes.load())); }

Peer_hit Embree_tracer::first_hit(const staircast::Query_ray_2<double>& ray) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = float(ray.ox);
  rh.ray.org_y = float(ray.oy);
  rh.ray.org_z = 0.0f;
  rh.ray.dir_x = float(ray.dx);
  rh.ray.dir_y = float(ray.dy);
  rh.ray.dir_z = 0.0f;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = ~0u;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {rh.hit.primID / per_rectangle_, double(rh.ray.tfar)};
}

}  // namespace staircast_peers

#else  // built without Embree

namespace staircast_peers {
struct Embree_tracer::Impl {};
bool Embree_tracer::available() { return false; }
Embree_tracer::Embree_tracer(const staircast::Scene_2<double>&, Geometry) { throw std::runtime_error("staircast was built without Embree"); }
Embree_tracer::~Embree_tracer() = default;
std::size_t Embree_tracer::bytes() const { return 0; }
Peer_hit Embree_tracer::first_hit(const staircast::Query_ray_2<double>&) const { return {}; }
}  // namespace staircast_peers

#endif
