#pragma once
// The two tail probabilities the diagnosis's tests refer to.

namespace beltsim::diagnosis {

// P(chi^2_k > x): the regularised upper incomplete gamma function Q(k/2, x/2).
double chi2_survival(double x, double k);

// P(F(1, nu) > x) = P(|t_nu| > sqrt x): the regularised incomplete beta function
// I_{nu/(nu+x)}(nu/2, 1/2).
double f1_survival(double x, double nu);

} // namespace beltsim::diagnosis
