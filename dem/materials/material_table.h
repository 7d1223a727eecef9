#pragma once

#include <string>
#include <vector>

namespace beltsim::dem {

// Bulk properties of one solid (particles, belt rubber, end-wall glass ...).
struct Material
{
  std::string name;
  double youngs_modulus = 5e7; // E [Pa]
  double poisson_ratio = 0.3;  // nu [-]
  double density = 2500.0;     // rho [kg/m^3], used by particles only
};

// Interaction properties of one pair of materials: particle-particle, particle-belt and
// particle-end-wall contacts differ.
struct PairProperties
{
  double restitution = 0.5;             // e [-]
  double friction = 0.5;                // Coulomb mu [-]
  double rolling_friction = 0.0;        // mu_r [-]
  double rolling_damping = 0.0;         // eta_r [-], EPSD viscous part (Ai et al. 2011)
  double cohesion_energy_density = 0.0; // SJKR k_c [J/m^3]; 0 switches cohesion off
  double normal_stiffness = 1e5;        // k_n [N/m], linear spring-dashpot only
  double stiffness_ratio = 2.0 / 7.0;   // k_s/k_n [-], linear spring-dashpot only
};

// Materials and the symmetric table of their pair properties.
class MaterialTable
{
public:
  // Adds a material; every pair with it starts from `default_pair`.
  int add(const Material& m, const PairProperties& default_pair = {});
  void set_pair(int a, int b, const PairProperties& p);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int a) const { return materials_.at(a); }
  const PairProperties& pair(int a, int b) const { return pairs_.at(index(a, b)); }

private:
  std::size_t index(int a, int b) const { return static_cast<std::size_t>(a * capacity_ + b); }

  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_;
  int capacity_ = 0;
};

// A wall's solid as a scene sees it: its name and how the particles meet it.
struct WallMaterial
{
  std::string name;
  PairProperties with_particles;
};

// The table of a scene with one kind of particle and some walls: the particles are material 0,
// wall k is material k + 1.  A wall's solid takes the particles' elastic constants (the contact
// stiffness is then the particles' own against a wall, as in the paper's DEM); walls never touch
// each other, so only their pairs with the particles matter.
MaterialTable particles_and_walls(const Material& particles, const PairProperties& particle_pair,
                                  const std::vector<WallMaterial>& walls);

} // namespace beltsim::dem
