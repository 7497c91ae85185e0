#include "solvers/topp/ipopt_reference.hpp"

#include <cmath>
#include <stdexcept>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

namespace aisketch {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kEps = 1e-9;  // keeps √b differentiable at rest

class ToppNlp : public Ipopt::TNLP {
 public:
  explicit ToppNlp(const PhaseConstraints& c) : c_(c), n_(c.s.size()) {
    for (std::size_t i = 0; i + 1 < n_; ++i) rows_ += c_.rows[i].size();
  }
  std::vector<double> b, a;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = Index(n_ + (n_ - 1));
    m = Index((n_ - 1) + rows_);
    nnz_jac = Index(3 * (n_ - 1) + 2 * rows_);
    nnz_h = Index(n_ + (n_ - 1));
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (std::size_t i = 0; i < n_; ++i) {
      xl[i] = 0.0;
      xu[i] = (i == 0 || i + 1 == n_) ? 0.0 : std::max(0.0, c_.x_max[i]);
    }
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      xl[n_ + i] = -1e19;
      xu[n_ + i] = 1e19;
    }
    std::size_t g = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i, ++g) gl[g] = gu[g] = 0.0;  // b_{i+1} − b_i − 2Δs a_i = 0
    for (std::size_t i = 0; i + 1 < n_; ++i)
      for (const PhaseRow& r : c_.rows[i]) {
        gl[g] = r.lo;
        gu[g] = r.hi;
        ++g;
      }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (std::size_t i = 0; i < 2 * n_ - 1; ++i) x[i] = 0.0;
    return true;
  }
  double ds(std::size_t i) const { return c_.s[i + 1] - c_.s[i]; }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i) f += 2 * ds(i) / (std::sqrt(x[i] + kEps) + std::sqrt(x[i + 1] + kEps));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index k = 0; k < n; ++k) g[k] = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      const double si = std::sqrt(x[i] + kEps), sj = std::sqrt(x[i + 1] + kEps), d = (si + sj) * (si + sj);
      g[i] += -ds(i) / (d * si);
      g[i + 1] += -ds(i) / (d * sj);
    }
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    std::size_t k = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i) g[k++] = x[i + 1] - x[i] - 2 * ds(i) * x[n_ + i];
    for (std::size_t i = 0; i + 1 < n_; ++i)
      for (const PhaseRow& r : c_.rows[i]) g[k++] = r.a * x[n_ + i] + r.b * x[i];
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* row, Index* col, Number* v) override {
    (void)x;
    std::size_t k = 0, g = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i, ++g) {
      if (v) {
        v[k] = 1.0;
        v[k + 1] = -1.0;
        v[k + 2] = -2 * ds(i);
      } else {
        row[k] = row[k + 1] = row[k + 2] = Index(g);
        col[k] = Index(i + 1);
        col[k + 1] = Index(i);
        col[k + 2] = Index(n_ + i);
      }
      k += 3;
    }
    for (std::size_t i = 0; i + 1 < n_; ++i)
      for (const PhaseRow& r : c_.rows[i]) {
        if (v) {
          v[k] = r.a;
          v[k + 1] = r.b;
        } else {
          row[k] = row[k + 1] = Index(g);
          col[k] = Index(n_ + i);
          col[k + 1] = Index(i);
        }
        k += 2;
        ++g;
      }
    return true;
  }
  // The objective's Hessian (constraints are linear): lower triangle over the b variables.
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* row,
              Index* col, Number* v) override {
    if (!v) {
      for (std::size_t i = 0; i < n_; ++i) {
        row[i] = col[i] = Index(i);
      }
      for (std::size_t i = 0; i + 1 < n_; ++i) {
        row[n_ + i] = Index(i + 1);
        col[n_ + i] = Index(i);
      }
      return true;
    }
    for (std::size_t i = 0; i < 2 * n_ - 1; ++i) v[i] = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      const double si = std::sqrt(x[i] + kEps), sj = std::sqrt(x[i + 1] + kEps), w = si + sj, d = ds(i);
      v[i] += obj_factor * d * (1 / (w * w * w * si * si) + 1 / (2 * w * w * si * si * si));
      v[i + 1] += obj_factor * d * (1 / (w * w * w * sj * sj) + 1 / (2 * w * w * sj * sj * sj));
      v[n_ + i] += obj_factor * d / (w * w * w * si * sj);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    b.assign(x, x + n_);
    a.assign(x + n_, x + 2 * n_ - 1);
  }

 private:
  const PhaseConstraints& c_;
  std::size_t n_, rows_ = 0;
};

}  // namespace

PhaseProfile solve_topp_with_ipopt(const PhaseConstraints& c, double tolerance) {
  PhaseProfile p;
  const std::size_t n = c.s.size();
  if (n < 2) {
    p.x.assign(n, 0.0);
    p.t.assign(n, 0.0);
    return p;
  }
  Ipopt::SmartPtr<ToppNlp> nlp = new ToppNlp(c);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetIntegerValue("max_iter", 20000);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("acceptable_tol", tolerance);
  app->Options()->SetIntegerValue("acceptable_iter", 1000);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialize");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level)
    throw std::runtime_error("Ipopt did not converge (status " + std::to_string(int(status)) + ")");
  p.x = nlp->b;
  p.u = nlp->a;
  p.t.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double v = std::sqrt(std::max(0.0, p.x[i])) + std::sqrt(std::max(0.0, p.x[i + 1]));
    p.t[i + 1] = p.t[i] + (v > 0 ? 2 * (c.s[i + 1] - c.s[i]) / v : 0.0);
  }
  return p;
}

}  // namespace aisketch
