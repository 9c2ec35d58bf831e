#include "core/ranks.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>

#if defined(DEMCRETE_MPI)
#include <mpi.h>
#endif

namespace demcrete {

namespace {

// mpirun (OpenMPI), srun with PMIx or PMI-2, or another MPI launcher started this process
bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

#if defined(DEMCRETE_MPI)
void finalize() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
#endif

}  // namespace

bool buildHasMpi() {
#if defined(DEMCRETE_MPI)
  return true;
#else
  return false;
#endif
}

const Ranks& Ranks::self() {
  static const Ranks one(1, 0, false);
  return one;
}

const Ranks& Ranks::world() {
#if defined(DEMCRETE_MPI)
  static const Ranks all = [] {
    if (!launchedByMpi()) return Ranks(1, 0, false);
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      std::atexit(finalize);
    }
    int size = 1, rank = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return Ranks(size, rank, size > 1);
  }();
  return all;
#else
  (void)launchedByMpi;
  return self();
#endif
}

void Ranks::sum(std::span<ExactSum> sums) const {
  if (!mpi_ || sums.empty()) return;
#if defined(DEMCRETE_MPI)
  constexpr int d = ExactSum::digits;
  std::vector<std::int64_t> digits(sums.size() * (d + 1));
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const auto c = sums[k].canonical();
    std::copy(c.begin(), c.end(), digits.begin() + long(k * (d + 1)));
    digits[k * (d + 1) + d] = sums[k].invalid() ? 1 : 0;
  }
  MPI_Allreduce(MPI_IN_PLACE, digits.data(), int(digits.size()), MPI_INT64_T, MPI_SUM,
                MPI_COMM_WORLD);
  for (std::size_t k = 0; k < sums.size(); ++k) {
    std::array<std::int64_t, d> c;
    std::copy_n(digits.begin() + long(k * (d + 1)), d, c.begin());
    sums[k] = ExactSum::fromCanonical(c, digits[k * (d + 1) + d] != 0);
  }
#endif
}

std::int64_t Ranks::sum(std::int64_t value) const {
#if defined(DEMCRETE_MPI)
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
#endif
  return value;
}

double Ranks::max(double value) const {
#if defined(DEMCRETE_MPI)
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
#endif
  return value;
}

double Ranks::min(double value) const {
#if defined(DEMCRETE_MPI)
  if (mpi_) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
#endif
  return value;
}

std::vector<double> Ranks::allGather(std::span<const double> mine) const {
  std::vector<double> all(mine.size() * std::size_t(size_));
#if defined(DEMCRETE_MPI)
  if (mpi_) {
    MPI_Allgather(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), int(mine.size()),
                  MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
  }
#endif
  std::copy(mine.begin(), mine.end(), all.begin());
  return all;
}

std::vector<std::uint64_t> Ranks::allGather(std::span<const std::uint64_t> mine) const {
  std::vector<std::uint64_t> all(mine.size() * std::size_t(size_));
#if defined(DEMCRETE_MPI)
  if (mpi_) {
    MPI_Allgather(mine.data(), int(mine.size()), MPI_UINT64_T, all.data(), int(mine.size()),
                  MPI_UINT64_T, MPI_COMM_WORLD);
    return all;
  }
#endif
  std::copy(mine.begin(), mine.end(), all.begin());
  return all;
}

std::vector<std::string> Ranks::exchange(const std::vector<std::string>& send) const {
  std::vector<std::uint64_t> receiveBytes(send.size());
#if defined(DEMCRETE_MPI)
  if (mpi_) {
    std::vector<std::uint64_t> sendBytes(send.size());
    for (std::size_t r = 0; r < send.size(); ++r) sendBytes[r] = send[r].size();
    MPI_Alltoall(sendBytes.data(), 1, MPI_UINT64_T, receiveBytes.data(), 1, MPI_UINT64_T,
                 MPI_COMM_WORLD);
  }
#endif
  return exchange(send, receiveBytes);
}

std::vector<std::string> Ranks::exchange(const std::vector<std::string>& send,
                                         const std::vector<std::uint64_t>& receiveBytes) const {
  std::vector<std::string> received(static_cast<std::size_t>(size_));
  received[std::size_t(rank_)] = send[std::size_t(rank_)];
#if !defined(DEMCRETE_MPI)
  (void)receiveBytes;
#else
  if (!mpi_) return received;
  const auto n = std::size_t(size_);
  std::vector<std::uint64_t> sendBytes(n);
  for (std::size_t r = 0; r < n; ++r) sendBytes[r] = send[r].size();
  std::vector<MPI_Request> requests;
  // messages of any size: in pieces under MPI's int count
  auto post = [&](char* data, std::uint64_t bytes, int peer, bool isSend) {
    for (std::uint64_t at = 0; at < bytes; at += piece) {
      const int count = int(std::min<std::uint64_t>(piece, bytes - at));
      MPI_Request q;
      if (isSend)
        MPI_Isend(data + at, count, MPI_BYTE, peer, 0, MPI_COMM_WORLD, &q);
      else
        MPI_Irecv(data + at, count, MPI_BYTE, peer, 0, MPI_COMM_WORLD, &q);
      requests.push_back(q);
    }
  };
  for (std::size_t r = 0; r < n; ++r) {
    if (r == std::size_t(rank_)) continue;
    received[r].resize(receiveBytes[r]);
    post(received[r].data(), receiveBytes[r], int(r), false);
  }
  for (std::size_t r = 0; r < n; ++r)
    if (r != std::size_t(rank_))
      post(const_cast<char*>(send[r].data()), sendBytes[r], int(r), true);
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
#endif
  return received;
}

void Ranks::gatherToRoot(std::string_view mine,
                         const std::function<void(std::string_view)>& take) const {
  if (!mpi_) {
    for (std::size_t at = 0; at < mine.size(); at += piece) take(mine.substr(at, piece));
    return;
  }
#if defined(DEMCRETE_MPI)
  if (rank_ != 0) {
    std::uint64_t bytes = mine.size();
    MPI_Send(&bytes, 1, MPI_UINT64_T, 0, 1, MPI_COMM_WORLD);
    for (std::uint64_t at = 0; at < bytes; at += piece)
      MPI_Send(mine.data() + at, int(std::min<std::uint64_t>(piece, bytes - at)), MPI_BYTE, 0, 2,
               MPI_COMM_WORLD);
    return;
  }
  for (std::size_t at = 0; at < mine.size(); at += piece) take(mine.substr(at, piece));
  std::string buffer;
  for (int r = 1; r < size_; ++r) {
    std::uint64_t bytes = 0;
    MPI_Recv(&bytes, 1, MPI_UINT64_T, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    for (std::uint64_t at = 0; at < bytes; at += piece) {
      buffer.resize(std::min<std::uint64_t>(piece, bytes - at));
      MPI_Recv(buffer.data(), int(buffer.size()), MPI_BYTE, r, 2, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      take(buffer);
    }
  }
#endif
}

void Ranks::broadcast(std::string& bytes) const {
#if defined(DEMCRETE_MPI)
  if (!mpi_) return;
  std::uint64_t n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  for (std::uint64_t at = 0; at < n; at += piece)
    MPI_Bcast(bytes.data() + at, int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, 0,
              MPI_COMM_WORLD);
#else
  (void)bytes;
#endif
}

void Ranks::abort(int status) const {
#if defined(DEMCRETE_MPI)
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

}  // namespace demcrete
