// Force closure of a set of frictional point contacts (SPEC §4): friction pyramids, the wrench
// matrix, the rank-6 test and the linear program of Zheng & Qian (is the origin strictly inside
// the convex hull of the primitive wrenches?).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace graspsynth {

/// A frictional point contact on the object: where, and the direction of the normal force the
/// hand applies (pointing into the object, i.e. minus the object's outward normal).
struct ContactPoint {
  Eigen::Vector3d p{0, 0, 0};
  Eigen::Vector3d force_direction{0, 0, 1};
};

/// The LP backend.
enum class LpSolver { kIpopt, kGlpk };

/// Parameters of the force-closure test.
struct ForceClosureOptions {
  LpSolver solver{LpSolver::kIpopt};  ///< the design's backend; GLPK is ~200× faster here
  double friction{0.75};         ///< μ
  int pyramid_edges{8};          ///< ρ, edges of the inscribed friction pyramid
  double interior_margin{1e-6};  ///< normalised LP value m·t must exceed this
  double rank_tolerance{1e-9};   ///< singular values below this × the largest count as zero
};

/// What the test found.
struct ForceClosureResult {
  bool in_force_closure{false};
  int rank{0};            ///< rank of the 6 × (k·ρ) wrench matrix
  double lp_value{0};     ///< m·t of the LP (1 would be the uniform combination), 0 if not optimal
  std::string reason;     ///< "ok", "too_few_contacts", "rank_deficient", "origin_not_interior", "lp_failed"
};

/// The 6 × (k·ρ) matrix of primitive wrenches (f, (c − centre) × f / radius), f the unit-length
/// edges of each contact's friction pyramid.
Eigen::MatrixXd WrenchMatrix(const std::vector<ContactPoint>& contacts, const Eigen::Vector3d& centre, double radius,
                             const ForceClosureOptions& options);

/// Rank of W (SVD, relative tolerance).
int WrenchRank(const Eigen::MatrixXd& W, double relative_tolerance);

/// Outcome of the interior LP.
struct InteriorLp {
  enum class Status { kOptimal, kInfeasible, kFailed };
  Status status{Status::kFailed};
  double value{0};  ///< m·t at the optimum (0 unless optimal)
};

/// The LP "max t: W λ = 0, Σλ = 1, λ_i ≥ t, λ ≥ 0" solved with GLPK's simplex. Infeasible means
/// the origin is not even in the hull of the columns; optimal with m·t > 0 means it is strictly
/// inside the cone they span (with rank 6: inside the hull's interior).
InteriorLp InteriorLpGlpk(const Eigen::MatrixXd& W);

/// The same LP with Ipopt (C++ interface, one configured application per thread).
InteriorLp InteriorLpIpopt(const Eigen::MatrixXd& W);

/// The LP with the chosen backend.
InteriorLp InteriorLpSolve(const Eigen::MatrixXd& W, LpSolver solver);

/// The convex hull of the wrench columns (qhull, 6-D) and the Ferrari–Canny L1 quality: the
/// radius of the largest ball about the origin inside the hull; 0 when the origin is not strictly
/// inside or the hull cannot be built (rank < 6, fewer than 7 columns). A nearly degenerate set
/// that qhull's merging cannot build is retried with joggled input (QJ).
struct HullTest {
  bool hull_built{false};
  double epsilon{0};
};
HullTest WrenchHullTest(const Eigen::MatrixXd& W);

/// Rank test, then the LP: in force closure ⇔ rank 6 and m·t > interior_margin.
ForceClosureResult TestForceClosure(const std::vector<ContactPoint>& contacts, const Eigen::Vector3d& centre,
                                    double radius, const ForceClosureOptions& options);

}  // namespace graspsynth
