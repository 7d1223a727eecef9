#pragma once

namespace beltsim::dem {

// Damping ratio for a coefficient of restitution e:  beta = ln e / sqrt(ln^2 e + pi^2)
// (negative; beta = 0 for e = 1).  Exact for the linear spring-dashpot, and for Hertz with the
// Tsuji-type damping 2 sqrt(5/6) beta sqrt(Sn m*) it restitutes e to better than 1e-5, which
// tests/dem/contact/restitution_test.cc shows by integrating the contact equation.
double damping_ratio_from_restitution(double e);

} // namespace beltsim::dem
