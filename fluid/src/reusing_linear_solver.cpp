#include "reusing_linear_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Eigen/SparseCore>
#include <unsupported/Eigen/IterativeSolvers>

namespace cosim::fluid {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

using CscMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;

/// Eigen preconditioner interface over an existing factorization: solve(r) = A_old⁻¹ r; compute() does nothing
/// (the factorization is kept on purpose).
class FactorizationPreconditioner {
 public:
  FactorizationPreconditioner() = default;
  void set(const SparseLu* lu) { lu_ = lu; }
  template <typename M> FactorizationPreconditioner& analyzePattern(const M&) { return *this; }
  template <typename M> FactorizationPreconditioner& factorize(const M&) { return *this; }
  template <typename M> FactorizationPreconditioner& compute(const M&) { return *this; }
  template <typename Rhs> Eigen::VectorXd solve(const Rhs& r) const {
    const Eigen::VectorXd rhs = r;
    Eigen::VectorXd z(rhs.size());
    lu_->solve({rhs.data(), static_cast<std::size_t>(rhs.size())}, {z.data(), static_cast<std::size_t>(z.size())});
    return z;
  }
  Eigen::ComputationInfo info() { return Eigen::Success; }

 private:
  const SparseLu* lu_ = nullptr;
};

}  // namespace

ReusingLinearSolver::ReuseState ReusingLinearSolver::reuse_state() const {
  if (!reuse_.enabled || stale_ || !lu_.has_numeric()) return {{}, true};  // the next solve factors anyway
  return {lu_.factored_values(), false};
}

void ReusingLinearSolver::restore_reuse_state(const ReuseState& state) {
  if (state.stale) {
    stale_ = true;  // the next solve factors: the factorization held now is never used
    return;
  }
  const std::size_t nnz = lu_.row_index().size();
  if (state.factored_values.size() != nnz)
    throw std::invalid_argument("ReusingLinearSolver::restore_reuse_state: " +
                                std::to_string(state.factored_values.size()) + " factored values, the pattern has " +
                                std::to_string(nnz));
  const auto& held = lu_.factored_values();
  const bool same = lu_.has_numeric() && held.size() == nnz &&
                    std::memcmp(held.data(), state.factored_values.data(), nnz * sizeof(double)) == 0;
  if (!same) lu_.factor(state.factored_values);  // the same values and pattern give the same factors (same BLAS)
  stale_ = false;
}

ReusingLinearSolver::ReusingLinearSolver(int size, std::vector<std::int64_t> col_start,
                                         std::vector<std::int64_t> row_index, FactorizationReuse reuse)
    : reuse_(reuse), lu_(size, std::move(col_start), std::move(row_index)) {}

LinearSolveReport ReusingLinearSolver::solve(std::span<const double> values, std::span<const double> b,
                                             std::span<double> x) {
  LinearSolveReport report;
  if (reuse_.enabled && !stale_) {
    const auto start = Clock::now();
    const auto n = static_cast<Eigen::Index>(b.size());
    const Eigen::Map<const CscMatrix> a(n, n, static_cast<Eigen::Index>(values.size()), lu_.col_start().data(),
                                        lu_.row_index().data(), values.data());
    const Eigen::Map<const Eigen::VectorXd> rhs(b.data(), n);
    Eigen::GMRES<CscMatrix, FactorizationPreconditioner> gmres;
    gmres.preconditioner().set(&lu_);
    gmres.setMaxIterations(reuse_.max_iterations);
    gmres.set_restart(reuse_.max_iterations);
    // GMRES stops on the preconditioned residual; the true one is checked below.
    gmres.setTolerance(reuse_.tolerance);
    gmres.compute(a);
    Eigen::VectorXd solution = gmres.solve(rhs);
    report.krylov_iterations = static_cast<int>(gmres.iterations());
    const double b_norm = rhs.norm();
    report.relative_residual = b_norm > 0 ? (rhs - a * solution).norm() / b_norm : 0.0;
    report.solve_seconds = seconds_since(start);
    if (report.relative_residual <= reuse_.max_relative_residual) {
      Eigen::Map<Eigen::VectorXd>(x.data(), n) = solution;
      stale_ = report.krylov_iterations > reuse_.refactor_after;
      return report;
    }
  }
  auto start = Clock::now();
  lu_.factor(values);
  ++factorizations_;
  stale_ = false;
  report.factored = true;
  report.factor_seconds = seconds_since(start);
  start = Clock::now();
  lu_.solve(b, x);
  report.solve_seconds += seconds_since(start);
  return report;
}

}  // namespace cosim::fluid
