#include "hessenberg.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace omnitraj::detail {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
// Sweeps per eigenvalue before giving up; every tenth is an exceptional shift, which breaks the
// cycles the Francis shifts can fall into (EISPACK's hqr does the same at 10 and 20).
constexpr int max_sweeps = 60;

}  // namespace

bool hessenberg_eigenvalues(double* h, int n, int ld, double* wr, double* wi) {
  const auto a = [h, ld](int i, int j) -> double& { return h[i + static_cast<std::ptrdiff_t>(j) * ld]; };
  double norm = 0.0;  // of the Hessenberg part: the scale of a negligible element where a diagonal vanishes
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= std::min(j + 1, n - 1); ++i) norm += std::abs(a(i, j));
  double shifted = 0.0;  // the sum of the exceptional shifts subtracted from the diagonal so far
  int hi = n - 1, lo = 0, sweeps = 0;
  while (hi >= 0) {
    // The unreduced window [lo, hi]: up from hi to the first negligible subdiagonal element.
    for (lo = hi; lo > 0; --lo) {
      double s = std::abs(a(lo - 1, lo - 1)) + std::abs(a(lo, lo));
      if (s == 0.0) s = norm;
      if (std::abs(a(lo, lo - 1)) <= eps * s) {
        a(lo, lo - 1) = 0.0;
        break;
      }
    }
    double x = a(hi, hi);
    if (lo == hi) {  // a 1 x 1 block: a real eigenvalue
      wr[hi] = x + shifted;
      wi[hi] = 0.0;
      --hi;
      sweeps = 0;
      continue;
    }
    double y = a(hi - 1, hi - 1), w = a(hi, hi - 1) * a(hi - 1, hi);
    if (lo == hi - 1) {  // a 2 x 2 block: two real eigenvalues or a complex pair, in closed form
      const double p = 0.5 * (y - x), q = p * p + w, z = std::sqrt(std::abs(q));
      x += shifted;
      if (q >= 0.0) {
        const double root = p + std::copysign(z, p);  // no cancellation: the larger first
        wr[hi - 1] = x + root;
        wr[hi] = root != 0.0 ? x - w / root : x + root;
        wi[hi - 1] = wi[hi] = 0.0;
      } else {
        wr[hi - 1] = wr[hi] = x + p;
        wi[hi - 1] = z;
        wi[hi] = -z;
      }
      hi -= 2;
      sweeps = 0;
      continue;
    }
    if (sweeps == max_sweeps) return false;
    if (sweeps % 10 == 9) {  // exceptional shift
      shifted += x;  // from every diagonal element left, so that every later eigenvalue adds it back
      for (int i = 0; i <= hi; ++i) a(i, i) -= x;
      const double s = std::abs(a(hi, hi - 1)) + std::abs(a(hi - 1, hi - 2));
      x = y = 0.75 * s;
      w = -0.4375 * s * s;
    }
    ++sweeps;
    // The double shift's first column (p, q, r), started at the lowest m where two consecutive
    // small subdiagonal elements let the bulge start without disturbing the rows above.
    int m = hi - 2;
    double p = 0.0, q = 0.0, r = 0.0;
    for (;; --m) {
      const double z = a(m, m), rr = x - z, ss = y - z;
      p = (rr * ss - w) / a(m + 1, m) + a(m, m + 1);
      q = a(m + 1, m + 1) - z - rr - ss;
      r = a(m + 2, m + 1);
      const double s = std::abs(p) + std::abs(q) + std::abs(r);
      p /= s;
      q /= s;
      r /= s;
      if (m == lo) break;
      const double u = std::abs(a(m, m - 1)) * (std::abs(q) + std::abs(r));
      const double v = std::abs(p) * (std::abs(a(m - 1, m - 1)) + std::abs(z) + std::abs(a(m + 1, m + 1)));
      if (u <= eps * v) break;
    }
    for (int i = m + 2; i <= hi; ++i) {
      a(i, i - 2) = 0.0;
      if (i != m + 2) a(i, i - 3) = 0.0;
    }
    // Chase the bulge down the window with 3 x 3 Householder reflectors (2 x 2 at the bottom),
    // applied to the window's rows and columns only: the eigenvalues need nothing outside it.
    for (int k = m; k < hi; ++k) {
      const bool last = k == hi - 1;
      if (k != m) {
        p = a(k, k - 1);
        q = a(k + 1, k - 1);
        r = last ? 0.0 : a(k + 2, k - 1);
        x = std::abs(p) + std::abs(q) + std::abs(r);
        if (x == 0.0) continue;
        p /= x;
        q /= x;
        r /= x;
      }
      const double s = std::copysign(std::sqrt(p * p + q * q + r * r), p);
      if (s == 0.0) continue;
      if (k == m) {
        if (lo != m) a(k, k - 1) = -a(k, k - 1);
      } else {
        a(k, k - 1) = -s * x;
      }
      p += s;
      x = p / s;
      y = q / s;
      const double z = r / s;
      q /= p;
      r /= p;
      for (int j = k; j <= hi; ++j) {
        double t = a(k, j) + q * a(k + 1, j);
        if (!last) {
          t += r * a(k + 2, j);
          a(k + 2, j) -= t * z;
        }
        a(k + 1, j) -= t * y;
        a(k, j) -= t * x;
      }
      for (int i = lo, end = std::min(hi, k + 3); i <= end; ++i) {
        double t = x * a(i, k) + y * a(i, k + 1);
        if (!last) {
          t += z * a(i, k + 2);
          a(i, k + 2) -= t * r;
        }
        a(i, k + 1) -= t * q;
        a(i, k) -= t;
      }
    }
  }
  return true;
}

}  // namespace omnitraj::detail
