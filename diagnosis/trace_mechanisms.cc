#include "diagnosis/trace_mechanisms.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace beltsim::diagnosis {
namespace {

// Phase bins of the phase-averaged traces the operators refer to.
constexpr int operator_bins = 50;

std::vector<double> phase_mean(const analysis::Series& s, const analysis::CycleClock& clock)
{
  return analysis::phase_average(s.time, s.value, clock, operator_bins).mean;
}

// A pad's cycle as its mean and first harmonics, from its phase-averaged trace: smooth, so that
// where it loads or unloads does not flip with the noise of a few cycles.
struct CycleShape
{
  static constexpr int harmonics = 3;
  double mean = 0.0;
  std::array<double, harmonics> a{}, b{};

  explicit CycleShape(const std::vector<double>& trace)
  {
    const double n = static_cast<double>(trace.size());
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const double v = trace[k];
      const Harmonics t((k + 0.5) / n);
      mean += v / n;
      for (int h = 0; h < harmonics; ++h) {
        a[h] += 2.0 / n * v * t.cos[h];
        b[h] += 2.0 / n * v * t.sin[h];
      }
    }
  }
  double swing(double phi) const // value minus mean
  {
    const Harmonics t(phi);
    double s = 0.0;
    for (int h = 0; h < harmonics; ++h)
      s += a[h] * t.cos[h] + b[h] * t.sin[h];
    return s;
  }
  double slope(double phi) const // d swing / d phi, up to 2 pi
  {
    const Harmonics t(phi);
    double d = 0.0;
    for (int h = 0; h < harmonics; ++h)
      d += (h + 1) * (-a[h] * t.sin[h] + b[h] * t.cos[h]);
    return d;
  }

private:
  // cos and sin of 2 pi h phi for h = 1 to `harmonics`, from one sincos by the angle sums: the
  // operators evaluate them at every sample of every run.
  struct Harmonics
  {
    std::array<double, harmonics> cos, sin;
    explicit Harmonics(double phi)
    {
      cos[0] = std::cos(2.0 * std::numbers::pi * phi);
      sin[0] = std::sin(2.0 * std::numbers::pi * phi);
      for (int h = 1; h < harmonics; ++h) {
        cos[h] = cos[h - 1] * cos[0] - sin[h - 1] * sin[0];
        sin[h] = sin[h - 1] * cos[0] + cos[h - 1] * sin[0];
      }
    }
  };
};

// Where a pad's cycle unloads, and how far: on each falling branch of the cycle shape, from the
// turning point at its top (0) to the one at its bottom (1); -1 while it loads.  Tabulated at
// `points` phases.
class UnloadingShare
{
public:
  static constexpr int points = 720;

  explicit UnloadingShare(const CycleShape& shape) : share_(points, -1.0)
  {
    std::vector<double> value(points);
    std::vector<bool> falling(points);
    for (int k = 0; k < points; ++k) {
      const double phi = (k + 0.5) / points;
      value[k] = shape.swing(phi);
      falling[k] = shape.slope(phi) < 0.0;
    }
    // Walk each falling branch from the loading sample before it (a cycle that only falls or
    // only loads has no turning point: nothing to share out).
    for (int start = 0; start < points; ++start) {
      if (!falling[start] || falling[wrap(start - 1)])
        continue;
      int end = start;
      while (falling[wrap(end + 1)] && wrap(end + 1) != start)
        ++end;
      const double top = value[wrap(start - 1)], bottom = value[wrap(end)];
      for (int k = start; k <= end; ++k)
        share_[wrap(k)] =
            top > bottom ? std::clamp((top - value[wrap(k)]) / (top - bottom), 0.0, 1.0) : 0.0;
    }
  }

  double operator()(double phi) const
  {
    // Linear between the two nearest points on one branch, else the nearer one.
    const double x = phi * points - 0.5;
    const int k = static_cast<int>(std::floor(x));
    const double w = x - k;
    const double a = share_[wrap(k)], b = share_[wrap(k + 1)];
    if (a >= 0.0 && b >= 0.0)
      return (1.0 - w) * a + w * b;
    return w < 0.5 ? a : b;
  }

private:
  static int wrap(int k) { return ((k % points) + points) % points; }

  std::vector<double> share_;
};

// The common frame of the operators: each sample of each pad mapped by `map(pad, i)`.
template <class Map>
PadTraces map_samples(const PadTraces& pads, Map map)
{
  PadTraces out = pads;
  for (std::size_t p = 0; p < out.size(); ++p)
    for (std::size_t i = 0; i < out[p].value.size(); ++i)
      out[p].value[i] = map(p, i);
  return out;
}

class TraceMechanism : public Mechanism
{
public:
  TraceMechanism(MechanismKind kind, const TraceContext& context) : kind_(kind), c_(context) {}

  MechanismKind kind() const override { return kind_; }

  std::string parameter() const override
  {
    switch (kind_) {
    case MechanismKind::sensor_gain:
      return "sensor/gain";
    case MechanismKind::sensor_nonlinearity:
      return "sensor/exponent";
    case MechanismKind::sensor_hysteresis:
      return "sensor/hysteresis";
    case MechanismKind::sensor_creep:
      return "sensor/creep";
    case MechanismKind::sensor_saturation:
      return "sensor/saturation pressure";
    case MechanismKind::sensor_noise:
      return "sensor/noise floor";
    case MechanismKind::rig_compliance:
      return "rig/stroke";
    default:
      throw std::invalid_argument("not a trace mechanism");
    }
  }

  std::string unit() const override
  {
    switch (kind_) {
    case MechanismKind::sensor_saturation:
    case MechanismKind::sensor_noise:
      return "Pa";
    case MechanismKind::rig_compliance:
      return "m";
    case MechanismKind::sensor_creep:
      return "1/decade";
    default:
      return "-";
    }
  }

  double reported(double u) const override
  {
    switch (kind_) {
    case MechanismKind::sensor_gain:
    case MechanismKind::sensor_nonlinearity:
      return 1.0 + u;
    case MechanismKind::sensor_saturation:
      return c_.peak_pressure * (1.0 - u);
    case MechanismKind::rig_compliance:
      return c_.stroke * (1.0 - u);
    default:
      return u;
    }
  }

  double step() const override
  {
    switch (kind_) {
    case MechanismKind::sensor_saturation:
      return 0.1;
    case MechanismKind::sensor_noise:
      return 0.1 * c_.reference_pressure;
    case MechanismKind::rig_compliance:
      return 0.05;
    default:
      return 0.02;
    }
  }

  double lower() const override
  {
    switch (kind_) {
    case MechanismKind::sensor_gain:
    case MechanismKind::sensor_nonlinearity:
    case MechanismKind::rig_compliance:
      return -0.5;
    default:
      return 0.0;
    }
  }

  double upper() const override
  {
    switch (kind_) {
    case MechanismKind::sensor_noise:
      return c_.reference_pressure;
    case MechanismKind::sensor_saturation:
    case MechanismKind::rig_compliance:
      return 0.9;
    default:
      return 0.5;
    }
  }

  PadTraces apply(const PadTraces& pads, std::size_t, double u) const override
  {
    switch (kind_) {
    case MechanismKind::sensor_gain: // p' = (1 + u) p
      return map_samples(pads, [&](auto p, auto i) { return (1.0 + u) * pads[p].value[i]; });
    case MechanismKind::sensor_nonlinearity: {
      // p' = p_ref (p / p_ref)^(1 + u): calibrated at p_ref, a power law about it.
      const double ref = c_.reference_pressure;
      return map_samples(pads, [&](auto p, auto i) {
        const double v = pads[p].value[i];
        return v > 0.0 ? ref * std::pow(v / ref, 1.0 + u) : v;
      });
    }
    case MechanismKind::sensor_hysteresis:
      return hysteresis(pads, u);
    case MechanismKind::sensor_creep:
      // p' = p (1 + u log10(1 + (t - t0) / 1 s)): a fractional rise u per decade of time under
      // load, the load applied at the first sample.
      return map_samples(pads, [&](auto p, auto i) {
        const double age = pads[p].time[i] - pads[p].time.front();
        return pads[p].value[i] * (1.0 + u * std::log10(1.0 + age / 1.0));
      });
    case MechanismKind::sensor_saturation: {
      if (u <= 0.0)
        return pads;
      const double cap = reported(u);
      return map_samples(pads, [&](auto p, auto i) { return std::min(pads[p].value[i], cap); });
    }
    case MechanismKind::sensor_noise:
      // Sensels below the floor t read zero.  With the sensel pressures of a pad exponentially
      // distributed about its mean p (the contact-force distribution of granular packings, Liu
      // et al. 1995, Science 269), the pad reads int_t^inf x e^(-x/p)/p dx = (p + t) e^(-t/p).
      return map_samples(pads, [&](auto p, auto i) {
        const double v = pads[p].value[i];
        return v > 0.0 ? (v + u) * std::exp(-u / v) : 0.0;
      });
    case MechanismKind::rig_compliance:
      return under_travel(pads, u);
    default:
      throw std::invalid_argument("not a trace mechanism");
    }
  }

private:
  // A closed loop, as a sensor's is (its reading cannot jump where the load turns): while the
  // pad unloads, p' = p (1 + 4 u s (1 - s)), s the share of the falling branch gone (0 at its
  // top, 1 at its bottom); p while it loads.  u is the over-read at mid-unloading.
  PadTraces hysteresis(const PadTraces& pads, double u) const
  {
    std::vector<UnloadingShare> shares;
    for (const CycleShape& shape : cycle_shapes(pads))
      shares.emplace_back(shape);
    return map_samples(pads, [&](auto p, auto i) {
      const double s = shares[p](c_.clock.phase(pads[p].time[i]));
      return pads[p].value[i] * (1.0 + (s >= 0.0 ? 4.0 * u * s * (1.0 - s) : 0.0));
    });
  }

  // The sides travel (1 - u) of the stroke.  To first order in the side angle the pad pressure's
  // swing about its cycle mean scales with the travel: p' = p - u (p_phase(phase) - p_mean).
  PadTraces under_travel(const PadTraces& pads, double u) const
  {
    const std::vector<CycleShape> shapes = cycle_shapes(pads);
    return map_samples(pads, [&](auto p, auto i) {
      return pads[p].value[i] - u * shapes[p].swing(c_.clock.phase(pads[p].time[i]));
    });
  }

  std::vector<CycleShape> cycle_shapes(const PadTraces& pads) const
  {
    std::vector<CycleShape> out;
    for (const analysis::Series& s : pads)
      out.emplace_back(phase_mean(s, c_.clock));
    return out;
  }

  MechanismKind kind_;
  TraceContext c_;
};

} // namespace

TraceContext trace_context(const std::vector<PadTraces>& seeds, const analysis::CycleClock& clock,
                           double stroke)
{
  TraceContext c{clock, 0.0, 0.0, stroke};
  double n = 0.0;
  for (const PadTraces& pads : seeds)
    for (const analysis::Series& s : pads) {
      for (double v : phase_mean(s, clock)) {
        if (std::isnan(v))
          continue;
        c.reference_pressure += v;
        n += 1.0;
        c.peak_pressure = std::max(c.peak_pressure, v);
      }
    }
  if (n == 0.0 || !(c.reference_pressure > 0.0))
    throw std::invalid_argument("trace_context: the simulated pads carry no load");
  c.reference_pressure /= n;
  return c;
}

std::unique_ptr<Mechanism> make_trace_mechanism(MechanismKind kind, const TraceContext& context)
{
  if (needs_simulation(kind))
    throw std::invalid_argument(std::string(mechanism_name(kind)) +
                                " needs perturbed simulations, not a trace operator");
  return std::make_unique<TraceMechanism>(kind, context);
}

} // namespace beltsim::diagnosis
