// The Ferrari–Canny quality from a qhull convex hull of the primitive wrenches.
#include <cstdio>
#include <limits>

#include "forceclosure/force_closure.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsynth {

HullTest WrenchHullTest(const Eigen::MatrixXd& W) {
  HullTest result;
  const int m = static_cast<int>(W.cols());
  if (m < 7) return result;  // fewer than 7 points cannot enclose a 6-D neighbourhood
  std::vector<coordT> points(static_cast<size_t>(m) * 6);
  for (int j = 0; j < m; ++j)
    for (int r = 0; r < 6; ++r) points[static_cast<size_t>(j) * 6 + r] = W(r, j);
  qhT storage;
  qhT* qh = &storage;
  FILE* errfile = std::fopen("/dev/null", "w");
  qh_zero(qh, errfile);
  // qhull's default options (merged facets, Qx in 6-D): without merging (Q0) qhull stops on
  // precision errors for many of these wrench sets.
  char options[] = "qhull";
  const int exitcode = qh_new_qhull(qh, 6, m, points.data(), False, options, nullptr, errfile);
  if (exitcode == 0) {
    // Inside iff the origin is on the inner side of every facet: normal·0 + offset < 0.
    double nearest = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { nearest = std::min(nearest, -facet->offset); }
    result.hull_built = true;
    result.epsilon = nearest > 0 ? nearest : 0.0;
  }
  // A degenerate (rank < 6) input makes qhull fail: the origin is not interior.
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errfile);
  return result;
}

}  // namespace graspsynth
