// UMFPACK LU factorization of a sparse matrix with a fixed pattern (SuiteSparse's umfpack_dl_* routines, 64-bit
// indices). The symbolic analysis (column ordering, fill-in estimate) is done on the first factorization and
// kept; later factorizations with the same pattern redo only the numeric phase. UMFPACK calls the BLAS selected
// by Debian's alternatives for libblas.so.3 (OpenBLAS serial on our machines; docs/fluid.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace cosim::fluid {

class SparseLu {
 public:
  /// The pattern (CSC, rows ascending in each column) is copied and fixed for the object's lifetime.
  SparseLu(int size, std::vector<std::int64_t> col_start, std::vector<std::int64_t> row_index);
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  /// Numeric factorization of the matrix with these values (symbolic analysis first if not done yet).
  /// Throws std::runtime_error with UMFPACK's status if the matrix is singular or memory runs out.
  void factor(std::span<const double> values);
  /// Solves A x = b with the last factorization.
  void solve(std::span<const double> b, std::span<double> x) const;
  bool has_symbolic() const { return symbolic_ != nullptr; }
  bool has_numeric() const { return numeric_ != nullptr; }
  /// The values of the last factorization (empty before the first).
  const std::vector<double>& factored_values() const { return values_; }
  int symbolic_analyses() const { return symbolic_analyses_; }
  const std::vector<std::int64_t>& col_start() const { return col_start_; }
  const std::vector<std::int64_t>& row_index() const { return row_index_; }

 private:
  int size_;
  std::vector<std::int64_t> col_start_, row_index_;
  std::vector<double> values_;  // the factorized values (UMFPACK's solve needs A for iterative refinement)
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  int symbolic_analyses_ = 0;
  std::vector<double> control_;
};

}  // namespace cosim::fluid
