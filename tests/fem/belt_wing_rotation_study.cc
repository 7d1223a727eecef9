// How the wing deforms at mid-span as E_trans falls, for docs/fem.md (a study,
// not a test: tests/fem/belt_span_trough_test.cc asserts its findings).
//   build-fem/tests/fem/belt_wing_rotation_study [n_along n_centre n_wing [line load N/m]]
// Wings under the 622 Pa Krause-Hettler active pressure, as in the tests.
#include "fem/belt_span.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deal.II/base/mpi.h>

int main(int argc, char** argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using namespace beltsim::fem;
  const auto arg = [&](int k, double fallback) { return argc > k ? std::atof(argv[k]) : fallback; };
  BeltSpanParameters p;
  p.mesh = {static_cast<unsigned int>(arg(1, 20)), static_cast<unsigned int>(arg(2, 8)),
            static_cast<unsigned int>(arg(3, 6))};
  p.load.wing_pressure = 622;
  p.load.line_load = arg(4, 0);
  const TroughCrossSection section(p.trough, p.material.thickness);
  const double x = p.trough.length / 2, c = section.fold_s(), e = section.edge_s();
  const double piece = 0.05 * (e - c), degree = M_PI / 180;
  const Eigen::Vector2d normal = section.normal(Panel::right_wing);

  std::printf("mesh (%u, %u, %u), line load %g N/m, right wing at x = a/2\n", p.mesh.n_along,
              p.mesh.n_centre, p.mesh.n_wing, p.load.line_load);
  std::printf("E_trans  opening  slope at fold  slope at edge  [deg] | edge out of plane  "
              "fold drop  edge outward [mm]\n");
  for (const double modulus : {400e6, 200e6, 100e6, 50e6, 25e6, 10e6, 5e6, 2e6}) {
    p.material.transverse_modulus = modulus;
    p.material.shear_modulus = modulus / 2.6;
    const BeltSpan span(p);
    const auto rotation = [&](double s0, double s1) {
      return span.chord_rotation(x, s0, s1) / degree;
    };
    const Eigen::Vector3d u_edge = span.midsurface_displacement(x, e);
    const Eigen::Vector3d u_fold = span.midsurface_displacement(x, c);
    const double out_of_plane = -(u_edge.y() * normal.x() + u_edge.z() * normal.y());
    std::printf("%4.0f MPa  %6.3f  %13.3f  %13.3f        | %17.3f  %9.3f  %12.3f\n", modulus / 1e6,
                rotation(c, e), rotation(c, c + piece), rotation(e - piece, e), 1e3 * out_of_plane,
                -1e3 * u_fold.z(), 1e3 * u_edge.y());
  }
}
