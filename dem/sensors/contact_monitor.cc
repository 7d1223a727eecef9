#include "dem/sensors/contact_monitor.h"

namespace beltsim::dem {

ContactMonitor::ContactMonitor(double interval)
    : interval_(interval), kinetic_{"kinetic_energy", "J", {}, {}},
      rotational_{"rotational_energy", "J", {}, {}}, pair_contacts_{"pair_contacts", "1", {}, {}},
      wall_contacts_{"wall_contacts", "1", {}, {}}, coordination_{
                                                        "coordination_number", "1", {}, {}}
{
}

void ContactMonitor::record(const SensorContext& c)
{
  if (c.time < next_ * (1.0 - 1e-12))
    return;
  next_ = c.time + interval_;
  double kin = 0.0, rot = 0.0;
  const ParticleStore& p = c.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    kin += 0.5 * p.mass[i] * p.v[i].squaredNorm();
    rot += 0.5 * p.inertia[i] * p.omega[i].squaredNorm();
  }
  double sums[5] = {kin, rot, static_cast<double>(c.pair_contacts),
                    static_cast<double>(c.wall_contact_count), static_cast<double>(p.n_owned())};
  c.sum_over_ranks(sums);
  const double n = sums[4];
  const auto push = [&](TimeSeries& s, double v) {
    s.time.push_back(c.time);
    s.value.push_back(v);
  };
  push(kinetic_, sums[0]);
  push(rotational_, sums[1]);
  push(pair_contacts_, sums[2]);
  push(wall_contacts_, sums[3]);
  push(coordination_, n > 0 ? 2.0 * sums[2] / n : 0.0);
}

void ContactMonitor::write_state(OutputArchive& out) const
{
  out.put(next_);
  for (const TimeSeries* s : series())
    write_series(out, *s);
}

void ContactMonitor::read_state(InputArchive& in)
{
  next_ = in.get<double>();
  for (TimeSeries* s : {&kinetic_, &rotational_, &pair_contacts_, &wall_contacts_, &coordination_})
    read_series(in, *s);
}

} // namespace beltsim::dem
