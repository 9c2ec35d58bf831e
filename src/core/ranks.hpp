#pragma once
// Ranks: the processes of one run, MPI's world when the program was started by mpirun or
// srun (and built with DEMCRETE_MPI), else one process alone. Every collective below is
// called by every rank in the same order, and gives every rank the same result.
//   - Sums are exact (ExactSum's canonical digits, int64, added by MPI_Allreduce: integer
//     addition in any order), so that a body's force, the energies and the stop tests have
//     the same bits on any number of ranks; max and min are exact already.
//   - exchange() sends each rank its own bytes and returns what each rank sent here; the
//     domain's halo and migration (sim/domain.hpp) are made of it.
//   - gatherToRoot() hands rank 0 every rank's bytes in rank order, a piece at a time: how
//     the state hash and the checkpoint see one state in the canonical order.
// Written on MPI's C API directly: a thin layer, one concept, no library of its own.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/exact_sum.hpp"

namespace demcrete {

class Ranks {
 public:
  // the run's ranks: MPI's world when started under mpirun or srun (initialised on the first
  // call, finalised at exit), else one rank
  static const Ranks& world();
  // one rank alone, whatever launched the program (a Python module's simulation, a test)
  static const Ranks& self();

  int size() const { return size_; }
  int rank() const { return rank_; }
  bool root() const { return rank_ == 0; }

  // every rank's sums added, exactly; each sum ends as the total on every rank
  void sum(std::span<ExactSum> sums) const;
  std::int64_t sum(std::int64_t value) const;
  double max(double value) const;
  double min(double value) const;
  bool any(bool value) const { return max(value ? 1.0 : 0.0) > 0; }

  // every rank's doubles (or words), as many on each, in rank order
  std::vector<double> allGather(std::span<const double> mine) const;
  std::vector<std::uint64_t> allGather(std::span<const std::uint64_t> mine) const;
  // send[r] to rank r (send.size() == size()); returns received[r], what rank r sent here
  std::vector<std::string> exchange(const std::vector<std::string>& send) const;
  // the same, when each rank knows what the others send it: receiveBytes[r] from rank r
  std::vector<std::string> exchange(const std::vector<std::string>& send,
                                    const std::vector<std::uint64_t>& receiveBytes) const;
  // rank 0 gets `take` called with each rank's `mine`, in rank order, in pieces of at most
  // `piece` bytes; the other ranks' calls return once rank 0 has what they sent
  void gatherToRoot(std::string_view mine, const std::function<void(std::string_view)>& take) const;
  // rank 0's bytes on every rank
  void broadcast(std::string& bytes) const;

  // ends every rank of the run at once (a rank that fails alone must not leave the others
  // waiting in a collective); on one rank, std::exit
  [[noreturn]] void abort(int status) const;

  static constexpr std::size_t piece = std::size_t(1) << 24;

 private:
  Ranks(int size, int rank, bool mpi) : size_(size), rank_(rank), mpi_(mpi) {}
  int size_, rank_;
  bool mpi_;
};

// built with MPI (DEMCRETE_MPI)
bool buildHasMpi();

}  // namespace demcrete
