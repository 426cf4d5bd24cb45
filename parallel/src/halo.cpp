#include "ballast/parallel/halo.hpp"

#include <stdexcept>

namespace ballast::parallel {

std::size_t HaloPlan::sentGrains() const {
  std::size_t n = 0;
  for (const auto& s : send) n += s.size();
  return n;
}

std::size_t HaloPlan::receivedGrains() const {
  std::size_t n = 0;
  for (const auto& r : recv) n += r.size();
  return n;
}

HaloPlan haloPlan(const GhostSets& sets, int rank, int stride) {
  const int parts = static_cast<int>(sets.owned.size());
  if (rank < 0 || rank >= parts) throw std::invalid_argument("haloPlan: no such rank");
  if (stride < 1) throw std::invalid_argument("haloPlan: stride must be at least 1");
  std::vector<std::vector<int>> send(static_cast<size_t>(parts)), recv(static_cast<size_t>(parts));
  // What rank q holds as ghosts and this rank owns, this rank sends to q; its own ghosts it receives
  // from their owners. Both lists come out ascending: the ghost lists are.
  for (int q = 0; q < parts; ++q) {
    if (q == rank) continue;
    for (int id : sets.ghosts[static_cast<size_t>(q)])
      if (sets.owner[static_cast<size_t>(id)] == rank) send[static_cast<size_t>(q)].push_back(id);
  }
  for (int id : sets.ghosts[static_cast<size_t>(rank)]) recv[static_cast<size_t>(sets.owner[static_cast<size_t>(id)])].push_back(id);
  HaloPlan plan;
  plan.rank = rank;
  plan.stride = stride;
  for (int q = 0; q < parts; ++q) {
    if (send[static_cast<size_t>(q)].empty() && recv[static_cast<size_t>(q)].empty()) continue;
    plan.peers.push_back(q);
    plan.sendBuffer.emplace_back(send[static_cast<size_t>(q)].size() * static_cast<size_t>(stride));
    plan.recvBuffer.emplace_back(recv[static_cast<size_t>(q)].size() * static_cast<size_t>(stride));
    plan.send.push_back(std::move(send[static_cast<size_t>(q)]));
    plan.recv.push_back(std::move(recv[static_cast<size_t>(q)]));
  }
  return plan;
}

}  // namespace ballast::parallel
