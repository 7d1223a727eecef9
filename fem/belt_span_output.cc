// VTU/PVD output of a BeltSpan: displacement and cell stresses.
#include "fem/belt_span.h"
#include "fem/belt_span_impl.h"
#include "output/atomic_file.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>
#include <filesystem>
#include <sstream>

namespace beltsim::fem {

using namespace dealii;

void BeltSpan::write_vtu(const std::string& directory, const std::string& basename) const
{
  const Impl& m = *impl_;
  // Cell stress at the cell centre: sigma = C : eps(u) + sigma_0 e_x (x) e_x.
  const char* names[6] = {"stress_xx", "stress_yy", "stress_zz",
                          "stress_yz", "stress_xz", "stress_xy"};
  const unsigned int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  std::vector<Vector<double>> stress(6, Vector<double>(m.triangulation.n_active_cells()));
  FEValues<3> fe_values(m.mapping, m.fe, QMidpoint<3>(), update_gradients);
  const FEValuesExtractors::Vector displacement(0);
  std::vector<SymmetricTensor<2, 3>> eps(1);
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    fe_values[displacement].get_function_symmetric_gradients(m.solution, eps);
    const StiffnessTensor& C =
        m.panel_stiffness[static_cast<int>(m.cell_panel[cell->active_cell_index()])];
    for (unsigned int v = 0; v < 6; ++v) {
      const unsigned int i = pairs[v][0], j = pairs[v][1];
      double s = (v == 0) ? m.longitudinal_prestress : 0.0;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = 0; l < 3; ++l)
          s += C[((i * 3 + j) * 3 + k) * 3 + l] * eps[0][k][l];
      stress[v][cell->active_cell_index()] = s;
    }
  }

  DataOut<3> data_out;
  data_out.attach_dof_handler(m.dof_handler);
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(m.solution, std::vector<std::string>(3, "displacement"),
                           DataOut<3>::type_dof_data, vector);
  for (unsigned int v = 0; v < 6; ++v)
    data_out.add_data_vector(stress[v], names[v], DataOut<3>::type_cell_data);
  data_out.build_patches(m.mapping, 2);

  const std::filesystem::path dir(directory);
  const std::string vtu = basename + ".vtu";
  std::ostringstream vtu_text, pvd_text;
  data_out.write_vtu(vtu_text);
  DataOutBase::write_pvd_record(pvd_text, {{0.0, vtu}});
  output::write_file_atomically(dir / vtu, vtu_text.str());
  output::write_file_atomically(dir / (basename + ".pvd"), pvd_text.str());
}

} // namespace beltsim::fem
