#include "clearance/clearance.h"

#include "core/parallel.h"

#include <chrono>
#include <cmath>

#include "core/pose.h"

namespace graspsynth {

std::vector<Eigen::Vector2d> CylinderBundle(double radius, const ClearanceParams& params) {
  std::vector<Eigen::Vector2d> offsets{{0, 0}};
  const int rings = params.cylinder_rings;
  for (int k = 1; k <= rings; ++k) {
    const double r = radius * k / rings;
    const int count = std::max(6, static_cast<int>(std::ceil(2 * M_PI * r / params.cylinder_ray_spacing)));
    // Alternate rings are rotated by half a step so that rays do not line up radially.
    const double phase = (k % 2) * M_PI / count;
    for (int i = 0; i < count; ++i) {
      const double a = phase + 2 * M_PI * i / count;
      offsets.emplace_back(r * std::cos(a), r * std::sin(a));
    }
  }
  return offsets;
}

std::vector<Eigen::Vector3d> ConeBundle(const ClearanceParams& params) {
  std::vector<Eigen::Vector3d> directions{Eigen::Vector3d::UnitZ()};
  const int rings = params.cone_rings;
  for (int k = 1; k <= rings; ++k) {
    const double theta = params.cone_half_angle * k / rings;
    const int count = std::max(6, params.cone_rays_per_ring * k / rings);
    const double phase = (k % 2) * M_PI / count;
    for (int i = 0; i < count; ++i) {
      const double a = phase + 2 * M_PI * i / count;
      directions.emplace_back(std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a), std::cos(theta));
    }
  }
  return directions;
}

double CylinderClearance(const World& world, const DirectedPoint& sample, double cap, const std::vector<Eigen::Vector2d>& bundle,
                         const ClearanceParams& params, int* rays) {
  const Eigen::Matrix3d R = RotationZTo(sample.n);
  const Eigen::Vector3d base = sample.p + params.ray_offset * sample.n;
  // The base disc must be free: its centre and eight points of its rim are tested exactly (a
  // ray from inside a large body may not leave it within reach).
  const double rim = bundle.empty() ? 0.0 : bundle.back().norm();
  for (int k = -1; k < 8; ++k) {
    const double a = 2 * M_PI * k / 8;
    const Eigen::Vector3d q = k < 0 ? base : Eigen::Vector3d(base + rim * (std::cos(a) * R.col(0) + std::sin(a) * R.col(1)));
    if (world.IsInside(q)) return 0;
  }
  double best = cap;
  int cast = 0;
  for (const Eigen::Vector2d& o : bundle) {
    // Each ray needs to look only as far as the best so far.
    const Eigen::Vector3d from = base + R.col(0) * o.x() + R.col(1) * o.y();
    const double reach = best - params.ray_offset;
    if (reach <= 0) break;
    const RayHit hit = world.CastRay(from, sample.n, reach);
    ++cast;
    if (!hit.hit) continue;
    if (hit.from_inside) {
      best = 0;
      break;
    }
    best = std::min(best, params.ray_offset + hit.distance);
  }
  if (rays) *rays += cast;
  return best;
}

double ConeClearance(const World& world, const DirectedPoint& sample, double cap, const std::vector<Eigen::Vector3d>& bundle,
                     const ClearanceParams& params, int* rays) {
  const Eigen::Matrix3d R = RotationZTo(sample.n);
  const Eigen::Vector3d apex = sample.p + params.ray_offset * sample.n;
  if (world.IsInside(apex)) return 0;
  double best = cap;
  int cast = 0;
  for (const Eigen::Vector3d& u : bundle) {
    const double cos_theta = u.z();
    // A hit at t counts as height ε + t·cos θ; beyond t = (best − ε) / cos θ it cannot lower best.
    const double reach = (best - params.ray_offset) / cos_theta;
    if (reach <= 0) break;
    const RayHit hit = world.CastRay(apex, R * u, reach);
    ++cast;
    if (!hit.hit) continue;
    if (hit.from_inside) {
      best = 0;
      break;
    }
    best = std::min(best, params.ray_offset + hit.distance * cos_theta);
  }
  if (rays) *rays += cast;
  return best;
}

ClearanceMaps ComputeClearanceMaps(const World& world, const DirectedPoints& samples, double cylinder_radius,
                                   double cylinder_length, double l_max, const ClearanceParams& params, int threads) {
  ClearanceMaps maps;
  const size_t n = samples.size();
  maps.cylinder.assign(n, 0);
  maps.cone.assign(n, 0);
  maps.unsafe.assign(n, 0);
  const std::vector<Eigen::Vector2d> disc = CylinderBundle(cylinder_radius, params);
  const std::vector<Eigen::Vector3d> cone = ConeBundle(params);
  threads = std::max(1, threads);
  std::vector<long long> rays(threads, 0);

  // Fixed chunks per thread: sample i is always computed the same way, whoever computes it.
  auto run = [&](auto&& per_sample) {
    RunWorkers(threads, [&](int t) {
      for (size_t i = t; i < n; i += threads) per_sample(i, t);
    });
  };
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  run([&](size_t i, int t) {
    int cast = 0;
    maps.cylinder[i] = CylinderClearance(world, samples[i], l_max + cylinder_length, disc, params, &cast);
    rays[t] += cast;
  });
  maps.cylinder_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  start = Clock::now();
  run([&](size_t i, int t) {
    int cast = 0;
    maps.cone[i] = ConeClearance(world, samples[i], l_max, cone, params, &cast);
    maps.unsafe[i] = maps.cone[i] < params.safety_threshold;
    rays[t] += cast;
  });
  maps.cone_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (long long r : rays) maps.rays += r;
  return maps;
}

namespace {

// The largest x in [0, cap] with collides(x) false, assuming monotonicity, to 1e-6.
template <typename Collides>
double Bisect(double cap, Collides collides) {
  if (!collides(cap)) return cap;
  double lo = 0, hi = cap;
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (collides(mid) ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace

double CylinderClearanceReference(ContactQuery& query, const DirectedPoint& sample, double radius, double cap, double offset) {
  const Eigen::Matrix3d R = RotationZTo(sample.n);
  return Bisect(cap, [&](double length) {
    const double l = std::max(length - offset, 1e-6);
    CollisionGeometry g;
    g.primitives.push_back({Primitive::Cylinder(radius, l), Eigen::Isometry3d::Identity()});
    const CollisionShape shape(g);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = sample.p + (offset + 0.5 * l) * sample.n;
    return query.MaxPenetration(shape, X, BodyFilter::kAll) > 1e-6;
  });
}

double ConeClearanceReference(ContactQuery& query, const DirectedPoint& sample, double half_angle, double cap, double offset) {
  const Eigen::Matrix3d R = RotationZTo(-sample.n);  // the primitive cone's apex is at +z
  return Bisect(cap, [&](double height) {
    const double h = std::max(height - offset, 1e-6);
    CollisionGeometry g;
    g.primitives.push_back({Primitive::Cone(h * std::tan(half_angle), h), Eigen::Isometry3d::Identity()});
    const CollisionShape shape(g);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = sample.p + (offset + 0.5 * h) * sample.n;
    return query.MaxPenetration(shape, X, BodyFilter::kAll) > 1e-6;
  });
}

}  // namespace graspsynth
