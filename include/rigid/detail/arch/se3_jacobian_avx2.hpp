// rigid — internal: SE3's Jacobian blocks on AVX2 + FMA registers (double precision).
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <type_traits>

#include "rigid/common.hpp"
#include "rigid/detail/formulas/se3_jacobian_scalars.hpp"

/// 1 where the target has AVX2 and FMA (GCC or Clang): SE3's Jacobian blocks in registers.
#if defined(__AVX2__) && defined(__FMA__) && defined(__GNUC__)
#define RIGID_DETAIL_AVX2_FMA 1
#include <immintrin.h>
#else
#define RIGID_DETAIL_AVX2_FMA 0
#endif

namespace rigid::detail {

#if RIGID_DETAIL_AVX2_FMA
/// The double-precision se3_jacobian_blocks (below) on 4-lane registers (x, y, z, 0), for a
/// column-major 6x6 destination p with column stride os. Column j of G is
/// (1 - beta s) e_j + beta w_j w + alpha w x e_j, column j of DG is
/// -m e_j + (beta v_j + k w_j) w + beta w_j v + u x e_j (k, m, u as in the scalar version), and
/// x e_j is a lane permutation with signs: 15 stores and about 50 vector operations instead of
/// 36 stores and 80 scalar ones.
EIGEN_ALWAYS_INLINE void se3_jacobian_blocks_avx2(const Vector3<double>& v,
                                                  const Vector3<double>& w, double alpha,
                                                  double beta, double dalpha, double dbeta,
                                                  double* p, Eigen::Index os) noexcept {
  const Se3JacobianScalars<double> c(v, w, beta, dalpha, dbeta);
  const __m256d W = _mm256_setr_pd(w(0), w(1), w(2), 0.0);
  const __m256d V = _mm256_setr_pd(v(0), v(1), v(2), 0.0);
  const __m256d bt = _mm256_set1_pd(beta);
  const __m256d U =
      _mm256_fmadd_pd(_mm256_set1_pd(alpha), V, _mm256_mul_pd(_mm256_set1_pd(c.du), W));
  const __m256d BW = _mm256_mul_pd(bt, W);                                          // beta w
  const __m256d C = _mm256_fmadd_pd(bt, V, _mm256_mul_pd(_mm256_set1_pd(c.k), W));  // beta v + k w
  const __m256d gd = _mm256_set1_pd(c.gd), mm = _mm256_set1_pd(-c.m);
  const __m256d zero = _mm256_setzero_pd();
  // x e_0 = (0, x2, -x1), x e_1 = (-x2, 0, x0), x e_2 = (x1, -x0, 0): lane 3 (zero) supplies
  // the zero entry.
  const __m256d sg0 = _mm256_setr_pd(1.0, 1.0, -1.0, 1.0),
                sg1 = _mm256_setr_pd(-1.0, 1.0, 1.0, 1.0),
                sg2 = _mm256_setr_pd(1.0, -1.0, 1.0, 1.0);
  const __m256d al = _mm256_set1_pd(alpha);
  const auto column = [&](auto j_tag, __m256d sg, __m256d pw, __m256d pu) {
    constexpr int j = decltype(j_tag)::value;
    constexpr int bc = j * 0x55;  // broadcast lane j
    const __m256d bwj = _mm256_permute4x64_pd(BW, bc);
    const __m256d g = _mm256_fmadd_pd(
        bwj, W, _mm256_fmadd_pd(_mm256_mul_pd(al, sg), pw, _mm256_blend_pd(zero, gd, 1 << j)));
    const __m256d dg = _mm256_fmadd_pd(
        _mm256_permute4x64_pd(C, bc), W,
        _mm256_fmadd_pd(bwj, V, _mm256_fmadd_pd(sg, pu, _mm256_blend_pd(zero, mm, 1 << j))));
    double* lo = p + j * os;                            // column j: (G e_j, 0)
    double* hi = p + (3 + j) * os;                      // column 3 + j: (DG e_j, G e_j)
    _mm256_storeu_pd(lo, _mm256_blend_pd(g, zero, 8));  // row 3 is 0 even for NaN input
    _mm_storeu_pd(lo + 4, _mm_setzero_pd());
    _mm256_storeu_pd(hi, dg);  // row 3 is rewritten next
    _mm_storeu_pd(hi + 3, _mm256_castpd256_pd128(g));
    _mm_store_sd(hi + 5, _mm256_extractf128_pd(g, 1));
  };
  // Lanes (3, 2, 1, 3), (2, 3, 0, 3) and (1, 0, 3, 3) of x.
  column(std::integral_constant<int, 0>{}, sg0, _mm256_permute4x64_pd(W, 0xDB),
         _mm256_permute4x64_pd(U, 0xDB));
  column(std::integral_constant<int, 1>{}, sg1, _mm256_permute4x64_pd(W, 0xCE),
         _mm256_permute4x64_pd(U, 0xCE));
  column(std::integral_constant<int, 2>{}, sg2, _mm256_permute4x64_pd(W, 0xF1),
         _mm256_permute4x64_pd(U, 0xF1));
}
#endif

}  // namespace rigid::detail
