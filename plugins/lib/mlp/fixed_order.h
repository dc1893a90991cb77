// Dense linear algebra of the affordance trainer (a Cholesky factorisation and the
// products of J^T J and of its Schur complement) whose every entry is computed in one
// fixed order, so that the baseline x86-64 code (SSE2) and the
// AVX2 code picked at run time give the same bits (docs/affordance.md, "Same bits on
// every CPU"):
//   L(i, j) = (A(i, j) - L(i, 0) L(j, 0) - L(i, 1) L(j, 1) - ... - L(i, j-1) L(j, j-1)) / L(j, j)
//   L(j, j) = sqrt(A(j, j) - L(j, 0)^2 - ... - L(j, j-1)^2),
// each product rounded, then subtracted, one at a time for k = 0, 1, ... (no fused
// multiply-add, no partial sums). Vectors run across rows: their lanes are separate
// entries, so the vector width changes no entry. Eigen's LLT sums in blocks whose order
// depends on the instruction set, which is why the trainer does not use it.
//
// Matrices are column-major doubles with a leading dimension (Eigen's default layout).
#pragma once

namespace irl::mlp {

/// The code path: `automatic` is AVX2 when the CPU has it, unless the environment sets
/// IRL_MLP_BASELINE (the golden test's run "as on a CPU without AVX2" does). Ask for
/// `avx2` only where resolved_isa() gives it.
enum class Isa { automatic, baseline, avx2 };

/// The path that `automatic` takes on this machine.
Isa resolved_isa(Isa isa = Isa::automatic);

/// Factors the lower triangle of the n x n matrix `a` in place (A = L L^T, L in the lower
/// triangle; the strict upper triangle is used as scratch). False when A is not positive
/// definite (a pivot is not > 0, or not a number); `a` is then partly overwritten.
bool cholesky_lower(double* a, int n, int ld, Isa isa = Isa::automatic);

/// The same, entry by entry in the order above: the definition the fast paths are
/// tested against.
bool cholesky_lower_reference(double* a, int n, int ld);

/// The lower triangle of C - X X^T for the n x k matrix X (leading dimension ldx), or
/// of -X X^T when `from_zero`: C(i, j) - X(i, 0) X(j, 0) - ... - X(i, k-1) X(j, k-1) for
/// i >= j, in that order (from 0 instead of C(i, j) when `from_zero`). The strict upper
/// triangle of C is used as scratch.
void subtract_gram_lower(const double* x, int n, int k, int ldx, double* c, int ldc, bool from_zero,
                         Isa isa = Isa::automatic);

/// C minus X Y^T, or -X Y^T when `from_zero`, for the m x k matrix X and the n x k matrix
/// Y (C: m x n): C(i, j) - X(i, 0) Y(j, 0) - ... - X(i, k-1) Y(j, k-1), in that order.
void subtract_product(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                      double* c, int ldc, bool from_zero, Isa isa = Isa::automatic);

/// C = X Y^T (C: m x n), entry (i, j) the negation of subtract_product's from zero: the
/// same products in the same order, so the same bits with or without AVX2.
void multiply_transposed(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                         double* c, int ldc, Isa isa = Isa::automatic);

}  // namespace irl::mlp
