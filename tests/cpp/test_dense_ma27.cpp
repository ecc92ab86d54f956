// Direct tests of the dense MA27 routines against Eigen references.
#include "check.hpp"

#include "ipopt/dense_ma27.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace ma = omnitraj::dense_ma27;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

struct Triplets {
  std::vector<int> irn, icn;
  std::vector<double> val;
};

// One triangle of M in random order and orientation; some entries are split into parts that
// MA27 must sum, and zero off-diagonals are mostly left out.
Triplets scatter(const MatrixXd& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Triplets t;
  auto add = [&](int i, int j, double v) {
    if (u(rng) < 0.5) std::swap(i, j);
    t.irn.push_back(i + 1);
    t.icn.push_back(j + 1);
    t.val.push_back(v);
  };
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = j; i < m.rows(); ++i) {
      const double v = m(i, j);
      if (v == 0.0 && i != j && u(rng) < 0.9) continue;
      const double r = u(rng);
      if (r < 0.15) {
        const double w = u(rng) * 2.0 - 0.5;
        add(i, j, w * v);
        add(i, j, (1.0 - w) * v);
      } else if (r < 0.2) {
        add(i, j, 0.25 * v);
        add(i, j, 0.5 * v);
        add(i, j, 0.25 * v);
      } else {
        add(i, j, v);
      }
    }
  }
  std::vector<int> perm(t.val.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Triplets s;
  for (int p : perm) {
    s.irn.push_back(t.irn[p]);
    s.icn.push_back(t.icn[p]);
    s.val.push_back(t.val[p]);
  }
  return s;
}

// Drives the routines the way Ipopt's Ma27TSolverInterface does (same array sizes).
struct Solver {
  int n = 0, nz = 0, nsteps = 0, maxfrt = 0, la = 0, liw = 0;
  Triplets t;
  std::vector<int> iw, ikeep;
  std::vector<double> a;
  int icntl[30], info_ad[20], info_bd[20];
  double cntl[5], ops = 0.0;

  Solver(int n_, Triplets t_) : n(n_), nz(int(t_.val.size())), t(std::move(t_)) {
    ma::ma27id(icntl, cntl);
    liw = 2 * (2 * nz + 3 * n + 1);
    iw.assign(std::max(liw, 1), 0);
    ikeep.assign(3 * std::max(n, 1), 0);
    std::vector<int> iw1(2 * std::max(n, 1));
    int iflag = 0;
    ma::ma27ad(&n, &nz, t.irn.data(), t.icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(),
               &nsteps, &iflag, icntl, cntl, info_ad, &ops);
    if (info_ad[0] >= 0) resize(5 * info_ad[5], std::max(nz, 5 * info_ad[4]));
  }

  void resize(int new_liw, int new_la) {
    liw = new_liw;
    la = new_la;
    iw.assign(liw, 0);
    a.assign(la, 0.0);
  }

  int factor(const std::vector<double>& values) {
    std::copy(values.begin(), values.end(), a.begin());
    std::vector<int> iw1(2 * n);
    ma::ma27bd(&n, &nz, t.irn.data(), t.icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
               &nsteps, &maxfrt, iw1.data(), icntl, cntl, info_bd);
    return info_bd[0];
  }
  int factor() { return factor(t.val); }

  VectorXd solve(const VectorXd& b) {
    VectorXd x = b;
    std::vector<double> w(maxfrt);
    std::vector<int> iw1(nsteps);
    ma::ma27cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1.data(),
               &nsteps, icntl, cntl);
    return x;
  }
};

double residual(const MatrixXd& m, const VectorXd& x, const VectorXd& b) {
  const double denom = m.cwiseAbs().rowwise().sum().maxCoeff() * x.lpNorm<Eigen::Infinity>();
  return (m * x - b).lpNorm<Eigen::Infinity>() / std::max(denom, 1e-300);
}

int negative_eigenvalues(const MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(m, Eigen::EigenvaluesOnly);
  return int((es.eigenvalues().array() < 0.0).count());
}

MatrixXd random_symmetric(int n, std::mt19937& rng, double density) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MatrixXd m = MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (i == j || u(rng) < density) m(i, j) = m(j, i) = g(rng);
    }
  }
  return m;
}

// [H J'; J -delta*I] with a zero diagonal block when delta == 0, as in Ipopt's KKT systems.
MatrixXd random_kkt(int nx, int nc, double delta, std::mt19937& rng) {
  std::normal_distribution<double> g;
  MatrixXd m = MatrixXd::Zero(nx + nc, nx + nc);
  m.topLeftCorner(nx, nx) = random_symmetric(nx, rng, 0.3);
  for (int i = 0; i < nc; ++i) {
    for (int j = 0; j < nx; ++j) m(nx + i, j) = m(j, nx + i) = g(rng);
  }
  m.bottomRightCorner(nc, nc).diagonal().setConstant(-delta);
  return m;
}

std::string tag(const char* kind, int n) { return std::string(kind) + " n=" + std::to_string(n); }

void check_nonsingular(const MatrixXd& m, std::mt19937& rng, const std::string& what) {
  const int n = int(m.rows());
  Solver s(n, scatter(m, rng));
  CHECK_MESSAGE(s.info_ad[0] == 0, what + ": MA27AD INFO(1)=" + std::to_string(s.info_ad[0]));
  const int flag = s.factor();
  CHECK_MESSAGE(flag == 0, what + ": MA27BD INFO(1)=" + std::to_string(flag));
  const int neg = negative_eigenvalues(m);
  CHECK_MESSAGE(s.info_bd[14] == neg, what + ": negative eigenvalues " + std::to_string(s.info_bd[14]) +
                                  " vs Eigen " + std::to_string(neg));
  std::normal_distribution<double> g;
  double worst = 0.0;
  for (int rhs = 0; rhs < 3; ++rhs) {
    VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = g(rng);
    worst = std::max(worst, residual(m, s.solve(b), b));
  }
  CHECK_MESSAGE(worst < 1e-10, what + ": residual " + std::to_string(worst));
}

void test_random_nonsingular() {
  std::mt19937 rng(12345);
  for (int n = 1; n <= 60; ++n) {
    check_nonsingular(random_symmetric(n, rng, 1.0), rng, tag("dense", n));
    check_nonsingular(random_symmetric(n, rng, 0.2), rng, tag("sparse", n));
  }
}

void test_kkt() {
  std::mt19937 rng(777);
  for (int nx = 1; nx <= 40; nx += 3) {
    for (int nc = 1; nc <= nx; nc += 4) {
      check_nonsingular(random_kkt(nx, nc, 0.0, rng), rng, tag("kkt", nx + nc));
      check_nonsingular(random_kkt(nx, nc, 1e-8, rng), rng, tag("kkt-delta", nx + nc));
    }
  }
}

// Symmetric scaling spanning 1e-6 .. 1e6, like barrier terms next to O(1) entries.
void test_badly_scaled() {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> e(-6.0, 6.0);
  for (int n = 2; n <= 40; n += 2) {
    VectorXd d(n);
    for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, e(rng));
    const MatrixXd m = d.asDiagonal() * random_kkt(n / 2, n - n / 2, 0.0, rng) * d.asDiagonal();
    check_nonsingular(m, rng, tag("scaled-kkt", n));
  }
}

// New values on the same pattern, and several solves per factorization.
void test_refactorize() {
  std::mt19937 rng(99);
  const int n = 25;
  const MatrixXd m1 = random_symmetric(n, rng, 0.4);
  Solver s(n, scatter(m1, rng));
  CHECK_MESSAGE(s.factor() == 0, "refactorize: first factorization");
  std::normal_distribution<double> g;
  // Same pattern, new values.
  MatrixXd m2 = MatrixXd::Zero(n, n);
  std::vector<double> v2(s.t.val.size());
  for (std::size_t k = 0; k < v2.size(); ++k) {
    const int i = s.t.irn[k] - 1, j = s.t.icn[k] - 1;
    v2[k] = s.t.val[k] * (1.0 + 0.5 * std::sin(3.0 * std::min(i, j) + std::max(i, j))) - 0.1;
    m2(i, j) += v2[k];
    if (i != j) m2(j, i) += v2[k];
  }
  CHECK_MESSAGE(s.factor(v2) == 0, "refactorize: second factorization");
  CHECK_MESSAGE(s.info_bd[14] == negative_eigenvalues(m2), "refactorize: inertia");
  for (int rhs = 0; rhs < 4; ++rhs) {
    VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = g(rng);
    CHECK_MESSAGE(residual(m2, s.solve(b), b) < 1e-10, "refactorize: residual, rhs " + std::to_string(rhs));
  }
}

// Bunch-Kaufman is not rank revealing, so a rank between the true one and N-1 is accepted.
void check_singular(const MatrixXd& m, int rank, std::mt19937& rng, const std::string& what) {
  const int n = int(m.rows());
  Solver s(n, scatter(m, rng));
  const int flag = s.factor();
  CHECK_MESSAGE(flag == 3, what + ": INFO(1)=" + std::to_string(flag) + ", expected 3");
  CHECK_MESSAGE(s.info_bd[1] >= rank && s.info_bd[1] < n,
        what + ": rank " + std::to_string(s.info_bd[1]) + ", true rank " + std::to_string(rank));
  // The factor stays usable for consistent right-hand sides (ma27_ignore_singularity=yes).
  std::normal_distribution<double> g;
  VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = g(rng);
  const VectorXd b = m * y;
  const VectorXd x = s.solve(b);
  CHECK_MESSAGE(x.allFinite() && residual(m, x, b) < 1e-10,
        what + ": consistent solve residual " + std::to_string(residual(m, x, b)));
}

void test_singular() {
  std::mt19937 rng(2024);
  std::normal_distribution<double> g;
  for (int n = 2; n <= 60; n += 3) {
    // Q diag(lambda) Q' with exact zeros among lambda: numerically (not exactly) singular.
    const int zeros = std::min(1 + n / 3 % 3, n - 1);
    Eigen::HouseholderQR<MatrixXd> qr(MatrixXd::NullaryExpr(n, n, [&] { return g(rng); }));
    const MatrixXd q = qr.householderQ();
    VectorXd lambda(n);
    for (int i = 0; i < n; ++i) lambda[i] = i < zeros ? 0.0 : (i % 2 ? -1.0 : 1.0) * (0.5 + i);
    const MatrixXd m = q * lambda.asDiagonal() * q.transpose();
    check_singular(0.5 * (m + m.transpose()), n - zeros, rng, tag("low-rank", n));
  }
  for (int n = 3; n <= 45; n += 6) {  // structurally singular: an all-zero row and column
    MatrixXd m = random_symmetric(n, rng, 0.5);
    m.row(n / 2).setZero();
    m.col(n / 2).setZero();
    check_singular(m, n - 1, rng, tag("zero-row", n));
  }
  for (int nx = 4; nx <= 30; nx += 5) {  // KKT with a repeated Jacobian row
    const int nc = 1 + nx / 3;
    MatrixXd m = random_kkt(nx, nc, 0.0, rng);
    m.row(nx + nc - 1) = m.row(nx);
    m.col(nx + nc - 1) = m.col(nx);
    check_singular(m, nx + nc - 1, rng, tag("dependent-rows", nx + nc));
  }
}

void test_workspace_too_small() {
  std::mt19937 rng(31);
  const int n = 30;
  const MatrixXd m = random_symmetric(n, rng, 0.5);
  Solver s(n, scatter(m, rng));
  const int la_min = s.info_ad[4], liw_min = s.info_ad[5];

  s.resize(liw_min, la_min - 1);
  CHECK_MESSAGE(s.factor() == -4, "LA too small: INFO(1)=-4");
  CHECK_MESSAGE(s.info_bd[1] >= la_min, "LA too small: INFO(2) asks for enough");
  s.resize(liw_min, s.info_bd[1]);
  CHECK_MESSAGE(s.factor() == 0, "LA grown to INFO(2): success");

  s.resize(liw_min - 1, la_min);
  CHECK_MESSAGE(s.factor() == -3, "LIW too small: INFO(1)=-3");
  CHECK_MESSAGE(s.info_bd[1] >= liw_min, "LIW too small: INFO(2) asks for enough");
  s.resize(s.info_bd[1], la_min);
  CHECK_MESSAGE(s.factor() == 0, "LIW grown to INFO(2): success");
  VectorXd b = VectorXd::LinSpaced(n, -1.0, 2.0);
  CHECK_MESSAGE(residual(m, s.solve(b), b) < 1e-10, "minimal workspace: residual");

  s.resize(liw_min, s.nz + n);
  CHECK_MESSAGE(s.factor() == -4 && s.info_bd[1] == la_min, "LA = NZ+N: INFO(2) equals MA27AD's INFO(5)");
}

void test_analyse_errors() {
  std::mt19937 rng(5);
  Triplets t = scatter(MatrixXd::Identity(3, 3), rng);
  Solver empty(0, t);
  CHECK_MESSAGE(empty.info_ad[0] == -1, "N=0: INFO(1)=-1");

  // An out-of-range entry is flagged by MA27AD and ignored by MA27BD, as in MA27.
  const MatrixXd m = random_symmetric(6, rng, 1.0);
  Triplets bad = scatter(m, rng);
  bad.irn.push_back(7);
  bad.icn.push_back(1);
  bad.val.push_back(1e3);
  Solver s(6, bad);
  CHECK_MESSAGE(s.info_ad[0] == 1 && s.info_ad[1] == 1, "out-of-range index: INFO(1)=1, INFO(2)=1");
  CHECK_MESSAGE(s.factor() == 0, "out-of-range index: factorization ignores it");
  const VectorXd b = VectorXd::Ones(6);
  CHECK_MESSAGE(residual(m, s.solve(b), b) < 1e-10, "out-of-range index: residual");
}

}  // namespace

int main() {
  test_random_nonsingular();
  test_kkt();
  test_badly_scaled();
  test_refactorize();
  test_singular();
  test_workspace_too_small();
  test_analyse_errors();
  return check::report();
}
