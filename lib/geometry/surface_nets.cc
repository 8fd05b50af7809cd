#include "geometry/surface_nets.h"

#include <array>
#include <cmath>
#include <vector>

namespace graspsynth {

namespace {

Mesh MeshSdfOnGrid(const Sdf& sdf, const Eigen::AlignedBox3d& box, double cell, const Eigen::Vector3d& shift) {
  const Eigen::Vector3d origin = box.min() - Eigen::Vector3d::Constant(2 * cell) - shift;
  const Eigen::Vector3d extent = box.sizes() + Eigen::Vector3d::Constant(4 * cell);
  const Eigen::Vector3i n = (extent / cell).array().ceil().cast<int>() + 1;  // nodes per axis
  auto node_index = [&](int i, int j, int k) { return (static_cast<size_t>(k) * n.y() + j) * n.x() + i; };
  auto node_position = [&](int i, int j, int k) { return Eigen::Vector3d(origin + cell * Eigen::Vector3d(i, j, k)); };

  // Sample the function at every grid node.
  std::vector<double> value(static_cast<size_t>(n.x()) * n.y() * n.z());
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) value[node_index(i, j, k)] = sdf(node_position(i, j, k));
  auto inside = [&](int i, int j, int k) { return value[node_index(i, j, k)] < 0; };

  // One vertex per crossed cell: the mean of the edge crossings, then a few Newton steps onto the
  // zero set (each step bounded so the vertex stays near its cell).
  Mesh mesh;
  std::vector<int> cell_vertex(static_cast<size_t>(n.x()) * n.y() * n.z(), -1);
  static const int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                    {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const double h = 0.05 * cell;
  for (int k = 0; k + 1 < n.z(); ++k)
    for (int j = 0; j + 1 < n.y(); ++j)
      for (int i = 0; i + 1 < n.x(); ++i) {
        std::array<double, 8> v;
        std::array<Eigen::Vector3d, 8> p;
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) {
          const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          v[c] = value[node_index(ci, cj, ck)];
          p[c] = node_position(ci, cj, ck);
          inside_count += v[c] < 0;
        }
        if (inside_count == 0 || inside_count == 8) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int crossings = 0;
        for (const auto& e : kEdges) {
          if ((v[e[0]] < 0) == (v[e[1]] < 0)) continue;
          const double t = v[e[0]] / (v[e[0]] - v[e[1]]);
          sum += p[e[0]] + t * (p[e[1]] - p[e[0]]);
          ++crossings;
        }
        Eigen::Vector3d x = sum / crossings;
        const Eigen::Vector3d centre = p[0] + Eigen::Vector3d::Constant(0.5 * cell);
        for (int iteration = 0; iteration < 4; ++iteration) {
          const double f = sdf(x);
          Eigen::Vector3d g;
          for (int a = 0; a < 3; ++a) {
            Eigen::Vector3d dx = Eigen::Vector3d::Zero();
            dx[a] = h;
            g[a] = (sdf(x + dx) - sdf(x - dx)) / (2 * h);
          }
          if (g.squaredNorm() < 1e-12) break;
          Eigen::Vector3d next = x - f * g / g.squaredNorm();
          // Keep the vertex within one cell of its own cell's centre.
          next = next.cwiseMax(centre - Eigen::Vector3d::Constant(cell)).cwiseMin(centre + Eigen::Vector3d::Constant(cell));
          x = next;
        }
        cell_vertex[node_index(i, j, k)] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(x);
      }

  // One quad per crossed grid edge, around the edge, facing from inside to outside.
  auto emit = [&](const std::array<int, 4>& q, bool flip) {
    const Eigen::Vector3d& a = mesh.vertices[q[0]];
    const Eigen::Vector3d& b = mesh.vertices[q[1]];
    const Eigen::Vector3d& c = mesh.vertices[q[2]];
    const Eigen::Vector3d& d = mesh.vertices[q[3]];
    std::array<Eigen::Vector3i, 2> tris;
    if ((a - c).squaredNorm() <= (b - d).squaredNorm()) {
      tris = {Eigen::Vector3i(q[0], q[1], q[2]), Eigen::Vector3i(q[0], q[2], q[3])};
    } else {
      tris = {Eigen::Vector3i(q[0], q[1], q[3]), Eigen::Vector3i(q[1], q[2], q[3])};
    }
    for (Eigen::Vector3i t : tris) {
      if (flip) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  };
  auto cv = [&](int i, int j, int k) { return cell_vertex[node_index(i, j, k)]; };
  for (int k = 1; k + 1 < n.z(); ++k)
    for (int j = 1; j + 1 < n.y(); ++j)
      for (int i = 1; i + 1 < n.x(); ++i) {
        const bool here = inside(i, j, k);
        // Edge along +x from node (i, j, k).
        if (i + 1 < n.x() && here != inside(i + 1, j, k)) {
          emit({cv(i, j - 1, k - 1), cv(i, j, k - 1), cv(i, j, k), cv(i, j - 1, k)}, !here);
        }
        // Edge along +y.
        if (j + 1 < n.y() && here != inside(i, j + 1, k)) {
          emit({cv(i - 1, j, k - 1), cv(i - 1, j, k), cv(i, j, k), cv(i, j, k - 1)}, !here);
        }
        // Edge along +z.
        if (k + 1 < n.z() && here != inside(i, j, k + 1)) {
          emit({cv(i - 1, j - 1, k), cv(i, j - 1, k), cv(i, j, k), cv(i - 1, j, k)}, !here);
        }
      }
  return mesh;
}

}  // namespace

Mesh MeshSdf(const Sdf& sdf, const Eigen::AlignedBox3d& box, double cell) {
  // A cell with an ambiguous face can make the net non-manifold there; such configurations
  // depend on where the grid falls, so the grid is shifted (deterministically) until the net is
  // a closed manifold.
  Mesh mesh;
  for (int attempt = 0; attempt < 32; ++attempt) {
    const Eigen::Vector3d shift = cell * Eigen::Vector3d(std::fmod(0.37 * attempt, 1.0), std::fmod(0.61 * attempt, 1.0),
                                                         std::fmod(0.23 * attempt, 1.0));
    mesh = MeshSdfOnGrid(sdf, box, cell, shift);
    Mesh check = mesh;
    const MeshReport report = CleanMesh(&check);
    if (report.watertight()) break;
  }
  return mesh;
}

}  // namespace graspsynth
