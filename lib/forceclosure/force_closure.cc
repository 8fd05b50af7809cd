#include "forceclosure/force_closure.h"

#include <glpk.h>

#include <cmath>

#include "core/pose.h"

namespace graspsynth {

Eigen::MatrixXd WrenchMatrix(const std::vector<ContactPoint>& contacts, const Eigen::Vector3d& centre, double radius,
                             const ForceClosureOptions& options) {
  const int rho = options.pyramid_edges;
  Eigen::MatrixXd W(6, static_cast<Eigen::Index>(contacts.size()) * rho);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d n = contacts[i].force_direction.normalized();
    const Eigen::Matrix3d R = RotationZTo(n);
    const Eigen::Vector3d t1 = R.col(0), t2 = R.col(1);
    // Edges of the pyramid inscribed in the cone of half-angle atan(μ), unit length.
    for (int e = 0; e < rho; ++e) {
      const double a = 2 * M_PI * e / rho;
      const Eigen::Vector3d f = (n + options.friction * (std::cos(a) * t1 + std::sin(a) * t2)).normalized();
      const Eigen::Vector3d torque = (contacts[i].p - centre).cross(f) / radius;
      W.col(static_cast<Eigen::Index>(i) * rho + e) << f, torque;
    }
  }
  return W;
}

int WrenchRank(const Eigen::MatrixXd& W, double relative_tolerance) {
  if (W.cols() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(W);
  const Eigen::VectorXd& s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > relative_tolerance * s[0]) ++rank;
  return rank;
}

namespace {

// GLPK keeps one environment per thread and frees it only when asked: every worker thread that
// solved an LP would leak it (5 kB a thread, LeakSanitizer; a long bench makes many threads).
// Each thread that uses GLPK frees its environment when it ends.
struct GlpkThreadEnvironment {
  ~GlpkThreadEnvironment() { glp_free_env(); }
};

}  // namespace

InteriorLp InteriorLpGlpk(const Eigen::MatrixXd& W) {
  thread_local GlpkThreadEnvironment environment;
  const int m = static_cast<int>(W.cols());
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  // Rows: 6 equalities W λ = 0, one Σλ = 1, m inequalities λ_i − t ≥ 0.
  glp_add_rows(lp, 7 + m);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp, 7, GLP_FX, 1.0, 1.0);
  for (int i = 1; i <= m; ++i) glp_set_row_bnds(lp, 7 + i, GLP_LO, 0.0, 0.0);
  // Columns: λ_1..λ_m ≥ 0, then t free.
  glp_add_cols(lp, m + 1);
  for (int j = 1; j <= m; ++j) glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp, m + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, m + 1, 1.0);

  // GLPK's arrays are 1-based.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto put = [&](int r, int c, double v) {
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  for (int j = 0; j < m; ++j) {
    for (int r = 0; r < 6; ++r)
      if (W(r, j) != 0.0) put(r + 1, j + 1, W(r, j));
    put(7, j + 1, 1.0);
    put(8 + j, j + 1, 1.0);
    put(8 + j, m + 1, -1.0);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_smcp parameters;
  glp_init_smcp(&parameters);
  parameters.msg_lev = GLP_MSG_OFF;
  glp_term_out(GLP_OFF);
  const int code = glp_simplex(lp, &parameters);
  InteriorLp result;
  if (code == 0 || code == GLP_ENOPFS) {
    const int status = code == GLP_ENOPFS ? GLP_NOFEAS : glp_get_status(lp);
    if (status == GLP_OPT) {
      result.status = InteriorLp::Status::kOptimal;
      result.value = glp_get_obj_val(lp) * m;
    } else if (status == GLP_NOFEAS) {
      result.status = InteriorLp::Status::kInfeasible;
    }
  }
  glp_delete_prob(lp);
  return result;
}

InteriorLp InteriorLpSolve(const Eigen::MatrixXd& W, LpSolver solver) {
  return solver == LpSolver::kIpopt ? InteriorLpIpopt(W) : InteriorLpGlpk(W);
}

ForceClosureResult TestForceClosure(const std::vector<ContactPoint>& contacts, const Eigen::Vector3d& centre,
                                    double radius, const ForceClosureOptions& options) {
  ForceClosureResult result;
  // Frictional point contacts need at least two to span six dimensions of wrenches.
  if (contacts.size() < 2) {
    result.reason = "too_few_contacts";
    return result;
  }
  const Eigen::MatrixXd W = WrenchMatrix(contacts, centre, radius, options);
  result.rank = WrenchRank(W, options.rank_tolerance);
  if (result.rank < 6) {
    result.reason = "rank_deficient";
    return result;
  }
  const InteriorLp lp = InteriorLpSolve(W, options.solver);
  if (lp.status == InteriorLp::Status::kFailed) {
    result.reason = "lp_failed";
    return result;
  }
  result.lp_value = lp.value;
  result.in_force_closure = lp.status == InteriorLp::Status::kOptimal && lp.value > options.interior_margin;
  result.reason = result.in_force_closure ? "ok" : "origin_not_interior";
  return result;
}

}  // namespace graspsynth
