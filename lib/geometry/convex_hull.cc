#include "geometry/convex_hull.h"

#include <cstdio>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsynth {

Mesh ConvexHull(const std::vector<Eigen::Vector3d>& points) {
  Mesh hull;
  if (points.size() < 4) return hull;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});

  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* errfile = std::fopen("/dev/null", "w");
  qh_zero(qh, errfile);
  char options[] = "qhull Qt";
  const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, errfile);
  if (exitcode == 0) {
    // Map qhull's point ids to compact vertex indices.
    std::vector<int> index(points.size(), -1);
    facetT* facet;
    FORALLfacets {
      int ids[3];
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) ids[k] = qh_pointid(qh, vertex->point);
        ++k;
      }
      if (k != 3) continue;
      Eigen::Vector3i tri;
      for (int j = 0; j < 3; ++j) {
        if (index[ids[j]] < 0) {
          index[ids[j]] = static_cast<int>(hull.vertices.size());
          hull.vertices.push_back(points[ids[j]]);
        }
        tri[j] = index[ids[j]];
      }
      // Orient the triangle along qhull's outward facet normal.
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Eigen::Vector3d c = (hull.vertices[tri[1]] - hull.vertices[tri[0]]).cross(hull.vertices[tri[2]] - hull.vertices[tri[0]]);
      if (c.dot(n) < 0) std::swap(tri[1], tri[2]);
      hull.triangles.push_back(tri);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errfile);
  return hull;
}

bool HalfSpaces::Contains(const Eigen::Vector3d& x, double tolerance) const {
  for (size_t i = 0; i < normals.size(); ++i) {
    if (normals[i].dot(x) > offsets[i] + tolerance) return false;
  }
  return true;
}

HalfSpaces HullPlanes(const Mesh& hull) {
  HalfSpaces planes;
  for (size_t t = 0; t < hull.triangles.size(); ++t) {
    const Eigen::Vector3d n = hull.TriangleNormal(t);
    if (n.isZero()) continue;
    planes.normals.push_back(n);
    planes.offsets.push_back(n.dot(hull.vertices[hull.triangles[t][0]]));
  }
  return planes;
}

}  // namespace graspsynth
