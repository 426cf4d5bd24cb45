// Who sends what to whom so that every process's ghosts are current: from the ghost sets (the same on
// every process, which all compute the same decomposition), one process's peers and, for each, the
// grains it sends (its own, ghosts there) and receives (its ghosts, owned there), ascending by id.
// The buffers live in the plan, so an exchange allocates nothing.
#pragma once

#include "ballast/parallel/ghosts.hpp"

#include <vector>

namespace ballast::parallel {

struct HaloPlan {
  int rank = 0;
  int stride = 0;                       // doubles per grain
  std::vector<int> peers;               // ascending
  std::vector<std::vector<int>> send;   // by peer: grains sent, ascending
  std::vector<std::vector<int>> recv;   // by peer: grains received, ascending
  std::vector<std::vector<double>> sendBuffer, recvBuffer;  // by peer: stride doubles per grain

  std::size_t sentGrains() const;
  std::size_t receivedGrains() const;
};

HaloPlan haloPlan(const GhostSets& sets, int rank, int stride);

}  // namespace ballast::parallel
