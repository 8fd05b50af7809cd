// The interior LP solved with Ipopt through its C++ interface (the design's backend).
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <mutex>

#include "forceclosure/force_closure.h"

namespace graspsynth {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// max t subject to W λ = 0, Σλ = 1, λ_i − t ≥ 0, λ ≥ 0 (minimise −t). Variables (λ_1..λ_m, t).
class InteriorLpNlp : public Ipopt::TNLP {
 public:
  explicit InteriorLpNlp(const Eigen::MatrixXd& W) : W_(W), m_(static_cast<Index>(W.cols())) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = m_ + 1;
    m = 7 + m_;
    nnz_jac_g = 6 * m_ + m_ + 2 * m_;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < m_; ++i) {
      x_l[i] = 0;
      x_u[i] = 2e19;
    }
    x_l[n - 1] = -2e19;
    x_u[n - 1] = 2e19;
    for (Index r = 0; r < 6; ++r) g_l[r] = g_u[r] = 0;
    g_l[6] = g_u[6] = 1;
    for (Index r = 7; r < m; ++r) {
      g_l[r] = 0;
      g_u[r] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < m_; ++i) x[i] = 1.0 / m_;
    x[n - 1] = 0;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    value = -x[n - 1];
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    for (Index i = 0; i < n; ++i) grad[i] = 0;
    grad[n - 1] = -1;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    for (Index r = 0; r < 6; ++r) {
      double sum = 0;
      for (Index j = 0; j < m_; ++j) sum += W_(r, j) * x[j];
      g[r] = sum;
    }
    double total = 0;
    for (Index j = 0; j < m_; ++j) total += x[j];
    g[6] = total;
    for (Index j = 0; j < m_; ++j) g[7 + j] = x[j] - x[n - 1];
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    if (values == nullptr) {
      for (Index r = 0; r < 6; ++r)
        for (Index j = 0; j < m_; ++j) rows[k] = r, cols[k++] = j;
      for (Index j = 0; j < m_; ++j) rows[k] = 6, cols[k++] = j;
      for (Index j = 0; j < m_; ++j) {
        rows[k] = 7 + j, cols[k++] = j;
        rows[k] = 7 + j, cols[k++] = n - 1;
      }
    } else {
      for (Index r = 0; r < 6; ++r)
        for (Index j = 0; j < m_; ++j) values[k++] = W_(r, j);
      for (Index j = 0; j < m_; ++j) values[k++] = 1;
      for (Index j = 0; j < m_; ++j) {
        values[k++] = 1;
        values[k++] = -1;
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*, Number*) override {
    return true;  // linear: no Hessian entries
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    t_ = x[n - 1];
  }

  Ipopt::SolverReturn status() const { return status_; }
  double t() const { return t_; }

 private:
  const Eigen::MatrixXd& W_;
  Index m_;
  Ipopt::SolverReturn status_{Ipopt::UNASSIGNED};
  double t_{0};
};

// Debian's Ipopt (3.11) solves with sequential MUMPS, whose Fortran state is global: two solves
// at once abort ("PB allocation in DMUMPS_LOAD_INIT", measured with `run --threads 2`), and two
// threads that end at once free the same MUMPS buffer twice as their applications are destroyed
// (AddressSanitizer, the verifier's bench test with two threads). Everything that touches MUMPS
// (set-up, solve, tear-down) holds this lock; GLPK has no such limit.
std::mutex& MumpsLock() {
  static std::mutex lock;
  return lock;
}

// One application per thread, configured once (its set-up is a large part of a tiny LP's cost),
// destroyed under the MUMPS lock when its thread ends.
struct ThreadApplication {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  ~ThreadApplication() {
    const std::lock_guard<std::mutex> lock(MumpsLock());
    app = nullptr;
  }
};

// The calling thread's application; call with MumpsLock() held.
Ipopt::IpoptApplication& Application() {
  thread_local ThreadApplication holder{[] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    a->Options()->SetIntegerValue("print_level", 0);
    a->Options()->SetStringValue("sb", "yes");
    // A linear program: constant derivatives, no Hessian. Measured on random contact sets:
    // 14 ms per LP with these; Mehrotra's predictor-corrector made it 14× slower (195 ms),
    // switching scaling off or tightening tol to 1e-10 changed nothing.
    a->Options()->SetStringValue("jac_c_constant", "yes");
    a->Options()->SetStringValue("jac_d_constant", "yes");
    a->Options()->SetStringValue("hessian_constant", "yes");
    a->Options()->SetNumericValue("tol", 1e-8);
    a->Initialize();
    return a;
  }()};
  return *holder.app;
}

}  // namespace

InteriorLp InteriorLpIpopt(const Eigen::MatrixXd& W) {
  Ipopt::SmartPtr<InteriorLpNlp> nlp = new InteriorLpNlp(W);
  const std::lock_guard<std::mutex> lock(MumpsLock());  // one MUMPS user at a time
  const Ipopt::ApplicationReturnStatus code = Application().OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  InteriorLp result;
  if (code == Ipopt::Solve_Succeeded || code == Ipopt::Solved_To_Acceptable_Level) {
    result.status = InteriorLp::Status::kOptimal;
    result.value = nlp->t() * static_cast<double>(W.cols());
  } else if (code == Ipopt::Infeasible_Problem_Detected) {
    result.status = InteriorLp::Status::kInfeasible;
  }
  return result;
}

}  // namespace graspsynth
