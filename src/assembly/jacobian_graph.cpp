#include "hooke/assembly/jacobian_graph.hpp"

#include <Tpetra_CrsGraph.hpp>

#include <algorithm>
#include <stdexcept>

namespace hooke {

namespace {

/// Column nodes of each owned node, sorted and unique: itself, the far end of each of its links
/// and every node of each group it belongs to. Also says whether the groups added any.
struct ColumnNodes {
  std::vector<size_t> start;
  std::vector<LocalOrdinal> nodes;
  bool linkBlocksOnly = true;
};

ColumnNodes columnNodesOf(const DistributedNetwork& network) {
  const LocalOrdinal numOwned = network.numOwnedNodes();
  const LocalOrdinal numLinks = network.numLocalLinks();
  const auto& ends = network.linkNodesHost();
  const auto& stencils = network.stencils();

  std::vector<size_t> start(numOwned + 1, 0);
  for (LocalOrdinal k = 0; k < numOwned; ++k) start[k + 1] = 1;
  for (LocalOrdinal l = 0; l < numLinks; ++l)
    for (int side = 0; side < 2; ++side)
      if (ends[2 * l + side] < numOwned) ++start[ends[2 * l + side] + 1];
  for (const auto& stencil : stencils)
    for (LocalOrdinal k = 0; k < numOwned; ++k)
      start[k + 1] += stencil.arity * (stencil.start[k + 1] - stencil.start[k]);
  for (LocalOrdinal k = 0; k < numOwned; ++k) start[k + 1] += start[k];

  std::vector<LocalOrdinal> all(start[numOwned]);
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (LocalOrdinal k = 0; k < numOwned; ++k) all[fill[k]++] = k;
  for (LocalOrdinal l = 0; l < numLinks; ++l)
    for (int side = 0; side < 2; ++side) {
      const LocalOrdinal k = ends[2 * l + side];
      if (k < numOwned) all[fill[k]++] = ends[2 * l + 1 - side];
    }
  std::vector<size_t> linkEnd(fill);
  for (const auto& stencil : stencils)
    for (LocalOrdinal k = 0; k < numOwned; ++k)
      for (LocalOrdinal m = stencil.start[k]; m < stencil.start[k + 1]; ++m) {
        const LocalOrdinal group = stencil.entries[m] / stencil.arity;
        for (int a = 0; a < stencil.arity; ++a)
          all[fill[k]++] = stencil.nodes[stencil.arity * group + a];
      }

  ColumnNodes columns;
  columns.start.assign(numOwned + 1, 0);
  columns.nodes.reserve(all.size());
  for (LocalOrdinal k = 0; k < numOwned; ++k) {
    const auto first = all.begin() + start[k];
    std::sort(first, all.begin() + linkEnd[k]);
    const auto linkCount = std::unique(first, all.begin() + linkEnd[k]) - first;
    std::sort(first, all.begin() + start[k + 1]);
    const auto last = std::unique(first, all.begin() + start[k + 1]);
    columns.linkBlocksOnly = columns.linkBlocksOnly && last - first == linkCount;
    columns.nodes.insert(columns.nodes.end(), first, last);
    columns.start[k + 1] = columns.nodes.size();
  }
  return columns;
}

}  // namespace

LocalOrdinal JacobianGraph::blockOffset(LocalOrdinal k, LocalOrdinal n) const {
  const auto first = columnNode.data() + firstBlock(k);
  const auto last = columnNode.data() + firstBlock(k + 1);
  const auto it = std::lower_bound(first, last, n);
  if (it == last || *it != n)
    throw std::logic_error("hooke: the Jacobian graph has no block for this node pair");
  return static_cast<LocalOrdinal>(it - first);
}

Teuchos::RCP<const CrsGraph> JacobianGraph::pointGraph() const {
  if (!pointGraph_.is_null()) return pointGraph_;
  // Rows: three per owned node, each with three entries per column node.
  using LocalGraph = CrsGraph::local_graph_device_type;
  const size_t numOwned = firstBlock.extent(0) - 1;
  const size_t numRows = kDim * numOwned;
  LocalGraph::row_map_type::non_const_type rowPtr("hooke::rowPtr", numRows + 1);
  auto rowPtrHost = Kokkos::create_mirror_view(rowPtr);
  rowPtrHost(0) = 0;
  for (size_t k = 0; k < numOwned; ++k)
    for (int a = 0; a < kDim; ++a)
      rowPtrHost(kDim * k + a + 1) =
          rowPtrHost(kDim * k + a) + kDim * (firstBlock(k + 1) - firstBlock(k));
  LocalGraph::entries_type::non_const_type columns("hooke::columns", rowPtrHost(numRows));
  auto columnsHost = Kokkos::create_mirror_view(columns);
  for (size_t k = 0; k < numOwned; ++k)
    for (int a = 0; a < kDim; ++a) {
      size_t e = rowPtrHost(kDim * k + a);
      for (size_t c = firstBlock(k); c < firstBlock(k + 1); ++c)
        for (int b = 0; b < kDim; ++b) columnsHost(e++) = kDim * columnNode(c) + b;
    }
  Kokkos::deep_copy(rowPtr, rowPtrHost);
  Kokkos::deep_copy(columns, columnsHost);
  // This constructor views our arrays as they are and returns a fill-complete graph, so the
  // layout's offsets index the matrix's values directly.
  pointGraph_ =
      Teuchos::rcp(new CrsGraph(LocalGraph(columns, rowPtr), rowMap, columnMap, rowMap, rowMap));
  const auto stored = pointGraph_->getLocalGraphHost();
  if (stored.entries.extent(0) != columnsHost.extent(0) ||
      stored.row_map(numRows) != rowPtrHost(numRows))
    throw std::logic_error("hooke: Tpetra repacked the Jacobian graph; block offsets are invalid");
  return pointGraph_;
}

JacobianGraph buildJacobianGraph(const DistributedNetwork& network) {
  const LocalOrdinal numOwned = network.numOwnedNodes();
  JacobianGraph result;
  result.rowMap = network.dofMap();
  result.columnMap = network.overlapDofMap();
  result.importer = network.overlapImport();
  {
    ColumnNodes columns = columnNodesOf(network);
    result.linkBlocksOnly = columns.linkBlocksOnly;
    result.layout.firstBlock = Kokkos::View<size_t*, DeviceType>("hooke::firstBlock", numOwned + 1);
    result.layout.columnNode = OrdinalView("hooke::columnNode", columns.nodes.size());
    result.firstBlock = Kokkos::create_mirror_view(result.layout.firstBlock);
    result.columnNode = Kokkos::create_mirror_view(result.layout.columnNode);
    for (LocalOrdinal k = 0; k <= numOwned; ++k) result.firstBlock(k) = columns.start[k];
    for (size_t c = 0; c < columns.nodes.size(); ++c) result.columnNode(c) = columns.nodes[c];
  }
  Kokkos::deep_copy(result.layout.firstBlock, result.firstBlock);
  Kokkos::deep_copy(result.layout.columnNode, result.columnNode);
  const auto& firstBlock = result.firstBlock;
  const auto count = [&](LocalOrdinal k) {
    return static_cast<LocalOrdinal>(firstBlock(k + 1) - firstBlock(k));
  };

  // What the two layouts share: each node's blocks, its diagonal's place and the block of each
  // link end. Then where the blocks are: point rows, three rows of 3 count(k) entries a node;
  // lower blocks, every diagonal block, then per node those left of the diagonal and the ghost
  // columns', 9 values each.
  BlockLayout& point = result.layout;
  point.diagonal = OrdinalView("hooke::diagonal", numOwned);
  const auto incidenceStart =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), network.incidence().start);
  const auto incidenceOther =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), network.incidence().other);
  point.endBlock = OrdinalView("hooke::endBlock", incidenceOther.extent(0));
  auto diagonal = Kokkos::create_mirror_view(point.diagonal);
  auto endBlock = Kokkos::create_mirror_view(point.endBlock);
  BlockLayout lower = point;
  lower.lowerBlocks = true;
  lower.base = Kokkos::View<size_t*, DeviceType>("hooke::lowerBase", numOwned);
  lower.kept = OrdinalView("hooke::lowerKept", numOwned);
  auto base = Kokkos::create_mirror_view(lower.base);
  auto kept = Kokkos::create_mirror_view(lower.kept);

  constexpr size_t kBlock = kDim * kDim;
  size_t offDiagonal = 0;  // the lower blocks' blocks after the diagonal ones
  for (LocalOrdinal k = 0; k < numOwned; ++k) {
    diagonal(k) = result.blockOffset(k, k);
    LocalOrdinal ghost = diagonal(k) + 1;
    while (ghost < count(k) && result.columnNode(firstBlock(k) + ghost) < numOwned) ++ghost;
    base(k) = kBlock * (numOwned + offDiagonal);
    kept(k) = ghost;
    offDiagonal += static_cast<size_t>(diagonal(k) + count(k) - ghost);
  }
  result.lowerBlocks = numOwned + offDiagonal;
  for (LocalOrdinal k = 0; k < numOwned; ++k)
    for (LocalOrdinal i = incidenceStart(k); i < incidenceStart(k + 1); ++i)
      endBlock(i) = result.blockOffset(k, incidenceOther(i));
  Kokkos::deep_copy(point.diagonal, diagonal);
  Kokkos::deep_copy(point.endBlock, endBlock);
  Kokkos::deep_copy(lower.base, base);
  Kokkos::deep_copy(lower.kept, kept);
  result.lowerLayout = lower;
  return result;
}

StencilLayout buildStencilLayout(const DistributedNetwork::LocalStencil& stencil,
                                 const JacobianGraph& graph) {
  if (stencil.arity <= 0 || stencil.start.empty())
    throw std::logic_error("hooke: a stencil layout for an effect that declared no stencil");
  const int arity = stencil.arity;
  const size_t numOwned = stencil.start.size() - 1;
  const size_t memberships = stencil.entries.size();
  const size_t groups = stencil.groups.size();
  StencilLayout layout;
  layout.arity = arity;
  layout.start = OrdinalView("hooke::stencilStart", numOwned + 1);
  layout.group = OrdinalView("hooke::stencilGroup", memberships);
  layout.role = OrdinalView("hooke::stencilRole", memberships);
  layout.nodes = Kokkos::View<LocalOrdinal**, DeviceType>("hooke::stencilNodes", groups, arity);
  layout.blocks =
      Kokkos::View<LocalOrdinal**, DeviceType>("hooke::stencilBlocks", memberships, arity);
  auto start = Kokkos::create_mirror_view(layout.start);
  auto group = Kokkos::create_mirror_view(layout.group);
  auto role = Kokkos::create_mirror_view(layout.role);
  auto nodes = Kokkos::create_mirror_view(layout.nodes);
  auto blocks = Kokkos::create_mirror_view(layout.blocks);
  for (size_t g = 0; g < groups; ++g)
    for (int a = 0; a < arity; ++a) nodes(g, a) = stencil.nodes[arity * g + a];
  for (size_t k = 0; k <= numOwned; ++k) start(k) = stencil.start[k];
  for (size_t k = 0; k < numOwned; ++k)
    for (LocalOrdinal m = stencil.start[k]; m < stencil.start[k + 1]; ++m) {
      group(m) = stencil.entries[m] / arity;
      role(m) = stencil.entries[m] % arity;
      for (int a = 0; a < arity; ++a)
        blocks(m, a) = graph.blockOffset(static_cast<LocalOrdinal>(k), nodes(group(m), a));
    }
  Kokkos::deep_copy(layout.start, start);
  Kokkos::deep_copy(layout.group, group);
  Kokkos::deep_copy(layout.role, role);
  Kokkos::deep_copy(layout.nodes, nodes);
  Kokkos::deep_copy(layout.blocks, blocks);
  return layout;
}

}  // namespace hooke
