// The AVX2 + FMA build of dense_update_impl.h (compiled with -mavx2 -mfma; called only where
// the CPU has both). Eigen is renamed here, so none of its template code compiled for AVX2
// can stand in for the default build's at link time; house_isolated_simd checks that this
// object defines no shared (weak) symbol outside that namespace.
#define Eigen hl_eigen_avx2
#define DENSE_UPDATE_SUFFIX Avx2
#include "homing/dense_update_impl.h"
