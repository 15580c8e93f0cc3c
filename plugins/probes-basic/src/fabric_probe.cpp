#include "fabric_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numbers>

#include "contact_gather.hpp"
#include "fabric_kernel.hpp"
#include "quicksand/errors.hpp"
#include "stress_kernel.hpp"

namespace quicksand::probes {

namespace {
constexpr char axes[] = "xyz";

std::string tensor_columns(const std::string& name) {
  std::string s;
  for (const char* c : {"xx", "yy", "zz", "xy", "xz", "yz"}) s += fmt::format(",{}_{}", name, c);
  return s;
}

std::string tensor_values(const Tensor3& t) {
  return fmt::format(",{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}", t[0][0], t[1][1], t[2][2],
                     t[0][1], t[0][2], t[1][2]);
}
}  // namespace

FabricProbe::FabricProbe(Parameters& params)
    : z_min_(params.has("z_min") ? params.number("z_min")
                                 : -std::numeric_limits<double>::infinity()),
      z_max_(params.has("z_max") ? params.number("z_max")
                                 : std::numeric_limits<double>::infinity()),
      strong_factor_(params.number("strong_threshold")),
      bins_(static_cast<std::size_t>(params.integer("histogram_bins"))),
      file_name_(params.string("file")),
      histogram_name_(params.string("histogram_file")) {
  const std::string plane = params.string("plane");  // the schema's enum: two distinct axes
  u_ = static_cast<int>(std::string(axes).find(plane[0])),
  v_ = static_cast<int>(std::string(axes).find(plane[1]));
  if (params.has("histogram_times"))
    histogram_times_ = params.raw("histogram_times").get<std::vector<double>>();
  std::sort(histogram_times_.begin(), histogram_times_.end());
  if (z_max_ < z_min_)
    throw ParameterError({"/z_max",
                          "z_max lies below z_min",
                          {fmt::format("z_min = {}, z_max = {}", z_min_, z_max_)}});
}

void FabricProbe::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(
      file_name_,
      "time_s,contacts,a_c,theta_c_rad,a_F,theta_F_rad,a_s,theta_s_rad,strong_threshold_N,strong_"
      "contacts,"
      "strong_contact_share,weak_contact_share,strong_force_share,weak_force_share" +
          tensor_columns("phi") + tensor_columns("ac") + tensor_columns("an") +
          tensor_columns("at") +
          ",a_c_3d,a_n_3d,a_t_3d,f0_N,sff_q_over_p,q_over_p,sff_tau_over_sigma,tau_over_sigma");
  if (bins_ > 0)
    histogram_ =
        &run.files->series(histogram_name_,
                           "time_s,label,bin,theta_low_rad,theta_high_rad,contacts,contact_fraction,"
                           "strong_contacts,force_N,force_fraction");
}

void FabricProbe::sample(const SimulationState& state) {
  const GatheredContacts g = free_contacts(state, z_min_, z_max_);
  const std::size_t n = g.contacts.size();
  std::vector<double> theta, fn;
  angles_and_forces(g, theta, fn);
  const StrongWeak split = strong_weak_split(fn, strong_factor_);
  std::vector<double> strong_theta;
  for (std::size_t k = 0; k < n; ++k)
    if (fn[k] > split.threshold) strong_theta.push_back(theta[k]);
  const PlanarAnisotropy c = planar_anisotropy(theta), f = planar_anisotropy(theta, fn),
                         s = planar_anisotropy(strong_theta);
  // The same contacts' Love-Weber stress (its volume cancels from the ratios and signs).
  const Tensor3 sigma = love_weber(g.contacts, 1.0);
  const StressInvariants inv = stress_invariants(sigma);
  const FabricTensors t = fabric_tensors(g.contacts, inv.deviator);
  const double q_over_p = inv.mean > 0 ? inv.q / inv.mean : 0.0;
  const double ratio =
      sigma[v_][v_] > 0 ? -0.5 * (sigma[u_][v_] + sigma[v_][u_]) / sigma[v_][v_] : 0.0;
  *out_ << fmt::format(
               "{:.9e},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.6e},{:.6e},{:.6e},"
               "{:.6e}",
               state.step.time, n, c.a, c.direction, f.a, f.direction, s.a, s.direction,
               split.threshold, split.strong, split.strong_contact_share, split.weak_contact_share,
               split.strong_force_share, split.weak_force_share)
        << tensor_values(t.phi) << tensor_values(t.ac) << tensor_values(t.an) << tensor_values(t.at)
        << fmt::format(",{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", t.a_c, t.a_n,
                       t.a_t, t.f0, 0.4 * (t.a_c + t.a_n + t.a_t), q_over_p,
                       sff_stress_ratio(t, u_, v_), ratio);
  if (histogram_ && histogram_due(state.step.time))
    write_histogram(state.step.time, "scheduled", theta, fn, split.threshold);
}

// A failure snapshot (docs/snapshot_triggers.md): the histogram of `state` only, labelled.
void FabricProbe::snapshot(const SimulationState& state, const std::string& label) {
  if (!histogram_) return;
  std::vector<double> theta, fn;
  angles_and_forces(free_contacts(state, z_min_, z_max_), theta, fn);
  write_histogram(state.step.time, label, theta, fn, strong_weak_split(fn, strong_factor_).threshold);
}

// Each contact's angle theta in the probe's plane (rad, [0, pi)) and its normal force (N).
void FabricProbe::angles_and_forces(const GatheredContacts& g, std::vector<double>& theta, std::vector<double>& fn) const {
  theta.resize(g.contacts.size()), fn.resize(g.contacts.size());
  for (std::size_t k = 0; k < g.contacts.size(); ++k)
    theta[k] = projected_angle(g.contacts[k].normal, u_, v_), fn[k] = g.contacts[k].normal_force;
}

// Every sample without histogram_times; else the first sample at or after each listed time.
bool FabricProbe::histogram_due(double time) {
  if (histogram_times_.empty()) return true;
  bool due = false;
  while (next_histogram_ < histogram_times_.size() && time >= histogram_times_[next_histogram_])
    ++next_histogram_, due = true;
  return due;
}

void FabricProbe::write_histogram(double time, const std::string& label, const std::vector<double>& theta,
                                  const std::vector<double>& fn, double threshold) {
  const AngleHistogram h = angle_histogram(theta, fn, threshold, bins_);
  double contacts = 0, force = 0;
  for (std::size_t b = 0; b < bins_; ++b) contacts += h.contacts[b], force += h.force[b];
  const double width = std::numbers::pi / static_cast<double>(bins_);
  for (std::size_t b = 0; b < bins_; ++b)
    *histogram_ << fmt::format("{:.9e},{},{},{:.6f},{:.6f},{},{:.6e},{},{:.6e},{:.6e}\n", time, label, b,
                               static_cast<double>(b) * width, static_cast<double>(b + 1) * width,
                               h.contacts[b], contacts > 0 ? h.contacts[b] / contacts : 0.0,
                               h.strong[b], h.force[b], force > 0 ? h.force[b] / force : 0.0);
}

void FabricProbe::save(io::BinaryWriter& out) const { out.value<std::uint64_t>(next_histogram_); }

void FabricProbe::restore(io::BinaryReader& in) {
  next_histogram_ = static_cast<std::size_t>(in.value<std::uint64_t>());
  if (next_histogram_ > histogram_times_.size()) next_histogram_ = histogram_times_.size();
}

void FabricProbe::finalize() { out_ = histogram_ = nullptr; }

}  // namespace quicksand::probes
