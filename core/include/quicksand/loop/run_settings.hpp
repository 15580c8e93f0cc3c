#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace quicksand {

/// The validated `run` block of a case (SI units).
struct RunSettings {
  double duration = 0;                    ///< simulated time to run, s
  std::array<int, 3> bricks = {0, 0, 0};  ///< /run/decomposition/bricks: per axis, 0 0 0 for the automatic choice
  bool split_z = false;                   ///< /run/decomposition/split_z
  double rebalance_above = 1.2;           ///< /run/decomposition/rebalance_above: largest / mean particle count
  std::size_t threads = 0;                ///< /run/threads: 0 for OMP_NUM_THREADS or the cores available
  std::optional<double> dem_time_step;    ///< fixed DEM step, s; else from the Rayleigh time
  double rayleigh_fraction = 0.2;         ///< DEM step = fraction x Rayleigh time of the smallest
  bool allow_unstable_time_step = false;  ///< accept a fixed DEM step above the contact law's stability bound
  std::optional<double> skin;             ///< neighbour skin, m; else skin_fraction x mean diameter
  double skin_fraction = 0.2;             ///< skin as a fraction of the mean diameter
  std::size_t reorder_every = 20;         ///< neighbour builds between reorderings (0: never)
  bool dashpot_end_of_step = true;        ///< dashpots see the estimated end-of-step velocity (else half-step)
  std::optional<double> fluid_time_step;  ///< fluid step, s; absent: one DEM step per fluid step
  bool fluid_adaptive = true;             ///< the solver may vary the fluid step within the limits
  double fluid_min_time_step = 1e-7;      ///< s
  double fluid_max_time_step = 1e-2;      ///< s
  bool fluid_forces_every_substep = false;  ///< recompute fluid forces every substep (else per fluid step)
  double fluid_audit_every = 1e-3;        ///< interval of fluid_audit.csv rows, s
  std::array<double, 3> gravity = {0.0, 0.0, -9.81};  ///< m/s^2
  double output_every = 0;                ///< default sampling interval of probes and writers, s
  std::string progress = "auto";          ///< auto | bar | log | none
  double log_every = 10;                  ///< wall seconds between progress log lines
  std::size_t check_every = 100;          ///< DEM substeps between checks for NaN and blow-ups
  double max_steps = 1e9;                 ///< refuse a run projected to take more DEM steps
  double max_overlap = 0.5;               ///< diverged once a contact's overlap exceeds this fraction of r_i + r_j
  double max_travel = 1;                  ///< diverged once a particle moves this many radii in one DEM step
  std::optional<double> stop_kinetic_energy;  ///< stop below this mean kinetic energy per particle, J
  double stop_after = 0;                  ///< but not before this time, s
  std::optional<double> stop_base_pressure;  ///< stop once p_base reaches this, Pa
  std::string stop_plate;                 ///< plate watched by the slip and speed criteria
  std::optional<double> stop_slip;        ///< stop once that plate moved this far along x, m
  std::optional<double> stop_plate_speed; ///< stop once it moves faster than this along x, m/s
  std::optional<double> stop_plate_creep; ///< stop once it moves slower than this along x, m/s
  /// Stop once the particle of this tag, having touched a particle or a wall, touches nothing.
  std::optional<std::uint64_t> stop_contacts_ended_tag;
  std::optional<std::uint64_t> stop_speed_tag;  ///< the particle the next two criteria watch
  std::optional<double> stop_speed_below;       ///< stop once its speed |v| is below this, m/s
  std::optional<double> stop_speed_above;       ///< stop once its speed |v| is above this, m/s
  std::optional<double> checkpoint_every; ///< simulated time between checkpoints, s
  bool checkpoint_at_end = false;         ///< write a checkpoint when the run ends
  bool stage_at_end = false;              ///< write checkpoints/stage.qsc (for --from) when the run ends
  std::uint64_t case_fingerprint = 0;     ///< identifies the case's physics in its checkpoints

  /// Reads the resolved `run` object.
  static RunSettings from_json(const nlohmann::json& run);
};

}  // namespace quicksand
