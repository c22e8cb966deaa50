#include "homing/dense_update.h"

#define DENSE_UPDATE_SUFFIX Sse2
#include "homing/dense_update_impl.h"

namespace hl::detail {

#ifdef HL_HAVE_AVX2_DENSE_UPDATE
bool denseFactorAvx2(double* S, long m);
void denseSolveAvx2(const double* L, long m, double* B, long k);
void denseGainAvx2(const double* L, long m, const double* PHt, long n, const double* nu, double* out);
void denseDowndateAvx2(const double* L, long m, double* PHt, long n, double* P);
#endif

DenseUpdate denseUpdate(DenseKernel k) {
#ifdef HL_HAVE_AVX2_DENSE_UPDATE
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  if (k == DenseKernel::Best && avx2)
    return {"avx2", denseFactorAvx2, denseSolveAvx2, denseGainAvx2, denseDowndateAvx2};
#else
  (void)k;
#endif
  return {"sse2", denseFactorSse2, denseSolveSse2, denseGainSse2, denseDowndateSse2};
}

}  // namespace hl::detail
