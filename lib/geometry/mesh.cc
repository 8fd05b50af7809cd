#include "geometry/mesh.h"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace graspsynth {

Eigen::Vector3d Mesh::TriangleNormal(size_t t) const {
  const Eigen::Vector3i& f = triangles[t];
  const Eigen::Vector3d c = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double norm = c.norm();
  return norm > 0 ? Eigen::Vector3d(c / norm) : Eigen::Vector3d::Zero();
}

double Mesh::TriangleArea(size_t t) const {
  const Eigen::Vector3i& f = triangles[t];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

double Mesh::Area() const {
  double area = 0;
  for (size_t t = 0; t < triangles.size(); ++t) area += TriangleArea(t);
  return area;
}

double Mesh::SignedVolume() const {
  double volume = 0;
  for (const Eigen::Vector3i& f : triangles) {
    volume += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]])) / 6.0;
  }
  return volume;
}

Eigen::AlignedBox3d Mesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : vertices) box.extend(v);
  return box;
}

void Mesh::Transform(const Eigen::Isometry3d& X) {
  for (Eigen::Vector3d& v : vertices) v = X * v;
}

void Mesh::Append(const Mesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Eigen::Vector3i& f : other.triangles) triangles.push_back(f + Eigen::Vector3i::Constant(offset));
}

MeshReport CleanMesh(Mesh* mesh, double min_area) {
  MeshReport report;

  // Weld vertices with bit-identical positions (formats such as STL repeat them per face).
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(mesh->vertices.size());
  std::vector<Eigen::Vector3d> welded;
  for (size_t i = 0; i < mesh->vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh->vertices[i];
    auto [it, inserted] = index_of.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(welded.size()));
    if (inserted) welded.push_back(v);
    remap[i] = it->second;
  }
  report.welded_vertices = static_cast<int>(mesh->vertices.size() - welded.size());
  mesh->vertices = std::move(welded);

  // Drop triangles that repeat a vertex or have (almost) no area.
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh->triangles.size());
  for (Eigen::Vector3i f : mesh->triangles) {
    for (int k = 0; k < 3; ++k) f[k] = remap[f[k]];
    const bool repeated = f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
    const double area =
        repeated ? 0.0
                 : 0.5 * (mesh->vertices[f[1]] - mesh->vertices[f[0]]).cross(mesh->vertices[f[2]] - mesh->vertices[f[0]]).norm();
    if (repeated || !(area > min_area)) {
      ++report.degenerate_dropped;
      continue;
    }
    kept.push_back(f);
  }
  mesh->triangles = std::move(kept);

  // Count how each undirected edge is used, and in which directions.
  std::unordered_map<uint64_t, std::array<int, 2>> edges;  // (forward uses, backward uses)
  for (const Eigen::Vector3i& f : mesh->triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = f[k], b = f[(k + 1) % 3];
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      edges[key][a < b ? 0 : 1] += 1;
    }
  }
  for (const auto& [key, uses] : edges) {
    const int total = uses[0] + uses[1];
    if (total == 1) ++report.boundary_edges;
    else if (total > 2) ++report.nonmanifold_edges;
    else if (uses[0] != 1) ++report.misoriented_edges;
  }

  // A closed mesh facing inward is inverted.
  if (report.watertight() && mesh->SignedVolume() < 0) {
    for (Eigen::Vector3i& f : mesh->triangles) std::swap(f[1], f[2]);
    report.flipped = true;
  }
  return report;
}

double WindingNumber(const Mesh& mesh, const Eigen::Vector3d& p) {
  // Van Oosterom & Strackee solid angle of each triangle, summed.
  double total = 0;
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]] - p, b = mesh.vertices[f[1]] - p, c = mesh.vertices[f[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * M_PI);
}

double RayMeshBruteForce(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                         double max_distance) {
  // Möller–Trumbore against every triangle.
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d& v0 = mesh.vertices[f[0]];
    const Eigen::Vector3d e1 = mesh.vertices[f[1]] - v0, e2 = mesh.vertices[f[2]] - v0;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = origin - v0;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(q) / det;
    if (t >= 0 && t < best) best = t;
  }
  return best <= max_distance ? best : -1.0;
}

// Ericson, Real-Time Collision Detection §5.1.5.
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double DistanceToMesh(const Mesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d q = ClosestPointOnTriangle(p, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

void HashMesh(ContentHash& hash, const Mesh& mesh) {
  for (const Eigen::Vector3d& v : mesh.vertices) hash.Bytes(v.data(), 3 * sizeof(double));
  for (const Eigen::Vector3i& t : mesh.triangles) hash.Bytes(t.data(), 3 * sizeof(int));
}

}  // namespace graspsynth
