#include "ballast/parallel/comm.hpp"

#include <mpi.h>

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

void Comm::abortAll(const std::string& message, int code) const {
  std::fprintf(stderr, "ballast: rank %d of %d: %s\n", rank_, size_, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this is for the compiler
}

}  // namespace ballast::parallel
