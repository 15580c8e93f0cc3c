#include "vans_incompressible.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "quicksand/errors.hpp"

namespace quicksand::vans {

VansIncompressible::VansIncompressible(Parameters& params)
    : top_(params.string("top") == "undrained" ? TopCondition::undrained : TopCondition::drained),
      base_pressure_(TimeFunction::from_json(params.raw("base_pressure"), "/base_pressure")),
      inflow_(params.string("base") == "inflow"),
      base_velocity_(TimeFunction::from_json(params.raw("base_velocity"), "/base_velocity")),
      min_porosity_(params.number("min_porosity")),
      tolerance_(params.number("tolerance")),
      courant_(params.number("courant")),
      advection_(params.boolean("advection")),
      one_way_(params.boolean("one_way")) {
  const auto u0 = params.numbers("initial_velocity", 3);
  initial_velocity_ = {u0[0], u0[1], u0[2]};
  fluid_.density = params.number("density");
  fluid_.viscosity = params.number("viscosity");
  fluid_.compressibility = 0;
  if (inflow_ && top_ == TopCondition::undrained)
    throw ParameterError({"/base", "base \"inflow\" needs a drained top: an incompressible fluid cannot enter a closed box",
                          {"set /fluid/top to \"drained\", or prescribe the base pressure (base \"pressure\")"}});
}

void VansIncompressible::check(const SimulationState& state, const DragLaw&) const {
  if (inflow_ && state.fluid.base_pressure_controlled)
    throw ParameterError({"/base", "base \"inflow\" solves for the base pressure, and a controller also drives it",
                          {"remove the pore_pressure controller or prescribe the base pressure (base \"pressure\")"}});
}

void VansIncompressible::initialize(SimulationState& state, const RunContext& run, const DragLaw&) {
  FluidGrid& g = state.fluid;
  g.fluid = fluid_;
  g.top = top_;
  g.carries_velocity = true;
  g.one_way = one_way_;
  if (run.restarted) return;
  if (!g.base_pressure_controlled && !inflow_) g.base_pressure = base_pressure_(state.step.time);
  std::fill(g.fluid_vx.begin(), g.fluid_vx.end(), initial_velocity_[0]);
  std::fill(g.fluid_vy.begin(), g.fluid_vy.end(), initial_velocity_[1]);
  std::fill(g.fluid_vz.begin(), g.fluid_vz.end(), initial_velocity_[2]);
}

double VansIncompressible::next_time_step() const {
  return proposal_ > 0 ? proposal_ : std::numeric_limits<double>::infinity();
}

// Advection (first-order upwind) and viscous stress of the fluid, explicit, per unit volume, N/m^3.
// Interior faces: the means of the two cells; the walls of a non-periodic x or y: no-slip at
// rest; the z bounds: add_bound_terms.
std::array<double, 3> VansIncompressible::explicit_terms(const FluidGrid& g, std::size_t ix, std::size_t iy,
                                                         std::size_t iz, const std::vector<double>& eps) const {
  const std::size_t c = g.index(ix, iy, iz);
  const auto nb = face_neighbours(g, ix, iy, iz);
  const double h[3] = {g.dx(), g.dy(), g.dz()};
  const std::vector<double>* u[3] = {&g.fluid_vx, &g.fluid_vy, &g.fluid_vz};
  std::array<double, 3> e{};
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const double sign = f % 2 == 0 ? -1.0 : 1.0;  // outward normal along the axis
    const std::size_t o = nb[static_cast<std::size_t>(f)];
    if (o == no_neighbour && axis < 2) {  // a fluid wall: no-slip at rest, at half a cell, no flux
      for (std::size_t k = 0; k < 3; ++k)
        e[k] -= fluid_.viscosity * eps[c] * (*u[k])[c] / (0.5 * h[axis] * h[axis]);
      continue;
    }
    if (o == no_neighbour) {
      add_bound_terms(g, c, f == 4, eps[c], e);
      continue;
    }
    double value[3];
    for (int k = 0; k < 3; ++k) value[k] = (*u[k])[o];
    const double eps_face = 0.5 * (eps[c] + eps[o]);
    for (int k = 0; k < 3; ++k)
      e[static_cast<std::size_t>(k)] += fluid_.viscosity * eps_face * (value[k] - (*u[k])[c]) / (h[axis] * h[axis]);
    if (advection_) {
      const double normal = sign * 0.5 * ((*u[axis])[c] + (*u[axis])[o]);  // outward face velocity
      const double flux = eps_face * normal / h[axis];                      // per unit volume, 1/s
      for (int k = 0; k < 3; ++k)
        e[static_cast<std::size_t>(k)] -= fluid_.density * flux * (normal > 0 ? (*u[k])[c] : value[k]);
    }
  }
  return e;
}

// The face of cell c on the base (base) or the top, porosity eps there. An open bound (the base,
// a drained top) lets the fluid through with zero normal gradient of every velocity component:
// no viscous stress, and the advective flux eps (w - v_bound) through the moving bound carries
// the upwind value, which zero gradient makes the cell's own velocity whether the fluid leaves
// or enters. An undrained top is an impermeable plate: no-slip at half a cell (at rest
// tangentially, the plate's velocity vertically) and no flux through it.
void VansIncompressible::add_bound_terms(const FluidGrid& g, std::size_t c, bool base, double eps,
                                         std::array<double, 3>& e) const {
  const double u[3] = {g.fluid_vx[c], g.fluid_vy[c], g.fluid_vz[c]};
  const double h = g.dz();
  if (!base && top_ == TopCondition::undrained) {
    const double wall[3] = {0.0, 0.0, g.v_top};
    for (std::size_t k = 0; k < 3; ++k) e[k] += fluid_.viscosity * eps * (wall[k] - u[k]) / (0.5 * h * h);
    return;
  }
  if (!advection_) return;
  const double outward = base ? g.v_bottom - u[2] : u[2] - g.v_top;  // relative to the bound, m/s
  const double flux = eps * outward / h;                              // per unit volume, 1/s
  for (std::size_t k = 0; k < 3; ++k) e[k] -= fluid_.density * flux * u[k];
}

VansIncompressible::Predictor VansIncompressible::predict(const FluidGrid& g, double dt) const {
  const std::size_t n = g.count();
  Predictor pr;
  pr.eps.resize(n);
  for (std::size_t c = 0; c < n; ++c) pr.eps[c] = one_way_ ? 1.0 : std::max(min_porosity_, g.porosity(c));
  for (auto& v : pr.u) v.resize(n);
  pr.a.resize(n);
  const double volume = g.cell_volume(), rho = fluid_.density;
  const std::vector<double>* u[3] = {&g.fluid_vx, &g.fluid_vy, &g.fluid_vz};
  const std::vector<double>* bv[3] = {&g.drag_vx, &g.drag_vy, &g.drag_vz};
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz)
    for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
      for (std::size_t ix = 0; ix < g.cells[0]; ++ix) {
        const std::size_t c = g.index(ix, iy, iz);
        const double inertia = rho * pr.eps[c] / dt, drag = one_way_ ? 0.0 : g.drag_sum[c] / volume;
        const auto e = explicit_terms(g, ix, iy, iz, pr.eps);
        for (int k = 0; k < 3; ++k) {
          const double particles = one_way_ ? 0.0 : (*bv[k])[c] / volume;  // sum w f v / V, N/m^3
          pr.u[k][c] = (inertia * (*u[k])[c] + particles + e[static_cast<std::size_t>(k)]) / (inertia + drag);
        }
        pr.a[c] = pr.eps[c] / (inertia + drag);
      }
  return pr;
}

// Mixture continuity per cell, sum over faces of A [(1 - eps) u_s + eps (u^ - a dp/dn)] = 0,
// with p_base on the base face and p = 0 (drained) or the plate's velocity (undrained) on top.
// With an inflow base p_base is one more unknown (index count()), uniform over the base, and its
// row prescribes the total flux (add_plenum_row).
void VansIncompressible::solve_pressure(FluidGrid& g, const Predictor& pr, double now) const {
  const std::size_t n = g.count(), unknowns = n + (inflow_ ? 1 : 0);
  const double h[3] = {g.dx(), g.dy(), g.dz()};
  const double area[3] = {g.dy() * g.dz(), g.dx() * g.dz(), g.dx() * g.dy()};
  const std::vector<double>* us[3] = {&g.solid_vx, &g.solid_vy, &g.solid_vz};
  const auto& vs = g.solid_volume;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(7 * unknowns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(unknowns));
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz)
    for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
      for (std::size_t ix = 0; ix < g.cells[0]; ++ix) {
        const std::size_t c = g.index(ix, iy, iz);
        const auto nb = face_neighbours(g, ix, iy, iz);
        double diagonal = 0, rhs = 0;
        for (int f = 0; f < 6; ++f) {
          const int axis = f / 2;
          const double sign = f % 2 == 0 ? -1.0 : 1.0;
          const std::size_t o = nb[static_cast<std::size_t>(f)];
          if (o == no_neighbour && axis < 2) continue;  // a fluid wall: no flux
          if (o == no_neighbour) {
            const bool bottom = f == 4;
            const double wall = bottom ? g.v_bottom : g.v_top;
            if (!bottom && top_ == TopCondition::undrained) {  // the mixture moves with the plate
              rhs -= area[2] * wall;
              continue;
            }
            const double t = area[2] * pr.eps[c] * pr.a[c] / (0.5 * h[2]);
            diagonal += t;
            if (bottom && inflow_)
              entries.emplace_back(static_cast<int>(c), static_cast<int>(n), -t);
            else
              rhs += t * (bottom ? g.base_pressure : 0.0);
            rhs -= sign * area[2] * ((1 - pr.eps[c]) * wall + pr.eps[c] * pr.u[2][c]);
            continue;
          }
          if (o == c) continue;  // a single cell along a periodic axis
          const double eps_face = 0.5 * (pr.eps[c] + pr.eps[o]), a_face = 0.5 * (pr.a[c] + pr.a[o]);
          const double solid = solid_face_velocity(vs[c], (*us[axis])[c], vs[o], (*us[axis])[o]);
          const double predicted = 0.5 * (pr.u[axis][c] + pr.u[axis][o]);
          const double t = area[axis] * eps_face * a_face / h[axis];
          diagonal += t;
          entries.emplace_back(static_cast<int>(c), static_cast<int>(o), -t);
          rhs -= sign * area[axis] * ((1 - eps_face) * solid + eps_face * predicted);
        }
        entries.emplace_back(static_cast<int>(c), static_cast<int>(c), diagonal);
        b[static_cast<Eigen::Index>(c)] = rhs;
      }
  if (inflow_) add_plenum_row(g, pr, now, entries, b);
  const auto size = static_cast<Eigen::Index>(unknowns);
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
  cg.setTolerance(tolerance_);
  cg.setMaxIterations(10 * size + 100);
  cg.compute(a);
  Eigen::VectorXd guess(size);
  std::copy(g.pressure.begin(), g.pressure.end(), guess.data());
  if (inflow_) guess[static_cast<Eigen::Index>(n)] = g.base_pressure;
  const Eigen::VectorXd p = cg.solveWithGuess(b, guess);
  if (cg.info() != Eigen::Success || !p.allFinite())
    throw RunDiverged("vans_incompressible: the pressure solve did not converge at t = " + std::to_string(now) + " s (" +
                      std::to_string(cg.iterations()) + " iterations)\n  check /grid, min_porosity and the fluid step");
  std::copy(p.data(), p.data() + static_cast<Eigen::Index>(n), g.pressure.begin());
  if (inflow_) g.base_pressure = p[static_cast<Eigen::Index>(n)];
}

// The base as a plenum under a distributor (the inlet of a fluidised bed): its pressure p_b is
// uniform and such that the mixture flux through the base, A (v_bottom + U(t)) with U the
// superficial fluid velocity relative to the base, enters: sum over the base faces of
// A_f [(1 - eps) v_bottom + eps (u^ - a (p - p_b) / (dz/2))] = A (v_bottom + U).
void VansIncompressible::add_plenum_row(const FluidGrid& g, const Predictor& pr, double now,
                                        std::vector<Eigen::Triplet<double>>& entries, Eigen::VectorXd& b) const {
  const std::size_t n = g.count(), layer = g.cells[0] * g.cells[1];
  const double face = g.dx() * g.dy();
  double diagonal = 0, rhs = g.area() * (g.v_bottom + base_velocity_(now));
  for (std::size_t c = 0; c < layer; ++c) {
    const double t = face * pr.eps[c] * pr.a[c] / (0.5 * g.dz());
    diagonal += t;
    entries.emplace_back(static_cast<int>(n), static_cast<int>(c), -t);
    rhs -= face * ((1 - pr.eps[c]) * g.v_bottom + pr.eps[c] * pr.u[2][c]);
  }
  entries.emplace_back(static_cast<int>(n), static_cast<int>(n), diagonal);
  b[static_cast<Eigen::Index>(n)] = rhs;
}

// u = u^ - a grad p at the cells; the face pressures weighted by the mobility eps a, which the
// grid calls permeability (eta eps a, m^2), as in the pressure equation.
void VansIncompressible::correct(FluidGrid& g, const Predictor& pr) {
  for (std::size_t c = 0; c < g.count(); ++c) g.permeability[c] = fluid_.viscosity * pr.eps[c] * pr.a[c];
  double fastest = 0;
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz)
    for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
      for (std::size_t ix = 0; ix < g.cells[0]; ++ix) {
        const std::size_t c = g.index(ix, iy, iz);
        const auto grad = pressure_gradient(g, ix, iy, iz);
        g.fluid_vx[c] = pr.u[0][c] - pr.a[c] * grad[0];
        g.fluid_vy[c] = pr.u[1][c] - pr.a[c] * grad[1];
        g.fluid_vz[c] = pr.u[2][c] - pr.a[c] * grad[2];
        fastest = std::max({fastest, std::abs(g.fluid_vx[c]), std::abs(g.fluid_vy[c]), std::abs(g.fluid_vz[c])});
      }
  const double h = std::min({g.dx(), g.dy(), g.dz()});
  const double viscous = 0.25 * fluid_.density * h * h / fluid_.viscosity;  // explicit viscosity, with margin
  const double convective = fastest > 0 ? courant_ * h / fastest : std::numeric_limits<double>::infinity();
  proposal_ = std::min(viscous, convective);
}

void VansIncompressible::advance(SimulationState& state, double dt) {
  FluidGrid& g = state.fluid;
  const double now = state.step.time + dt;
  if (inflow_ && g.base_pressure_controlled)
    throw ParameterError({"/base", "base \"inflow\" solves for the base pressure, and a controller also drives it",
                          {"remove the pore_pressure controller or prescribe the base pressure (base \"pressure\")"}});
  if (!g.base_pressure_controlled && !inflow_) g.base_pressure = base_pressure_(now);
  const Predictor pr = predict(g, dt);
  solve_pressure(g, pr, now);
  correct(g, pr);
  double top = 0, inflow = 0;
  const std::size_t layer = g.cells[0] * g.cells[1];
  const double area = g.dx() * g.dy();
  for (std::size_t c = 0; c < layer; ++c) {  // fluid volume flux through the base face, upward
    const double w = pr.u[2][c] - pr.a[c] * (g.pressure[c] - g.base_pressure) / (0.5 * g.dz());
    inflow += area * pr.eps[c] * w;
  }
  if (top_ == TopCondition::undrained) {
    for (std::size_t c = g.count() - layer; c < g.count(); ++c) top += g.pressure[c];
    top /= static_cast<double>(layer);
  }
  g.top_pressure = top;
  g.base_inflow = inflow;
  g.base_volume += inflow * dt;
}

}  // namespace quicksand::vans
