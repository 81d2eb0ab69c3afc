#pragma once
// What an effect couples beyond the links: groups of nodes whose terms depend on all of their
// nodes together (a beam's three, an angle's three, a dihedral's four). An effect declares its
// groups before the network is distributed, each rank a share of them (a block of its file's
// records); the distribution deals every group to the owners of its nodes, ghosts every node of
// a group that touches an owned node, and gives the Newton matrix's graph a block for every pair
// of nodes in a group. Plain host data in global node indices, free of Trilinos, like Network.

#include <cstdint>
#include <vector>

namespace hooke {

/// Some of an effect's groups: a rank's share, each group held by one rank as declared (the
/// ranks' shares in rank order, as blocks are), then by the owner of each of its nodes.
struct Stencil {
  /// Nodes per group.
  int arity = 0;
  /// The g-th group held is nodes[arity g] ... nodes[arity g + arity - 1], in the order the
  /// effect reads them.
  std::vector<std::int64_t> nodes;
  /// What the effect keeps of each group held (a beam's rigidity and curvature), valuesPerGroup
  /// a group: read with the groups, so that the effect, built later, need not read them again.
  int valuesPerGroup = 0;
  std::vector<double> values;
  /// The effect's own index of each group held, increasing.
  std::vector<std::int64_t> groups;

  std::int64_t numGroups() const {
    return arity > 0 ? static_cast<std::int64_t>(nodes.size()) / arity : 0;
  }
};

}  // namespace hooke
