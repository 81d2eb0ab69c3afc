#pragma once
// IBAMR's vertex and spring files, and Hooke's mass and velocity files, read into blocks
// (network/network_block.hpp), so that no rank holds the whole network: rank 0 reads each file
// a chunk of records at a time and sends every rank the records of its block
// (core/root_stream.hpp). A repeated spring (IBAMR keeps the first spring of a node pair) is
// found by the holder of its lower node's block, to which every spring is sent; the springs
// kept are numbered in file order and dealt out in blocks again.
// Blocks, errors and rank 0's warnings (their text and order) are those of readVertexFile,
// readSpringFile, readMassFile and readVelocityFile on the whole files.

#include "hooke/io/network_files.hpp"
#include "hooke/network/network_block.hpp"

#include <Teuchos_Comm.hpp>

#include <string>

namespace hooke::io {

/// Collective: this rank's block of the vertex file's nodes (positions, firstNode and
/// whole.numNodes set; velocities and masses left empty). Warnings on rank 0.
NetworkBlock readVertexBlock(const std::string& path, const Teuchos::Comm<int>& comm,
                             Warnings* warnings);

/// Collective: this rank's share of Hooke's mass file (one mass a node of `block`, the file's
/// count block.whole.numNodes) to block.masses, or of its velocity file to block.velocities.
void readMassBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm);
void readVelocityBlock(const std::string& path, NetworkBlock& block,
                       const Teuchos::Comm<int>& comm);

/// Collective: this rank's block of the spring file's springs kept (linkNodes, stiffness,
/// restLength, firstLink and whole.numLinks set in `block`), node indices below
/// block.whole.numNodes. Warnings on rank 0.
void readSpringBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm,
                     Warnings* warnings);

}  // namespace hooke::io
