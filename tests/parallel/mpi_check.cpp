// Run under mpirun by ctest (tests/parallel/CMakeLists.txt), once per process count:
//   mpi_check sum   every rank sums its share of 20 000 terms spread over 600 decades; the exact sum
//                   across ranks must have the bits of the serial sum of all of them (exit 0), and the
//                   share depends on the process count, so 1, 2 and 3 processes agree only if it does;
//   mpi_check halo  3 000 grains split over the processes: each fills its own grains' 13 values, the
//                   halo exchange must give every ghost its owner's values bit for bit and leave
//                   everything else untouched, twice over (the plan's buffers are reused);
//   mpi_check fail  the last rank fails while the others wait in a collective call: every process
//                   must stop, with the failing rank's message and exit code 3.
#include "ballast/parallel/comm.hpp"
#include "ballast/parallel/ghosts.hpp"

#include "random_grains.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

std::vector<double> terms() {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1000, 1000);
  std::vector<double> t(20000);
  for (double& x : t) x = std::ldexp(mantissa(rng), exponent(rng));
  return t;
}

int sum() {
  ballast::parallel::Comm& comm = ballast::parallel::Comm::world();
  const std::vector<double> t = terms();
  ballast::ExactSum serial, mine;
  double naive = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    serial.add(t[i]);
    // Rank r takes every term whose scrambled index falls to it: a different split on every count.
    if (static_cast<int>((i * 2654435761u) % 1009u) % comm.size() == comm.rank()) mine.add(t[i]), naive += t[i];
  }
  const double exact = comm.sum(mine).value();
  const bool same = std::bit_cast<std::uint64_t>(exact) == std::bit_cast<std::uint64_t>(serial.value());
  std::printf("rank %d of %d: exact %a, serial %a, this rank's naive part %a: %s\n", comm.rank(), comm.size(), exact,
              serial.value(), naive, same ? "same bits" : "DIFFERENT");
  return same ? 0 : 1;
}

int halo() {
  ballast::parallel::Comm& comm = ballast::parallel::Comm::world();
  using ballast::parallel::Vec3;
  const int n = 3000, stride = 13;
  const ballast::parallel::test::Grains g = ballast::parallel::test::randomGrains(n, 5, 0.3, 0.015);
  const std::vector<Vec3>& c = g.centroids;
  const std::vector<ballast::contact::Aabb>& boxes = g.boxes;
  const auto sets = ballast::parallel::ghostSets(ballast::parallel::bisect(c, {}, comm.size()), c, boxes,
                                                 ballast::parallel::reach(c, boxes));
  ballast::parallel::HaloPlan plan = ballast::parallel::haloPlan(sets, comm.rank(), stride);
  const double nan = std::nan("");
  std::vector<double> v(static_cast<size_t>(n * stride), nan);
  int bad = 0;
  for (int round = 1; round <= 2; ++round) {
    auto value = [&](int id, int k) { return round * id + k / 16.0; };
    for (int id : sets.owned[static_cast<size_t>(comm.rank())])
      for (int k = 0; k < stride; ++k) v[static_cast<size_t>(id * stride + k)] = value(id, k);
    comm.exchange(plan, v);
    std::vector<char> ghost(static_cast<size_t>(n), 0);
    for (int id : sets.ghosts[static_cast<size_t>(comm.rank())]) ghost[static_cast<size_t>(id)] = 1;
    for (int id = 0; id < n; ++id) {
      const bool mine = sets.owner[static_cast<size_t>(id)] == comm.rank();
      for (int k = 0; k < stride; ++k) {
        const double x = v[static_cast<size_t>(id * stride + k)];
        if (mine || ghost[static_cast<size_t>(id)]) bad += x == value(id, k) ? 0 : 1;
        else bad += std::isnan(x) ? 0 : 1;
      }
    }
  }
  std::printf("rank %d of %d: %zu own grains, sent %zu, received %zu (%zu ghosts) from %zu peers: %d wrong values\n",
              comm.rank(), comm.size(), sets.owned[static_cast<size_t>(comm.rank())].size(), plan.sentGrains(),
              plan.receivedGrains(), sets.ghosts[static_cast<size_t>(comm.rank())].size(), plan.peers.size(), bad);
  const bool exchanged = comm.size() == 1 || plan.receivedGrains() > 0;
  return bad == 0 && exchanged ? 0 : 1;
}

int fail() {
  ballast::parallel::Comm& comm = ballast::parallel::Comm::world();
  if (comm.rank() == comm.size() - 1) comm.abortAll("a deliberate failure", 3);
  comm.barrier();  // the others wait here for a rank that never comes
  std::printf("rank %d passed the barrier: the failing rank did not stop it\n", comm.rank());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "sum") == 0) return sum();
  if (argc == 2 && std::strcmp(argv[1], "halo") == 0) return halo();
  if (argc == 2 && std::strcmp(argv[1], "fail") == 0) return fail();
  std::fprintf(stderr, "usage: mpi_check sum|halo|fail\n");
  return 2;
}
