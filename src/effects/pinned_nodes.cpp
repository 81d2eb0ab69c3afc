#include "hooke/effects/pinned_nodes.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/network_files.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

namespace hooke {

EffectRegistration PinnedNodes::registration() {
  return {"Pinned Nodes", "Nodes held exactly at their initial positions (not a penalty)",
          [] {
            auto valid = Teuchos::rcp(new Teuchos::ParameterList("Pinned Nodes"));
            const auto index = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>());
            index->setMin(0);
            valid->set("Nodes", Teuchos::Array<int>(), "0-based indices of the pinned nodes",
                       Teuchos::rcp(new Teuchos::ArrayNumberValidator<int>(index)));
            valid->set("Box", Teuchos::Array<double>(),
                       "{xmin, ymin, zmin, xmax, ymax, zmax}: pins every node whose initial "
                       "position lies in this box (its faces included), as a mesh's boundary "
                       "is picked; adds to Nodes and File",
                       Teuchos::rcp(new Teuchos::ArrayNumberValidator<double>(
                           Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>()))));
            valid->set("Mesh Groups", Teuchos::Array<std::string>(),
                       "Names of parts of the scene's mesh (Mesh File: Gmsh's physical groups, "
                       "OBJ's g groups; with Structures '<structure>/<group>'): pins every "
                       "node of each; adds to Nodes and File",
                       Teuchos::rcp(new Teuchos::ArrayStringValidator(
                           Teuchos::rcp(new Teuchos::StringValidator()))));
            valid->set("File", "",
                       "IBAMR .anchor file (first line M, then one node index a line), relative "
                       "to the scene's folder, numbering the nodes of all structures; adds to "
                       "Nodes and to the structures' Anchor Files",
                       Teuchos::rcp(new Teuchos::FileNameValidator(false)));
            return valid;
          },
          [](const EffectContext& c) { return std::make_unique<PinnedNodes>(c); }};
}

PinnedNodes::PinnedNodes(const EffectContext& context) {
  const auto n = context.network.numNodes;
  for (int node : context.params.get<Teuchos::Array<int>>("Nodes")) {
    if (node >= n)
      throw InputError(context.origin + "/Nodes: node " + std::to_string(node) +
                       " is out of range [0, " + std::to_string(n) + ")");
    nodes_.push_back(node);
  }
  // A file's anchors reach the owners of their nodes alone, which is where pins are looked up.
  for (const auto& file : nodeFiles(context, "File", "Anchor File")) {
    auto anchors = ownedRecords(context, file, io::RecordReader::Kind::Anchors);
    const auto& values = anchors.values();
    for (std::size_t r = 0; r < anchors.records().size(); ++r)
      nodes_.push_back(file.firstNode + static_cast<std::int64_t>(values[anchors.width() * r]));
    anchors.finish();
  }
  if (const auto& box = context.params.get<Teuchos::Array<double>>("Box"); !box.empty()) {
    if (box.size() != 6 || box[0] > box[3] || box[1] > box[4] || box[2] > box[5])
      throw InputError(context.origin +
                       "/Box: give {xmin, ymin, zmin, xmax, ymax, zmax}, each min <= its max");
    // Each rank looks at the nodes it owns: the pins of others' nodes reach it with their
    // ghosts (StepProblem).
    const auto& x = context.values.positions;
    const auto& overlap = context.local.overlapNodes();
    long long inside = 0;
    for (LocalOrdinal k = 0; k < context.local.numOwnedNodes(); ++k) {
      bool in = true;
      for (int a = 0; a < 3; ++a) in = in && x[3 * k + a] >= box[a] && x[3 * k + a] <= box[a + 3];
      if (in) {
        nodes_.push_back(overlap[k]);
        ++inside;
      }
    }
    long long anywhere = 0;
    Teuchos::reduceAll(*context.comm, Teuchos::REDUCE_SUM, inside, Teuchos::outArg(anywhere));
    if (anywhere == 0) throw InputError(context.origin + "/Box: no node lies in the box");
  }
  const auto& groups = context.network.nodeGroups;
  for (const auto& name : context.params.get<Teuchos::Array<std::string>>("Mesh Groups")) {
    const auto group = groups.find(name);
    if (group == groups.end()) {
      std::string known;
      for (const auto& [other, nodes] : groups)
        known += (known.empty() ? "'" : ", '") + other + "'";
      throw InputError(context.origin + "/Mesh Groups: the mesh has no group '" + name + "'" +
                       (known.empty() ? std::string(" (it has none)") : "; it has " + known));
    }
    nodes_.insert(nodes_.end(), group->second.begin(), group->second.end());
  }
  // A Box's nodes are on their owners only: the question is whether any rank pins a node.
  long long here = static_cast<long long>(nodes_.size()), total = 0;
  Teuchos::reduceAll(*context.comm, Teuchos::REDUCE_SUM, here, Teuchos::outArg(total));
  if (total == 0)
    throw InputError(context.origin +
                     ": no nodes pinned; give 'Nodes', 'Box', 'Mesh Groups' or 'File' (or a "
                     "structure's Anchor File)");
}

}  // namespace hooke
