#include "calibration/periodic_shear_test.h"

#include "dem/particles/lattice_insertion.h"
#include "dem/system/dem_system.h"
#include "dem/system/run_control.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace beltsim::calibration {
namespace {

using dem::Vec3;

// A plate spanning x0..x1 and the cell's width (with a margin), at height z, with triangular
// ridges across the shear direction: `pitch` apart, `ridge` high, pointing up (+1) or down (-1).
// Flat plates would let the layer slide along them at the wall friction instead of shearing it.
dem::TriangleMesh make_ridged_plate(double x0, double x1, double width, double z, double pitch,
                                    double ridge, int direction, int material)
{
  const int segments = 2 * static_cast<int>(std::ceil((x1 - x0) / pitch));
  const double margin = 0.1 * width;
  std::vector<Vec3> vertices;
  for (int k = 0; k <= segments; ++k) {
    const double x = x0 + 0.5 * pitch * k, zk = z + direction * (k % 2 == 1 ? ridge : 0.0);
    vertices.emplace_back(x, -margin, zk);
    vertices.emplace_back(x, width + margin, zk);
  }
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k < segments; ++k) {
    const int a = 2 * k, b = 2 * k + 2, c = 2 * k + 3, d = 2 * k + 1;
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
  }
  return dem::TriangleMesh(std::move(vertices), std::move(triangles), material);
}

// The top plate's servo.  It moves the plate in proportion to the stress error: fast while the
// loose lattice (about half the final solid fraction, and without gravity) consolidates; during
// the shear at the shear speed per unit error, plus an integral part (time constant 0.05 s)
// that supplies the steady speed of dilation or contraction, which a proportional servo alone
// would follow only with a lasting stress error.  Once shearing, the plate also slides along x
// at the shear speed.
class ServoPlate final : public dem::MeshMotion
{
public:
  ServoPlate(const PeriodicShearSettings& test, double area, double z0, double shear_start)
      : test_(test), target_(test.normal_stress * area),
        fill_servo_speed_(test.height / test.consolidation_time), z0_(z0), z_(z0),
        shear_start_(shear_start)
  {
  }

  void place(const dem::MeshMotionContext& c, dem::TriangleMesh& mesh) override
  {
    if (c.time > placed_time_) { // a new time level: one servo update from the last step's load
      constexpr double integral_time = 0.05; // [s]
      const double force = dem::wall_force(c.last_contacts, c.wall).z();
      const double error = std::clamp((target_ - force) / target_, -1.0, 1.0);
      const bool shearing = c.time > shear_start_;
      double vz = -fill_servo_speed_ * error;
      if (shearing) {
        integral_speed_ -= test_.shear_speed * error * c.dt / integral_time;
        vz = -test_.shear_speed * error + integral_speed_;
      }
      velocity_ = Vec3(shearing ? test_.shear_speed : 0.0, 0.0, vz);
      x_ += velocity_.x() * c.dt;
      z_ += velocity_.z() * c.dt;
      placed_time_ = c.time;
    }
    moved_.resize(mesh.n_vertices());
    for (std::size_t i = 0; i < moved_.size(); ++i)
      moved_[i] = mesh.reference_vertex(i) + Vec3(x_, 0.0, z_ - z0_);
    velocities_.assign(moved_.size(), velocity_);
    mesh.set_vertex_state(moved_, velocities_);
  }
  void write_state(dem::OutputArchive& out) const override
  {
    for (double v : {x_, z_, integral_speed_, placed_time_})
      out.put(v);
    out.put(velocity_);
  }
  void read_state(dem::InputArchive& in) override
  {
    for (double* v : {&x_, &z_, &integral_speed_, &placed_time_})
      *v = in.get<double>();
    velocity_ = in.get<Vec3>();
  }

  double displacement() const { return x_; }
  double height() const { return z_; }

private:
  PeriodicShearSettings test_;
  double target_, fill_servo_speed_, z0_;
  double x_ = 0.0, z_, integral_speed_ = 0.0, placed_time_ = 0.0;
  double shear_start_;
  Vec3 velocity_ = Vec3::Zero();
  std::vector<Vec3> moved_, velocities_;
};

// The top plate's stresses during the shear, each sample the mean over `every` steps.
class PlateTrace final : public dem::Sensor
{
public:
  PlateTrace(int wall, const ServoPlate& plate, double shear_start, long every, double area,
             double ridge)
      : wall_(wall), plate_(plate), shear_start_(shear_start), every_(every), area_(area),
        ridge_(ridge)
  {
  }
  std::string name() const override { return "shear plate"; }
  void record(const dem::SensorContext& c) override
  {
    if (c.time <= shear_start_)
      return;
    sum_ += dem::wall_force(c.wall_contacts, wall_);
    if (++steps_ % every_ != 0)
      return;
    sum_ /= static_cast<double>(every_);
    // The layer holds the plate back: its force on the plate points against the motion.
    trace_.push_back(
        {plate_.displacement(), -sum_.x() / area_, sum_.z() / area_, plate_.height() - 2 * ridge_});
    sum_.setZero();
  }
  std::vector<const dem::TimeSeries*> series() const override { return {}; }
  void write_state(dem::OutputArchive& out) const override
  {
    out.put(sum_);
    out.put<std::int64_t>(steps_);
    out.put_vector(trace_);
  }
  void read_state(dem::InputArchive& in) override
  {
    sum_ = in.get<Vec3>();
    steps_ = in.get<std::int64_t>();
    trace_ = in.get_vector<ShearTracePoint>();
  }
  const std::vector<ShearTracePoint>& trace() const { return trace_; }

private:
  int wall_;
  const ServoPlate& plate_;
  double shear_start_;
  long every_;
  double area_, ridge_;
  Vec3 sum_ = Vec3::Zero();
  long steps_ = 0;
  std::vector<ShearTracePoint> trace_;
};

} // namespace

dem::MaterialTable periodic_shear_materials(const dem::Material& solid,
                                            const dem::PairProperties& pair)
{
  dem::PairProperties smooth = pair;
  smooth.friction = 0.0;
  smooth.rolling_friction = 0.0;
  smooth.cohesion_energy_density = 0.0;
  // In PeriodicShearMaterials' order.
  return dem::particles_and_walls(solid, pair, {{"plate", pair}, {"side wall", smooth}});
}

PeriodicShearResult
run_periodic_shear(const PeriodicShearSettings& test, const dem::DemSettings& settings,
                   const dem::MaterialTable& materials, const PeriodicShearMaterials& ids,
                   const dem::SizeDistributionSettings& sizes, std::ostream* progress)
{
  const auto start = std::chrono::steady_clock::now();
  const auto distribution = dem::make_size_distribution(sizes);
  const double d_max = distribution->max_diameter();
  if (std::min({test.length, test.width, test.height}) < 5 * d_max)
    throw std::invalid_argument("periodic shear: the cell must be at least 5 particle diameters "
                                "long, wide and high");
  const double ridge = 0.5 * d_max, pitch = d_max;

  dem::DemSettings s = settings;
  s.gravity = Vec3::Zero(); // an element test: no stress gradient across the layer
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -0.5 * test.width, -test.height);
  s.domain_upper = Vec3(test.length, 1.5 * test.width, 3 * test.height);
  dem::DemSystem dem(s, materials);
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitY(), ids.side_wall, Vec3::Zero()});
  dem.walls().add_plane({Vec3(0, test.width, 0), -Vec3::UnitY(), ids.side_wall, Vec3::Zero()});
  // The plates reach 2 pitches past the periodic cell; the top one also covers its travel.
  const double over = 2 * pitch;
  dem.walls().add_mesh(
      make_ridged_plate(-over, test.length + over, test.width, 0.0, pitch, ridge, +1, ids.plate));
  const double top_start = 2 * ridge + test.height + 0.1 * d_max;
  const int top =
      dem.walls().add_mesh(make_ridged_plate(-over - test.shear_distance, test.length + over,
                                             test.width, top_start, pitch, ridge, -1, ids.plate));

  std::mt19937_64 rng(test.seed);
  double diameter_sum = 0.0;
  for (const auto& p :
       dem::lattice_insertion(Vec3(0, 0, ridge), Vec3(test.length, test.width, ridge + test.height),
                              *distribution, 10000000, rng)) {
    dem.add_particle(p.x, p.radius, ids.particle);
    diameter_sum += 2 * p.radius;
  }
  const std::size_t n = dem.particles().n_owned();
  if (n == 0)
    throw std::invalid_argument("periodic shear: no particle fits the cell");
  const double d_mean = diameter_sum / n;
  const double density = materials.material(ids.particle).density;

  const double area = test.length * test.width, dt = s.time_step;
  const long consolidation_steps = static_cast<long>(std::ceil(test.consolidation_time / dt));
  const long shear_steps =
      static_cast<long>(std::ceil(test.shear_distance / test.shear_speed / dt));
  // The plate placed for step k + 1 shears from k = consolidation_steps on.
  const double shear_start = (consolidation_steps + 0.5) * dt;
  auto servo = std::make_unique<ServoPlate>(test, area, top_start, shear_start);
  const ServoPlate& plate = *servo;
  dem.walls().set_motion(top, std::move(servo));
  const auto& trace = dem.add_sensor(std::make_unique<PlateTrace>(
      top, plate, shear_start, std::max<long>(1, shear_steps / 400), area, ridge));

  dem::RunControl run(dem, progress, "shear", consolidation_steps + shear_steps);
  run.set_stage(std::to_string(static_cast<int>(test.normal_stress)) + " Pa");
  run.set_status([&] {
    const auto& t = trace.trace();
    char line[96];
    std::snprintf(line, sizeof line, "displacement %.4f m, tan phi %.3f", plate.displacement(),
                  t.empty() ? 0.0 : t.back().shear_stress / t.back().normal_stress);
    return std::string(line);
  });
  if (!run.advance(consolidation_steps + shear_steps))
    throw dem::Interrupted();

  PeriodicShearResult result{};
  result.particles = n;
  result.trace = trace.trace();
  double tau = 0.0, sigma = 0.0, ratio2 = 0.0;
  std::size_t m = 0;
  for (const auto& p : result.trace)
    if (p.displacement >= 0.5 * test.shear_distance) {
      tau += p.shear_stress;
      sigma += p.normal_stress;
      ++m;
    }
  if (m == 0 || !(sigma > 0.0))
    throw std::runtime_error("periodic shear: the plate lost contact with the layer");
  result.friction_coefficient = tau / sigma;
  for (const auto& p : result.trace)
    if (p.displacement >= 0.5 * test.shear_distance) {
      const double dr = p.shear_stress / p.normal_stress - result.friction_coefficient;
      ratio2 += dr * dr;
    }
  result.friction_spread = std::sqrt(ratio2 / m);
  result.normal_stress = sigma / m;
  const double height = result.trace.back().sample_height;
  result.inertial_number =
      test.shear_speed / height * d_mean * std::sqrt(density / result.normal_stress);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace beltsim::calibration
