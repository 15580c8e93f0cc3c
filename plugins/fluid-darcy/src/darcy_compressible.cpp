#include "darcy_compressible.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "permeability.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::darcy {

DarcyCompressible::DarcyCompressible(Parameters& params)
    : top_(params.string("top") == "undrained" ? TopCondition::undrained : TopCondition::drained),
      base_pressure_(TimeFunction::from_json(params.raw("base_pressure"), "/base_pressure")),
      inflow_(params.string("base") == "inflow"),
      base_velocity_(TimeFunction::from_json(params.raw("base_velocity"), "/base_velocity")),
      from_drag_law_(params.string("permeability") == "drag_law"),
      kozeny_constant_(params.number("kozeny_constant")),
      min_porosity_(params.number("min_porosity")),
      max_porosity_(params.number("max_porosity")),
      pressure_change_(params.number("pressure_change")),
      porosity_change_(params.number("porosity_change")),
      pressure_scale_(params.number("pressure_scale")),
      tolerance_(params.number("tolerance")),
      initial_pressure_(params.number("initial_pressure")) {
  fluid_.density = params.number("density");
  fluid_.viscosity = params.number("viscosity");
  fluid_.compressibility = params.number("compressibility");
  if (!(max_porosity_ > min_porosity_))
    throw ParameterError({"/max_porosity", "max_porosity must exceed min_porosity", {"e.g. min 0.2, max 0.9"}});
  if (inflow_ && top_ == TopCondition::undrained && !(fluid_.compressibility > 0))
    throw ParameterError({"/base", "base \"inflow\" into an undrained layer needs a compressible fluid",
                          {"set /fluid/compressibility > 0, drain the top, or prescribe the base pressure"}});
}

namespace {
// The initial layer in a log line: its mean (clamped) porosity phi and mean permeability k, and
// Goren's hydraulic diffusivity c_v = k / (eta phi beta_f) of those means, m^2/s (infinite for
// an incompressible fluid, beta_f = 0: pressure diffuses at once).
void log_diffusivity(const FluidGrid& g, const FluidProperties& f, double min_porosity, double max_porosity) {
  double n = 0, k = 0;
  for (std::size_t c = 0; c < g.count(); ++c) {
    n += std::clamp(g.porosity(c), min_porosity, max_porosity);
    k += g.permeability[c];
  }
  n /= static_cast<double>(g.count()), k /= static_cast<double>(g.count());
  const double cv = k / (f.viscosity * n * f.compressibility);
  const double height = g.z_top - g.z_bottom;
  spdlog::info("darcy_compressible: layer mean porosity {:.6g}, permeability {:.6g} m^2; diffusivity c_v = k / (eta phi beta_f) = {:.6g} m^2/s, "
               "drainage time H^2 / c_v = {:.6g} s over H = {:.6g} m",
               n, k, cv, height * height / cv, height);
}
}  // namespace

void DarcyCompressible::initialize(SimulationState& state, const RunContext& run, const DragLaw& drag) {
  drag_ = &drag;
  FluidGrid& g = state.fluid;
  g.fluid = fluid_;
  g.top = top_;
  g.carries_velocity = false;
  if (run.restarted) return;  // the checkpoint has the fields
  if (!g.base_pressure_controlled) g.base_pressure = inflow_ ? initial_pressure_ : base_pressure_(state.step.time);
  std::fill(g.pressure.begin(), g.pressure.end(), initial_pressure_);
  g.top_pressure = top_ == TopCondition::undrained ? initial_pressure_ : 0.0;
  update_permeability(g);  // of the initial deposit
  log_diffusivity(g, fluid_, min_porosity_, max_porosity_);
}

void DarcyCompressible::check(const SimulationState& state, const DragLaw& drag) const {
  if (inflow_ && state.fluid.base_pressure_controlled)
    throw ParameterError({"/base", "base \"inflow\" solves for the base pressure, and a controller also drives it",
                          {"remove the pore_pressure controller or prescribe the base pressure (base \"pressure\")"}});
  if (!from_drag_law_) return;
  const double k = drag.slow_flow_permeability(0.4, 1e-3, fluid_.density, fluid_.viscosity);
  if (!(std::isfinite(k) && k > 0))
    throw ParameterError({"/permeability", "\"drag_law\" needs a drag law with drag, and /drag gives none",
                          {"select a law in /drag (e.g. {\"type\": \"gidaspow\"}) or use \"kozeny_carman\""}});
}

double DarcyCompressible::next_time_step() const {
  return proposal_ > 0 ? proposal_ : std::numeric_limits<double>::infinity();
}

void DarcyCompressible::update_permeability(FluidGrid& g) const {
  for (std::size_t c = 0; c < g.count(); ++c) {
    const double n = std::clamp(g.porosity(c), min_porosity_, max_porosity_);
    if (!(g.diameter[c] > 0)) {  // no particle anywhere: no permeability to speak of
      g.permeability[c] = 0;
      continue;
    }
    g.permeability[c] = from_drag_law_ ? drag_->slow_flow_permeability(n, g.diameter[c], fluid_.density, fluid_.viscosity)
                                       : kozeny_carman(g.diameter[c], n, kozeny_constant_);
  }
}

namespace {
double harmonic(double a, double b) { return a + b > 0 ? 2 * a * b / (a + b) : 0.0; }
}  // namespace

// Net outward solid volume flux of a cell, m^3/s: the integral of div u_s over the cell, with
// the solid velocity on interior faces the solid-volume-weighted mean of the two cells and the
// plates' velocities on the bottom and top faces.
double DarcyCompressible::solid_divergence(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz) const {
  const std::size_t c = g.index(ix, iy, iz);
  const auto nb = face_neighbours(g, ix, iy, iz);
  const auto& v = g.solid_volume;
  // The solid velocity on face k: 0 on a fluid wall of x or y.
  auto face = [&](const std::vector<double>& u, std::size_t k) {
    return nb[k] == no_neighbour ? 0.0 : solid_face_velocity(v[c], u[c], v[nb[k]], u[nb[k]]);
  };
  const double ax = g.dy() * g.dz(), ay = g.dx() * g.dz(), az = g.dx() * g.dy();
  double flux = ax * (face(g.solid_vx, 1) - face(g.solid_vx, 0));
  flux += ay * (face(g.solid_vy, 3) - face(g.solid_vy, 2));
  const double up = nb[5] != no_neighbour ? face(g.solid_vz, 5) : g.v_top;
  const double down = nb[4] != no_neighbour ? face(g.solid_vz, 4) : g.v_bottom;
  return flux + az * (up - down);
}

// Backward Euler: (S/dt) p + sum_f T_f (p - p_f) = (S/dt) p_old - div, S = phi beta V (m^3/Pa),
// T = (k_face / eta) A / distance (m^3/(Pa s)), harmonic-mean face permeabilities. With an
// inflow base, p_b is unknown number count(), uniform over the base (a plenum), and its row is
// sum over the base faces of T (p_b - p) = base_flux (A U(t + dt), m^3/s).
void DarcyCompressible::assemble(const FluidGrid& g, double dt, double base_flux, Eigen::SparseMatrix<double>& a,
                                 Eigen::VectorXd& b) const {
  const auto [nx, ny, nz] = g.cells;
  const double dx = g.dx(), dy = g.dy(), dz = g.dz(), volume = g.cell_volume();
  const double eta = fluid_.viscosity;
  const std::size_t unknowns = g.count() + (inflow_ ? 1 : 0), plenum = g.count();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(7 * unknowns);
  b.resize(static_cast<Eigen::Index>(unknowns));
  double plenum_diagonal = 0;
  for (std::size_t iz = 0; iz < nz; ++iz)
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const std::size_t c = g.index(ix, iy, iz);
        const double k = g.permeability[c];
        // The porosity clamped as for k: a cell smaller than its particles can hold more solid
        // than its volume (centroid deposition).
        const double n = std::clamp(g.porosity(c), min_porosity_, max_porosity_);
        const double storage = n * fluid_.compressibility * volume / dt;
        double diagonal = storage;
        double rhs = storage * g.pressure[c] - solid_divergence(g, ix, iy, iz);
        const auto nb = face_neighbours(g, ix, iy, iz);
        auto link = [&](std::size_t o, double area, double distance) {
          if (o == c || o == no_neighbour) return;  // a single periodic cell links to itself; a wall or bound: below
          const double t = harmonic(k, g.permeability[o]) / eta * area / distance;
          diagonal += t;
          entries.emplace_back(static_cast<int>(c), static_cast<int>(o), -t);
        };
        link(nb[0], dy * dz, dx), link(nb[1], dy * dz, dx);  // a fluid wall of x or y has no flux
        link(nb[2], dx * dz, dy), link(nb[3], dx * dz, dy);
        link(nb[4], dx * dy, dz), link(nb[5], dx * dy, dz);
        const double boundary = k / eta * dx * dy / (0.5 * dz);  // centre to the bottom or top face
        if (iz == 0 && inflow_) {
          diagonal += boundary, plenum_diagonal += boundary;
          entries.emplace_back(static_cast<int>(c), static_cast<int>(plenum), -boundary);
          entries.emplace_back(static_cast<int>(plenum), static_cast<int>(c), -boundary);
        } else if (iz == 0) {
          diagonal += boundary, rhs += boundary * g.base_pressure;
        }
        if (iz + 1 == nz && top_ == TopCondition::drained) diagonal += boundary;  // p = 0 on the top face
        entries.emplace_back(static_cast<int>(c), static_cast<int>(c), diagonal);
        b[static_cast<Eigen::Index>(c)] = rhs;
      }
  if (inflow_) {
    if (!(plenum_diagonal > 0))
      throw RunDiverged("darcy_compressible: base \"inflow\", and no cell of the base layer has a permeability\n"
                        "  the base layer holds no particles: nothing carries the flux");
    entries.emplace_back(static_cast<int>(plenum), static_cast<int>(plenum), plenum_diagonal);
    b[static_cast<Eigen::Index>(plenum)] = base_flux;
  }
  a.resize(static_cast<Eigen::Index>(unknowns), static_cast<Eigen::Index>(unknowns));
  a.setFromTriplets(entries.begin(), entries.end());  // duplicates (nx or ny = 2) are summed
}

void DarcyCompressible::advance(SimulationState& state, double dt) {
  FluidGrid& g = state.fluid;
  if (inflow_ && g.base_pressure_controlled)
    throw ParameterError({"/base", "base \"inflow\" solves for the base pressure, and a controller also drives it",
                          {"remove the pore_pressure controller or prescribe the base pressure (base \"pressure\")"}});
  if (!g.base_pressure_controlled && !inflow_) g.base_pressure = base_pressure_(state.step.time + dt);
  update_permeability(g);
  Eigen::SparseMatrix<double> a;
  Eigen::VectorXd b;
  assemble(g, dt, g.area() * base_velocity_(state.step.time + dt), a, b);
  const Eigen::Map<Eigen::VectorXd> p(g.pressure.data(), static_cast<Eigen::Index>(g.count()));
  const Eigen::VectorXd before = p;
  Eigen::VectorXd guess(b.size());
  guess.head(p.size()) = p;
  if (inflow_) guess[p.size()] = g.base_pressure;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
  cg.setTolerance(tolerance_);
  cg.setMaxIterations(10 * static_cast<Eigen::Index>(g.count()) + 100);
  cg.compute(a);
  const Eigen::VectorXd solution = cg.solveWithGuess(b, guess);
  if (cg.info() != Eigen::Success || !solution.allFinite())
    throw RunDiverged("darcy_compressible: the pressure solve did not converge at t = " + std::to_string(state.step.time) +
                      " s (" + std::to_string(cg.iterations()) + " iterations, error " + std::to_string(cg.error()) +
                      ")\n  check the permeability range (min_porosity, max_porosity) and the fluid step limits");
  iterations_ = static_cast<std::size_t>(cg.iterations());
  std::copy(solution.data(), solution.data() + p.size(), g.pressure.begin());
  if (inflow_) g.base_pressure = solution[p.size()];
  // The mean pressure on the top surface.
  double top = 0;
  if (top_ == TopCondition::undrained) {
    const std::size_t layer = g.cells[0] * g.cells[1], first = g.count() - layer;
    for (std::size_t c = first; c < g.count(); ++c) top += g.pressure[c];
    top /= static_cast<double>(layer);
  }
  g.top_pressure = top;
  g.base_inflow = base_inflow(g);
  g.base_volume += g.base_inflow * dt;
  propose_next_step(g, before, dt);
}

// Step control: the next step keeps the largest pressure change near pressure_change times the
// pressure scale and the largest solid-fraction change near porosity_change, growing by at most
// 25 % and shrinking by at most half per step.
void DarcyCompressible::propose_next_step(const FluidGrid& g, const Eigen::VectorXd& before, double dt) {
  double dp = 0, scale = std::max(pressure_scale_, std::abs(g.base_pressure));
  for (std::size_t c = 0; c < g.count(); ++c) {
    dp = std::max(dp, std::abs(g.pressure[c] - before[static_cast<Eigen::Index>(c)]));
    scale = std::max(scale, std::abs(g.pressure[c]));
  }
  double dphi = 0;
  const double volume = g.cell_volume();
  if (previous_solid_.size() == g.count())
    for (std::size_t c = 0; c < g.count(); ++c) dphi = std::max(dphi, std::abs(g.solid_volume[c] / volume - previous_solid_[c]));
  previous_solid_.resize(g.count());
  for (std::size_t c = 0; c < g.count(); ++c) previous_solid_[c] = g.solid_volume[c] / volume;
  const double worst = std::max(dp / (pressure_change_ * scale), dphi / porosity_change_);
  const double factor = worst > 0 ? std::clamp(0.9 / worst, 0.5, 1.25) : 1.25;
  proposal_ = dt * factor;
}

double DarcyCompressible::base_inflow(const FluidGrid& g) const {
  double q = 0;
  const double area = g.dx() * g.dy();
  for (std::size_t c = 0; c < g.cells[0] * g.cells[1]; ++c)
    q += g.permeability[c] / fluid_.viscosity * area / (0.5 * g.dz()) * (g.base_pressure - g.pressure[c]);
  return q;
}

void DarcyCompressible::save(io::BinaryWriter& out) const {
  out.vector(previous_solid_);
  out.value(proposal_);
}

void DarcyCompressible::restore(io::BinaryReader& in) {
  in.vector(previous_solid_);
  in.value(proposal_);
}

}  // namespace quicksand::darcy
