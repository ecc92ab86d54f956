#include <omnitraj/trajectory/chebyshev.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace omnitraj::cheb {
namespace {
constexpr double pi = 3.14159265358979323846;
}  // namespace

double evaluate(ConstRef c, double tau) {
  const double s = 2.0 * tau - 1.0;
  double b1 = 0.0, b2 = 0.0;
  for (Eigen::Index k = c.size() - 1; k >= 1; --k) {
    const double b0 = c(k) + 2.0 * s * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  return c.size() == 0 ? 0.0 : c(0) + s * b1 - b2;
}

void derivative(ConstRef c, Eigen::Ref<Eigen::VectorXd> out) {
  // d_{k-1} = d_{k+1} + 2k c_k in s; d/dtau = 2 d/ds.
  const Eigen::Index n = c.size() - 1;
  out.setZero();
  if (n < 1) return;
  double next = 0.0, after = 0.0;  // d_{k+1}, d_{k+2}... as the recurrence walks down
  for (Eigen::Index k = n; k >= 1; --k) {
    const double d = after + 2.0 * static_cast<double>(k) * c(k);
    out(k - 1) = 2.0 * d;
    after = next;
    next = d;
  }
  out(0) *= 0.5;
}

void multiply_add(ConstRef p, ConstRef q, double scale, Eigen::Ref<Eigen::VectorXd> out) {
  // T_i T_j = (T_{i+j} + T_{|i-j|}) / 2
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double pi = 0.5 * scale * p(i);
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      out(i + j) += pi * q(j);
      out(std::abs(i - j)) += pi * q(j);
    }
  }
}

Eigen::VectorXd from_monomial(const Eigen::VectorXd& monomial) {
  // Horner in Chebyshev arithmetic: r <- r * tau + m_k with tau = (T_0 + T_1) / 2 and
  // T_1 T_k = (T_{k+1} + T_{k-1}) / 2.
  const Eigen::Index n = monomial.size();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n, 1)), next(r.size());
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    next.setZero();
    for (Eigen::Index j = 0; j + 1 < r.size(); ++j) {
      next(j) += 0.5 * r(j);  // r T_0 / 2
      if (j == 0) next(1) += 0.5 * r(0);
      else {
        next(j + 1) += 0.25 * r(j);
        next(j - 1) += 0.25 * r(j);
      }
    }
    next(0) += monomial(k);
    r.swap(next);
  }
  return r;
}

Eigen::VectorXd nodes(int degree) {
  const int count = degree + 1;
  Eigen::VectorXd tau(count);
  for (int j = 0; j < count; ++j) tau(j) = 0.5 * (1.0 + std::cos(pi * (j + 0.5) / count));
  return tau;
}

Eigen::VectorXd interpolate(const Eigen::VectorXd& values) {
  // Discrete orthogonality of T_k at the first-kind points: c_k = (2 / N) sum_j f_j T_k(s_j).
  const Eigen::Index count = values.size();
  Eigen::VectorXd c(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < count; ++j) sum += values(j) * std::cos(pi * k * (j + 0.5) / count);
    c(k) = (k == 0 ? 1.0 : 2.0) * sum / count;
  }
  return c;
}

Eigen::MatrixXd restriction(Eigen::Index size, double lo, double hi) {
  const Eigen::VectorXd sigma = nodes(static_cast<int>(size) - 1);
  Eigen::MatrixXd out(size, size);
  Eigen::VectorXd values(size);
  for (Eigen::Index j = 0; j < size; ++j) {
    const Eigen::VectorXd unit = Eigen::VectorXd::Unit(size, j);
    for (Eigen::Index i = 0; i < size; ++i) values(i) = evaluate(unit, lo + (hi - lo) * sigma(i));
    out.col(j) = interpolate(values);
  }
  return out;
}

Eigen::VectorXd to_monomial(const Eigen::VectorXd& chebyshev) {
  const Eigen::Index n = chebyshev.size();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n, 1));
  // T_k(2 tau - 1) in powers of tau by the recurrence T_{k+1} = 2 (2 tau - 1) T_k - T_{k-1}.
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(out.size()), current = previous, next = previous;
  previous(0) = 1.0;                              // T_0
  if (out.size() > 1) {
    current(0) = -1.0;  // T_1 = 2 tau - 1
    current(1) = 2.0;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd& t = k == 0 ? previous : current;
    out += chebyshev(k) * t;
    if (k == 0) continue;
    next = -2.0 * current - previous;
    next.tail(out.size() - 1) += 4.0 * current.head(out.size() - 1);
    previous.swap(current);
    current.swap(next);
  }
  return out;
}

}  // namespace omnitraj::cheb
