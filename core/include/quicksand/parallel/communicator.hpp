#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace quicksand::parallel {

/// Counts of what a rank sent, for the communication benchmark (docs/benchmarks.md).
struct TrafficCount {
  std::uint64_t messages = 0;  ///< point-to-point messages sent (collectives not counted)
  std::uint64_t bytes = 0;     ///< their payload, bytes
  std::uint64_t collectives = 0;  ///< reductions, broadcasts and gathers this rank took part in
};

/// The processes of one run (MPI's world communicator in an MPI build started by mpirun or
/// srun; otherwise one process). Every operation is collective unless it says otherwise, and
/// every reduction gives every rank the same bits: it is summed on rank 0 and broadcast, so that
/// replicated state (plates, the fluid grid) never drifts between ranks.
class Communicator {
 public:
  /// A single process (size 1): every operation is the identity.
  Communicator() = default;
  /// MPI's world communicator when MPI was started (start_mpi()), else a single process.
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// True when the run is split over more than one rank.
  bool distributed() const { return size_ > 1; }
  bool is_root() const { return rank_ == 0; }

  /// Element-wise sum of `n` doubles over the ranks, the same on every rank.
  void sum(double* values, std::size_t n) const;
  void sum(std::vector<double>& values) const { sum(values.data(), values.size()); }
  double sum(double value) const;
  std::uint64_t sum(std::uint64_t value) const;
  double max(double value) const;
  double min(double value) const;
  /// True on every rank when `flag` is true on any rank.
  bool any(bool flag) const;
  /// Rank 0's bytes on every rank.
  void broadcast(std::string& bytes) const;
  /// Each rank's bytes, on rank 0 in rank order (empty elsewhere).
  std::vector<std::string> gather(const std::string& bytes) const;
  /// Sends out[r] to rank r and returns what each rank sent to this one (index: the sender).
  std::vector<std::string> all_to_all(const std::vector<std::string>& out) const;
  /// Sends `out` to rank `to` and receives from rank `from` (either may be this rank; -1: none,
  /// an open end). Collective between the two.
  void exchange(int to, const std::vector<double>& out, int from, std::vector<double>& in) const;
  /// exchange() where both sides know the sizes: `in` arrives sized (one message, not two).
  void exchange_sized(int to, const std::vector<double>& out, int from, std::vector<double>& in) const;
  /// Stops every rank with `code` (MPI_Abort): for an error one rank met alone.
  [[noreturn]] void abort(int code) const;

  /// What this rank has sent so far.
  const TrafficCount& traffic() const { return *traffic_; }
  void reset_traffic() const { *traffic_ = {}; }

 private:
  Communicator(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0;
  int size_ = 1;
  std::shared_ptr<TrafficCount> traffic_ = std::make_shared<TrafficCount>();
};

/// Whether this build can run over MPI (QUICKSAND_MPI at configure time).
bool mpi_built();
/// How many processes a launcher started together with this one, and the variable that says so:
/// OMPI_COMM_WORLD_SIZE (OpenMPI's mpirun), PMI_SIZE (MPICH, srun --mpi=pmi2), or
/// SLURM_STEP_NUM_TASKS where PMIX_RANK is set (srun --mpi=pmix); {1, ""} for a process on its own.
struct LaunchedProcesses {
  long count = 1;
  const char* variable = "";
};
LaunchedProcesses launched_processes();
/// Starts MPI when this process is one of several a launcher started (launched_processes()
/// above 1) and this is an MPI build; a process started on its
/// own, or as the only one, runs without MPI (the serial code, bit for bit). Call once, from
/// main(), before anything else of the run.
void start_mpi(int* argc, char*** argv);
/// Ends MPI when start_mpi() started it (at the end of main()).
void stop_mpi();

}  // namespace quicksand::parallel
