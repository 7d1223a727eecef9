#include "diagnosis/distributions.h"

#include <algorithm>
#include <cmath>

namespace beltsim::diagnosis {
namespace {

// b0 + a1/(b1 + a2/(b2 + ...)) by the modified Lentz method; term(n) gives (a_n, b_n).
template <class Term>
double continued_fraction(double b0, Term term)
{
  const double tiny = 1e-300;
  double f = b0 == 0.0 ? tiny : b0, c = f, d = 0.0;
  for (int n = 1; n < 10000; ++n) {
    const auto [a, b] = term(n);
    d = b + a * d;
    d = 1.0 / (std::abs(d) < tiny ? tiny : d);
    c = b + a / c;
    c = std::abs(c) < tiny ? tiny : c;
    const double delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-15)
      break;
  }
  return f;
}

// I_y(a, b) for y < (a + 1) / (a + b + 2), where its fraction converges fast (A&S 26.5.8).
double incomplete_beta_fraction(double y, double a, double b)
{
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(y) + b * std::log1p(-y));
  const double f = continued_fraction(0.0, [&](int n) {
    if (n == 1)
      return std::pair{1.0, 1.0};
    const int k = n - 1, m = k / 2;
    const double d = k % 2 == 0 ? m * (b - m) * y / ((a + 2 * m - 1) * (a + 2 * m))
                                : -(a + m) * (a + b + m) * y / ((a + 2 * m) * (a + 2 * m + 1));
    return std::pair{d, 1.0};
  });
  return front * f / a;
}

} // namespace

double chi2_survival(double x, double k)
{
  // Q(a, y): the series of P for y < a + 1 (A&S 6.5.29), else the continued fraction of Q
  // (A&S 6.5.31).
  const double a = 0.5 * k, y = 0.5 * x;
  if (y <= 0.0)
    return 1.0;
  const double front = std::exp(a * std::log(y) - y - std::lgamma(a));
  if (y < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000 && std::abs(term) > 1e-15 * std::abs(sum); ++n) {
      term *= y / (a + n);
      sum += term;
    }
    return std::clamp(1.0 - front * sum, 0.0, 1.0);
  }
  const double f = continued_fraction(0.0, [&](int n) {
    return n == 1 ? std::pair{1.0, y + 1.0 - a}
                  : std::pair{-(n - 1.0) * (n - 1.0 - a), y + 2.0 * n - 1.0 - a};
  });
  return std::clamp(front * f, 0.0, 1.0);
}

double f1_survival(double x, double nu)
{
  return f_survival(x, 1.0, nu);
}

double t_two_sided_quantile(double p, double nu)
{
  double lo = 0.0, hi = 1.0;
  while (f1_survival(hi * hi, nu) > p)
    hi *= 2.0;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f1_survival(mid * mid, nu) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double f_survival(double x, double d1, double d2)
{
  if (x <= 0.0)
    return 1.0;
  const double a = 0.5 * d2, b = 0.5 * d1, y = d2 / (d2 + d1 * x);
  const double p = y < (a + 1.0) / (a + b + 2.0) ? incomplete_beta_fraction(y, a, b)
                                                 : 1.0 - incomplete_beta_fraction(1.0 - y, b, a);
  return std::clamp(p, 0.0, 1.0);
}

} // namespace beltsim::diagnosis
