#include "sparse_lu.hpp"

#include <stdexcept>
#include <string>

#include <umfpack.h>

namespace cosim::fluid {

namespace {
void check(long status, const char* phase) {
  if (status != UMFPACK_OK) {
    std::string what = std::string("UMFPACK ") + phase + " failed with status " + std::to_string(status);
    if (status == UMFPACK_WARNING_singular_matrix) what += " (singular matrix: check the boundary conditions)";
    if (status == UMFPACK_ERROR_out_of_memory) what += " (out of memory)";
    throw std::runtime_error(what);
  }
}
}  // namespace

SparseLu::SparseLu(int size, std::vector<std::int64_t> col_start, std::vector<std::int64_t> row_index)
    : size_(size), col_start_(std::move(col_start)), row_index_(std::move(row_index)), control_(UMFPACK_CONTROL) {
  umfpack_dl_defaults(control_.data());
  // Our matrices are structurally symmetric (constrained rows and columns are both eliminated) saddle-point
  // systems: the symmetric strategy (ordering of A + Aᵀ, diagonal pivots preferred, off-diagonal ones taken
  // where the pressure block is zero) with METIS nested dissection gives 3–4× fewer flops than the default
  // unsymmetric COLAMD strategy on the DFG and cavity matrices (docs/fluid.md, "Linear solver").
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control_[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
  // No iterative refinement in the solve: every system we solve is a Newton (or Oseen) correction whose
  // residual is re-evaluated afterwards; refinement steps would double the solve cost for nothing.
  control_[UMFPACK_IRSTEP] = 0;
}

SparseLu::~SparseLu() {
  if (numeric_ != nullptr) umfpack_dl_free_numeric(&numeric_);
  if (symbolic_ != nullptr) umfpack_dl_free_symbolic(&symbolic_);
}

void SparseLu::factor(std::span<const double> values) {
  values_.assign(values.begin(), values.end());
  double info[UMFPACK_INFO];
  static_assert(sizeof(SuiteSparse_long) == sizeof(std::int64_t));
  const auto* ap = reinterpret_cast<const SuiteSparse_long*>(col_start_.data());
  const auto* ai = reinterpret_cast<const SuiteSparse_long*>(row_index_.data());
  if (symbolic_ == nullptr) {
    check(umfpack_dl_symbolic(size_, size_, ap, ai, values_.data(), &symbolic_, control_.data(), info),
          "symbolic analysis");
    ++symbolic_analyses_;

  }
  if (numeric_ != nullptr) umfpack_dl_free_numeric(&numeric_);
  check(umfpack_dl_numeric(ap, ai, values_.data(), symbolic_, &numeric_, control_.data(), info),
        "numeric factorization");
}

void SparseLu::solve(std::span<const double> b, std::span<double> x) const {
  if (numeric_ == nullptr) throw std::logic_error("SparseLu::solve before factor");
  double info[UMFPACK_INFO];
  const auto* ap = reinterpret_cast<const SuiteSparse_long*>(col_start_.data());
  const auto* ai = reinterpret_cast<const SuiteSparse_long*>(row_index_.data());
  check(umfpack_dl_solve(UMFPACK_A, ap, ai, values_.data(), x.data(), b.data(), numeric_,
                         const_cast<double*>(control_.data()), info),
        "solve");
}

}  // namespace cosim::fluid
