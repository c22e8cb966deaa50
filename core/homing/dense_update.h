#pragma once
// The dense half of the local map EKF's update (Goedemé et al. 2005; docs/algorithms.md 4.2),
// on column-major arrays: factor S = L L^T, apply the gain, and downdate P by W^T W with
// W = L^-1 (P H^T)^T. Two builds of one source: Eigen's default (SSE2) kernels and, chosen
// at run time where the CPU has them (x86-64 builds), AVX2 + FMA kernels (2.2 to 2.5 times the
// speed at a state of 614, BM_EkfDenseUpdate; their rounding differs in the last bits, so
// results may differ between CPUs with and without AVX2 + FMA, never between runs or thread
// counts on one machine).
//
//   hl::detail::DenseUpdate u = hl::detail::denseUpdate();   // DenseKernel::Best
//   if (!u.factor(S.data(), m)) ...;                           // S's lower half -> L
//   u.solve(S.data(), m, B.data(), k);                         // B <- S^-1 B
//   u.gain(S.data(), m, PHt.data(), n, nu.data(), out.data()); // out = P H^T S^-1 nu
//   u.downdate(S.data(), m, PHt.data(), n, P.data());          // P -= P H^T S^-1 H P (PHt overwritten)

namespace hl::detail {

struct DenseUpdate {
  const char* name;  // "avx2" or "sse2"
  bool (*factor)(double* S, long m);
  void (*solve)(const double* L, long m, double* B, long k);  // B (m x k) <- S^-1 B
  void (*gain)(const double* L, long m, const double* PHt, long n, const double* nu, double* out);
  void (*downdate)(const double* L, long m, double* PHt, long n, double* P);  // PHt is overwritten
};

enum class DenseKernel { Best, Portable };
DenseUpdate denseUpdate(DenseKernel k = DenseKernel::Best);

}  // namespace hl::detail
