// The body of hl::detail::DenseUpdate's functions, compiled twice (dense_update.cpp and
// dense_update_avx2.cpp, which renames Eigen by a macro first). Each includes it once, with
// DENSE_UPDATE_SUFFIX naming its functions; hence no #pragma once.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#define DENSE_UPDATE_CAT2(a, b) a##b
#define DENSE_UPDATE_CAT(a, b) DENSE_UPDATE_CAT2(a, b)
#define DENSE_UPDATE_FN(name) DENSE_UPDATE_CAT(name, DENSE_UPDATE_SUFFIX)

namespace hl::detail {

bool DENSE_UPDATE_FN(denseFactor)(double* S, long m) {
  Eigen::Map<Eigen::MatrixXd> s(S, m, m);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(s);  // in place: the lower half becomes L
  return llt.info() == Eigen::Success;
}

void DENSE_UPDATE_FN(denseSolve)(const double* L, long m, double* B, long k) {
  const Eigen::Map<const Eigen::MatrixXd> l(L, m, m);
  Eigen::Map<Eigen::MatrixXd> b(B, m, k);
  l.triangularView<Eigen::Lower>().solveInPlace(b);
  l.triangularView<Eigen::Lower>().transpose().solveInPlace(b);
}

void DENSE_UPDATE_FN(denseGain)(const double* L, long m, const double* PHt, long n, const double* nu, double* out) {
  const Eigen::Map<const Eigen::MatrixXd> l(L, m, m), pht(PHt, n, m);
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(nu, m);
  l.triangularView<Eigen::Lower>().solveInPlace(y);
  l.triangularView<Eigen::Lower>().transpose().solveInPlace(y);
  Eigen::Map<Eigen::VectorXd>(out, n).noalias() = pht * y;
}

void DENSE_UPDATE_FN(denseDowndate)(const double* L, long m, double* PHt, long n, double* P) {
  const Eigen::Map<const Eigen::MatrixXd> l(L, m, m);
  Eigen::Map<Eigen::MatrixXd> w(PHt, n, m), p(P, n, n);
  // W^T = P H^T L^-T in place (n x m, the layout P H^T already has: a transposed copy cost
  // more than the solve), then P -= W^T W on the lower half and mirrored.
  l.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(w);
  p.selfadjointView<Eigen::Lower>().rankUpdate(w, -1.0);
  p.triangularView<Eigen::StrictlyUpper>() = p.transpose();
}

}  // namespace hl::detail

#undef DENSE_UPDATE_FN
#undef DENSE_UPDATE_CAT
#undef DENSE_UPDATE_CAT2
