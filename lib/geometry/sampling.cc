#include "geometry/sampling.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <unordered_map>

#include "geometry/convex_hull.h"

namespace graspsynth {
namespace {

// The hash of a grid cell (21 bits per axis), shared by the grids below.
uint64_t Key(const Eigen::Vector3i& c) {
  return (static_cast<uint64_t>(c.x() & 0x1fffff) << 42) | (static_cast<uint64_t>(c.y() & 0x1fffff) << 21) |
         static_cast<uint64_t>(c.z() & 0x1fffff);
}

// A hash grid of accepted samples with cell size = spacing.
class SampleGrid {
 public:
  explicit SampleGrid(double cell) : cell_(cell) {}

  void Insert(const DirectedPoint& point) { cells_[Key(Cell(point.p))].push_back(point); }

  // Whether an accepted sample lies within `radius` (<= cell) with a normal within 60°.
  bool Conflicts(const DirectedPoint& point, double radius) const {
    const Eigen::Vector3i c = Cell(point.p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const DirectedPoint& q : it->second) {
            if ((q.p - point.p).squaredNorm() < radius * radius && q.n.dot(point.n) > 0.5) return true;
          }
        }
    return false;
  }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  double cell_;
  std::unordered_map<uint64_t, std::vector<DirectedPoint>> cells_;
};

// The triangles of a mesh bucketed by a uniform grid, for "is the surface within r of p" (r at
// most the cell size).
class TriangleGrid {
 public:
  TriangleGrid(const Mesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      Eigen::AlignedBox3d box;
      for (int k = 0; k < 3; ++k) box.extend(mesh.vertices[mesh.triangles[t][k]]);
      const Eigen::Vector3i lo = Cell(box.min()), hi = Cell(box.max());
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int z = lo.z(); z <= hi.z(); ++z) cells_[Key({x, y, z})].push_back(static_cast<int>(t));
    }
  }

  bool WithinDistance(const Eigen::Vector3d& p, double radius) const {
    const Eigen::Vector3i c = Cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int t : it->second) {
            const Eigen::Vector3i& f = mesh_.triangles[t];
            const Eigen::Vector3d q =
                ClosestPointOnTriangle(p, mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]]);
            if ((q - p).squaredNorm() <= radius * radius) return true;
          }
        }
    return false;
  }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  const Mesh& mesh_;
  double cell_;
  std::unordered_map<uint64_t, std::vector<int>> cells_;
};

}  // namespace

DirectedPoints SampleSurface(const Mesh& mesh, double spacing, Rng& rng, const SurfaceProjector& project,
                             const DirectedPoints& existing, const std::function<bool(const DirectedPoint&)>& reject) {
  // Cumulative areas for area-weighted triangle choice.
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    total += mesh.TriangleArea(t);
    cumulative[t] = total;
  }
  if (total <= 0) return {};
  const size_t candidates = static_cast<size_t>(std::ceil(12.0 * total / (spacing * spacing))) + 16;

  SampleGrid grid(spacing);
  for (const DirectedPoint& e : existing) grid.Insert(e);
  DirectedPoints accepted;
  for (size_t i = 0; i < candidates; ++i) {
    const double target = rng.Uniform() * total;
    const size_t t = std::min(mesh.triangles.size() - 1,
                              static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), target) -
                                                  cumulative.begin()));
    // Uniform point in the triangle (square-root parametrisation).
    const double r1 = std::sqrt(rng.Uniform()), r2 = rng.Uniform();
    const Eigen::Vector3i& f = mesh.triangles[t];
    DirectedPoint point;
    point.p = (1 - r1) * mesh.vertices[f[0]] + r1 * (1 - r2) * mesh.vertices[f[1]] + r1 * r2 * mesh.vertices[f[2]];
    point.n = mesh.TriangleNormal(t);
    if (project) project(&point);
    if (grid.Conflicts(point, spacing)) continue;
    if (reject && reject(point)) continue;
    grid.Insert(point);
    accepted.push_back(point);
  }
  return accepted;
}

int NearestSample(const DirectedPoints& samples, const Eigen::Vector3d& p) {
  int best = -1;
  double best_sq = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < samples.size(); ++k) {
    const double sq = (samples[k].p - p).squaredNorm();
    if (sq < best_sq) {
      best_sq = sq;
      best = static_cast<int>(k);
    }
  }
  return best;
}

ObjectSamples SampleObject(const Mesh& surface, double spacing, Rng& rng, const SurfaceProjector& project) {
  ObjectSamples samples;
  samples.surface = SampleSurface(surface, spacing, rng, project);
  // Hull samples only where the hull leaves the surface (over concavities and openings): a hull
  // point within kOnSurface of the surface is the surface, which its own samples cover.
  const double kOnSurface = 0.001;
  const Mesh hull = ConvexHull(surface.vertices);
  const TriangleGrid near_surface(surface, std::max(spacing, kOnSurface));
  samples.hull = SampleSurface(hull, spacing, rng, {}, samples.surface,
                               [&](const DirectedPoint& p) { return near_surface.WithinDistance(p.p, kOnSurface); });
  samples.combined = samples.surface;
  samples.combined.insert(samples.combined.end(), samples.hull.begin(), samples.hull.end());
  return samples;
}

}  // namespace graspsynth
