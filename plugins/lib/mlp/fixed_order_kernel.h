// The kernels of fixed_order.h, written once for any vector width W (2: SSE2, 4: AVX2) and
// included by one source file per instruction set (fixed_order.cpp, fixed_order_avx2.cpp).
// Everything here has internal linkage, so that code compiled for AVX2 never stands in
// for the baseline's. Every entry is a chain of "minus one rounded product" in k order;
// lanes and tiles only decide which entries are computed side by side.
#pragma once

#include <cstring>
#include <vector>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace irl::mlp {
namespace {

template <int W>
struct Lanes;
template <>
struct Lanes<1> {
  using type = double;
};
template <>
struct Lanes<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct Lanes<4> {
  typedef double type __attribute__((vector_size(32)));
};

template <int W>
using Vec = typename Lanes<W>::type;

template <int W>
inline Vec<W> load(const double* p) {
  Vec<W> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <int W>
inline void store(double* p, const Vec<W>& v) {
  std::memcpy(p, &v, sizeof v);
}

template <int W>
inline Vec<W> splat(double value) {
  if constexpr (W == 1) {
    return value;
  } else {
    Vec<W> v;
    for (int l = 0; l < W; ++l) v[l] = value;
    return v;
  }
}

/// splat(*p), as one broadcast load where there is one (GCC otherwise loads four
/// neighbours at once and shuffles them apart, which costs a shuffle port).
template <int W>
inline Vec<W> splat_from(const double* p) {
#ifdef __AVX__
  if constexpr (W == 4) return reinterpret_cast<Vec<4>>(_mm256_broadcast_sd(p));
#endif
  return splat<W>(*p);
}

/// One NV W x NC block: acc(r, j) = C(r, j) (kLoad) or 0, minus X(r, kk) Y(j, kk) for kk
/// in order, with X(r, kk) at x[kk ldx + r] and Y(j, kk) at y[kk ldy + j]. The loops are
/// unrolled whole, so that the accumulators stay in registers (as an array that is
/// indexed at run time they went through the stack at every k).
template <int W, int NV, int NC, bool kLoad>
inline void block(const double* x, long ldx, const double* y, long ldy, int k, double* c,
                  long ldc) {
  Vec<W> acc[NC][NV];
#pragma GCC unroll 4
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) acc[j][v] = kLoad ? load<W>(c + j * ldc + v * W) : splat<W>(0.0);
  for (int kk = 0; kk < k; ++kk, x += ldx, y += ldy) {
    Vec<W> xv[NV];
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) xv[v] = load<W>(x + v * W);
#pragma GCC unroll 4
    for (int j = 0; j < NC; ++j) {
      const Vec<W> yj = splat_from<W>(y + j);
#pragma GCC unroll 4
      for (int v = 0; v < NV; ++v) acc[j][v] -= xv[v] * yj;
    }
  }
#pragma GCC unroll 4
  for (int j = 0; j < NC; ++j)
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) store<W>(c + j * ldc + v * W, acc[j][v]);
}

/// block() at rows [i0, i0 + NV W) and columns [j0, j0 + NC) of C, for k in [k0, k1).
template <int W, int NV, int NC, bool kLoad>
inline void block_at(const double* x, int ldx, const double* y, int ldy, int k0, int k1, double* c,
                     int ldc, int i0, int j0) {
  block<W, NV, NC, kLoad>(x + static_cast<long>(k0) * ldx + i0, ldx,
                          y + static_cast<long>(k0) * ldy + j0, ldy, k1 - k0,
                          c + static_cast<long>(j0) * ldc + i0, ldc);
}

/// Rows [r0, n) of the NC columns from j0: blocks of 2 vectors, then one vector, then
/// single rows.
template <int W, int NC, bool kLoad>
inline void columns(const double* x, int ldx, const double* y, int ldy, int k0, int k1, double* c,
                    int ldc, int r0, int n, int j0) {
  int i = r0;
  for (; i + 2 * W <= n; i += 2 * W)
    block_at<W, 2, NC, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, i, j0);
  if constexpr (W > 1)
    for (; i + W <= n; i += W) block_at<W, 1, NC, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, i, j0);
  for (; i < n; ++i) block_at<1, 1, NC, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, i, j0);
}

/// columns() for 1 to 4 columns.
template <int W, bool kLoad>
inline void update(const double* x, int ldx, const double* y, int ldy, int k0, int k1, double* c,
                   int ldc, int r0, int n, int j0, int nc) {
  switch (nc) {
    case 4:
      return columns<W, 4, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, r0, n, j0);
    case 3:
      return columns<W, 3, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, r0, n, j0);
    case 2:
      return columns<W, 2, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, r0, n, j0);
    default:
      return columns<W, 1, kLoad>(x, ldx, y, ldy, k0, k1, c, ldc, r0, n, j0);
  }
}

/// Rows of a matrix copied tile by tile: tile t holds rows [t T, t T + T) of
/// columns [k0, k1), k-major (entry (r, k) at t T K + (k - k0) T + r), the rows past the
/// end zero. The products then read memory in order, and a tile's rows stay in L1.
/// Rows per packed tile: 3 vectors with AVX2 (12 accumulators of its 16 registers), 2
/// with SSE2.
template <int W>
constexpr int kPackedVectors = W == 4 ? 3 : 2;

template <int W>
struct Packed {
  static constexpr int T = kPackedVectors<W> * W;
  int rows = 0, k = 0, tiles = 0;
  std::vector<double> data;

  void pack(const double* x, int ldx, int row0, int n, int k0, int k1) {
    rows = n - row0;
    k = k1 - k0;
    tiles = (rows + T - 1) / T;
    data.assign(static_cast<std::size_t>(tiles) * T * k, 0.0);
    for (int kk = 0; kk < k; ++kk) {
      const double* col = x + static_cast<long>(k0 + kk) * ldx + row0;
      for (int r = 0; r < rows; ++r)
        data[(static_cast<std::size_t>(r / T) * k + kk) * T + r % T] = col[r];
    }
  }
  const double* tile(int t) const { return data.data() + static_cast<std::size_t>(t) * T * k; }
  /// Row r's entry for the first k; the next k is T further.
  const double* row(int r) const { return tile(r / T) + r % T; }
};

/// The lower triangle of the square C[row0.., row0..] (rows and columns row0 .. row0 +
/// p.rows): C(i, j) -= sum over the packed k of P(i, k) P(j, k), from zero instead of C
/// when !kLoad. Blocks crossing the diagonal also write entries above it (scratch);
/// blocks crossing the matrix's edge go through a local copy.
template <int W, bool kLoad>
void packed_lower(const Packed<W>& p, double* c, int ldc) {
  constexpr int T = Packed<W>::T, NC = 4;
  static_assert(T % NC == 0);
  const int m = p.rows;
  double local[NC * T];
  for (int t = 0; t < p.tiles; ++t) {
    const int r0 = t * T;
    const int last = r0 + T < m ? r0 + T : m;  // rows [r0, last)
    const double* x = p.tile(t);
    for (int c0 = 0; c0 < last; c0 += NC) {
      const int nc = c0 + NC < m ? NC : m - c0;
      const double* y = p.row(c0);
      double* out = c + static_cast<long>(c0) * ldc + r0;
      if (last - r0 == T && nc == NC) {
        block<W, kPackedVectors<W>, NC, kLoad>(x, T, y, T, p.k, out, ldc);
        continue;
      }
      for (int j = 0; j < nc; ++j)
        for (int r = 0; r < last - r0; ++r) local[j * T + r] = out[static_cast<long>(j) * ldc + r];
      block<W, kPackedVectors<W>, NC, kLoad>(x, T, y, T, p.k, local, T);
      for (int j = 0; j < nc; ++j)
        for (int r = 0; r < last - r0; ++r) out[static_cast<long>(j) * ldc + r] = local[j * T + r];
    }
  }
}

constexpr int kGroup = 4;   // columns finished together
constexpr int kPanel = 64;  // columns whose products update the rest at once (a multiple of kGroup)

/// Right-looking by panels of kPanel columns; in a panel, left-looking by groups of
/// kGroup columns. Entry (i, j) gets its products for k < j in increasing k either way.
template <int W>
bool factor(double* a, int n, int ld) {
  Packed<W> panel;
  for (int p0 = 0; p0 < n; p0 += kPanel) {
    const int p1 = p0 + kPanel < n ? p0 + kPanel : n;
    for (int g0 = p0; g0 < p1; g0 += kGroup) {
      const int g1 = g0 + kGroup < p1 ? g0 + kGroup : p1;
      if (g0 > p0) update<W, true>(a, ld, a, ld, p0, g0, a, ld, g0, n, g0, g1 - g0);
      for (int j = g0; j < g1; ++j) {
        double* aj = a + static_cast<long>(j) * ld;
        for (int k = g0; k < j; ++k) {
          const double* ak = a + static_cast<long>(k) * ld;
          const double ljk = ak[j];
          for (int i = j; i < n; ++i) aj[i] -= ak[i] * ljk;
        }
        const double pivot = aj[j];
        if (!(pivot > 0)) return false;
        const double d = __builtin_sqrt(pivot);
        aj[j] = d;
        for (int i = j + 1; i < n; ++i) aj[i] /= d;
      }
    }
    if (p1 == n) break;
    panel.pack(a, ld, p1, n, p0, p1);
    packed_lower<W, true>(panel, a + static_cast<long>(p1) * ld + p1, ld);
  }
  return true;
}

template <int W>
void gram(const double* x, int n, int k, int ldx, double* c, int ldc, bool from_zero) {
  Packed<W> p;
  p.pack(x, ldx, 0, n, 0, k);
  if (from_zero)
    packed_lower<W, false>(p, c, ldc);
  else
    packed_lower<W, true>(p, c, ldc);
}

/// C (m x n) minus X Y^T, or -X Y^T when from_zero, in k order (X: m x k, Y: n x k).
template <int W>
void product(const double* x, int ldx, const double* y, int ldy, int m, int n, int k, double* c,
             int ldc, bool from_zero) {
  for (int j0 = 0; j0 < n; j0 += kGroup) {
    const int nc = j0 + kGroup < n ? kGroup : n - j0;
    if (from_zero)
      update<W, false>(x, ldx, y, ldy, 0, k, c, ldc, 0, m, j0, nc);
    else
      update<W, true>(x, ldx, y, ldy, 0, k, c, ldc, 0, m, j0, nc);
  }
}

}  // namespace
}  // namespace irl::mlp
