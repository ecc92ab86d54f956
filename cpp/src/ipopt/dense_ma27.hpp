#pragma once

namespace omnitraj {

/// Makes Ipopt's linear_solver=ma27 use the dense LAPACK MA27 stand-in (idempotent, thread-safe).
void register_dense_ma27();

/// The four routines with HSL MA27's Fortran interface (all arguments by pointer, 1-based
/// IRN/ICN, ICNTL[30], CNTL[5], INFO[20]); exposed for tests and direct use.
namespace dense_ma27 {
void ma27id(int* icntl, double* cntl);
void ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep,
            int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl, int* info, double* ops);
void ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw,
            int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl,
            int* info);
void ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs,
            int* iw1, int* nsteps, int* icntl, double* cntl);
}  // namespace dense_ma27

}  // namespace omnitraj
