#include "hooke/network/distribution.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>

namespace hooke {

DistributedNetwork::DistributedNetwork(const NetworkPart& part, NetworkInfo info,
                                       Teuchos::RCP<const Comm> comm,
                                       const std::vector<const Stencil*>& stencils,
                                       NodePartition partition)
    : comm_(std::move(comm)), info_(std::move(info)), partition_(std::move(partition)) {
  using Teuchos::rcp;
  const GlobalOrdinal indexBase = 0;
  const auto& ownedNodes = partition_.owned;
  numOwned_ = static_cast<LocalOrdinal>(ownedNodes.size());
  // Where each of the part's nodes (increasing) is kept here.
  std::vector<LocalOrdinal> localOfPlace(part.nodes.size());
  for (LocalOrdinal k = 0; k < numOwned_; ++k) localOfPlace[part.place(ownedNodes[k])] = k;
  const auto local = [&](GlobalOrdinal g) -> LocalOrdinal {
    const auto a = part.place(g);
    return a < 0 ? -1 : localOfPlace[a];
  };
  const auto owned = [&](GlobalOrdinal g) { return part.place(g) >= 0; };
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  std::vector<GlobalOrdinal> ownedDofs(kDim * ownedNodes.size());
  for (size_t k = 0; k < ownedNodes.size(); ++k)
    for (int c = 0; c < kDim; ++c) ownedDofs[kDim * k + c] = kDim * ownedNodes[k] + c;
  // Blocks of index in their order keep the contiguous map (and Tpetra's fast paths for it).
  const bool blocks = partition_.method == "Blocks" && !partition_.renumbered;
  dofMap_ = blocks ? rcp(new Map(static_cast<Tpetra::global_size_t>(kDim * info_.numNodes),
                                 ownedDofs.size(), indexBase, comm_))
                   : rcp(new Map(invalid, Teuchos::ArrayView<const GlobalOrdinal>(ownedDofs),
                                 indexBase, comm_));

  // Every link of the part touches an owned node (network/network_part.hpp).
  std::vector<GlobalOrdinal> ghosts;
  const auto& ends = part.linkNodes;
  globalLinks_ = part.links;
  for (size_t a = 0; a < part.links.size(); ++a) {
    const GlobalOrdinal i = ends[2 * a], j = ends[2 * a + 1];
    const bool ownI = owned(i), ownJ = owned(j);
    numCutLinks_ += ownI != ownJ;
    if (!ownI) ghosts.push_back(i);
    if (!ownJ) ghosts.push_back(j);
  }
  // A stencil's groups here are those that touch an owned node (dealStencil).
  for (const Stencil* stencil : stencils) {
    LocalStencil& group = stencils_.emplace_back();
    group.arity = stencil->arity;
    for (std::int64_t g = 0; g < stencil->numGroups(); ++g) {
      const auto first = stencil->nodes.begin() + stencil->arity * g;
      if (std::none_of(first, first + stencil->arity, owned))
        throw std::logic_error("DistributedNetwork: a stencil's group touches no owned node");
      group.groups.push_back(g);
      for (auto node = first; node != first + stencil->arity; ++node)
        if (!owned(*node)) ghosts.push_back(*node);
    }
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());

  overlapNodes_.resize(static_cast<size_t>(numOwned_) + ghosts.size());
  std::copy(ownedNodes.begin(), ownedNodes.end(), overlapNodes_.begin());
  std::copy(ghosts.begin(), ghosts.end(), overlapNodes_.begin() + numOwned_);

  const auto overlapIndex = [&](GlobalOrdinal g) -> LocalOrdinal {
    if (const LocalOrdinal k = local(g); k >= 0) return k;
    const auto it = std::lower_bound(ghosts.begin(), ghosts.end(), g);
    return numOwned_ + static_cast<LocalOrdinal>(it - ghosts.begin());
  };
  linkNodesHost_.resize(ends.size());
  for (size_t e = 0; e < ends.size(); ++e) linkNodesHost_[e] = overlapIndex(ends[e]);
  buildIncidence();
  for (size_t s = 0; s < stencils.size(); ++s) {
    LocalStencil& group = stencils_[s];
    const int arity = group.arity;
    group.nodes.reserve(arity * group.groups.size());
    for (const std::int64_t g : group.groups)
      for (int a = 0; a < arity; ++a)
        group.nodes.push_back(overlapIndex(stencils[s]->nodes[arity * g + a]));
    // Groups are in global order, so filling each node's list in group order sorts it.
    group.start.assign(numOwned_ + 1, 0);
    for (const LocalOrdinal n : group.nodes)
      if (n < numOwned_) ++group.start[n + 1];
    for (LocalOrdinal k = 0; k < numOwned_; ++k) group.start[k + 1] += group.start[k];
    group.entries.resize(group.start[numOwned_]);
    std::vector<LocalOrdinal> next(group.start.begin(), group.start.end() - 1);
    for (size_t e = 0; e < group.nodes.size(); ++e)
      if (group.nodes[e] < numOwned_)
        group.entries[next[group.nodes[e]]++] = static_cast<LocalOrdinal>(e);
  }

  std::vector<GlobalOrdinal> overlapDofs(kDim * overlapNodes_.size());
  for (size_t n = 0; n < overlapNodes_.size(); ++n)
    for (int c = 0; c < kDim; ++c) overlapDofs[kDim * n + c] = kDim * overlapNodes_[n] + c;
  overlapDofMap_ =
      rcp(new Map(invalid, Teuchos::ArrayView<const GlobalOrdinal>(overlapDofs), indexBase, comm_));
  overlapImport_ = rcp(new Import(dofMap_, overlapDofMap_));
}

void DistributedNetwork::buildIncidence() {
  const size_t links = globalLinks_.size();
  std::vector<LocalOrdinal> start(numOwned_ + 1, 0);
  for (size_t e = 0; e < 2 * links; ++e)
    if (linkNodesHost_[e] < numOwned_) ++start[linkNodesHost_[e] + 1];
  for (LocalOrdinal k = 0; k < numOwned_; ++k) start[k + 1] += start[k];
  std::vector<LocalOrdinal> entries(start[numOwned_]), next(start.begin(), start.end() - 1);
  for (size_t e = 0; e < 2 * links; ++e)
    if (linkNodesHost_[e] < numOwned_)
      entries[next[linkNodesHost_[e]]++] = static_cast<LocalOrdinal>(e);
  // By the other end's global index, then the link's: the same order on any partition.
  const auto key = [&](LocalOrdinal e) {
    return std::make_pair(overlapNodes_[linkNodesHost_[e ^ 1]], globalLinks_[e / 2]);
  };
  for (LocalOrdinal k = 0; k < numOwned_; ++k)
    std::sort(entries.begin() + start[k], entries.begin() + start[k + 1],
              [&](LocalOrdinal a, LocalOrdinal b) { return key(a) < key(b); });
  std::vector<LocalOrdinal> other(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) other[i] = linkNodesHost_[entries[i] ^ 1];
  incidence_.start = toDevice<OrdinalView>(start, "hooke::incidenceStart");
  incidence_.entries = toDevice<OrdinalView>(entries, "hooke::incidence");
  incidence_.other = toDevice<OrdinalView>(other, "hooke::incidenceOther");
}

LocalOrdinal DistributedNetwork::ownedIndex(std::int64_t node) const {
  const LocalOrdinal dof = dofMap_->getLocalElement(kDim * node);
  return dof == Teuchos::OrdinalTraits<LocalOrdinal>::invalid() ? -1 : dof / kDim;
}

std::vector<int> DistributedNetwork::owners(const std::vector<std::int64_t>& nodes) const {
  // Each node asked once: Tpetra 13.2's directory gives wrong ranks, even -1, to a list that
  // repeats an index (a file naming a node twice).
  std::vector<GlobalOrdinal> dofs(nodes.size());
  for (std::size_t a = 0; a < nodes.size(); ++a) dofs[a] = kDim * nodes[a];
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  std::vector<int> ofDof(dofs.size());
  dofMap_->getRemoteIndexList(Teuchos::ArrayView<const GlobalOrdinal>(dofs),
                              Teuchos::ArrayView<int>(ofDof));
  std::vector<int> ranks(nodes.size());
  for (std::size_t a = 0; a < nodes.size(); ++a)
    ranks[a] = ofDof[std::lower_bound(dofs.begin(), dofs.end(), kDim * nodes[a]) - dofs.begin()];
  return ranks;
}

ScalarView DistributedNetwork::incidenceValues(const std::vector<double>& perLink,
                                               const char* label) const {
  const auto entries = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), incidence_.entries);
  std::vector<double> values(entries.extent(0));
  for (size_t i = 0; i < values.size(); ++i) values[i] = perLink[entries(i) / 2];
  return toDevice<ScalarView>(values, label);
}

NetworkValues localValues(const DistributedNetwork& network, const NetworkPart& part) {
  NetworkValues values;
  // The part's links are the local links, in their order.
  values.stiffness = part.stiffness;
  values.restLength = part.restLength;
  const LocalOrdinal numOwned = network.numOwnedNodes();
  const auto& overlap = network.overlapNodes();
  values.velocities.resize(kDim * static_cast<size_t>(numOwned));
  values.masses.resize(numOwned);
  Vector owned(network.dofMap()), ghosted(network.overlapDofMap());
  {
    const auto view = owned.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LocalOrdinal k = 0; k < numOwned; ++k) {
      const auto a = part.place(overlap[k]);
      values.masses[k] = part.masses[a];
      for (int c = 0; c < kDim; ++c) {
        values.velocities[kDim * k + c] = part.velocities[kDim * a + c];
        view(kDim * k + c, 0) = part.positions[kDim * a + c];
      }
    }
  }
  ghosted.doImport(owned, *network.overlapImport(), Tpetra::INSERT);
  const auto view = ghosted.getLocalViewHost(Tpetra::Access::ReadOnly);
  values.positions.resize(view.extent(0));
  for (size_t i = 0; i < values.positions.size(); ++i) values.positions[i] = view(i, 0);
  return values;
}

}  // namespace hooke
