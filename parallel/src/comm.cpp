#include "ballast/parallel/comm.hpp"

#include <mpi.h>

#include <array>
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
