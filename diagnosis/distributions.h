#pragma once
// The tail probabilities the diagnosis's tests refer to.

namespace beltsim::diagnosis {

// P(chi^2_k > x): the regularised upper incomplete gamma function Q(k/2, x/2).
double chi2_survival(double x, double k);

// P(F(1, nu) > x) = P(|t_nu| > sqrt x): the regularised incomplete beta function
// I_{nu/(nu+x)}(nu/2, 1/2).
double f1_survival(double x, double nu);

// P(F(d1, d2) > x) = I_{d2/(d2+d1 x)}(d2/2, d1/2).
double f_survival(double x, double d1, double d2);

// The x with P(|t_nu| > x) = p, 0 < p < 1.
double t_two_sided_quantile(double p, double nu);

} // namespace beltsim::diagnosis
