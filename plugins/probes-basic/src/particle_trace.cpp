#include "particle_trace.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace quicksand::probes {

ParticleTrace::ParticleTrace(Parameters& params)
    : tags_(params.raw("tags").get<std::vector<std::uint64_t>>()), file_name_(params.string("file")) {}

void ParticleTrace::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_name_, "time_s,tag,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,fx_N,fy_N,fz_N,"
          "tx_Nm,ty_Nm,tz_Nm,rotation_rad,radius_m");
}

void ParticleTrace::sample(const SimulationState& state) {
  const auto& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!tags_.empty() && std::find(tags_.begin(), tags_.end(), p.tag[i]) == tags_.end()) continue;
    *out_ << fmt::format("{:.12e},{},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},"
                        "{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e}\n",
                        state.step.time, p.tag[i], p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i],
                        p.wy[i], p.wz[i], p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i], p.tz[i], p.turned[i], p.radius[i]);
  }
}

void ParticleTrace::finalize() { out_ = nullptr; }

}  // namespace quicksand::probes
