#pragma once
// Dense complex solves for the panel method: LU (square) or least squares (QR, with the lid
// rows), through LAPACK (OpenBLAS) when available, else Eigen. Private to panel3d.
#include <Eigen/Dense>

#include "seakeep/common/types.hpp"

namespace seakeep::panel3d::detail {

/// Solves A X = B in place of B (square A: LU with partial pivoting; taller A: least
/// squares by Householder QR). A is destroyed. Returns the reciprocal condition estimate
/// (1-norm; of R for least squares). Throws NumericalError on a singular matrix. A may be a
/// block of a taller matrix (its leading dimension is A.outerStride()).
double solve_dense(Eigen::Ref<Eigen::MatrixXcd> A, Eigen::MatrixXcd& B, bool use_lapack);

/// Whether the LAPACK path was compiled in.
bool lapack_available();

/// Limits the BLAS threads (1 inside parallel frequency loops; 0 restores one per core).
void set_blas_threads(int threads);

/// C -= A B^T (complex; blocks of column-major matrices): zgemm when LAPACK (OpenBLAS) is
/// compiled in and `use_blas` (PanelOptions::use_lapack), about twice Eigen's speed for the
/// wave part's 7 x n x 64 products, else Eigen. Called from several threads at once: the
/// caller keeps BLAS on one thread meanwhile.
void subtract_product_transposed(const Eigen::Ref<const Eigen::MatrixXcd>& A,
                                 const Eigen::Ref<const Eigen::MatrixXcd>& B, Eigen::Ref<Eigen::MatrixXcd> C,
                                 bool use_blas = true);
/// C -= A B, the same way.
void subtract_product(const Eigen::Ref<const Eigen::MatrixXcd>& A, const Eigen::Ref<const Eigen::MatrixXcd>& B,
                      Eigen::Ref<Eigen::MatrixXcd> C, bool use_blas = true);

}  // namespace seakeep::panel3d::detail
