#include "linear_solve.hpp"

#include <algorithm>
#include <vector>

#include "seakeep/common/errors.hpp"

#ifdef SEAKEEP_HAVE_LAPACK
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda,
             const int* ipiv, std::complex<double>* b, const int* ldb, int* info, std::size_t);
void zgecon_(const char* norm, const int* n, const std::complex<double>* a, const int* lda, const double* anorm,
             double* rcond, std::complex<double>* work, double* rwork, int* info, std::size_t);
void zgels_(const char* trans, const int* m, const int* n, const int* nrhs, std::complex<double>* a, const int* lda,
            std::complex<double>* b, const int* ldb, std::complex<double>* work, const int* lwork, int* info,
            std::size_t);
void ztrcon_(const char* norm, const char* uplo, const char* diag, const int* n, const std::complex<double>* a,
             const int* lda, double* rcond, std::complex<double>* work, double* rwork, int* info, std::size_t,
             std::size_t, std::size_t);
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t, std::size_t);
void openblas_set_num_threads(int);
int openblas_get_num_procs(void);
}
#endif

namespace seakeep::panel3d::detail {

bool lapack_available() {
#ifdef SEAKEEP_HAVE_LAPACK
  return true;
#else
  return false;
#endif
}

void set_blas_threads([[maybe_unused]] int threads) {
#ifdef SEAKEEP_HAVE_LAPACK
  openblas_set_num_threads(threads > 0 ? threads : openblas_get_num_procs());
#endif
}

namespace {
// C -= A op(B), op(B) = B or B^T.
void subtract(const Eigen::Ref<const Eigen::MatrixXcd>& A, const Eigen::Ref<const Eigen::MatrixXcd>& B,
              Eigen::Ref<Eigen::MatrixXcd> C, bool transpose_b, [[maybe_unused]] bool use_blas) {
  const Eigen::Index b_rows = transpose_b ? B.cols() : B.rows(), b_cols = transpose_b ? B.rows() : B.cols();
  if (A.rows() != C.rows() || b_cols != C.cols() || A.cols() != b_rows)
    throw NumericalError("subtract_product: inconsistent matrix sizes");
  if (C.size() == 0 || A.cols() == 0) return;
#ifdef SEAKEEP_HAVE_LAPACK
  if (use_blas) {
    const int m = static_cast<int>(C.rows()), n = static_cast<int>(C.cols()), k = static_cast<int>(A.cols());
    const int lda = static_cast<int>(A.outerStride()), ldb = static_cast<int>(B.outerStride()),
              ldc = static_cast<int>(C.outerStride());
    const std::complex<double> minus_one(-1.0), one(1.0);
    zgemm_("N", transpose_b ? "T" : "N", &m, &n, &k, &minus_one, A.data(), &lda, B.data(), &ldb, &one, C.data(),
           &ldc, 1, 1);
    return;
  }
#endif
  if (transpose_b)
    C.noalias() -= A * B.transpose();
  else
    C.noalias() -= A * B;
}
}  // namespace

void subtract_product_transposed(const Eigen::Ref<const Eigen::MatrixXcd>& A,
                                 const Eigen::Ref<const Eigen::MatrixXcd>& B, Eigen::Ref<Eigen::MatrixXcd> C,
                                 bool use_blas) {
  subtract(A, B, C, true, use_blas);
}

void subtract_product(const Eigen::Ref<const Eigen::MatrixXcd>& A, const Eigen::Ref<const Eigen::MatrixXcd>& B,
                      Eigen::Ref<Eigen::MatrixXcd> C, bool use_blas) {
  subtract(A, B, C, false, use_blas);
}

double solve_dense(Eigen::Ref<Eigen::MatrixXcd> A, Eigen::MatrixXcd& B, bool use_lapack) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols()), nrhs = static_cast<int>(B.cols());
  const int lda = static_cast<int>(A.outerStride());
  if (m < n || B.rows() != m) throw NumericalError("solve_dense: inconsistent matrix sizes");
#ifdef SEAKEEP_HAVE_LAPACK
  if (use_lapack) {
    int info = 0;
    if (m == n) {
      // 1-norm for zgecon: |a| as sqrt(re^2 + im^2) (vectorises; std::abs is a hypot per entry).
      const double anorm = A.cwiseAbs2().cwiseSqrt().colwise().sum().maxCoeff();
      std::vector<int> pivots(n);
      zgetrf_(&m, &n, A.data(), &lda, pivots.data(), &info);
      if (info > 0) throw NumericalError("singular influence matrix (zgetrf info " + std::to_string(info) + ")");
      double rcond = 0.0;
      std::vector<std::complex<double>> work(2 * n);
      std::vector<double> rwork(2 * n);
      zgecon_("1", &n, A.data(), &lda, &anorm, &rcond, work.data(), rwork.data(), &info, 1);
      zgetrs_("N", &n, &nrhs, A.data(), &lda, pivots.data(), B.data(), &m, &info, 1);
      return rcond;
    }
    std::complex<double> query;
    int lwork = -1;
    zgels_("N", &m, &n, &nrhs, A.data(), &lda, B.data(), &m, &query, &lwork, &info, 1);
    lwork = static_cast<int>(query.real());
    std::vector<std::complex<double>> work(std::max(1, lwork));
    zgels_("N", &m, &n, &nrhs, A.data(), &lda, B.data(), &m, work.data(), &lwork, &info, 1);
    if (info > 0) throw NumericalError("rank-deficient least-squares system (zgels info " + std::to_string(info) + ")");
    double rcond = 0.0;
    std::vector<std::complex<double>> w2(2 * n);
    std::vector<double> rwork(n);
    ztrcon_("1", "U", "N", &n, A.data(), &lda, &rcond, w2.data(), rwork.data(), &info, 1, 1, 1);
    B.conservativeResize(n, Eigen::NoChange);
    return rcond;
  }
#endif
  if (m == n) {
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
    const double rcond = lu.rcond();
    B = lu.solve(B);
    return rcond;
  }
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(A);
  const Eigen::VectorXd d = qr.matrixQR().diagonal().cwiseAbs();
  Eigen::MatrixXcd X = qr.solve(B);
  B = X;
  return d.maxCoeff() > 0 ? d.minCoeff() / d.maxCoeff() : 0.0;  // crude without LAPACK
}

}  // namespace seakeep::panel3d::detail
