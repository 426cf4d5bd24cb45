#include "ballast/parallel/comm.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace ballast::parallel {

Comm& Comm::world() {
  static Comm comm;
  return comm;
}

Comm::Comm() {
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Comm::~Comm() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

ExactSum Comm::sum(const ExactSum& local) const {
  if (size_ == 1) return local;
  const auto words = local.words();
  std::array<std::int64_t, ExactSum::kWords> total{};
  MPI_Allreduce(words.data(), total.data(), ExactSum::kWords, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  return ExactSum::fromWords(total);
}

void Comm::sum(std::span<ExactSum> sums, std::span<std::int64_t> counts) const {
  if (size_ == 1) return;
  constexpr size_t kw = ExactSum::kWords;
  static std::vector<std::int64_t> buffer;  // MPI is called from one thread (FUNNELED)
  buffer.resize(sums.size() * kw + counts.size());
  for (size_t k = 0; k < sums.size(); ++k) {
    const auto w = sums[k].words();
    std::copy(w.begin(), w.end(), buffer.begin() + static_cast<std::ptrdiff_t>(k * kw));
  }
  std::copy(counts.begin(), counts.end(), buffer.begin() + static_cast<std::ptrdiff_t>(sums.size() * kw));
  MPI_Allreduce(MPI_IN_PLACE, buffer.data(), static_cast<int>(buffer.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  for (size_t k = 0; k < sums.size(); ++k)
    sums[k] = ExactSum::fromWords(std::span<const std::int64_t, kw>(buffer.data() + k * kw, kw));
  std::copy(buffer.begin() + static_cast<std::ptrdiff_t>(sums.size() * kw), buffer.end(), counts.begin());
}

void Comm::allGather(std::span<const std::byte> mine, std::vector<std::byte>& all) const {
  if (size_ == 1) {
    all.assign(mine.begin(), mine.end());
    return;
  }
  if (mine.size() > static_cast<size_t>(INT32_MAX)) abortAll("allGather: more than 2 GB from one process", 2);
  std::vector<int> sizes(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
  const int n = static_cast<int>(mine.size());
  MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::int64_t total = 0;
  for (int r = 0; r < size_; ++r) {
    if (total > INT32_MAX) abortAll("allGather: more than 2 GB in all", 2);
    offsets[static_cast<size_t>(r)] = static_cast<int>(total);
    total += sizes[static_cast<size_t>(r)];
  }
  if (total > INT32_MAX) abortAll("allGather: more than 2 GB in all", 2);
  all.resize(static_cast<size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
}

void Comm::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void Comm::exchange(HaloPlan& plan, std::span<double> values) const {
  const size_t stride = static_cast<size_t>(plan.stride);
  const size_t peers = plan.peers.size();
  std::array<MPI_Request, 2 * 64> fixed;  // requests for up to 64 peers without allocating
  if (peers > 64) abortAll("halo exchange: more than 64 peers", 2);
  MPI_Request* request = fixed.data();
  constexpr int kTag = 7;
  for (size_t k = 0; k < peers; ++k) {
    MPI_Irecv(plan.recvBuffer[k].data(), static_cast<int>(plan.recvBuffer[k].size()), MPI_DOUBLE, plan.peers[k], kTag,
              MPI_COMM_WORLD, &request[k]);
  }
  for (size_t k = 0; k < peers; ++k) {
    double* out = plan.sendBuffer[k].data();
    for (int id : plan.send[k])
      for (size_t c = 0; c < stride; ++c) *out++ = values[static_cast<size_t>(id) * stride + c];
    MPI_Isend(plan.sendBuffer[k].data(), static_cast<int>(plan.sendBuffer[k].size()), MPI_DOUBLE, plan.peers[k], kTag,
              MPI_COMM_WORLD, &request[peers + k]);
  }
  MPI_Waitall(static_cast<int>(2 * peers), request, MPI_STATUSES_IGNORE);
  for (size_t k = 0; k < peers; ++k) {
    const double* in = plan.recvBuffer[k].data();
    for (int id : plan.recv[k])
      for (size_t c = 0; c < stride; ++c) values[static_cast<size_t>(id) * stride + c] = *in++;
  }
}

void Comm::abortAll(const std::string& message, int code) const {
  std::fprintf(stderr, "ballast: rank %d of %d: %s\n", rank_, size_, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this is for the compiler
}

}  // namespace ballast::parallel
