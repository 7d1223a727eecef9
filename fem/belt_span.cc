#include "fem/belt_span.h"

#include "fem/belt_span_impl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/numerics/vector_tools.h>
#include <map>
#include <stdexcept>

namespace beltsim::fem {

using namespace dealii;

namespace {
constexpr double gravity = 9.81; // m/s^2

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// All threads: the BLAS under CHOLMOD runs its own.
double process_cpu_seconds()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int panel_index(Panel p)
{
  return static_cast<int>(p);
}

// Grid lines of n equal steps over [a, b], without the last point.
void append_uniform(std::vector<double>& lines, double a, double b, unsigned int n)
{
  for (unsigned int k = 0; k < n; ++k)
    lines.push_back(a + (b - a) * k / n);
}
} // namespace

BeltSpan::Impl::Impl(const BeltSpanParameters& parameters)
    : prm(parameters), section(parameters.trough, parameters.material.thickness), fe(FE_Q<3>(2), 3),
      supports(idler_roll_lines(parameters.idlers, section), parameters.contact)
{
  // Axially moving belt: the centripetal force of the belt running over its own
  // sag takes m' v^2 out of the tension (Wickert & Mote 1990, J. Appl. Mech. 57).
  const double area = section.shape().belt_width() * prm.material.thickness;
  const double t_eff = prm.operation.tension -
                       prm.material.density * area * prm.operation.speed * prm.operation.speed;
  if (prm.supports == SupportModel::periodic_idlers && t_eff <= 0)
    throw std::invalid_argument("BeltSpan: effective tension T - m' v^2 must be positive");
  longitudinal_prestress = t_eff / area;

  const auto start = std::chrono::steady_clock::now();
  make_grid();
  setup_system();
  find_supports();
  make_constraints();
  assemble_system(true);
  assemble_span_load();
  timings.assemble_s = seconds_since(start);
  factorize();
  make_surface();
  solve(nullptr);
}

// The belt is meshed as a box in parametric coordinates (x, s, t), then each
// vertex is moved onto the troughed reference shape.  The box's lexicographic
// cell layout gives the parametric point location used by every sampler.
void BeltSpan::Impl::make_grid()
{
  const double a = prm.trough.length, c = section.fold_s(), e = section.edge_s();
  const double h = prm.material.thickness;
  const FeMesh& m = prm.mesh;
  append_uniform(x_grid, 0, a, m.n_along);
  x_grid.push_back(a);
  append_uniform(s_grid, -e, -c, m.n_wing);
  append_uniform(s_grid, -c, c, m.n_centre);
  append_uniform(s_grid, c, e, m.n_wing);
  s_grid.push_back(e);

  std::vector<std::vector<double>> steps(3);
  for (std::size_t i = 0; i + 1 < x_grid.size(); ++i)
    steps[0].push_back(x_grid[i + 1] - x_grid[i]);
  for (std::size_t j = 0; j + 1 < s_grid.size(); ++j)
    steps[1].push_back(s_grid[j + 1] - s_grid[j]);
  steps[2] = {h};
  GridGenerator::subdivided_hyper_rectangle(triangulation, steps, Point<3>(0, -e, -h / 2),
                                            Point<3>(a, e, h / 2), /*colorize=*/true);

  const std::size_t n_s = s_grid.size() - 1;
  cell_at.resize((x_grid.size() - 1) * n_s);
  cell_panel.resize(triangulation.n_active_cells());
  for (const auto& cell : triangulation.active_cell_iterators()) {
    const Point<3> centre = cell->center();
    const std::size_t i =
        std::upper_bound(x_grid.begin(), x_grid.end(), centre[0]) - x_grid.begin() - 1;
    const std::size_t j =
        std::upper_bound(s_grid.begin(), s_grid.end(), centre[1]) - s_grid.begin() - 1;
    cell_at[i * n_s + j] = cell;
    cell_panel[cell->active_cell_index()] = section.panel(centre[1]);
  }

  GridTools::transform(
      [this](const Point<3>& p) {
        const Eigen::Vector2d yz = section.point(p[1], p[2]);
        return Point<3>(p[0], yz.x(), yz.y());
      },
      triangulation);

  for (const Panel p : {Panel::left_wing, Panel::centre, Panel::right_wing}) {
    const Eigen::Vector2d t = section.tangent(p);
    panel_stiffness[panel_index(p)] = stiffness_in_panel(prm.material, t.x(), t.y());
  }
}

void BeltSpan::Impl::setup_system()
{
  dof_handler.reinit(triangulation);
  dof_handler.distribute_dofs(fe);

  dof_component.resize(dof_handler.n_dofs());
  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < dofs.size(); ++i)
      dof_component[dofs[i]] = fe.system_to_component_index(i).first;
  }

  DynamicSparsityPattern dsp(dof_handler.n_dofs());
  DoFTools::make_sparsity_pattern(dof_handler, dsp);
  full_pattern.copy_from(dsp);
  stiffness.reinit(full_pattern);
  for (auto* v : {&span_load, &load, &solution, &residual})
    v->reinit(dof_handler.n_dofs());
}

// Nodes of both end faces, keyed by their (y, z) position so that a node on
// x = 0 finds its periodic twin on x = a.  Roll constraints go on the side that
// make_periodicity_constraints leaves unconstrained (the masters).
void BeltSpan::Impl::find_supports()
{
  if (prm.supports != SupportModel::periodic_idlers)
    return;
  AffineConstraints<double> periodicity;
  DoFTools::make_periodicity_constraints(dof_handler, end_x0, end_xa, 0, periodicity);

  std::vector<Point<3>> points(dof_handler.n_dofs());
  DoFTools::map_dofs_to_support_points(mapping, dof_handler, points);
  using Key = std::pair<long, long>;
  const auto key = [&](const Point<3>& p) {
    const double scale = 1e9 / section.shape().belt_width();
    return Key{std::lround(p[1] * scale), std::lround(p[2] * scale)};
  };
  std::array<std::map<Key, NodeDofs>, 2> end_nodes;

  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->at_boundary())
      continue;
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < dofs.size(); ++i) {
      const auto [component, base] = fe.system_to_component_index(i);
      const Point<3>& p = points[dofs[i]];
      const double tol = 1e-9 * prm.trough.length;
      const bool at_0 = std::abs(p[0]) < tol, at_a = std::abs(p[0] - prm.trough.length) < tol;
      if (component != 0 || !(at_0 || at_a))
        continue;
      NodeDofs node;
      for (unsigned int c = 0; c < 3; ++c)
        node[c] = dofs[fe.component_to_system_index(c, base)];
      end_nodes[at_a ? 1 : 0][key(p)] = node;
    }
  }
  const bool x0_is_master = !periodicity.is_constrained(end_nodes[0].begin()->second[0]);
  const auto& masters = end_nodes[x0_is_master ? 0 : 1];
  const auto& twins = end_nodes[x0_is_master ? 1 : 0];

  const double z_bottom = section.point(0, -prm.material.thickness / 2).y();
  for (const auto& [k, node] : masters) {
    const NodeDofs& twin = twins.at(k);
    const Point<3>& p = points[node[0]];
    supports.add_node(node, twin, {p[1], p[2]});
    if (k == key(Point<3>(0, 0, z_bottom)))
      supports.set_pin(node, twin);
  }
}

void BeltSpan::Impl::make_constraints()
{
  constraints.clear();
  if (prm.supports == SupportModel::periodic_idlers) {
    DoFTools::make_periodicity_constraints(dof_handler, end_x0, end_xa, 0, constraints);
    for (const LinearConstraint& line : supports.constraints()) {
      constraints.add_line(line.dof);
      for (const auto& [dof, coefficient] : line.entries)
        constraints.add_entry(line.dof, dof, coefficient);
    }
  } else {
    for (const auto id : {end_x0, end_xa})
      VectorTools::interpolate_boundary_values(mapping, dof_handler, id,
                                               Functions::ZeroFunction<3>(3), constraints);
  }
  constraints.close();

  DynamicSparsityPattern dsp(dof_handler.n_dofs());
  DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, /*keep_constrained_dofs=*/false);
  system_matrix.clear();
  condensed_pattern.copy_from(dsp);
  system_matrix.reinit(condensed_pattern);
}

// Pre-stressed linear elasticity, for all test functions v:
//   a(u, v) = int eps(v) : C : eps(u) + sigma_0 : (grad(u)^T grad(v)) dV.
// The second term is the geometric (initial-stress) stiffness (Bathe, Finite
// Element Procedures, ch. 6: the initial-stress term of the linearised
// total-Lagrangian formulation about the pre-stressed reference).
// With sigma_0 = sigma_xx e_x (x) e_x it reads sigma_xx du_k/dx dv_k/dx: the
// string stiffness that makes the belt sag like a cable between idlers.
void BeltSpan::Impl::assemble_system(bool include_unconstrained_stiffness)
{
  const QGauss<3> quadrature(3);
  FEValues<3> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
  const unsigned int n = fe.n_dofs_per_cell();
  FullMatrix<double> cell_matrix(n, n);
  std::vector<types::global_dof_index> dofs(n);
  std::vector<unsigned int> comp(n);
  for (unsigned int i = 0; i < n; ++i)
    comp[i] = fe.system_to_component_index(i).first;
  // g[i] = grad N_i; h[i][d][b] = sum_a g_i[a] C_{c_i a d b}, so that
  // eps(phi_i) : C : eps(phi_j) = sum_b h[i][c_j][b] g_j[b] (phi_i = N_i e_{c_i}).
  std::vector<std::array<double, 3>> g(n);
  std::vector<std::array<double, 9>> hc(n);
  const double sigma_0 = longitudinal_prestress;

  if (include_unconstrained_stiffness)
    stiffness = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    const StiffnessTensor& C = panel_stiffness[panel_index(cell_panel[cell->active_cell_index()])];
    cell_matrix = 0;
    for (const unsigned int q : fe_values.quadrature_point_indices()) {
      const double jxw = fe_values.JxW(q);
      for (unsigned int i = 0; i < n; ++i) {
        const Tensor<1, 3> grad = fe_values.shape_grad(i, q);
        g[i] = {{grad[0], grad[1], grad[2]}};
        for (unsigned int db = 0; db < 9; ++db) {
          double sum = 0;
          for (unsigned int a = 0; a < 3; ++a)
            sum += g[i][a] * C[(comp[i] * 3 + a) * 9 + db];
          hc[i][db] = sum;
        }
      }
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = i; j < n; ++j) {
          const double* hij = &hc[i][comp[j] * 3];
          double value = hij[0] * g[j][0] + hij[1] * g[j][1] + hij[2] * g[j][2];
          if (comp[i] == comp[j])
            value += sigma_0 * g[i][0] * g[j][0];
          cell_matrix(i, j) += value * jxw;
        }
    }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < i; ++j)
        cell_matrix(i, j) = cell_matrix(j, i);
    cell->get_dof_indices(dofs);
    if (include_unconstrained_stiffness)
      stiffness.add(dofs, cell_matrix);
    constraints.distribute_local_to_global(cell_matrix, dofs, system_matrix);
  }
}

// Self-weight rho g in the volume; the material line load q as the uniform
// vertical traction q a / A_top on the top face; the wing pressure p as the
// traction -p n on the wings' top faces.
void BeltSpan::Impl::assemble_span_load()
{
  const QGauss<3> quadrature(3);
  const QGauss<2> face_quadrature(3);
  FEValues<3> fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
  FEFaceValues<3> fe_face_values(mapping, fe, face_quadrature,
                                 update_values | update_normal_vectors | update_JxW_values);
  const unsigned int n = fe.n_dofs_per_cell();
  Vector<double> cell_rhs(n);
  std::vector<types::global_dof_index> dofs(n);
  const double weight = prm.load.self_weight ? prm.material.density * gravity : 0.0;
  const double line_traction = prm.load.line_load / section.top_width();

  span_load = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    cell_rhs = 0;
    fe_values.reinit(cell);
    for (const unsigned int q : fe_values.quadrature_point_indices())
      for (unsigned int i = 0; i < n; ++i)
        if (fe.system_to_component_index(i).first == 2)
          cell_rhs(i) -= weight * fe_values.shape_value(i, q) * fe_values.JxW(q);

    const bool wing = cell_panel[cell->active_cell_index()] != Panel::centre;
    for (const auto& face : cell->face_iterators()) {
      if (!face->at_boundary() || face->boundary_id() != top_face)
        continue;
      fe_face_values.reinit(cell, face);
      for (const unsigned int q : fe_face_values.quadrature_point_indices()) {
        Tensor<1, 3> traction;
        traction[2] = -line_traction;
        if (wing)
          traction -= prm.load.wing_pressure * fe_face_values.normal_vector(q);
        for (unsigned int i = 0; i < n; ++i)
          cell_rhs(i) += traction[fe.system_to_component_index(i).first] *
                         fe_face_values.shape_value(i, q) * fe_face_values.JxW(q);
      }
    }
    cell->get_dof_indices(dofs);
    span_load.add(dofs, cell_rhs);
  }
}

void BeltSpan::Impl::factorize()
{
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  std::vector<std::size_t> row_start{0};
  std::vector<unsigned int> columns;
  std::vector<double> values;
  for (types::global_dof_index row = 0; row < system_matrix.m(); ++row) {
    for (auto entry = system_matrix.begin(row); entry != system_matrix.end(row); ++entry) {
      columns.push_back(entry->column());
      values.push_back(entry->value());
    }
    row_start.push_back(columns.size());
  }
  direct_solver.factorize(system_matrix.m(), row_start, columns, values);
  timings.factorize_s = seconds_since(start);
  timings.factorize_cpu_s = process_cpu_seconds() - cpu_start;
  ++timings.factorizations;
}

// Solve with the stored factorisation; for unilateral supports, repeat with a
// new contact set until no roll pulls on the belt and the belt penetrates none
// (a primal-dual active set, Hintermueller, Ito & Kunisch 2002).
void BeltSpan::Impl::solve(const BeltLoads* loads)
{
  const auto map_start = std::chrono::steady_clock::now();
  load = span_load;
  if (loads)
    surface_sampler.add_point_forces(loads->forces, load.begin());
  timings.map_loads_s = seconds_since(map_start);

  constexpr unsigned int max_active_set_steps = 50;
  for (unsigned int step = 0;; ++step) {
    const auto start = std::chrono::steady_clock::now();
    solution = load;
    constraints.condense(solution);
    direct_solver.solve(solution.begin());
    constraints.distribute(solution);
    timings.solve_s = seconds_since(start);

    // residual = K u - f: the support force on the belt at the constrained DoFs.
    stiffness.vmult(residual, solution);
    residual -= load;
    if (prm.supports != SupportModel::periodic_idlers)
      break;
    const std::vector<double> r(residual.begin(), residual.end());
    const std::vector<double> u(solution.begin(), solution.end());
    if (!supports.update_active_set(r, u))
      break;
    if (step == max_active_set_steps)
      throw std::runtime_error("BeltSpan: unilateral support contact set does not settle");
    make_constraints();
    assemble_system(false);
    factorize();
  }
  const auto extract_start = std::chrono::steady_clock::now();
  update_surface();
  timings.extract_surface_s = seconds_since(extract_start);
}

FieldSampler BeltSpan::Impl::make_sampler(const std::vector<Eigen::Vector3d>& parametric) const
{
  FieldSampler sampler;
  const std::size_t n_s = s_grid.size() - 1;
  const double h = prm.material.thickness;
  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  std::vector<FieldSampler::Term> terms;
  const auto locate = [](const std::vector<double>& lines, double v) {
    const std::size_t k = std::upper_bound(lines.begin(), lines.end(), v) - lines.begin();
    return std::clamp<std::size_t>(k, 1, lines.size() - 1) - 1;
  };
  for (const Eigen::Vector3d& p : parametric) {
    const std::size_t i = locate(x_grid, p.x()), j = locate(s_grid, p.y());
    const double dx = x_grid[i + 1] - x_grid[i];
    const Point<3> unit((p.x() - x_grid[i]) / dx, (p.y() - s_grid[j]) / (s_grid[j + 1] - s_grid[j]),
                        (p.z() + h / 2) / h);
    const DoFHandler<3>::active_cell_iterator cell(&triangulation, cell_at[i * n_s + j]->level(),
                                                   cell_at[i * n_s + j]->index(), &dof_handler);
    cell->get_dof_indices(dofs);
    terms.clear();
    for (unsigned int k = 0; k < dofs.size(); ++k) {
      // x is affine in the first unit coordinate and y, z do not depend on it,
      // so d/dx = (1 / dx) d/d(xi).
      const double value = fe.shape_value(k, unit), d_dx = fe.shape_grad(k, unit)[0] / dx;
      if (std::abs(value) > 1e-14 || std::abs(d_dx) > 1e-14)
        terms.push_back(
            {dofs[k], static_cast<int>(fe.system_to_component_index(k).first), value, d_dx});
    }
    const Point<3> x = mapping.transform_unit_to_real_cell(cell, unit);
    sampler.add_point({x[0], x[1], x[2]}, terms);
  }
  return sampler;
}

// Vertex grid of the top face with fold lines on vertex lines, and two
// triangles per grid quad.
void BeltSpan::Impl::make_surface()
{
  const double spacing = prm.surface.spacing, a = prm.trough.length;
  const auto steps = [spacing](double length) {
    return std::max(1u, static_cast<unsigned int>(std::ceil(length / spacing - 1e-9)));
  };
  std::vector<double> xs, ss;
  append_uniform(xs, 0, a, steps(a));
  xs.push_back(a);
  const double c = section.fold_s(), e = section.edge_s();
  append_uniform(ss, -e, -c, steps(e - c));
  append_uniform(ss, -c, c, steps(2 * c));
  append_uniform(ss, c, e, steps(e - c));
  ss.push_back(e);

  std::vector<Eigen::Vector3d> parametric;
  for (double x : xs)
    for (double s : ss)
      parametric.emplace_back(x, s, prm.material.thickness / 2);
  surface_sampler = make_sampler(parametric);

  surface.n_along = xs.size();
  surface.n_across = ss.size();
  surface.triangles.clear();
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ss.size(); ++j) {
      const std::size_t v00 = i * ss.size() + j, v10 = v00 + ss.size();
      surface.triangles.push_back({{v00, v10, v10 + 1}});
      surface.triangles.push_back({{v00, v10 + 1, v00 + 1}});
    }
}

// Steady running belt: in the idler frame the deformed shape is stationary and
// material moves through it at speed v along the deformed x-tangent
// (e_x + du/dx) / |e_x + du/dx|.
void BeltSpan::Impl::update_surface()
{
  const std::size_t n = surface_sampler.size();
  surface.positions.resize(n);
  surface.velocities.resize(n);
  const double* u = solution.begin();
  for (std::size_t i = 0; i < n; ++i) {
    surface.positions[i] =
        surface_sampler.reference_position(i) + surface_sampler.displacement(i, u);
    const Eigen::Vector3d tangent =
        Eigen::Vector3d::UnitX() + surface_sampler.displacement_x_derivative(i, u);
    surface.velocities[i] = prm.operation.speed * tangent.normalized();
  }
}

BeltSpan::BeltSpan(const BeltSpanParameters& parameters) : impl_(std::make_unique<Impl>(parameters))
{
}

BeltSpan::~BeltSpan() = default;

void BeltSpan::solve(const BeltLoads& loads)
{
  impl_->solve(&loads);
}

const BeltSurface& BeltSpan::surface() const
{
  return impl_->surface;
}

BeltSurface BeltSpan::reference_surface() const
{
  BeltSurface reference = impl_->surface;
  for (std::size_t i = 0; i < reference.n_vertices(); ++i)
    reference.positions[i] = impl_->surface_sampler.reference_position(i);
  return reference;
}

double BeltSpan::effective_tension() const
{
  return impl_->longitudinal_prestress * impl_->section.shape().belt_width() *
         impl_->prm.material.thickness;
}

std::size_t BeltSpan::n_dofs() const
{
  return impl_->dof_handler.n_dofs();
}

const SolverTimings& BeltSpan::timings() const
{
  return impl_->timings;
}

const BeltSpanParameters& BeltSpan::parameters() const
{
  return impl_->prm;
}

Eigen::Vector3d BeltSpan::midsurface_displacement(double x, double s) const
{
  return impl_->make_sampler({{x, s, 0.0}}).displacement(0, impl_->solution.begin());
}

double BeltSpan::chord_rotation(double x, double s0, double s1) const
{
  const FieldSampler sampler = impl_->make_sampler({{x, s0, 0.0}, {x, s1, 0.0}});
  const double* u = impl_->solution.begin();
  const Eigen::Vector3d d0 = sampler.reference_position(1) - sampler.reference_position(0);
  const Eigen::Vector3d d1 = d0 + sampler.displacement(1, u) - sampler.displacement(0, u);
  const double side = s1 > s0 ? 1.0 : -1.0; // the left wing mirrored onto the right
  return std::atan2(d0.z(), side * d0.y()) - std::atan2(d1.z(), side * d1.y());
}

Eigen::Vector3d BeltSpan::displacement_at(const Eigen::Vector3d& point) const
{
  Vector<double> value(3);
  VectorTools::point_value(impl_->mapping, impl_->dof_handler, impl_->solution,
                           Point<3>(point.x(), point.y(), point.z()), value);
  return {value[0], value[1], value[2]};
}

// Wing rotation from the mid-surface chord fold -> edge of each wing: the
// trough opens when the chord's angle to the horizontal drops.
BeltProfiles BeltSpan::profiles(unsigned int n_points) const
{
  const double a = impl_->prm.trough.length;
  const double c = impl_->section.fold_s(), e = impl_->section.edge_s();
  std::vector<Eigen::Vector3d> points;
  BeltProfiles out;
  for (unsigned int k = 0; k < n_points; ++k) {
    const double x = a * k / std::max(1u, n_points - 1);
    out.x.push_back(x);
    for (const double s : {0.0, -c, -e, c, e})
      points.emplace_back(x, s, 0.0);
  }
  const FieldSampler sampler = impl_->make_sampler(points);
  const double* u = impl_->solution.begin();
  const auto deformed = [&](std::size_t i) {
    return Eigen::Vector3d(sampler.reference_position(i) + sampler.displacement(i, u));
  };
  const auto opening = [&](std::size_t fold, std::size_t edge, double side) {
    const Eigen::Vector3d d0 = sampler.reference_position(edge) - sampler.reference_position(fold);
    const Eigen::Vector3d d1 = deformed(edge) - deformed(fold);
    return std::atan2(d0.z(), side * d0.y()) - std::atan2(d1.z(), side * d1.y());
  };
  for (unsigned int k = 0; k < n_points; ++k) {
    const std::size_t i = 5 * k;
    out.centre_sag.push_back(-sampler.displacement(i, u).z());
    out.wing_rotation.push_back(0.5 * (opening(i + 1, i + 2, -1.0) + opening(i + 3, i + 4, 1.0)));
  }
  return out;
}

Eigen::Vector3d BeltSpan::total_support_reaction() const
{
  const Impl& m = *impl_;
  if (m.prm.supports == SupportModel::periodic_idlers)
    return m.supports.total_reaction(std::vector<double>(m.residual.begin(), m.residual.end()));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (types::global_dof_index d = 0; d < m.dof_handler.n_dofs(); ++d)
    if (m.constraints.is_constrained(d))
      sum[m.dof_component[d]] += m.residual[d];
  return sum;
}

std::vector<double> BeltSpan::roll_forces() const
{
  const Impl& m = *impl_;
  if (m.prm.supports != SupportModel::periodic_idlers)
    throw std::logic_error("BeltSpan::roll_forces: the span has no idler rolls");
  return m.supports.roll_forces(std::vector<double>(m.residual.begin(), m.residual.end()));
}

Eigen::Vector3d BeltSpan::total_applied_load() const
{
  // Shape functions sum to one per component, so DoF loads add up to the force.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (types::global_dof_index d = 0; d < impl_->dof_handler.n_dofs(); ++d)
    sum[impl_->dof_component[d]] += impl_->load[d];
  return sum;
}

std::size_t BeltSpan::n_active_contacts() const
{
  return impl_->supports.n_active_contacts();
}

} // namespace beltsim::fem
