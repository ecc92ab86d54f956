// MA27 interface on a dense Bunch-Kaufman factorization (LAPACK dsytrf/dsytrs).
//
// For the small KKT systems of trajectory problems a dense factorization beats MUMPS' sparse
// machinery, and unlike Debian's MUMPS it is reentrant. Everything a later call needs lives in
// the caller's A/IW/IKEEP arrays (MA27CD sees nothing else), so there is no hidden state and
// concurrent Ipopt instances cannot interfere.
//
// Storage (0-based):
//   IKEEP[0]        dsytrf workspace length, chosen by MA27AD
//   IW[0], IW[1]    N and NZ as seen by MA27BD (NZ locates the factor in A)
//   IW[2 .. 2+N)    dsytrf pivot information
//   A[0 .. NZ)      caller's entries
//   A[NZ .. NZ+N)   symmetric scaling S
//   then N*N        factor of S*A*S (column-major, lower triangle), then dsytrf workspace.
#include "dense_ma27.hpp"

#include "HSLLoader.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <type_traits>

// Reference LAPACK is built with gfortran, which expects the hidden CHARACTER length
// arguments; leaving them out is undefined behaviour that has corrupted stacks in practice.
extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info, std::size_t uplo_len);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t uplo_len);
}

static_assert(std::is_same<ipfint, int>::value, "Ipopt's Fortran INTEGER must be int");

namespace omnitraj {
namespace dense_ma27 {
namespace {

constexpr int kIwHeader = 2;

std::int64_t real_space(int n, int nz, int lwork) {
  return std::int64_t(nz) + n + std::int64_t(n) * n + lwork;
}

// Symmetric Ruiz equilibration (every row's largest entry driven to ~1). It makes one absolute
// pivot tolerance meaningful: barrier terms of 1e10 next to O(1) Jacobian entries would
// otherwise make legitimate pivots look negligible relative to ||A||.
void equilibrate(int n, double* f, double* s, double* rowmax) {
  std::fill(s, s + n, 1.0);
  for (int iter = 0; iter < 20; ++iter) {
    std::fill(rowmax, rowmax + n, 0.0);
    for (int c = 0; c < n; ++c) {
      for (int r = c; r < n; ++r) {
        const double v = std::abs(f[std::size_t(c) * n + r]);
        rowmax[r] = std::max(rowmax[r], v);
        rowmax[c] = std::max(rowmax[c], v);
      }
    }
    const bool converged = std::all_of(rowmax, rowmax + n, [](double m) {
      return m == 0.0 || std::abs(1.0 - m) <= 0.1;
    });
    if (converged) return;
    for (int i = 0; i < n; ++i) {
      rowmax[i] = rowmax[i] > 0.0 ? 1.0 / std::sqrt(rowmax[i]) : 1.0;
      s[i] *= rowmax[i];
    }
    for (int c = 0; c < n; ++c) {
      for (int r = c; r < n; ++r) f[std::size_t(c) * n + r] *= rowmax[r] * rowmax[c];
    }
  }
}

// Eigenvalues of the 2x2 pivot block [a b; b c], larger magnitude first. The smaller one comes
// from the determinant: accurate for Bunch-Kaufman blocks, where |b| dominates, so its sign
// (the inertia) is reliable.
void eigenvalues_2x2(double a, double b, double c, double& big, double& small) {
  const double mid = 0.5 * (a + c);
  const double rad = std::hypot(0.5 * (a - c), b);
  big = mid >= 0.0 ? mid + rad : mid - rad;
  small = big != 0.0 ? (a * c - b * b) / big : 0.0;
}

// Pivot eigenvalues below tol count as zero (rank deficiency) and are replaced by nonzero
// values of the factor's scale, `unit`. Ipopt then sees MA27's "singular" flag, yet MA27CD
// stays finite and still solves consistent singular systems (ma27_ignore_singularity=yes),
// because the replacement only acts outside the range of A.
struct PivotCheck {
  double tol, unit;
  int rank, negative = 0;

  bool zero(double lambda) {
    if (std::abs(lambda) <= tol) {
      --rank;
      return true;
    }
    negative += lambda < 0.0;
    return false;
  }

  void block_1x1(double& d) {
    if (zero(d)) d = unit;
  }

  void block_2x2(double& a, double& b, double& c) {
    double big, small;
    eigenvalues_2x2(a, b, c, big, small);
    const bool big_zero = zero(big);
    if (!zero(small)) return;
    double vx = b, vy = big - a;  // eigenvector of big, from the better conditioned row
    if (std::hypot(big - c, b) > std::hypot(vx, vy)) {
      vx = big - c;
      vy = b;
    }
    const double norm = std::hypot(vx, vy);
    vx /= norm;
    vy /= norm;
    // Opposite signs keep the rebuilt off-diagonal away from zero; dsytrs divides by it.
    const double l0 = big_zero ? unit : big;
    const double l1 = -l0;
    a = l0 * vx * vx + l1 * vy * vy;
    b = (l0 - l1) * vx * vy;
    c = l0 * vy * vy + l1 * vx * vx;
  }
};

// Clears INFO and checks N >= 1 and NZ >= 0, flagging MA27's errors -1 and -2 as MA27AD and MA27BD do.
bool sizes_valid(int n, int nz, int* info) {
  std::fill(info, info + 20, 0);
  if (n < 1) {
    info[0] = -1;
    info[1] = n;
  } else if (nz < 0) {
    info[0] = -2;
    info[1] = nz;
  }
  return info[0] == 0;
}

}  // namespace

void ma27id(int* icntl, double* cntl) {
  // HSL's documented defaults, for callers that inspect them; none of them changes the result.
  std::fill(icntl, icntl + 30, 0);
  icntl[0] = 6;
  icntl[1] = 6;
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;
  cntl[1] = 1.0;
}

// IFLAG (a caller-supplied pivot order) is ignored: the dense factorization pivots itself.
void ma27ad(int* n_in, int* nz_in, const int* irn, const int* icn, int*, int*, int* ikeep, int*,
            int* nsteps, int*, int*, double*, int* info, double* ops) {
  const int n = *n_in, nz = *nz_in;
  if (!sizes_valid(n, nz, info)) return;
  double lwork_opt = 0.0, dummy_a = 0.0;
  int query = -1, dummy_ipiv = 0, lapack_info = 0;
  dsytrf_("L", &n, &dummy_a, &n, &dummy_ipiv, &lwork_opt, &query, &lapack_info, 1);
  const int lwork = std::max(n, int(lwork_opt));  // at least N: MA27BD also needs N scratch
  const std::int64_t la = real_space(n, nz, lwork);
  if (la > std::numeric_limits<int>::max()) {  // a dense factor of this order overflows LA
    info[0] = -1;
    info[1] = n;
    return;
  }
  int out_of_range = 0;
  for (int k = 0; k < nz; ++k) {
    out_of_range += irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n;
  }
  if (out_of_range > 0) {  // MA27's warning: such entries are ignored
    info[0] = 1;
    info[1] = out_of_range;
  }
  ikeep[0] = lwork;
  info[2] = info[4] = int(la);            // NRLTOT, NRLNEC
  info[3] = info[5] = n + kIwHeader;      // NIRTOT, NIRNEC
  info[6] = n * n;                        // NRLADU
  info[7] = n + kIwHeader;                // NIRADU
  *nsteps = n;
  *ops = double(n) * n * n / 3.0;
}

void ma27bd(int* n_in, int* nz_in, const int* irn, const int* icn, double* a, int* la, int* iw,
            int* liw, int* ikeep, int*, int* maxfrt, int*, int*, double*, int* info) {
  const int n = *n_in, nz = *nz_in;
  if (!sizes_valid(n, nz, info)) return;
  if (*liw < n + kIwHeader) {
    info[0] = -3;
    info[1] = n + kIwHeader;
    return;
  }
  const int lwork = ikeep[0];
  const std::int64_t need = real_space(n, nz, lwork);
  if (*la < need) {
    info[0] = -4;
    info[1] = int(std::min<std::int64_t>(need, std::numeric_limits<int>::max()));
    return;
  }
  double* s = a + nz;
  double* f = s + n;
  double* work = f + std::size_t(n) * n;
  int* ipiv = iw + kIwHeader;

  std::fill(f, work, 0.0);
  for (int k = 0; k < nz; ++k) {
    const int i = irn[k], j = icn[k];
    if (i < 1 || i > n || j < 1 || j > n) continue;  // reported by MA27AD, ignored as in MA27
    f[std::size_t(std::min(i, j) - 1) * n + (std::max(i, j) - 1)] += a[k];
  }
  equilibrate(n, f, s, work);
  int lapack_info = 0;  // > 0 flags an exactly zero pivot, which the tolerance below catches
  dsytrf_("L", &n, f, &n, ipiv, work, &lwork, &lapack_info, 1);

  double dmax = 0.0;
  for (int k = 0; k < n; k += ipiv[k] > 0 ? 1 : 2) {
    const double* d = f + std::size_t(k) * n + k;
    double big = d[0], small = 0.0;
    if (ipiv[k] < 0) eigenvalues_2x2(d[0], d[1], d[n + 1], big, small);
    dmax = std::max(dmax, std::abs(big));
  }
  // Bunch-Kaufman is not rank revealing, so this is a heuristic: on random rank-deficient
  // matrices the spurious pivots stayed below ~2e3 n eps max|D| (all but ~0.1% of them, which
  // then go unflagged), while genuine pivots of matrices with condition numbers up to 1e6
  // stayed above ~2e5 n eps max|D|. (Real MA27 with CNTL(3)=0 flags exact zeros only.)
  PivotCheck check{1e4 * n * std::numeric_limits<double>::epsilon() * dmax,
                   dmax > 0.0 ? dmax : 1.0, n};
  int two_by_two = 0;
  for (int k = 0; k < n;) {
    double* d = f + std::size_t(k) * n + k;
    if (ipiv[k] > 0) {
      check.block_1x1(d[0]);
      k += 1;
    } else {
      check.block_2x2(d[0], d[1], d[n + 1]);
      ++two_by_two;
      k += 2;
    }
  }
  iw[0] = n;
  iw[1] = nz;
  if (check.rank < n) {
    info[0] = 3;
    info[1] = check.rank;
  }
  info[8] = n * n + n;         // NRLBDU
  info[9] = n + kIwHeader;     // NIRBDU
  info[13] = two_by_two;       // NTWO
  info[14] = check.negative;   // NEIG
  *maxfrt = n;
}

void ma27cd(int*, double* a, int*, int* iw, int*, double*, int*, double* rhs, int*, int*, int*,
            double*) {
  const int n = iw[0];
  const double* s = a + iw[1];
  const double* f = s + n;
  const int one = 1;
  int lapack_info = 0;
  for (int i = 0; i < n; ++i) rhs[i] *= s[i];
  dsytrs_("L", &n, &one, f, &n, iw + kIwHeader, rhs, &n, &lapack_info, 1);
  for (int i = 0; i < n; ++i) rhs[i] *= s[i];
}

}  // namespace dense_ma27

// Ipopt 3.11.9 (Debian, built with the linear solver loader and without HSL) creates the MA27
// interface in AlgorithmBuilder::BuildBasicAlgorithm and calls LSL_loadHSL (dlopen of
// libhsl.so, an OPTION_INVALID exception if absent) only if LSL_isMA27available() is false.
// That test merely checks the function pointers that LSL_setMA27 stores, so after this call
// no HSL library is needed. MC19 scaling is looked up the same way and is not provided here,
// so linear_system_scaling must stay at its default (none in this build), not mc19.
void register_dense_ma27() {
  // LSL_setMA27 writes process-wide pointers; writing them once avoids a data race with
  // solves that are already running in other threads.
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA27(dense_ma27::ma27ad, dense_ma27::ma27bd, dense_ma27::ma27cd, dense_ma27::ma27id);
  });
}

}  // namespace omnitraj
