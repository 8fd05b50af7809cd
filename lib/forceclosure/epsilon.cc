// The Ferrari–Canny quality from a qhull convex hull of the primitive wrenches.
#include <cstdio>
#include <limits>

#include "forceclosure/force_closure.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsynth {

namespace {

// One qhull run on the points (column-major 6 × m) with the given options; the smallest distance
// from the origin to a facet's hyperplane (negative when the origin is outside), or qhull's exit
// code when it could not build the hull.
struct HullRun {
  int exitcode{0};
  double nearest{0};
};

HullRun RunQhull(std::vector<coordT>& points, int m, const char* flags) {
  qhT storage;
  qhT* qh = &storage;
  FILE* errfile = std::fopen("/dev/null", "w");
  qh_zero(qh, errfile);
  char options[32];
  std::snprintf(options, sizeof(options), "qhull %s", flags);
  HullRun run;
  run.exitcode = qh_new_qhull(qh, 6, m, points.data(), False, options, nullptr, errfile);
  if (run.exitcode == 0) {
    // Inside iff the origin is on the inner side of every facet: normal·0 + offset < 0.
    run.nearest = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { run.nearest = std::min(run.nearest, -facet->offset); }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errfile);
  return run;
}

}  // namespace

HullTest WrenchHullTest(const Eigen::MatrixXd& W) {
  HullTest result;
  const int m = static_cast<int>(W.cols());
  if (m < 7) return result;  // fewer than 7 points cannot enclose a 6-D neighbourhood
  std::vector<coordT> points(static_cast<size_t>(m) * 6);
  for (int j = 0; j < m; ++j)
    for (int r = 0; r < 6; ++r) points[static_cast<size_t>(j) * 6 + r] = W(r, j);
  // qhull's default options (merged facets, Qx in 6-D): without merging (Q0) qhull stops on
  // precision errors for many of these wrench sets.
  HullRun run = RunQhull(points, m, "");
  // Contacts along a nearly flat patch (a pad on a face of a mesh, normals a few 1e-5 apart) give
  // nearly coplanar wrenches, on which merging can fail with a precision, topology or wide-facet
  // error even with the origin deep inside (15 of the large mug's 1,252 table grasps). The
  // joggled input (QJ: coordinates perturbed by ~1e-11 relative) builds those hulls, and its ε
  // differs from the exact one by about that much. A singular input (rank < 6) still fails: the
  // origin is not interior.
  if (run.exitcode == qh_ERRprec || run.exitcode == qh_ERRtopology || run.exitcode == qh_ERRwide) {
    run = RunQhull(points, m, "QJ");
  }
  if (run.exitcode == 0) {
    result.hull_built = true;
    result.epsilon = run.nearest > 0 ? run.nearest : 0.0;
  }
  return result;
}

}  // namespace graspsynth
