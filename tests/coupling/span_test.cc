// `beltsim span` on the CI case (cases/span_river_sand_ci.prm) against the physics the coupled
// span must show.  The runs are shared by the tests of this process (one ctest entry), and all
// use the same seed, so every variant starts from the same packing: differences between runs are
// the variant's, not the packing's.  Tolerances are the runs' own standard errors (from the two
// halves of the measuring window) where the claim is "equal within noise".
#include "tests/app/run_beltsim.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>

namespace beltsim::test {
namespace {

const std::string ci_case = BELTSIM_SOURCE_DIR "/cases/span_river_sand_ci.prm";

struct SpanRun
{
  int exit_code = -1;
  nlohmann::json summary;
};

const SpanRun& span_run(const std::string& name, const std::string& sets = "")
{
  static std::map<std::string, SpanRun> runs;
  auto found = runs.find(name);
  if (found != runs.end())
    return found->second;
  const ProcessResult r = run_beltsim("span " + ci_case + " --set threads=1 " + sets +
                                      " --output " + fresh_directory("span_" + name) + " --json");
  SpanRun run{r.exit_code, {}};
  if (r.exit_code == 0 || r.exit_code == 1)
    run.summary = r.summary();
  else
    ADD_FAILURE() << name << ": exit " << r.exit_code << "\n" << r.err;
  return runs.emplace(name, run).first->second;
}

std::vector<double> values(const nlohmann::json& s, const char* key)
{
  return s.at(key).get<std::vector<double>>();
}

double number(const nlohmann::json& s, const char* key)
{
  return s.at(key).get<double>();
}

} // namespace

// 1. The rigid control: the belt keeps its idler shape, so nothing varies along the span and
//    the belt does no work on the material.
TEST(Span, RigidControlIsUniformAndFreeOfResistance)
{
  const nlohmann::json& s = span_run("rigid", "--set coupling/mode=rigid").summary;
  const std::vector<double> p = values(s, "wing_pressure_profile_Pa");
  const double mean = number(s, "mean_wing_pressure_Pa");
  const double error = number(s, "wing_pressure_standard_error_Pa") * std::sqrt(3.0);
  for (double pb : p)
    EXPECT_LE(std::abs(pb - mean), 3 * error + 1e-9 * mean);
  EXPECT_EQ(number(s, "switch_position_fraction"), -1.0);
  EXPECT_LE(std::abs(number(s, "flexure_resistance_N")),
            3 * number(s, "flexure_resistance_standard_error_N") + 1e-12);
  EXPECT_EQ(number(s, "midspan_sag_m"), 0.0);
}

// 2. Emergence: coupled, the bulk next to the wings relaxes (K below the rigid control's) in the
//    first half after the idler and is squeezed (above it) in the second half; the switch lies
//    between 0.3 a and 0.9 a.  The K minimum and maximum sit in those halves.
TEST(Span, ActiveAndPassiveStatesEmergeAlongTheSpan)
{
  const nlohmann::json& s = span_run("steady").summary;
  const std::vector<double> k = values(s, "lateral_ratio_profile");
  const std::size_t n = k.size();
  const std::size_t low = std::min_element(k.begin(), k.end()) - k.begin();
  const std::size_t high = std::max_element(k.begin(), k.end()) - k.begin();
  EXPECT_LT(low, n / 2) << "K minimum at bin " << low;
  EXPECT_GE(high, n / 2) << "K maximum at bin " << high;
  const double k_rigid = number(s, "rigid_lateral_ratio"),
               error = number(s, "lateral_ratio_standard_error");
  EXPECT_LT(k[low], k_rigid - 3 * error);
  EXPECT_GT(k[high], k_rigid + 3 * error);
  const double x = number(s, "switch_position_fraction");
  EXPECT_GE(x, 0.3);
  EXPECT_LE(x, 0.9);
}

// 2b. Half the tension: the belt sags further and the state swings further from active to
//     passive.  On the 1.2 m span: at 0.6 m the belt's own bending carries much of the load and
//     halving T moved the sag by 15 % only, the K swing by 1.5 of its standard errors.  The
//     swing is the first harmonic's peak-to-peak (every bin counts, not the two noisiest).
TEST(SpanTension, TheStateSwingGrowsAsTheTensionFalls)
{
  const std::string long_span = "--set 'span/idler spacing=1.2' --set 'coupling/bins along=20' ";
  const nlohmann::json& full =
      span_run("long_full", long_span + "--set belt/tension=10000").summary;
  const nlohmann::json& half = span_run("long_half", long_span + "--set belt/tension=5000").summary;
  const auto sag_noise = [](const nlohmann::json& s) {
    return s.at("history").back().at("displacement_noise").get<double>() *
           s.at("midspan_sag_m").get<double>();
  };
  EXPECT_GT(number(half, "midspan_sag_m") - number(full, "midspan_sag_m"),
            3 * std::hypot(sag_noise(half), sag_noise(full)));
  EXPECT_GT(number(half, "lateral_ratio_swing") - number(full, "lateral_ratio_swing"),
            3 * std::hypot(number(half, "lateral_ratio_swing_standard_error"),
                           number(full, "lateral_ratio_swing_standard_error")));
}

// 3. Convergence: below tolerance before the iteration limit, and the same sag from a cautious
//    and a bold first relaxation factor.
TEST(Span, ConvergesToTheSameSagFromAnyFirstRelaxation)
{
  const SpanRun& bold = span_run("steady");
  const SpanRun& cautious = span_run("relaxation_0.1", "--set coupling/relaxation=0.1");
  for (const SpanRun* r : {&bold, &cautious}) {
    EXPECT_EQ(r->exit_code, 0);
    EXPECT_TRUE(r->summary.at("converged").get<bool>());
  }
  const double sag = number(bold.summary, "midspan_sag_m");
  EXPECT_NEAR(number(cautious.summary, "midspan_sag_m"), sag, 0.02 * sag);
}

// 3b. Quasi-static FE solves every few hundred steps reach the steady answer within noise.
TEST(Span, StaggeredCouplingReachesTheSteadyAnswer)
{
  const nlohmann::json& steady = span_run("steady").summary;
  const nlohmann::json& staggered = span_run("staggered", "--set coupling/mode=staggered").summary;
  const double sag = number(steady, "midspan_sag_m");
  const auto noise = [](const nlohmann::json& s) {
    return s.at("history").back().at("displacement_noise").get<double>();
  };
  EXPECT_NEAR(number(staggered, "midspan_sag_m"), sag,
              3 * std::hypot(noise(steady), noise(staggered)) * sag);
}

// 4. Balance: the belt carries the material's weight, and no particle leaves the belt.
TEST(Span, TheBeltCarriesTheWeightOfTheMaterial)
{
  const nlohmann::json& s = span_run("steady").summary;
  const double weight = number(s, "material_weight_N");
  EXPECT_NEAR(number(s, "belt_vertical_load_N"), weight, 0.01 * weight);
  EXPECT_EQ(s.at("particles_lost").get<int>(), 0);
  EXPECT_EQ(s.at("wall_contacts_dropped").get<int>(), 0);
}

// 5. The flexure resistance two ways, and the energy booked contact by contact: the power the
//    belt and gravity put in is what the contacts dissipate.
TEST(Span, EnergyAndMomentumGiveTheSameFlexureResistance)
{
  const nlohmann::json& s = span_run("steady").summary;
  const double energy = number(s, "flexure_resistance_N");
  const double momentum = number(s, "flexure_resistance_momentum_N");
  const double combined = std::hypot(number(s, "flexure_resistance_standard_error_N"),
                                     number(s, "flexure_resistance_momentum_standard_error_N"));
  EXPECT_GT(energy, 3 * number(s, "flexure_resistance_standard_error_N"));
  EXPECT_NEAR(momentum, energy, std::max(0.05 * energy, 2 * combined));
  const double input = energy + number(s, "gravity_work_N");
  EXPECT_NEAR(number(s, "dissipation_N"), input, 0.05 * input);
}

// 6. A belt 1000 times stiffer hardly sags: its wing pressures are the rigid control's.
TEST(Span, AStiffBeltGivesTheRigidControl)
{
  const nlohmann::json& rigid = span_run("rigid", "--set coupling/mode=rigid").summary;
  const nlohmann::json& stiff =
      span_run("stiff",
               "--set 'belt/longitudinal modulus=444e9' --set 'belt/transverse modulus=50e9'"
               " --set 'belt/shear modulus=19.2e9'")
          .summary;
  const std::vector<double> pr = values(rigid, "wing_pressure_profile_Pa");
  const std::vector<double> ps = values(stiff, "wing_pressure_profile_Pa");
  const double noise =
      std::sqrt(3.0) * std::hypot(number(rigid, "wing_pressure_standard_error_Pa"),
                                  number(stiff, "wing_pressure_standard_error_Pa"));
  for (std::size_t b = 0; b < pr.size(); ++b)
    EXPECT_NEAR(ps[b], pr[b], 3 * noise) << "bin " << b;
}

// A run stopped short of convergence writes everything, says so and exits 1; its restart file
// continues it at the next iteration to the converged answer.
TEST(Span, ContinuesFromItsRestartFile)
{
  const std::string first = fresh_directory("span_first_two");
  const ProcessResult stopped = run_beltsim("span " + ci_case +
                                            " --set threads=1 --set 'coupling/max iterations=2'"
                                            " --output " +
                                            first + " --json");
  ASSERT_EQ(stopped.exit_code, 1) << stopped.err;
  EXPECT_FALSE(stopped.summary().at("converged").get<bool>());
  EXPECT_EQ(stopped.summary().at("iterations").get<int>(), 2);
  for (const char* file :
       {"summary.json", "span.h5", "restart.bin", "belt.pvd", "particles.pvd", "span_particles.vtu",
        "span_states.png", "span_belt.png", "span_convergence.png"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(first) / file)) << file;
  const ProcessResult continued =
      run_beltsim("span " + ci_case + " --set threads=1 --set 'restart/file=" + first +
                  "/restart.bin' --output " + fresh_directory("span_continued") + " --json");
  ASSERT_EQ(continued.exit_code, 0) << continued.err;
  const nlohmann::json& s = continued.summary();
  EXPECT_GT(s.at("iterations").get<int>(), 2);
  EXPECT_EQ(s.at("history").size(), s.at("iterations").get<std::size_t>());
  // The same physics as the uninterrupted run: both stopped within the coupling tolerance (2 %)
  // of the fixed point, net of their window noise.
  const nlohmann::json& straight = span_run("steady").summary;
  const double sag = number(straight, "midspan_sag_m");
  EXPECT_NEAR(number(s, "midspan_sag_m"), sag,
              3 * straight.at("history").back().at("displacement_noise").get<double>() * sag +
                  0.02 * sag);
}

// 7. Periodicity: the DEM box of one span forbids every disturbance longer than a span.  With
//    three spans in the box (the FE solving one span under their mean load), any one span must
//    match the one-span box: its profiles bin by bin (a chi-square over the bins against the
//    99.9 % quantile), its flexure resistance and its sag.  The two runs have different packings.
TEST(SpanPeriodicity, EachSpanOfThreeMatchesTheOneSpanBox)
{
  const SpanRun& one = span_run("one_span");
  const SpanRun& three = span_run("three_spans", "--set span/spans=3");
  for (const SpanRun* r : {&one, &three})
    ASSERT_EQ(r->exit_code, 0);
  const nlohmann::json &s1 = one.summary, &s3 = three.summary;
  ASSERT_EQ(s3.at("span_profiles").size(), 3u);
  const nlohmann::json& middle = s3.at("span_profiles").at(1);
  const nlohmann::json& single = s1.at("span_profiles").at(0);
  // chi-square with 10 degrees of freedom (the CI case's bins): 29.6 at 99.9 %.
  constexpr double chi2_999_10 = 29.59;
  const auto chi2 = [&](const char* profile, const char* error) {
    const std::vector<double> a = single.at(profile).get<std::vector<double>>();
    const std::vector<double> b = middle.at(profile).get<std::vector<double>>();
    EXPECT_EQ(a.size(), 10u);
    const double var = std::pow(number(s1, error), 2) + std::pow(number(s3, error), 2);
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      sum += (a[k] - b[k]) * (a[k] - b[k]) / var;
    return sum;
  };
  EXPECT_LT(chi2("wing_pressure_Pa", "span_profile_wing_pressure_standard_error_Pa"), chi2_999_10);
  EXPECT_LT(chi2("lateral_ratio", "span_profile_lateral_ratio_standard_error"), chi2_999_10);
  EXPECT_NEAR(number(s3, "flexure_resistance_N"), number(s1, "flexure_resistance_N"),
              3 * std::hypot(number(s1, "flexure_resistance_standard_error_N"),
                             number(s3, "flexure_resistance_standard_error_N")));
  const auto sag_noise = [](const nlohmann::json& s) {
    return s.at("history").back().at("displacement_noise").get<double>() *
           s.at("midspan_sag_m").get<double>();
  };
  EXPECT_NEAR(number(s3, "midspan_sag_m"), number(s1, "midspan_sag_m"),
              3 * std::hypot(sag_noise(s1), sag_noise(s3)));
  // The box's weight is carried by the belt, span for span.
  EXPECT_NEAR(number(s3, "belt_vertical_load_N"), number(s3, "material_weight_N"),
              0.01 * number(s3, "material_weight_N"));
}

// 8. Bad input names its parameter and exits 2 before anything runs.
TEST(Span, BadInputIsRefusedWithTheParameterNamed)
{
  const std::pair<const char*, const char*> cases[] = {
      {"--set 'trough/loaded wing length=0.25'", "trough/loaded wing length"},
      {"--set belt/speed=20 --set belt/tension=100", "belt/tension"},
      {"--set 'coupling/window transits=0.5'", "coupling/window transits"},
  };
  for (const auto& [sets, parameter] : cases) {
    const ProcessResult r =
        run_beltsim("span " + ci_case + " " + sets + " --output " + fresh_directory("span_bad"));
    EXPECT_EQ(r.exit_code, 2) << sets;
    EXPECT_NE(r.err.find(parameter), std::string::npos) << r.err;
  }
}

} // namespace beltsim::test
