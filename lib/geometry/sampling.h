// Directed points on surfaces: the object samples O_dp and the hand contact samples (SPEC §2).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "core/pose.h"
#include "geometry/mesh.h"

namespace graspsynth {

/// A position with a unit direction (the paper's directed point).
struct DirectedPoint {
  Eigen::Vector3d p{0, 0, 0};
  Eigen::Vector3d n{0, 0, 1};
};
using DirectedPoints = std::vector<DirectedPoint>;

/// Corrects a sample drawn on a tessellation to the exact surface (position and normal), e.g.
/// for primitives; may be empty.
using SurfaceProjector = std::function<void(DirectedPoint*)>;

/// Samples a surface at spacing s, roughly uniformly by area: random candidates (about 12 per s²,
/// area-weighted) are accepted in order unless an accepted sample lies within s with a normal
/// less than 60° away (so the two sides of a thin wall do not suppress each other). Normals are
/// the triangles' (outward for an outward-oriented mesh), or the projector's.
/// `existing` samples count as accepted already but are not returned; candidates for which
/// `reject` is true are skipped.
DirectedPoints SampleSurface(const Mesh& mesh, double spacing, Rng& rng, const SurfaceProjector& project = {},
                             const DirectedPoints& existing = {},
                             const std::function<bool(const DirectedPoint&)>& reject = {});

/// The object samples of the paper's Fig. 2: the surface, the convex hull (only where it is more
/// than 1 mm from the surface: over concavities and openings), and both together.
struct ObjectSamples {
  DirectedPoints surface;
  DirectedPoints hull;
  DirectedPoints combined;  ///< surface then hull: O_dp
};

/// The index of the sample nearest to p (position only; the lowest index on ties), -1 when empty.
/// Brute force: for occasional queries (contacts, ray hits), not the cost function's.
int NearestSample(const DirectedPoints& samples, const Eigen::Vector3d& p);

/// Samples the object's surface and its convex hull at `spacing`.
ObjectSamples SampleObject(const Mesh& surface, double spacing, Rng& rng, const SurfaceProjector& project = {});

}  // namespace graspsynth
