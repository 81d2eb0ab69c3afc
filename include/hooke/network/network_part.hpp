#pragma once
// How the whole network, which rank 0 alone reads, reaches the ranks without any other rank
// holding all of it: rank 0 describes it to every rank (NetworkInfo), and deals each rank the
// nodes it is to own with every link that touches them, one rank after another.

#include "hooke/core/tpetra.hpp"
#include "hooke/network/network.hpp"

#include <Teuchos_Comm.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hooke {

/// The nodes one rank owns and the links that touch them, in increasing global order.
struct NetworkPart {
  std::vector<GlobalOrdinal> nodes;
  /// 3 values a node (positions, velocities) and one (masses), in the order of `nodes`.
  std::vector<double> positions, velocities, masses;
  /// The global indices of the links, their two ends (global nodes), stiffnesses and rest
  /// lengths.
  std::vector<std::int64_t> links, linkNodes;
  std::vector<double> stiffness, restLength;

  /// The place of a node in `nodes`, or -1 if it is not there, in constant time; index() must
  /// have run since `nodes` was filled (dealNetwork's parts come indexed).
  std::int64_t place(GlobalOrdinal node) const;
  /// Makes place() a subtraction when `nodes` is one run of numbers (blocks), else a lookup.
  void index();

 private:
  bool indexed_ = false;
  std::unordered_map<GlobalOrdinal, std::int64_t> places_;  ///< empty for one run of numbers
};

/// Collective: rank 0's description of its `global` (the other ranks' is not read), on every
/// rank.
NetworkInfo shareInfo(const Network& global, const Comm& comm);

/// Collective: each rank's part, dealt by rank 0 from its `global` and `owner` (the rank of
/// every node; neither is read elsewhere), one rank at a time, so that rank 0 holds one part
/// beside the network.
NetworkPart dealNetwork(const Network& global, const std::vector<int>& owner, const Comm& comm);

}  // namespace hooke
