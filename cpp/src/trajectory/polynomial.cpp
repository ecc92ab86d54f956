#include <omnitraj/trajectory/polynomial.hpp>

namespace omnitraj::poly {

double evaluate(ConstRef c, double x) {
  double value = 0.0;
  for (Eigen::Index m = c.size() - 1; m >= 0; --m) value = value * x + c(m);
  return value;
}

double evaluate_derivative(ConstRef c, double x, int k) {
  double value = 0.0;
  for (Eigen::Index m = c.size() - 1; m >= k; --m) {
    double falling = 1.0;  // m! / (m - k)!
    for (int j = 0; j < k; ++j) falling *= static_cast<double>(m - j);
    value = value * x + falling * c(m);
  }
  return value;
}

void derivative(ConstRef c, int k, Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  for (Eigen::Index m = k; m < c.size(); ++m) {
    double falling = 1.0;
    for (int j = 0; j < k; ++j) falling *= static_cast<double>(m - j);
    out(m - k) = falling * c(m);
  }
}

void multiply_add(ConstRef p, ConstRef q, double scale, Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double pi = scale * p(i);
    for (Eigen::Index j = 0; j < q.size(); ++j) out(i + j) += pi * q(j);
  }
}

}  // namespace omnitraj::poly
