#pragma once

namespace omnitraj::detail {

/// The eigenvalues of an n x n upper Hessenberg matrix h (column-major, leading dimension ld),
/// overwritten: Francis's implicit double-shift QR, eigenvalues only. Each sweep updates only the
/// unreduced window it works on (no Schur form, no vectors), and the matrix already is Hessenberg,
/// so nothing is reduced first: about 10 w^2 flops per sweep of a window of order w, in place,
/// without allocation. Eigenvalue k is wr[k] + i wi[k] (complex pairs conjugate, adjacent).
/// Returns false where an eigenvalue has not converged in 30 sweeps (then wr, wi are incomplete).
bool hessenberg_eigenvalues(double* h, int n, int ld, double* wr, double* wi);

}  // namespace omnitraj::detail
