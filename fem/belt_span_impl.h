// Internal to fem/: the deal.II state behind BeltSpan.  Only fem/*.cc include it.
#pragma once

#include "fem/belt_span.h"
#include "fem/field_sampler.h"
#include "fem/sparse_cholesky.h"

#include <array>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <vector>

namespace beltsim::fem {

// Boundary ids of the colourised parametric box (x, s, t).
enum BoundaryId : dealii::types::boundary_id
{
  end_x0 = 0,
  end_xa = 1,
  top_face = 5
};

struct BeltSpan::Impl
{
  explicit Impl(const BeltSpanParameters& parameters);

  // The deal.II tutorial skeleton; the constructor runs it once.
  void make_grid();
  void setup_system();
  void find_supports();
  void make_constraints();
  void assemble_system(bool include_unconstrained_stiffness);
  void assemble_span_load();
  void factorize();
  void solve(const BeltLoads* loads);
  void update_surface();

  // Sampler for points given in parametric coordinates (x, s, t).
  FieldSampler make_sampler(const std::vector<Eigen::Vector3d>& parametric_points) const;
  void make_surface();

  BeltSpanParameters prm;
  TroughCrossSection section;
  double longitudinal_prestress; // Pa, sigma_0 = (T - m' v^2) / (B h)

  // Parametric grid lines and the cell between them: cell_at[i * n_s + j].
  std::vector<double> x_grid, s_grid;
  std::vector<dealii::Triangulation<3>::active_cell_iterator> cell_at;
  std::vector<Panel> cell_panel; // by active cell index

  dealii::Triangulation<3> triangulation;
  dealii::FESystem<3> fe;
  dealii::DoFHandler<3> dof_handler;
  dealii::MappingQ1<3> mapping;
  std::vector<unsigned int> dof_component;

  IdlerSupports supports;
  dealii::AffineConstraints<double> constraints;
  dealii::SparsityPattern full_pattern, condensed_pattern;
  dealii::SparseMatrix<double> stiffness;     // unconstrained, for reactions
  dealii::SparseMatrix<double> system_matrix; // condensed, factorised
  SparseCholesky direct_solver;
  std::array<StiffnessTensor, 3> panel_stiffness;

  dealii::Vector<double> span_load, load, solution, residual;

  FieldSampler surface_sampler;
  BeltSurface surface;
  SolverTimings timings;
};

} // namespace beltsim::fem
