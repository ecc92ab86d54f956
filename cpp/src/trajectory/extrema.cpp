#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include "hessenberg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitraj {
namespace {

// Parlett-Reinsch balancing by powers of two: exact in floating point, and it reduces the norm of
// a companion matrix by orders of magnitude, which is what the eigenvalue accuracy depends on.
void balance(Eigen::Ref<Eigen::MatrixXd> a) {
  const Eigen::Index n = a.rows();
  for (bool done = false; !done;) {
    done = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = a.col(i).cwiseAbs().sum() - std::abs(a(i, i));
      double r = a.row(i).cwiseAbs().sum() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      while (c < r / 2.0) { f *= 2.0; c *= 4.0; }
      while (c > r * 2.0) { f /= 2.0; c /= 4.0; }
      if ((c + r) / f < 0.95 * s) {
        done = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

// Newton steps on q = p' (q_tau = q') at tau, kept only while they shrink |q|: a polished root is
// never worse than the eigenvalue it started from, also at multiple roots where Newton is slow.
double polish(cheb::ConstRef q, cheb::ConstRef q_tau, double tau) {
  double best = tau, best_residual = std::abs(cheb::evaluate(q, tau));
  for (int iteration = 0; iteration < 4 && best_residual > 0.0; ++iteration) {
    const double slope = cheb::evaluate(q_tau, best);
    if (slope == 0.0) break;
    const double next = std::clamp(best - cheb::evaluate(q, best) / slope, 0.0, 1.0);
    const double residual = std::abs(cheb::evaluate(q, next));
    if (residual >= best_residual) break;
    best = next;
    best_residual = residual;
  }
  return best;
}

// c (degree m >= 1, Chebyshev in s) divided by (s - e) into b (m values): from
// (s - e) sum_k b_k T_k = sum_j c_j T_j with s T_0 = T_1, s T_k = (T_{k+1} + T_{k-1}) / 2, solved from
// the top; the remainder, c's value at e, is left out.
void divide_by_root(cheb::ConstRef c, Eigen::Index m, double e, Eigen::Ref<Eigen::VectorXd> b) {
  if (m == 1) {
    b(0) = c(1);
    return;
  }
  b(m - 1) = 2.0 * c(m);
  for (Eigen::Index j = m - 1; j >= 2; --j) b(j - 1) = 2.0 * (c(j) + e * b(j)) - (j + 1 < m ? b(j + 1) : 0.0);
  b(0) = c(1) + e * b(1) - (m >= 3 ? 0.5 * b(2) : 0.0);
}

// A Chebyshev series' value at s = 1 or s = -1: T_k(1) = 1, T_k(-1) = (-1)^k.
double at_end(cheb::ConstRef c, double e) {
  double value = 0.0, sign = 1.0;
  for (Eigen::Index k = 0; k < c.size(); ++k, sign *= e) value += sign * c(k);
  return value;
}

// The pieces [0, 1] is cut into, and the lowest degree worth it: below, one colleague matrix (of
// order <= 13) costs less than restricting p to every piece and a smaller matrix on the pieces left,
// as measured on obstacles' polynomials of degree 6 and 7 paths.
constexpr int candidate_pieces = 8;
constexpr int pieces_from_degree = 15;

// The series in sigma of c (n + 1 values) restricted to tau = lo + (hi - lo) sigma, into out:
// Clenshaw's recurrence b_k = c_k + 2 s b_{k+1} - b_{k+2}, p = c_0 + s b_1 - b_2, in series
// arithmetic, where s = 2 tau - 1 = alpha + beta s' in the piece's own s' and s' T_j = (T_{j+1} +
// T_{j-1}) / 2, s' T_0 = T_1. b1, b2: work of n + 1 values each.
void restrict_series(const double* c, int n, double lo, double hi, double* b1, double* b2, double* out) {
  const double beta = hi - lo, alpha = 2.0 * lo - 1.0 + beta;
  for (int j = 0; j <= n; ++j) b1[j] = b2[j] = 0.0;
  // b1 holds b_{k+1} (degree n - k - 1), b2 b_{k+2}; b_k = c_k + 2 s b_{k+1} - b_{k+2} overwrites b2.
  for (int k = n; k >= 0; --k) {
    const int d = n - k - 1;  // b_{k+1}'s degree; -1: zero
    const double f = k == 0 ? 1.0 : 2.0;
    for (int j = 0; j <= d + 1; ++j) b2[j] = -b2[j];
    for (int j = 0; j <= d; ++j) {
      const double v = f * b1[j], half = 0.5 * beta * v;
      b2[j] += alpha * v;
      if (j == 0) {
        b2[1] += beta * v;
      } else {
        b2[j + 1] += half;
        b2[j - 1] += half;
      }
    }
    b2[0] += c[k];
    std::swap(b1, b2);
  }
  for (int j = 0; j <= n; ++j) out[j] = b1[j];
}

}  // namespace

IntervalMinimizer::IntervalMinimizer(int max_degree)
    : max_degree_(max_degree),
      // The pieces' work space only where they are used: no allocation for lower degrees.
      pieces_(max_degree >= pieces_from_degree ? max_degree + 1 : 0, candidate_pieces),
      derivative_(std::max(1, max_degree)),
      curvature_(std::max(1, max_degree)),
      deflated_(std::max(1, max_degree)),
      quotient_(std::max(1, max_degree)),
      colleague_(std::max(1, max_degree - 1), std::max(1, max_degree - 1)),
      real_(colleague_.rows()),
      imaginary_(colleague_.rows()),
      critical_((max_degree >= pieces_from_degree ? candidate_pieces : 1) * std::max(1, max_degree) + 1) {
  if (max_degree < 0) detail::reject("max_degree", "must be >= 0");
  for (Eigen::VectorXd& v : clenshaw_) v.resize(pieces_.rows());
}

int IntervalMinimizer::find_critical_points(const Eigen::Ref<const Eigen::VectorXd>& p) {
  count_ = 0;
  if (p.size() - 1 > max_degree_) {
    detail::reject("p", "degree exceeds the workspace");
    return -1;
  }
  if (!p.allFinite()) return -1;
  return append_critical_points(p, 0.0, 1.0);
}

bool IntervalMinimizer::restrict_to_pieces(const Eigen::Ref<const Eigen::VectorXd>& p) {
  const Eigen::Index size = p.size();
  if (size - 1 < pieces_from_degree || size - 1 > max_degree_ || !p.allFinite()) return false;
  for (int j = 0; j < candidate_pieces; ++j)
    restrict_series(p.data(), static_cast<int>(size - 1), double(j) / candidate_pieces, double(j + 1) / candidate_pieces,
                    clenshaw_[0].data(), clenshaw_[1].data(), pieces_.col(j).data());
  return true;
}

// The pieces' bounds carry the restriction's rounding: an allowance of 1e-12 of p's size.
int IntervalMinimizer::append_pieces_below(const Eigen::Ref<const Eigen::VectorXd>& p, double below) {
  const Eigen::Index size = p.size();
  const double allowance = 1e-12 * p.cwiseAbs().sum();
  for (int j = 0; j < candidate_pieces; ++j) {
    const auto r = pieces_.col(j).head(size);
    if (r(0) - r.tail(size - 1).cwiseAbs().sum() >= below + allowance) continue;
    // No critical point where p' keeps its sign: its constant term outweighs the rest.
    auto slope = derivative_.head(size - 1);
    cheb::derivative(r, slope);
    if (std::abs(slope(0)) > slope.tail(size - 2).cwiseAbs().sum()) continue;
    if (append_critical_points(r, double(j) / candidate_pieces, double(j + 1) / candidate_pieces) < 0) return -1;
  }
  return count_;
}

int IntervalMinimizer::find_critical_points_below(const Eigen::Ref<const Eigen::VectorXd>& p, double below) {
  if (!restrict_to_pieces(p)) return find_critical_points(p);
  count_ = 0;
  return append_pieces_below(p, below);
}

int IntervalMinimizer::find_minimum_candidates(const Eigen::Ref<const Eigen::VectorXd>& p) {
  if (!restrict_to_pieces(p)) return find_critical_points(p);
  count_ = 0;
  // The lowest value at a piece's centre (T_k(0) = cos(k pi / 2)) or an end.
  double upper = std::min(cheb::evaluate(p, 0.0), cheb::evaluate(p, 1.0)), centre = -1.0;
  for (int j = 0; j < candidate_pieces; ++j) {
    double value = 0.0;
    for (Eigen::Index k = 0; k < p.size(); k += 2) value += (k % 4 == 0 ? 1.0 : -1.0) * pieces_(k, j);
    if (value < upper) {
      upper = value;
      centre = (j + 0.5) / candidate_pieces;
    }
  }
  if (centre >= 0.0) critical_(count_++) = centre;
  return append_pieces_below(p, upper);
}

int IntervalMinimizer::append_critical_points(const Eigen::Ref<const Eigen::VectorXd>& p, double lo, double hi) {
  const Eigen::Index degree = p.size() - 1;
  if (degree < 2) return count_;  // constant or linear: extrema only at the end points
  auto q = derivative_.head(degree);
  cheb::derivative(p, q);
  auto q_tau = curvature_.head(std::max<Eigen::Index>(1, degree - 1));
  cheb::derivative(q, q_tau);

  // |T_k| <= 1, so dropping a top coefficient changes p' by at most its size: coefficients below
  // rounding level relative to the whole are no roots in the interval, only noise that would put
  // huge eigenvalues into the colleague matrix.
  const double size = q.cwiseAbs().sum();
  if (size == 0.0) return count_;
  Eigen::Index m = degree - 1;  // degree of p'
  while (m > 0 && std::abs(q(m)) <= 1e-14 * size) --m;
  auto add = [&](double s) {
    if (s < -1.0 - 1e-9 || s > 1.0 + 1e-9) return;
    critical_(count_++) = lo + (hi - lo) * polish(q, q_tau, std::clamp(0.5 * (s + 1.0), 0.0, 1.0));
  };
  if (m == 0) return count_;
  // A root of p' at an end of the interval (a boundary state at rest makes it one of a distance's
  // or a speed's) is divided out: the QR iteration costs the cube of the matrix's order, and the
  // ends are every caller's candidates anyway. Dropping the remainder moves the other roots by
  // rounding only; each is polished on p' itself below.
  auto r = deflated_.head(m + 1);
  r = q.head(m + 1);
  for (const double end : {-1.0, 1.0})
    while (m >= 2 && std::abs(at_end(r.head(m + 1), end)) <= 1e-13 * size) {
      divide_by_root(r.head(m + 1), m, end, quotient_.head(m));
      r.head(m) = quotient_.head(m);
      --m;
      add(end);
    }
  if (m == 1) {
    add(-r(0) / r(1));
    return count_;
  }
  // The colleague matrix A has s A's rows from s T_0 = T_1, s T_k = (T_{k+1} + T_{k-1}) / 2 and,
  // in its last row, T_m eliminated by p' = 0. A is lower Hessenberg; its transpose (same
  // eigenvalues) is upper Hessenberg, which the QR iteration takes as it is.
  auto c = colleague_.topLeftCorner(m, m);
  c.setZero();
  c(1, 0) = 1.0;
  for (Eigen::Index k = 1; k + 1 < m; ++k) {
    c(k - 1, k) = 0.5;
    c(k + 1, k) = 0.5;
  }
  c(m - 2, m - 1) += 0.5;
  for (Eigen::Index j = 0; j < m; ++j) c(j, m - 1) -= r(j) / (2.0 * r(m));
  balance(c);
  if (!detail::hessenberg_eigenvalues(c.data(), static_cast<int>(m), static_cast<int>(colleague_.rows()), real_.data(),
                                      imaginary_.data()))
    return -1;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (imaginary_(j) == 0.0) {
      add(real_(j));
    } else if (imaginary_(j) > 0.0 && (hi - lo) * imaginary_(j) <= 1e-4 * (1.0 + std::abs(real_(j)))) {
      // A double root of p' may come out as a pair with an imaginary part near sqrt(eps): keep
      // the real part of near-real pairs too (once per pair; near in [0, 1]'s units, whatever the
      // piece); an extra candidate can only refine the minimum.
      add(real_(j));
    }
  }
  return count_;
}

Extremum IntervalMinimizer::minimize(const Eigen::Ref<const Eigen::VectorXd>& p) {
  Extremum best{cheb::evaluate(p, 0.0), 0.0};
  const double at_one = cheb::evaluate(p, 1.0);
  if (at_one < best.value) best = {at_one, 1.0};
  const int n = find_minimum_candidates(p);
  if (n < 0) return {std::numeric_limits<double>::quiet_NaN(), 0.0};
  for (int i = 0; i < n; ++i) {
    const double value = cheb::evaluate(p, critical_(i));
    if (value < best.value) best = {value, critical_(i)};
  }
  return best;
}

}  // namespace omnitraj
