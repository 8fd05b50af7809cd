#include "verify/surface.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace graspsynth::verify {
namespace {

// Where on a triangle its closest point to p lies: the face, an edge k = (v_k, v_k+1), or a vertex k.
struct TrianglePoint {
  Eigen::Vector3d point;
  enum class Feature { kFace, kEdge, kVertex } feature{Feature::kFace};
  int index{0};
};

// Ericson, Real-Time Collision Detection §5.1.5, with the feature reported.
TrianglePoint ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) {
  using F = TrianglePoint::Feature;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, F::kVertex, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, F::kVertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + d1 / (d1 - d3) * ab, F::kEdge, 0};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, F::kVertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + d2 / (d2 - d6) * ac, F::kEdge, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), F::kEdge, 1};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), F::kFace, 0};
}

}  // namespace

TriangleSurface::TriangleSurface(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles, double band,
                                 double cell)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), band_(band), cell_(cell) {
  if (vertices_.empty() || triangles_.empty()) throw std::invalid_argument("an empty surface");
  lower_ = upper_ = vertices_[0];
  for (const Eigen::Vector3d& v : vertices_) lower_ = lower_.cwiseMin(v), upper_ = upper_.cwiseMax(v);
  // Face normals, angle-weighted vertex normals and edge normals (the mean of the two faces'):
  // the pseudo-normals whose sign test tells inside from outside at any feature (Bærentzen & Aanæs 2005).
  vertex_normals_.assign(vertices_.size(), Eigen::Vector3d::Zero());
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_sum;
  for (const Eigen::Vector3i& t : triangles_) {
    const Eigen::Vector3d n = (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]);
    const Eigen::Vector3d unit = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    face_normals_.push_back(unit);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = vertices_[t[(k + 1) % 3]] - vertices_[t[k]], e2 = vertices_[t[(k + 2) % 3]] - vertices_[t[k]];
      const double angle = e1.norm() > 0 && e2.norm() > 0 ? std::acos(std::clamp(e1.normalized().dot(e2.normalized()), -1.0, 1.0)) : 0;
      vertex_normals_[t[k]] += angle * unit;
      edge_sum.try_emplace(std::minmax(t[k], t[(k + 1) % 3]), Eigen::Vector3d::Zero()).first->second += unit;
    }
  }
  for (Eigen::Vector3d& n : vertex_normals_)
    if (n.norm() > 0) n.normalize();
  for (size_t i = 0; i < triangles_.size(); ++i) {
    std::array<Eigen::Vector3d, 3> e;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d s = edge_sum.at(std::minmax(triangles_[i][k], triangles_[i][(k + 1) % 3]));
      e[k] = s.norm() > 0 ? Eigen::Vector3d(s.normalized()) : face_normals_[i];
    }
    edge_normals_.push_back(e);
  }
  // The hash: each triangle in every cell whose centre is within band + half a cell diagonal of it
  // (none without a cell size: a surface only for inside tests).
  if (!(cell_ > 0)) return;
  const double reach = band_ + 0.5 * std::sqrt(3.0) * cell_;
  for (size_t i = 0; i < triangles_.size(); ++i) {
    const Eigen::Vector3i& t = triangles_[i];
    const Eigen::Vector3d& a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
    const Eigen::Vector3i lo = Cell(a.cwiseMin(b).cwiseMin(c) - Eigen::Vector3d::Constant(band_));
    const Eigen::Vector3i hi = Cell(a.cwiseMax(b).cwiseMax(c) + Eigen::Vector3d::Constant(band_));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const Eigen::Vector3d centre = (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * cell_;
          if ((ClosestOnTriangle(centre, a, b, c).point - centre).norm() <= reach) grid_[Key({x, y, z})].push_back(static_cast<int>(i));
        }
  }
}

Eigen::Vector3i TriangleSurface::Cell(const Eigen::Vector3d& p) const {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                         static_cast<int>(std::floor(p.z() / cell_)));
}

int64_t TriangleSurface::Key(const Eigen::Vector3i& c) const {
  constexpr int64_t kSpan = 1 << 20;
  return ((static_cast<int64_t>(c.x()) + kSpan / 2) * kSpan + (c.y() + kSpan / 2)) * kSpan + (c.z() + kSpan / 2);
}

TriangleSurface::Closest TriangleSurface::ClosestNear(const Eigen::Vector3d& p) const {
  Closest out;
  const auto it = grid_.find(Key(Cell(p)));
  if (it == grid_.end()) return out;
  double best = band_;
  int best_triangle = -1;
  TrianglePoint best_point;
  for (int i : it->second) {
    const Eigen::Vector3i& t = triangles_[i];
    const TrianglePoint q = ClosestOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
    const double d = (q.point - p).norm();
    if (d <= best) best = d, best_triangle = i, best_point = q;
  }
  if (best_triangle < 0) return out;
  out.near = true;
  out.distance = best;
  out.point = best_point.point;
  Eigen::Vector3d pseudo = face_normals_[best_triangle];
  switch (best_point.feature) {
    case TrianglePoint::Feature::kFace: pseudo = face_normals_[best_triangle]; break;
    case TrianglePoint::Feature::kEdge: pseudo = edge_normals_[best_triangle][best_point.index]; break;
    case TrianglePoint::Feature::kVertex: pseudo = vertex_normals_[triangles_[best_triangle][best_point.index]]; break;
  }
  const Eigen::Vector3d away = p - best_point.point;
  out.inside = away.dot(pseudo) < 0;
  out.on_face = best_point.feature == TrianglePoint::Feature::kFace;
  out.pseudo = pseudo;
  // Outward normal: a face's own; at an edge or vertex, the direction to a point outside (the
  // distance's gradient, in the feature's normal cone), else the pseudo-normal.
  out.normal = pseudo;
  if (best_point.feature != TrianglePoint::Feature::kFace && !out.inside && away.norm() > 1e-9) out.normal = away.normalized();
  return out;
}

int TriangleSurface::Crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& d, bool* grazing) const {
  // Möller–Trumbore; a hit within 1e-9 of an edge (in barycentric terms) counts as grazing.
  int count = 0;
  for (const Eigen::Vector3i& t : triangles_) {
    const Eigen::Vector3d& a = vertices_[t[0]];
    const Eigen::Vector3d e1 = vertices_[t[1]] - a, e2 = vertices_[t[2]] - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < -1e-9 || u > 1 + 1e-9) continue;
    const Eigen::Vector3d qv = s.cross(e1);
    const double v = d.dot(qv) / det;
    if (v < -1e-9 || u + v > 1 + 1e-9) continue;
    const double along = e2.dot(qv) / det;
    if (along <= 0) continue;
    if (u < 1e-9 || v < 1e-9 || u + v > 1 - 1e-9) *grazing = true;
    ++count;
  }
  return count;
}

bool TriangleSurface::Inside(const Eigen::Vector3d& p) const {
  if ((p.array() < lower_.array()).any() || (p.array() > upper_.array()).any()) return false;
  const Eigen::Vector3d directions[] = {Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
                                        Eigen::Vector3d(-0.2311, 0.8172, -0.5279).normalized(),
                                        Eigen::Vector3d(0.6619, -0.1303, 0.7382).normalized()};
  for (const Eigen::Vector3d& d : directions) {
    bool grazing = false;
    const int n = Crossings(p, d, &grazing);
    if (!grazing) return n % 2 == 1;
  }
  bool grazing = false;
  return Crossings(p, directions[0], &grazing) % 2 == 1;
}

}  // namespace graspsynth::verify
