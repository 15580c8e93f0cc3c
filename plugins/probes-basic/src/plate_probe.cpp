#include "plate_probe.hpp"

#include <fmt/format.h>

namespace quicksand::probes {

PlateProbe::PlateProbe(Parameters& params) : file_name_(params.string("file")) {}

void PlateProbe::initialize(const SimulationState&, const RunContext& run) {
  out_ = &run.files->series(file_name_, "time_s,plate,dx_m,dy_m,dz_m,vx_m_s,vy_m_s,vz_m_s,fx_N,fy_N,fz_N,sx_Pa,sy_Pa,sz_Pa");
}

void PlateProbe::sample(const SimulationState& state) {
  for (const auto& plate : state.plates) {
    const auto& d = plate.displacement;
    const auto& v = plate.velocity;
    const auto& f = plate.contact_force;
    *out_ << fmt::format("{:.9e},{},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.9e},{:.9e},{:.9e}\n",
                        state.step.time, plate.name, d[0], d[1], d[2], v[0], v[1], v[2], f[0], f[1], f[2],
                        f[0] / plate.area, f[1] / plate.area, f[2] / plate.area);
  }
}

void PlateProbe::finalize() { out_ = nullptr; }

}  // namespace quicksand::probes
