// Clearance maps (paper §IV-A, SPEC §3.1–3.2): for every object sample, how far a cylinder
// (CylCM) and a cone (ConCM) can grow along its outward normal before they meet the scene (the
// obstacles and the object itself). Computed once per scene with ray bundles; exact references
// by bisection with contact tests, for the tests.
#pragma once

#include <vector>

#include "geometry/sampling.h"
#include "params/params.h"
#include "world/world.h"

namespace graspsynth {

/// The maps over a sample set, index-aligned with it.
struct ClearanceMaps {
  std::vector<double> cylinder;  ///< CylCM, m, in [0, cylinder cap]
  std::vector<double> cone;      ///< ConCM, m, in [0, cone cap]
  std::vector<char> unsafe;      ///< point safety cost: 1 where ConCM < β
  double cylinder_seconds{0};
  double cone_seconds{0};
  long long rays{0};             ///< bundle rays cast for both maps (inside tests not counted)
};

/// The ray bundle of a cylinder of radius r: offsets in the disc (the axis first, then rings at
/// r·k/K, k = 1..K, each with ceil(2π r_k / spacing) rays), in the disc's own 2-D frame.
std::vector<Eigen::Vector2d> CylinderBundle(double radius, const ClearanceParams& params);
/// The cone's ray directions in its own frame (axis +z): the axis, then rings at θ = φ·k/K with
/// rays_per_ring · k / K rays (at least 6).
std::vector<Eigen::Vector3d> ConeBundle(const ClearanceParams& params);

/// CylCM of one sample: the smallest hit distance (from p) of the bundle's rays, cast along n
/// from p + ε·n + offset, capped at `cap`; 0 when the disc's centre or one of 8 points on its rim
/// lies inside a body (tested exactly), or a ray leaves a body (it started inside). `rays` counts
/// the bundle's rays (not the inside tests').
double CylinderClearance(const World& world, const DirectedPoint& sample, double cap, const std::vector<Eigen::Vector2d>& bundle,
                         const ClearanceParams& params, int* rays = nullptr);
/// ConCM of one sample: min over the cone's rays of t_i·cos θ_i (the tallest cone with no hit),
/// capped at `cap`; 0 when the apex p + ε·n is inside a body.
double ConeClearance(const World& world, const DirectedPoint& sample, double cap, const std::vector<Eigen::Vector3d>& bundle,
                     const ClearanceParams& params, int* rays = nullptr);

/// Both maps for every sample, split over `threads` threads by fixed chunks (each sample is
/// independent, so the result does not depend on the thread count). CylCM caps at l_max + the
/// cylinder's length, ConCM at l_max.
ClearanceMaps ComputeClearanceMaps(const World& world, const DirectedPoints& samples, double cylinder_radius,
                                   double cylinder_length, double l_max, const ClearanceParams& params, int threads = 1);

/// Exact references (slow): the longest cylinder of radius r on p + ε·n along n, and the tallest
/// cone of half-angle φ with its apex at p + ε·n, that penetrate no body of `query`'s world by
/// more than 1 µm, by bisection to 1e-6 m with contact tests. Build the world from surface meshes
/// (no convex pieces) for references on the surfaces the rays see.
double CylinderClearanceReference(ContactQuery& query, const DirectedPoint& sample, double radius, double cap, double offset);
double ConeClearanceReference(ContactQuery& query, const DirectedPoint& sample, double half_angle, double cap, double offset);

}  // namespace graspsynth
