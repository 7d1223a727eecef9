// Tail probabilities against tabulated values (Abramowitz & Stegun, Tables 26.7 and 26.8).

#include "diagnosis/distributions.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::diagnosis {
namespace {

TEST(Chi2Survival, MatchesClosedFormsAndTables)
{
  // k = 2: exp(-x/2) exactly; k = 1: erfc(sqrt(x/2)).
  for (double x : {0.1, 1.0, 3.0, 10.0, 40.0})
    EXPECT_NEAR(chi2_survival(x, 2.0), std::exp(-x / 2.0), 1e-13 * (1 + std::exp(-x / 2)));
  for (double x : {0.5, 3.841458820694124, 9.0, 25.0})
    EXPECT_NEAR(chi2_survival(x, 1.0), std::erfc(std::sqrt(x / 2.0)), 1e-12);
  // The 0.01 quantile of chi^2_100 is 135.807 (A&S Table 26.8).
  EXPECT_NEAR(chi2_survival(135.807, 100.0), 0.01, 1e-5);
}

TEST(F1Survival, IsTheTwoSidedTailOfStudentsT)
{
  // nu = 1: the Cauchy tail, P(|t| > s) = 1 - 2 atan(s) / pi.
  for (double s : {0.3, 1.0, 4.0})
    EXPECT_NEAR(f1_survival(s * s, 1.0), 1.0 - 2.0 * std::atan(s) / M_PI, 1e-12);
  // t_0.995 with 11 degrees of freedom is 3.106 (A&S Table 26.10): two-sided 0.01.
  EXPECT_NEAR(f1_survival(3.106 * 3.106, 11.0), 0.01, 1e-4);
  // Large nu: the normal tail.
  EXPECT_NEAR(f1_survival(9.0, 1e6), std::erfc(3.0 / std::sqrt(2.0)), 1e-6);
  // F tables (Abramowitz & Stegun 26.6): the upper 5 % point of F(8, 120) is 2.02, of F(4, 10)
  // 3.48; F(2, d2) has the closed form (1 + 2x/d2)^(-d2/2).
  EXPECT_NEAR(f_survival(2.02, 8.0, 120.0), 0.05, 5e-4);
  EXPECT_NEAR(f_survival(3.48, 4.0, 10.0), 0.05, 5e-4);
  EXPECT_NEAR(f_survival(1.7, 2.0, 9.0), std::pow(1.0 + 2.0 * 1.7 / 9.0, -4.5), 1e-12);
}

TEST(TQuantile, MatchesTablesAndClosedForms)
{
  // Two-sided 5 %: t_0.975 is 12.706 with 1 degree of freedom (tan(0.475 pi), the Cauchy's),
  // 4.303 with 2 and 2.571 with 5 (A&S Table 26.10), 1.960 for the normal.
  EXPECT_NEAR(t_two_sided_quantile(0.05, 1.0), std::tan(0.475 * M_PI), 1e-9);
  EXPECT_NEAR(t_two_sided_quantile(0.05, 2.0), 4.303, 5e-4);
  EXPECT_NEAR(t_two_sided_quantile(0.05, 5.0), 2.571, 5e-4);
  EXPECT_NEAR(t_two_sided_quantile(0.05, 1e6), 1.960, 5e-4);
  // nu = 2 has the closed form P(|t| > x) = 1 - x / sqrt(2 + x^2): x = (1 - p) sqrt(2 / (p (2 -
  // p))).
  for (double p : {0.01, 0.3})
    EXPECT_NEAR(t_two_sided_quantile(p, 2.0), (1.0 - p) * std::sqrt(2.0 / (p * (2.0 - p))), 1e-9);
}

} // namespace
} // namespace beltsim::diagnosis
