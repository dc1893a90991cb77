#include "fixed_order.h"

#include <cmath>
#include <cstdlib>

#include "fixed_order_kernel.h"

namespace irl::mlp {

namespace detail {
bool cholesky_lower_avx2(double* a, int n, int ld);
void subtract_gram_lower_avx2(const double* x, int n, int k, int ldx, double* c, int ldc,
                              bool from_zero);
void subtract_product_avx2(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                           double* c, int ldc, bool from_zero);
}  // namespace detail

Isa resolved_isa(Isa isa) {
  if (isa != Isa::automatic) return isa;
#ifdef IRL_MLP_AVX2_PATH
  static const Isa picked = [] {
    if (std::getenv("IRL_MLP_BASELINE") != nullptr) return Isa::baseline;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? Isa::avx2 : Isa::baseline;
  }();
  return picked;
#else
  return Isa::baseline;
#endif
}

bool cholesky_lower(double* a, int n, int ld, Isa isa) {
#ifdef IRL_MLP_AVX2_PATH
  if (resolved_isa(isa) == Isa::avx2) return detail::cholesky_lower_avx2(a, n, ld);
#endif
  (void)isa;
  return factor<2>(a, n, ld);
}

void subtract_gram_lower(const double* x, int n, int k, int ldx, double* c, int ldc, bool from_zero,
                         Isa isa) {
#ifdef IRL_MLP_AVX2_PATH
  if (resolved_isa(isa) == Isa::avx2)
    return detail::subtract_gram_lower_avx2(x, n, k, ldx, c, ldc, from_zero);
#endif
  (void)isa;
  gram<2>(x, n, k, ldx, c, ldc, from_zero);
}

void subtract_product(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                      double* c, int ldc, bool from_zero, Isa isa) {
#ifdef IRL_MLP_AVX2_PATH
  if (resolved_isa(isa) == Isa::avx2)
    return detail::subtract_product_avx2(x, ldx, y, ldy, m, n, k, c, ldc, from_zero);
#endif
  (void)isa;
  product<2>(x, ldx, y, ldy, m, n, k, c, ldc, from_zero);
}

void multiply_transposed(const double* x, int ldx, const double* y, int ldy, int m, int n, int k,
                         double* c, int ldc, Isa isa) {
  subtract_product(x, ldx, y, ldy, m, n, k, c, ldc, true, isa);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i)
      c[static_cast<long>(j) * ldc + i] = -c[static_cast<long>(j) * ldc + i];
}

bool cholesky_lower_reference(double* a, int n, int ld) {
  auto at = [&](int i, int j) -> double& { return a[static_cast<long>(j) * ld + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      double s = at(i, j);
      for (int k = 0; k < j; ++k) s -= at(i, k) * at(j, k);
      if (i == j) {
        if (!(s > 0)) return false;
        at(j, j) = std::sqrt(s);
      } else {
        at(i, j) = s / at(j, j);
      }
    }
  return true;
}

}  // namespace irl::mlp
