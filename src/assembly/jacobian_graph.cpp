#include "hooke/assembly/jacobian_graph.hpp"

#include <Tpetra_CrsGraph.hpp>

#include <algorithm>
#include <stdexcept>

namespace hooke {

JacobianGraph buildJacobianGraph(const DistributedNetwork& network) {
  const LocalOrdinal numOwned = network.numOwnedNodes();
  const LocalOrdinal numLinks = network.numLocalLinks();
  const auto& ends = network.linkNodesHost();

  // Column nodes of each owned node: itself and the far end of each of its links, sorted.
  std::vector<size_t> start(numOwned + 1, 0);
  for (LocalOrdinal k = 0; k < numOwned; ++k) start[k + 1] = 1;
  for (LocalOrdinal l = 0; l < numLinks; ++l)
    for (int side = 0; side < 2; ++side)
      if (ends[2 * l + side] < numOwned) ++start[ends[2 * l + side] + 1];
  for (LocalOrdinal k = 0; k < numOwned; ++k) start[k + 1] += start[k];
  std::vector<LocalOrdinal> columnNodes(start[numOwned]);
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (LocalOrdinal k = 0; k < numOwned; ++k) columnNodes[fill[k]++] = k;
  for (LocalOrdinal l = 0; l < numLinks; ++l)
    for (int side = 0; side < 2; ++side) {
      const LocalOrdinal k = ends[2 * l + side];
      if (k < numOwned) columnNodes[fill[k]++] = ends[2 * l + 1 - side];
    }
  std::vector<LocalOrdinal> count(numOwned);
  for (LocalOrdinal k = 0; k < numOwned; ++k) {
    auto first = columnNodes.begin() + start[k], last = columnNodes.begin() + start[k + 1];
    std::sort(first, last);
    count[k] = static_cast<LocalOrdinal>(std::unique(first, last) - first);
  }
  const auto blockOffset = [&](LocalOrdinal k, LocalOrdinal n) {
    const auto first = columnNodes.begin() + start[k];
    return kDim * static_cast<LocalOrdinal>(std::lower_bound(first, first + count[k], n) - first);
  };

  using LocalGraph = CrsGraph::local_graph_device_type;
  const size_t numRows = kDim * static_cast<size_t>(numOwned);
  LocalGraph::row_map_type::non_const_type rowPtr("hooke::rowPtr", numRows + 1);
  auto rowPtrHost = Kokkos::create_mirror_view(rowPtr);
  rowPtrHost(0) = 0;
  for (LocalOrdinal k = 0; k < numOwned; ++k)
    for (int a = 0; a < kDim; ++a)
      rowPtrHost(kDim * k + a + 1) = rowPtrHost(kDim * k + a) + kDim * count[k];
  LocalGraph::entries_type::non_const_type columns("hooke::columns", rowPtrHost(numRows));
  auto columnsHost = Kokkos::create_mirror_view(columns);

  BlockLayout layout;
  layout.rowStart = Kokkos::View<size_t*, DeviceType>("hooke::rowStart", numOwned);
  layout.rowLength = OrdinalView("hooke::rowLength", numOwned);
  layout.diagonal = OrdinalView("hooke::diagonal", numOwned);
  const auto incidenceStart =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), network.incidence().start);
  const auto incidenceOther =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), network.incidence().other);
  layout.endBlock = OrdinalView("hooke::endBlock", incidenceOther.extent(0));
  auto rowStart = Kokkos::create_mirror_view(layout.rowStart);
  auto rowLength = Kokkos::create_mirror_view(layout.rowLength);
  auto diagonal = Kokkos::create_mirror_view(layout.diagonal);
  auto endBlock = Kokkos::create_mirror_view(layout.endBlock);

  for (LocalOrdinal k = 0; k < numOwned; ++k) {
    rowStart(k) = rowPtrHost(kDim * k);
    rowLength(k) = kDim * count[k];
    diagonal(k) = blockOffset(k, k);
    for (int a = 0; a < kDim; ++a) {
      size_t e = rowPtrHost(kDim * k + a);
      for (LocalOrdinal c = 0; c < count[k]; ++c)
        for (int b = 0; b < kDim; ++b) columnsHost(e++) = kDim * columnNodes[start[k] + c] + b;
    }
  }
  for (LocalOrdinal k = 0; k < numOwned; ++k)
    for (LocalOrdinal i = incidenceStart(k); i < incidenceStart(k + 1); ++i)
      endBlock(i) = blockOffset(k, incidenceOther(i));
  Kokkos::deep_copy(rowPtr, rowPtrHost);
  Kokkos::deep_copy(columns, columnsHost);
  Kokkos::deep_copy(layout.rowStart, rowStart);
  Kokkos::deep_copy(layout.rowLength, rowLength);
  Kokkos::deep_copy(layout.diagonal, diagonal);
  Kokkos::deep_copy(layout.endBlock, endBlock);

  // This constructor views our arrays as they are and returns a fill-complete graph, so the
  // offsets above index the matrix's values directly.
  JacobianGraph result;
  result.graph =
      Teuchos::rcp(new CrsGraph(LocalGraph(columns, rowPtr), network.dofMap(),
                                network.overlapDofMap(), network.dofMap(), network.dofMap()));
  const auto stored = result.graph->getLocalGraphHost();
  if (stored.entries.extent(0) != columnsHost.extent(0) ||
      stored.row_map(numRows) != rowPtrHost(numRows))
    throw std::logic_error("hooke: Tpetra repacked the Jacobian graph; block offsets are invalid");
  result.layout = layout;
  return result;
}

}  // namespace hooke
