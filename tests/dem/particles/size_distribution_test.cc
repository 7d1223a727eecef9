#include "dem/particles/size_distribution.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

std::vector<double> draw(const SizeDistributionSettings& s, int n)
{
  const auto d = make_size_distribution(s);
  std::mt19937_64 rng(42);
  std::vector<double> out(n);
  for (double& x : out)
    x = d->sample(rng);
  return out;
}

double fraction_below(const std::vector<double>& v, double x)
{
  return static_cast<double>(std::count_if(v.begin(), v.end(), [x](double d) { return d < x; })) /
         static_cast<double>(v.size());
}

} // namespace

TEST(SizeDistribution, MonodisperseUniformAndTable)
{
  SizeDistributionSettings s;
  s.diameter = 0.004;
  EXPECT_EQ(draw(s, 10), std::vector<double>(10, 0.004));

  // Uniform in diameter over the paper's 2-5 mm sand: cumulative fraction (d - 2)/3 mm.
  s.kind = SizeDistributionKind::uniform_diameter;
  const std::vector<double> u = draw(s, 100000);
  EXPECT_GE(*std::min_element(u.begin(), u.end()), 0.002);
  EXPECT_LE(*std::max_element(u.begin(), u.end()), 0.005);
  EXPECT_NEAR(fraction_below(u, 0.003), 1.0 / 3.0, 0.005); // 3 sigma of 100k samples

  // A user table: 20 % below 3 mm, 100 % below 5 mm, linear in between.
  s.kind = SizeDistributionKind::table;
  s.table_diameter = {0.002, 0.003, 0.005};
  s.table_cumulative = {0.0, 0.2, 1.0};
  const std::vector<double> t = draw(s, 100000);
  EXPECT_NEAR(fraction_below(t, 0.003), 0.2, 0.004);
  EXPECT_NEAR(fraction_below(t, 0.004), 0.6, 0.005);
  EXPECT_EQ(make_size_distribution(s)->max_diameter(), 0.005);

  s.table_cumulative = {0.0, 0.5, 0.9}; // does not end at 1
  EXPECT_THROW(make_size_distribution(s), std::invalid_argument);
}

} // namespace beltsim::dem
