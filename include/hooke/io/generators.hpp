#pragma once
// Built-in networks, so a scene can run without data files: the Scene/Generator sublist.
//
// Types and their geometry (s = Spacing):
//   Chain           Nodes X nodes at (ix s, 0, 0).
//   Cloth           Nodes X x Nodes Y nodes at (ix s, iy s, 0).
//   Lattice         Nodes X x Nodes Y x Nodes Z nodes at (ix s, iy s, iz s).
//   Random Network  Number of Nodes points uniform in the cube [0, s cbrt(N))^3, each linked to its
//                   Neighbours nearest other points (all others if there are fewer).
// Node ids run x fastest: id = ix + nx (iy + ny iz). A Chain is the Lattice with ny = nz = 1 and a
// Cloth the Lattice with nz = 1, so all three share one link order:
//   1. axis links (id, id+1), then (id, id+nx), then (id, id+nx ny), each group in order of id;
//   2. when Diagonal Stiffness > 0 (Cloth, Lattice): for the faces normal to z, then y, then x,
//      in order of their lowest corner a with edges u, v (u before v in x, y, z order), the
//      diagonals (a, a+u+v) then (a+u, a+v). Every face of the grid gets both, exactly once.
// A Random Network's links are the pairs (i, j), i < j, where either is among the other's
// nearest neighbours, sorted by i then j; no pair appears twice.
//
// Rest lengths are Rest Length Factor times the link's length before Position Jitter is applied.
// Masses are 1 and velocities 0: the scene sets them. One std::mt19937_64 seeded with Seed draws,
// in this order, the Random Network's coordinates (node by node, x y z), its log-uniform link
// stiffnesses (link by link, only when Maximum Stiffness > 0) and the jitter (node by node, x y z,
// only when Position Jitter > 0). Doubles are made from the raw 64-bit draws, not by <random>'s
// distributions, so a seed gives the same network with every standard library.

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "hooke/network/network_block.hpp"

namespace hooke::io {

/// Every Generator key with its default, documentation and validator.
Teuchos::RCP<const Teuchos::ParameterList> validGeneratorParameters();

/// Builds the network `generator` describes. It must already have been validated against
/// validGeneratorParameters() with defaults set. Throws InputError for combinations the
/// validators cannot see (a log-uniform range that is empty or starts at 0).
Network generateNetwork(const Teuchos::ParameterList& generator);

/// Collective: this rank's block of generateNetwork(generator), bit for bit whatever the ranks,
/// its `whole` holding the sizes. A Chain, Cloth or Lattice is built from the nodes' and links'
/// indices alone (generateGridBlock); a Random Network's links are found among every rank's
/// points without any rank holding them all (nearest_neighbours.hpp). The draws of the nodes
/// and links before the block's are skipped. `machineShare`: the part of the whole that the
/// ranks on this machine build, which must fit in its memory (else InputError, on every rank,
/// before anything is allocated).
NetworkBlock generateBlock(const Teuchos::ParameterList& generator, const Teuchos::Comm<int>& comm,
                           double machineShare = 1.0);

/// Rank `rank`'s block (of `ranks`) of a Chain, Cloth or Lattice, built without communication:
/// generateBlock's on a communicator of `ranks`.
NetworkBlock generateGridBlock(const Teuchos::ParameterList& generator, int ranks, int rank,
                               double machineShare = 1.0);

}  // namespace hooke::io
