#include "geometry/primitive.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace graspsynth {

Primitive Primitive::Box(const Eigen::Vector3d& size) {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.size = size;
  return p;
}

Primitive Primitive::Cylinder(double radius, double length) {
  Primitive p;
  p.type = PrimitiveType::kCylinder;
  p.radius = radius;
  p.length = length;
  return p;
}

Primitive Primitive::Sphere(double radius) {
  Primitive p;
  p.type = PrimitiveType::kSphere;
  p.radius = radius;
  return p;
}

Primitive Primitive::Capsule(double radius, double length) {
  Primitive p = Cylinder(radius, length);
  p.type = PrimitiveType::kCapsule;
  return p;
}

Primitive Primitive::Cone(double radius, double length) {
  Primitive p = Cylinder(radius, length);
  p.type = PrimitiveType::kCone;
  return p;
}

std::string Primitive::TypeName() const {
  switch (type) {
    case PrimitiveType::kBox: return "box";
    case PrimitiveType::kCylinder: return "cylinder";
    case PrimitiveType::kSphere: return "sphere";
    case PrimitiveType::kCapsule: return "capsule";
    case PrimitiveType::kCone: return "cone";
  }
  return "?";
}

std::optional<PrimitiveType> PrimitiveTypeFromName(const std::string& name) {
  if (name == "box") return PrimitiveType::kBox;
  if (name == "cylinder") return PrimitiveType::kCylinder;
  if (name == "sphere") return PrimitiveType::kSphere;
  if (name == "capsule") return PrimitiveType::kCapsule;
  if (name == "cone") return PrimitiveType::kCone;
  return std::nullopt;
}

bool Primitive::Contains(const Eigen::Vector3d& p) const {
  const double rho = std::hypot(p.x(), p.y());
  const double h = 0.5 * length;
  switch (type) {
    case PrimitiveType::kBox:
      return (p.cwiseAbs() - 0.5 * size).maxCoeff() <= 0;
    case PrimitiveType::kCylinder:
      return rho <= radius && std::abs(p.z()) <= h;
    case PrimitiveType::kSphere:
      return p.norm() <= radius;
    case PrimitiveType::kCapsule:
      return (p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -h, h))).norm() <= radius;
    case PrimitiveType::kCone:
      return std::abs(p.z()) <= h && rho <= radius * (h - p.z()) / length;
  }
  return false;
}

namespace {

// Closest point to q on the 2-D segment ab, with the parameter.
Eigen::Vector2d ClosestOnSegment2(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

void Primitive::ProjectToSurface(const Eigen::Vector3d& p, Eigen::Vector3d* surface, Eigen::Vector3d* normal) const {
  const double h = 0.5 * length;
  const double rho = std::hypot(p.x(), p.y());
  // Radial unit vector in the xy-plane (x when p is on the axis).
  const Eigen::Vector3d radial = rho > 1e-15 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0) : Eigen::Vector3d::UnitX();
  switch (type) {
    case PrimitiveType::kBox: {
      const Eigen::Vector3d half = 0.5 * size;
      const Eigen::Vector3d clamped = p.cwiseMax(-half).cwiseMin(half);
      // A point inside, on the surface, or outside by no more than rounding (a tessellated or
      // sampled face point) goes to its nearest face with that face's normal; a normal from
      // p − clamped would be zero there.
      if (Contains(p) || (p - clamped).norm() <= 1e-12) {
        // Push to the nearest face.
        int axis = 0;
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
          const double gap = std::abs(half[k] - std::abs(p[k]));
          if (gap < best) {
            best = gap;
            axis = k;
          }
        }
        *surface = clamped;
        (*surface)[axis] = std::copysign(half[axis], p[axis]);
        *normal = Eigen::Vector3d::Zero();
        (*normal)[axis] = std::copysign(1.0, p[axis]);
      } else {
        *surface = clamped;
        *normal = (p - clamped).normalized();
      }
      return;
    }
    case PrimitiveType::kSphere: {
      const Eigen::Vector3d n = p.norm() > 1e-15 ? Eigen::Vector3d(p.normalized()) : Eigen::Vector3d::UnitZ();
      *surface = radius * n;
      *normal = n;
      return;
    }
    case PrimitiveType::kCapsule: {
      const Eigen::Vector3d c(0, 0, std::clamp(p.z(), -h, h));
      const Eigen::Vector3d d = p - c;
      const Eigen::Vector3d n = d.norm() > 1e-15 ? Eigen::Vector3d(d.normalized()) : radial;
      *surface = c + radius * n;
      *normal = n;
      return;
    }
    case PrimitiveType::kCylinder:
    case PrimitiveType::kCone: {
      // Work in the (rho, z) half-plane: the outline is a polyline; take its closest segment.
      std::vector<Eigen::Vector2d> outline;
      if (type == PrimitiveType::kCylinder) {
        outline = {{0, -h}, {radius, -h}, {radius, h}, {0, h}};
      } else {
        outline = {{0, -h}, {radius, -h}, {0, h}};
      }
      const Eigen::Vector2d q(rho, p.z());
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector2d best_point, best_normal;
      for (size_t i = 0; i + 1 < outline.size(); ++i) {
        const Eigen::Vector2d c = ClosestOnSegment2(q, outline[i], outline[i + 1]);
        const double dist = (q - c).norm();
        if (dist < best) {
          best = dist;
          best_point = c;
          const Eigen::Vector2d e = outline[i + 1] - outline[i];
          best_normal = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for this winding
        }
      }
      *surface = best_point.x() * radial + Eigen::Vector3d(0, 0, best_point.y());
      *normal = best_normal.x() * radial + Eigen::Vector3d(0, 0, best_normal.y());
      return;
    }
  }
}

namespace {

// Smallest root t >= 0 of a t² + 2 b t + c = 0 passing `accept`, or +inf.
template <typename Accept>
double SmallestRoot(double a, double b, double c, Accept accept) {
  double best = std::numeric_limits<double>::infinity();
  if (std::abs(a) < 1e-300) {
    if (std::abs(b) > 1e-300) {
      const double t = -c / (2 * b);
      if (t >= 0 && accept(t)) best = t;
    }
    return best;
  }
  const double disc = b * b - a * c;
  if (disc < 0) return best;
  const double s = std::sqrt(disc);
  for (double t : {(-b - s) / a, (-b + s) / a}) {
    if (t >= 0 && t < best && accept(t)) best = t;
  }
  return best;
}

// Smallest t >= 0 where the ray meets the plane z = z0 inside the disc of radius r.
double DiscHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double z0, double r) {
  if (std::abs(d.z()) < 1e-300) return std::numeric_limits<double>::infinity();
  const double t = (z0 - o.z()) / d.z();
  if (t < 0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q = o + t * d;
  return q.x() * q.x() + q.y() * q.y() <= r * r ? t : std::numeric_limits<double>::infinity();
}

// Smallest t >= 0 where the ray meets the sphere (centre c, radius r) with z on the given side.
double SphereHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r,
                 const std::function<bool(double)>& keep_z) {
  const Eigen::Vector3d m = o - c;
  return SmallestRoot(d.squaredNorm(), m.dot(d), m.squaredNorm() - r * r, [&](double t) { return keep_z((o + t * d).z()); });
}

}  // namespace

double Primitive::RayIntersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  const double inf = std::numeric_limits<double>::infinity();
  const double h = 0.5 * length;
  double t = inf;
  switch (type) {
    case PrimitiveType::kBox: {
      // Slabs: entry = max of the near planes, exit = min of the far planes.
      const Eigen::Vector3d half = 0.5 * size;
      double t0 = -inf, t1 = inf;
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-300) {
          if (std::abs(o[a]) > half[a]) return -1;
          continue;
        }
        double ta = (-half[a] - o[a]) / d[a], tb = (half[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 > t1 || t1 < 0) return -1;
      t = t0 >= 0 ? t0 : t1;
      break;
    }
    case PrimitiveType::kSphere:
      t = SphereHit(o, d, Eigen::Vector3d::Zero(), radius, [](double) { return true; });
      break;
    case PrimitiveType::kCylinder:
    case PrimitiveType::kCapsule: {
      // The side (x² + y² = r², |z| <= h), then the caps (discs or hemispheres).
      t = SmallestRoot(d.x() * d.x() + d.y() * d.y(), o.x() * d.x() + o.y() * d.y(),
                       o.x() * o.x() + o.y() * o.y() - radius * radius,
                       [&](double s) { return std::abs(o.z() + s * d.z()) <= h; });
      if (type == PrimitiveType::kCylinder) {
        t = std::min({t, DiscHit(o, d, -h, radius), DiscHit(o, d, h, radius)});
      } else {
        t = std::min(t, SphereHit(o, d, {0, 0, h}, radius, [h](double z) { return z >= h; }));
        t = std::min(t, SphereHit(o, d, {0, 0, -h}, radius, [h](double z) { return z <= -h; }));
      }
      break;
    }
    case PrimitiveType::kCone: {
      // Apex at z = h; radius at height z is k (h - z) with k = r / length, for |z| <= h.
      const double k = radius / length;
      const double k2 = k * k;
      const double w = h - o.z();
      t = SmallestRoot(d.x() * d.x() + d.y() * d.y() - k2 * d.z() * d.z(), o.x() * d.x() + o.y() * d.y() + k2 * w * d.z(),
                       o.x() * o.x() + o.y() * o.y() - k2 * w * w,
                       [&](double s) { return std::abs(o.z() + s * d.z()) <= h; });
      t = std::min(t, DiscHit(o, d, -h, radius));
      break;
    }
  }
  return std::isfinite(t) ? t : -1;
}

double Primitive::BoundingRadius() const {
  switch (type) {
    case PrimitiveType::kBox: return 0.5 * size.norm();
    case PrimitiveType::kSphere: return radius;
    case PrimitiveType::kCapsule: return 0.5 * length + radius;
    case PrimitiveType::kCylinder:
    case PrimitiveType::kCone: return std::hypot(radius, 0.5 * length);
  }
  return 0;
}

namespace {

int Segments(double radius, double max_edge) {
  return std::max(16, static_cast<int>(std::ceil(2 * M_PI * radius / max_edge)));
}

// A closed surface of revolution about z from a profile (rho, z) running from the bottom pole
// (rho = 0) to the top pole (rho = 0); counter-clockwise seen from outside.
Mesh Revolve(const std::vector<Eigen::Vector2d>& profile, int segments) {
  Mesh mesh;
  const int n = static_cast<int>(profile.size());
  // Bottom pole, rings, top pole.
  mesh.vertices.emplace_back(0, 0, profile.front().y());
  for (int i = 1; i < n - 1; ++i) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      mesh.vertices.emplace_back(profile[i].x() * std::cos(a), profile[i].x() * std::sin(a), profile[i].y());
    }
  }
  mesh.vertices.emplace_back(0, 0, profile.back().y());
  const int top = static_cast<int>(mesh.vertices.size()) - 1;
  auto ring = [&](int i, int s) { return 1 + (i - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(0, ring(1, s + 1), ring(1, s));
  for (int i = 1; i + 2 < n; ++i) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.emplace_back(ring(i, s), ring(i, s + 1), ring(i + 1, s + 1));
      mesh.triangles.emplace_back(ring(i, s), ring(i + 1, s + 1), ring(i + 1, s));
    }
  }
  for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(ring(n - 2, s), ring(n - 2, s + 1), top);
  return mesh;
}

}  // namespace

Mesh Tessellate(const Primitive& p, double max_edge) {
  const double h = 0.5 * p.length;
  switch (p.type) {
    case PrimitiveType::kBox: {
      Mesh mesh;
      const Eigen::Vector3d half = 0.5 * p.size;
      for (int i = 0; i < 8; ++i) {
        mesh.vertices.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
      }
      const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& q : quads) {
        mesh.triangles.emplace_back(q[0], q[1], q[2]);
        mesh.triangles.emplace_back(q[0], q[2], q[3]);
      }
      return mesh;
    }
    case PrimitiveType::kSphere:
    case PrimitiveType::kCapsule: {
      // Latitude rings; a capsule is a sphere split at its equator.
      const int segments = Segments(p.radius, max_edge);
      const int half_rings = std::max(4, segments / 4);
      std::vector<Eigen::Vector2d> profile;
      for (int i = 0; i <= 2 * half_rings; ++i) {
        const double phi = -M_PI / 2 + M_PI * i / (2 * half_rings);
        const double shift = p.type == PrimitiveType::kCapsule ? (i < half_rings ? -h : (i > half_rings ? h : 0)) : 0;
        if (p.type == PrimitiveType::kCapsule && i == half_rings) {
          profile.emplace_back(p.radius, -h);
          const int straight = std::max(1, static_cast<int>(std::ceil(p.length / max_edge)));
          for (int k = 1; k <= straight; ++k) profile.emplace_back(p.radius, -h + p.length * k / straight);
          continue;
        }
        profile.emplace_back(p.radius * std::cos(phi), p.radius * std::sin(phi) + shift);
      }
      profile.front().x() = 0;
      profile.back().x() = 0;
      return Revolve(profile, segments);
    }
    case PrimitiveType::kCylinder: {
      const int segments = Segments(p.radius, max_edge);
      const int straight = std::max(1, static_cast<int>(std::ceil(p.length / max_edge)));
      std::vector<Eigen::Vector2d> profile{{0, -h}};
      const int cap = std::max(1, static_cast<int>(std::ceil(p.radius / max_edge)));
      for (int k = 1; k <= cap; ++k) profile.emplace_back(p.radius * k / cap, -h);
      for (int k = 1; k <= straight; ++k) profile.emplace_back(p.radius, -h + p.length * k / straight);
      for (int k = cap - 1; k >= 1; --k) profile.emplace_back(p.radius * k / cap, h);
      profile.emplace_back(0, h);
      return Revolve(profile, segments);
    }
    case PrimitiveType::kCone: {
      const int segments = Segments(p.radius, max_edge);
      std::vector<Eigen::Vector2d> profile{{0, -h}};
      const int cap = std::max(1, static_cast<int>(std::ceil(p.radius / max_edge)));
      for (int k = 1; k <= cap; ++k) profile.emplace_back(p.radius * k / cap, -h);
      const int slant = std::max(1, static_cast<int>(std::ceil(std::hypot(p.radius, p.length) / max_edge)));
      for (int k = 1; k < slant; ++k) {
        const double t = static_cast<double>(k) / slant;
        profile.emplace_back(p.radius * (1 - t), -h + p.length * t);
      }
      profile.emplace_back(0, h);
      return Revolve(profile, segments);
    }
  }
  return {};
}

}  // namespace graspsynth
