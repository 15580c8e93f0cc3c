#include "quicksand/parallel/communicator.hpp"

#include <cstdlib>
#include <algorithm>
#include <numeric>

#ifdef QUICKSAND_HAVE_MPI
#include <mpi.h>
#endif

namespace quicksand::parallel {

namespace {
bool started_mpi = false;  // by start_mpi(): set once in main(), before any thread exists

// The value of `name` when it is a whole number, else 0.
long whole_number(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return 0;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return *end == '\0' && n > 0 ? n : 0;
}
}  // namespace

LaunchedProcesses launched_processes() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const long n = whole_number(name); n > 1) return {n, name};
  // srun --mpi=pmix sets no size of its own before MPI_Init: the step's task count says it.
  if (std::getenv("PMIX_RANK") != nullptr)
    if (const long n = whole_number("SLURM_STEP_NUM_TASKS"); n > 1) return {n, "SLURM_STEP_NUM_TASKS"};
  return {1, ""};
}

namespace {
// Started as one of several processes (a single one runs as one process, without MPI).
bool launched_by_mpi() { return launched_processes().count > 1; }
}  // namespace

#ifdef QUICKSAND_HAVE_MPI
bool mpi_built() { return true; }

void start_mpi(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);  // threads only inside the loops
  started_mpi = true;
}

void stop_mpi() {
  if (started_mpi) MPI_Finalize();
  started_mpi = false;
}

Communicator Communicator::world() {
  if (!started_mpi) return {};
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return {rank, size};
}

// Summed on rank 0 (MPI_Reduce: a tree, log P steps, whatever order its algorithm takes for this
// rank count), then broadcast: every rank gets rank 0's bits (an MPI_Allreduce may give each rank
// its own rounding).
void Communicator::sum(double* values, std::size_t n) const {
  if (!distributed() || n == 0) return;
  ++traffic_->collectives;
  MPI_Reduce(is_root() ? MPI_IN_PLACE : values, values, static_cast<int>(n), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Bcast(values, static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::uint64_t Communicator::sum(std::uint64_t value) const {
  if (!distributed()) return value;
  ++traffic_->collectives;
  std::uint64_t out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);  // integers: exact in any order
  return out;
}

double Communicator::max(double value) const {
  if (!distributed()) return value;
  ++traffic_->collectives;
  double out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);  // exact in any order
  return out;
}

double Communicator::min(double value) const {
  if (!distributed()) return value;
  ++traffic_->collectives;
  double out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}

bool Communicator::any(bool flag) const {
  if (!distributed()) return flag;
  ++traffic_->collectives;
  int in = flag ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

void Communicator::broadcast(std::string& bytes) const {
  if (!distributed()) return;
  ++traffic_->collectives;
  std::uint64_t n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

std::vector<std::string> Communicator::gather(const std::string& bytes) const {
  if (!distributed()) return {bytes};
  ++traffic_->collectives;
  int n = static_cast<int>(bytes.size());
  std::vector<int> counts(is_root() ? static_cast<std::size_t>(size_) : 0), offsets(counts.size());
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (is_root()) {
    std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
    all.resize(static_cast<std::size_t>(offsets.back() + counts.back()));
  }
  MPI_Gatherv(bytes.data(), n, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (std::size_t r = 0; r < counts.size(); ++r)
    out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
  return out;
}

std::vector<std::string> Communicator::all_to_all(const std::vector<std::string>& out) const {
  if (!distributed()) return out;
  ++traffic_->collectives;
  const auto p = static_cast<std::size_t>(size_);
  std::vector<int> send_counts(p), recv_counts(p), send_offsets(p), recv_offsets(p);
  std::string send;
  for (std::size_t r = 0; r < p; ++r) {
    send_counts[r] = static_cast<int>(out[r].size());
    send_offsets[r] = static_cast<int>(send.size());
    send += out[r];
    if (r != static_cast<std::size_t>(rank_) && !out[r].empty()) ++traffic_->messages, traffic_->bytes += out[r].size();
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::exclusive_scan(recv_counts.begin(), recv_counts.end(), recv_offsets.begin(), 0);
  std::string recv(static_cast<std::size_t>(recv_offsets.back() + recv_counts.back()), '\0');
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_CHAR, recv.data(), recv_counts.data(),
                recv_offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::string> in(p);
  for (std::size_t r = 0; r < p; ++r)
    in[r] = recv.substr(static_cast<std::size_t>(recv_offsets[r]), static_cast<std::size_t>(recv_counts[r]));
  return in;
}

void Communicator::exchange(int to, const std::vector<double>& out, int from, std::vector<double>& in) const {
  if (to == rank_ && from == rank_) {  // a periodic image of this rank's own particles
    in = out;
    return;
  }
  if (to >= 0 && to != rank_) ++traffic_->messages, traffic_->bytes += out.size() * sizeof(double);
  const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
  std::uint64_t n_out = out.size(), n_in = 0;
  MPI_Sendrecv(&n_out, 1, MPI_UINT64_T, dest, 1, &n_in, 1, MPI_UINT64_T, source, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  in.resize(n_in);
  MPI_Sendrecv(out.data(), static_cast<int>(n_out), MPI_DOUBLE, dest, 2, in.data(), static_cast<int>(n_in), MPI_DOUBLE,
               source, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void Communicator::exchange_sized(int to, const std::vector<double>& out, int from, std::vector<double>& in) const {
  if (to == rank_ && from == rank_) {
    in = out;
    return;
  }
  if (to >= 0 && to != rank_) ++traffic_->messages, traffic_->bytes += out.size() * sizeof(double);
  const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
  MPI_Sendrecv(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, dest, 3, in.data(), static_cast<int>(in.size()),
               MPI_DOUBLE, source, 3, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void Communicator::abort(int code) const {
  if (started_mpi) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

#else  // a serial build: one process, every operation the identity

bool mpi_built() { return false; }
void start_mpi(int*, char***) {}
void stop_mpi() {}
Communicator Communicator::world() { return {}; }
void Communicator::sum(double*, std::size_t) const {}
std::uint64_t Communicator::sum(std::uint64_t value) const { return value; }
double Communicator::max(double value) const { return value; }
double Communicator::min(double value) const { return value; }
bool Communicator::any(bool flag) const { return flag; }
void Communicator::broadcast(std::string&) const {}
std::vector<std::string> Communicator::gather(const std::string& bytes) const { return {bytes}; }
std::vector<std::string> Communicator::all_to_all(const std::vector<std::string>& out) const { return out; }
void Communicator::exchange(int to, const std::vector<double>& out, int from, std::vector<double>& in) const {
  if (to < 0 || from < 0) in.clear();
  else in = out;
}
void Communicator::exchange_sized(int to, const std::vector<double>& out, int from, std::vector<double>& in) const {
  if (to < 0 || from < 0) return;
  in = out;
}
void Communicator::abort(int code) const { std::_Exit(code); }

#endif

double Communicator::sum(double value) const {
  sum(&value, 1);
  return value;
}

}  // namespace quicksand::parallel
