// fixed_order.h's kernels with AVX2's four-double vectors (this file alone is compiled with
// -mavx2, and without FMA); called only on CPUs that have AVX2 (fixed_order.cpp).
#include "fixed_order_kernel.h"

namespace irl::mlp::detail {

bool cholesky_lower_avx2(double* a, int n, int ld) { return factor<4>(a, n, ld); }

void subtract_gram_lower_avx2(const double* x, int n, int k, int ldx, double* c, int ldc,
                              bool from_zero) {
  gram<4>(x, n, k, ldx, c, ldc, from_zero);
}

void subtract_product_avx2(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                           double* c, int ldc, bool from_zero) {
  product<4>(x, ldx, y, ldy, m, n, k, c, ldc, from_zero);
}

}  // namespace irl::mlp::detail
