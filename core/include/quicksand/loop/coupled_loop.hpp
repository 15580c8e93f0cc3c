#pragma once
#include <fstream>
#include <functional>
#include <istream>
#include <ostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "quicksand/dem/end_of_step_velocity.hpp"
#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/io/output_files.hpp"

#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/loop/case_models.hpp"
#include "quicksand/loop/particle_stop_events.hpp"
#include "quicksand/loop/phase_timer.hpp"
#include "quicksand/loop/run_settings.hpp"
#include "quicksand/parallel/threads.hpp"
#include "quicksand/parallel/gathered_state.hpp"
#include "quicksand/loop/snapshot_triggers.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Called once per fluid step with the state, for progress reporting.
using ProgressCallback = std::function<void(const StepInfo& step, double duration)>;

/// The time steps a run uses, derived from the settings and the particles.
struct TimeSteps {
  double dem = 0;            ///< DEM substep, s
  double fluid = 0;          ///< fluid step, s (a whole number of DEM substeps)
  std::size_t substeps = 1;  ///< DEM substeps per fluid step
  std::uint64_t fluid_steps = 0;  ///< fluid steps in the run
  double skin = 0;           ///< neighbour-list skin, m
};

/// A run that starts a new stage from another run's checkpoint: particles (with their contact
/// history), plates (moved as the case now says) and the fluid's pressure and velocity carry
/// over; time starts again at 0.
struct StageStart {
  std::string checkpoint;       ///< the checkpoint file's bytes
  bool reset_rotation = false;  ///< zero the particles' accumulated rotation
  bool reset_shear = false;     ///< zero the plates' accumulated displacement along x
};

/// How a run ended, for finalize(): what it writes at the end depends on it.
enum class RunEnding {
  completed,    ///< the duration or a stop criterion: end checkpoint and stage checkpoint as the case says
  interrupted,  ///< a signal: a checkpoint to resume from (when the case writes checkpoints), no stage checkpoint
  failed,       ///< diverged or an error: no checkpoints (the state or the disk cannot be trusted)
};

/// The minimal core: runs the registered models through the named phases of a coupled step
/// (fluid steps with DEM substeps inside). It holds no physics of its own beyond integration.
class CoupledLoop {
 public:
  CoupledLoop(RunSettings settings, CaseModels models, SimulationState state, RunContext run);

  /// Inserts the particles and chooses the time steps; writes nothing. Throws ParameterError
  /// (pointer into the case) when no time step can be chosen.
  void prepare();
  /// Makes prepare() take the particles, plates and contact history from a checkpoint of an
  /// earlier stage instead of the case's sources (which must be empty).
  void start_stage_from(StageStart stage) { stage_ = std::move(stage); }
  /// Replaces the prepared state by that of a checkpoint (particles, plates, walls, neighbour
  /// lists with history, time, schedules); throws io::CheckpointError for another format version,
  /// another case, or a damaged file. Call between prepare() and initialize().
  void restore_checkpoint(std::istream& in);
  /// Writes the whole state as a checkpoint.
  void save_checkpoint(std::ostream& out) const;
  /// Writes a smaller checkpoint for starting a later stage (--from) only: no ghosts, no forces
  /// (a stage recomputes them), only the contacts that carry history.
  void save_stage_checkpoint(std::ostream& out) const;
  /// Over MPI ranks (a run started as several processes by mpirun or srun): splits the particles
  /// into the ranks' bricks, after prepare() or a restore (every rank holds every particle until
  /// then); throws ParameterError for a split the box cannot take. Collective. Does nothing in one
  /// process or when done already (initialize() calls it too).
  void distribute();
  /// Initializes every model (probes and writers open their files) and takes the first samples.
  void initialize();
  /// Runs to the end of the duration, or until the stop criterion holds; throws RunDiverged when
  /// the state turns non-finite.
  void run(const ProgressCallback& progress = {});
  /// Runs `fluid_steps` more fluid steps, past the case's duration if need be (benchmarks).
  void advance(std::uint64_t fluid_steps);
  /// Ends the run after the current fluid step, as if a stop criterion held (`reason` becomes the
  /// stop reason, e.g. "signal SIGINT"); safe to call from the progress callback.
  void request_stop(std::string reason);
  /// Finalizes probes, writers and the fluid (also after a failed run, keeping their output),
  /// writes the end checkpoints `ending` allows, and closes the output files; throws
  /// io::OutputError when an output could not be written.
  void finalize(RunEnding ending = RunEnding::completed);
  /// The run's output files (series, streams, whole files; checked and flushed by the loop).
  io::OutputFiles& outputs() { return *files_; }

  const TimeSteps& time_steps() const { return steps_; }
  /// Whether the run ended early because the particles came to rest (run/stop).
  bool stopped_at_rest() const { return stop_reason_ == "at rest"; }
  /// Why the run ended before its duration ("" when it did not): "at rest", "base pressure",
  /// "slip", "plate speed", "creep settled", "contacts ended", "particle speed below",
  /// "particle speed above".
  const std::string& stop_reason() const { return stop_reason_; }
  /// Neighbour-list builds so far (0 when the contact model needs no pairs).
  std::uint64_t neighbour_builds() const { return neighbours_ ? neighbours_->builds() : 0; }
  const SimulationState& state() const { return state_; }
  const PhaseTimer& timer() const { return timer_; }
  /// The threads of the run's parallel loops, chosen by prepare() (docs/parallel.md).
  const parallel::ThreadChoice& threads() const { return threads_; }
  /// The ranks' bricks of a run over MPI ranks (null in one process).
  const parallel::Decomposition* decomposition() const { return split_.get(); }
  /// The run's particles, over all its ranks (this process's in one process).
  std::size_t particles_in_run() const { return split_ ? particles_in_run_ : state_.particles.size(); }
  /// Whether the failure the loop last threw was met by every rank together (a divergence the
  /// ranks agreed on), so that every rank ends the run itself rather than stopping the others.
  bool failure_is_collective() const { return failure_collective_; }

 private:
  /// One fluid step of the current number of substeps, or `most_substeps` if fewer.
  void fluid_step(std::size_t most_substeps);
  void adapt_fluid_step();
  void open_fluid_audit();
  void fluid_audit_due();
  void dem_substep();
  void sample_due();
  /// Hands the failure news probe `probe` published to the snapshot triggers, at time `now` (s).
  void pass_failure_news(std::size_t probe, double now);
  void resume_schedules(double t, double dt);  // due times (s) for the probes and writers a checkpoint lacks
  void check_finite() const;
  /// check_finite(), and the deepest contact's overlap against /run/check/max_overlap (RunDiverged).
  void check_blow_up() const;
  void check_blow_up_here() const;  // check_blow_up() on this rank's share
  /// Over ranks: throws RunDiverged on every rank when `failure` (a message, "" for none) is
  /// non-empty on any, with the first such rank's message. Collective.
  void agree_on_failure(const std::string& failure) const;
  void sum_plate_forces();  // over ranks: the plates' contact forces summed (collective)
  /// The whole state on rank 0 (null on the others). Collective.
  std::unique_ptr<parallel::GatheredState> gathered() const;
  /// Refuses a DEM step `dt` (s) above the contact law's stability bound (ParameterError).
  void check_stable(double dt) const;
  void check_initial_state() const;  // the blow-up checks on the prepared state, as ParameterError
  void check_run_limits() const;  // settings that contradict each other
  void insert_particles();        // the sources, each checked against memory, the box and the walls
  bool at_rest() const;
  std::string stop_due() const;
  /// The Rayleigh time of the smallest particle, s (refused where a material has no E and nu).
  double smallest_rayleigh_time() const;
  /// The same, or none where a particle's material has no youngs_modulus and poisson_ratio.
  std::optional<double> smallest_rayleigh_time_if_elastic() const;
  /// Rebuilds the neighbour lists if the particles moved far enough, and refreshes the ghosts.
  void update_neighbours();
  /// Adds the contact forces of a substep of `step` s (the springs' displacement interval: 0 for
  /// the initial forces); the dashpots see `dashpot_velocity` (null: the particles' own).
  void contact_forces(const dem::EndOfStepVelocity* dashpot_velocity, double step);
  void event_stop_due();  // the particle events of /run/stop, after every DEM step
  /// Freezes the particles from index `first` on whose centres lie in `box` (a source's "freeze").
  void freeze(std::size_t first, const FreezeBox& box);
  void form_plates();
  void load_stage();
  void carry_stage_history();
  void check_models();
  void find_stop_plate();
  void checkpoint_due();
  void write_checkpoint_file() const;
  void save_header(io::BinaryWriter& out) const;      // magic, version, fingerprint, step, time steps
  void save_fluid_tail(io::BinaryWriter& out) const;  // fluid grid, solver state, audit and stop state
  void save_probe_states(io::BinaryWriter& out) const;  // each probe's type and running state
  void restore_probe_states();                          // after the probes' initialize() on a restart
  TimeSteps choose_time_steps() const;
  double choose_skin() const;

  RunSettings settings_;
  parallel::ThreadChoice threads_;
  CaseModels models_;
  SimulationState state_;
  RunContext run_;
  TimeSteps steps_;
  PhaseTimer timer_;
  std::unique_ptr<dem::NeighbourList> neighbours_;
  std::unique_ptr<parallel::Decomposition> split_;  // the ranks' bricks (null: one process)
  mutable bool failure_collective_ = false;
  std::size_t particles_in_run_ = 0;  // over the ranks, counted before the split
  std::vector<double> plate_forces_;  // scratch of sum_plate_forces()
  mutable std::uint64_t gathers_ = 0;                // gathered() calls: each gathered pair list's generation
  dem::EndOfStepVelocity end_of_step_;  ///< scratch: the dashpots' velocities of the current substep
  std::vector<double> next_probe_;
  std::vector<double> next_writer_;
  double next_checkpoint_ = 0;
  double next_audit_ = 0;
  std::unique_ptr<io::OutputFiles> files_;
  RunEvents events_;           // what the models publish (RunContext::events)
  SnapshotTriggers triggers_;  // the models' failure_snapshots
  std::ostream* audit_ = nullptr;  // fluid_audit.csv
  bool restored_ = false;
  std::vector<std::pair<std::string, std::string>> probe_states_;  // read from a checkpoint: type, bytes
  bool stopped_ = false;
  std::string stop_reason_;
  std::optional<StageStart> stage_;
  std::string_view stage_rest_;  // the stage checkpoint after its walls, for carry_stage_history()
  std::size_t stage_walls_ = 0;  // the walls of the run that wrote it (its wall pairs index them)
  bool stage_has_neighbours_ = false;
  std::optional<std::size_t> stop_plate_;  // index of /run/stop/plate
  double stop_plate_x0_ = 0;               // its x displacement at the start
  ParticleStopEvents stop_events_;         // /run/stop/contacts_ended and particle_speed
  std::uint64_t materials_version_ = 0;  // of the table the contact model was initialized with
  bool finalized_ = false;
};

}  // namespace quicksand
