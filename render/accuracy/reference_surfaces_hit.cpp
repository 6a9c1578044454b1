// The ray tests against the analytic surfaces: closed forms for the quadrics and the cylinder, sphere
// tracing for the torus, marching and bisection for the height field.
#include <algorithm>
#include <cmath>

#include "reference_surfaces.hpp"
#include "reference_surfaces_detail.hpp"

namespace lightlab {
namespace {

using namespace surface_detail;

// The ray's parameter range inside the sphere of `radius` around the origin, or false.
bool clipToSphere(const glm::dvec3& o, const glm::dvec3& d, double radius, double& t0, double& t1) {
  const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  t0 = std::max(0.0, (-b - s) / a);
  t1 = (-b + s) / a;
  return t1 > t0;
}

std::optional<SurfaceHit> hitUnitSphere(const glm::dvec3& o, const glm::dvec3& d) {
  double t0 = 0, t1 = 0;
  if (!clipToSphere(o, d, 1.0, t0, t1)) return std::nullopt;
  const double t = t0 > 0.0 ? t0 : t1;
  const glm::dvec3 p = o + t * d;
  return SurfaceHit{t, p, glm::normalize(p)};
}

std::optional<SurfaceHit> hitCylinder(const glm::dvec3& origin, const glm::dvec3& dir) {
  const glm::dmat3 frame = cylinderFrame();
  const glm::dmat3 inv = glm::transpose(frame);
  const glm::dvec3 o = inv * origin, d = inv * dir;
  double best = 1e300;
  glm::dvec3 normal(0.0);
  const double a = d.x * d.x + d.y * d.y, b = o.x * d.x + o.y * d.y,
               c = o.x * o.x + o.y * o.y - kCylinderRadius * kCylinderRadius;
  if (a > 0.0 && b * b - a * c >= 0.0) {
    const double t = (-b - std::sqrt(b * b - a * c)) / a;
    const glm::dvec3 p = o + t * d;
    if (t > 0.0 && std::abs(p.z) <= kCylinderHalfHeight) {
      best = t;
      normal = glm::normalize(glm::dvec3(p.x, p.y, 0.0));
    }
  }
  for (double side : {-1.0, 1.0}) {
    if (d.z == 0.0) break;
    const double t = (side * kCylinderHalfHeight - o.z) / d.z;
    const glm::dvec3 p = o + t * d;
    if (t > 0.0 && t < best && p.x * p.x + p.y * p.y <= kCylinderRadius * kCylinderRadius &&
        d.z * side < 0.0) {
      best = t;
      normal = {0.0, 0.0, side};
    }
  }
  if (best == 1e300) return std::nullopt;
  return SurfaceHit{best, origin + best * dir, frame * normal};
}

double torusDistance(const glm::dvec3& p) {
  return glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.y)) - kTorusR, p.z)) - kTorusTube;
}

// Sphere tracing on the torus's exact distance function, which never steps past the surface.
std::optional<SurfaceHit> hitTorus(const glm::dvec3& o, const glm::dvec3& dir) {
  const glm::dvec3 d = glm::normalize(dir);
  double t = 0, t1 = 0;
  if (!clipToSphere(o, d, kTorusR + kTorusTube + 1e-6, t, t1)) return std::nullopt;
  for (int i = 0; i < 2000 && t <= t1; ++i) {
    const glm::dvec3 p = o + t * d;
    const double dist = torusDistance(p);
    if (dist < 1e-12) {
      const glm::dvec3 ringPoint = kTorusR * glm::normalize(glm::dvec3(p.x, p.y, 0.0));
      return SurfaceHit{t / glm::length(dir), p, glm::normalize(p - ringPoint)};
    }
    t += dist;
  }
  return std::nullopt;
}

// March the height above the surface along the ray inside the field's box, then bisect the crossing.
std::optional<SurfaceHit> hitHeightField(const glm::dvec3& o, const glm::dvec3& d) {
  double t0 = 0.0, t1 = 1e300;
  const glm::dvec3 lo(-1, -1, -0.5), hi(1, 1, 0.5);
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 >= t1) return std::nullopt;
  auto above = [&](double t) {
    const glm::dvec3 p = o + t * d;
    return p.z - heightF(p.x, p.y);
  };
  constexpr int kSteps = 128;  // the field is smooth: a crossing spans many steps away from grazing rays
  double prevT = t0, prev = above(t0);
  for (int i = 1; i <= kSteps; ++i) {
    const double t = t0 + (t1 - t0) * i / kSteps, h = above(t);
    if ((prev > 0.0) != (h > 0.0)) {
      double a = prevT, b = t;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (a + b);
        ((above(mid) > 0.0) == (prev > 0.0) ? a : b) = mid;
      }
      const glm::dvec3 p = o + 0.5 * (a + b) * d;
      return SurfaceHit{0.5 * (a + b), p, heightNormal(p.x, p.y)};
    }
    prevT = t;
    prev = h;
  }
  return std::nullopt;
}

}  // namespace

std::optional<SurfaceHit> intersectSurface(SurfaceKind kind, const glm::dvec3& origin,
                                           const glm::dvec3& dir) {
  switch (kind) {
    case SurfaceKind::UvSphere:
    case SurfaceKind::Icosphere:
      return hitUnitSphere(origin, dir);
    case SurfaceKind::Ellipsoid: {
      auto hit = hitUnitSphere(origin / kEllipsoidAxes, dir / kEllipsoidAxes);
      if (!hit) return hit;
      hit->point = origin + hit->t * dir;
      hit->normal = glm::normalize(hit->point / (kEllipsoidAxes * kEllipsoidAxes));
      return hit;
    }
    case SurfaceKind::Torus:
      return hitTorus(origin, dir);
    case SurfaceKind::HeightField:
      return hitHeightField(origin, dir);
    case SurfaceKind::Cylinder:
      return hitCylinder(origin, dir);
  }
  return std::nullopt;
}

}  // namespace lightlab
