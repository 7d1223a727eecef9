#include "dem/system/time_step_check.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace beltsim::dem {

TimeStepCheck check_time_step(double dt, double max_fraction, const ContactModel& model,
                              const MaterialTable& materials, const CoefficientTable& coefficients,
                              const ParticleStore& particles)
{
  const int n_mat = materials.size();
  std::vector<double> r_min(n_mat, 1e300), m_min(n_mat, 1e300);
  for (std::size_t i = 0; i < particles.n_owned(); ++i) {
    const int a = particles.material[i];
    r_min[a] = std::min(r_min[a], particles.radius[i]);
    m_min[a] = std::min(m_min[a], particles.mass[i]);
  }
  double limit = 1e300;
  for (int a = 0; a < n_mat; ++a) {
    if (r_min[a] == 1e300)
      continue;
    for (int b = 0; b < n_mat; ++b)
      limit = std::min(limit, model.critical_time(materials.material(a), coefficients(a, b),
                                                  r_min[a], m_min[a]));
  }
  TimeStepCheck check{limit, limit < 1e300 ? dt / limit : 0.0, {}};
  std::ostringstream msg;
  const char* what =
      model.kind() == ContactModelKind::hertz_mindlin ? "Rayleigh time" : "contact period";
  msg << "time step " << dt << " s = " << 100.0 * check.fraction << "% of the minimum " << what
      << " " << limit << " s";
  check.message = msg.str();
  if (check.fraction > max_fraction) {
    std::ostringstream err;
    err << check.message << "; the allowed fraction is " << max_fraction
        << ", so the time step must not exceed " << max_fraction * limit << " s";
    throw std::runtime_error(err.str());
  }
  return check;
}

} // namespace beltsim::dem
