#include "scene_fixture.hpp"

#include "hooke/core/collective.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Vector.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>

namespace hooke::test {

namespace fs = std::filesystem;

ScratchDir::ScratchDir(const std::string& name, const Teuchos::Comm<int>& comm) : comm_(comm) {
  // Every rank needs the same name: rank 0's process id makes it unique.
  path_ =
      (fs::temp_directory_path() / ("hooke-test-" + name + "-np" + std::to_string(comm.getSize()) +
                                    "-" + std::to_string(::getpid())))
          .string();
  std::vector<char> buffer(path_.begin(), path_.end());
  int size = static_cast<int>(buffer.size());
  Teuchos::broadcast(comm, 0, &size);
  buffer.resize(size);
  Teuchos::broadcast(comm, 0, size, buffer.data());
  path_.assign(buffer.begin(), buffer.end());
  if (comm.getRank() == 0) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  comm.barrier();
}

ScratchDir::~ScratchDir() {
  comm_.barrier();
  if (comm_.getRank() == 0) fs::remove_all(path_);
}

std::string ScratchDir::write(const std::string& name, const std::string& text) const {
  const std::string file = (fs::path(path_) / name).string();
  if (comm_.getRank() == 0) std::ofstream(file) << text;
  comm_.barrier();
  return file;
}

std::string sceneXml(const std::string& body) {
  return "<ParameterList name=\"Hooke\">\n" + body + "\n</ParameterList>\n";
}

std::string outputSublist(const ScratchDir& dir) {
  return "<ParameterList name=\"Output\"><Parameter name=\"Directory\" type=\"string\" value=\"" +
         dir.path() + "/out\"/></ParameterList>";
}

namespace {

/// Every rank's `mine`, in rank order, on rank 0.
template <class T>
std::vector<T> joined(const std::vector<T>& mine, const Teuchos::Comm<int>& comm) {
  if (comm.getRank() != 0) {
    sendVector(comm, mine, 0);
    return {};
  }
  std::vector<T> all = mine;
  for (int p = 1; p < comm.getSize(); ++p) {
    std::vector<T> theirs;
    receiveVector(comm, p, theirs);
    all.insert(all.end(), theirs.begin(), theirs.end());
  }
  return all;
}

}  // namespace

Network wholeNetwork(const Scene& scene, const Teuchos::Comm<int>& comm) {
  Network network = scene.network;
  if (scene.block) {
    const NetworkBlock& block = *scene.block;
    network.positions = joined(block.positions, comm);
    network.velocities = joined(block.velocities, comm);
    network.masses = joined(block.masses, comm);
    network.linkNodes = joined(block.linkNodes, comm);
    network.stiffness = joined(block.stiffness, comm);
    network.restLength = joined(block.restLength, comm);
    network.dimension = block.whole.dimension;
    network.numMassivePoints = block.whole.numMassivePoints;
    network.structures = block.whole.structures;
    network.nodeGroups = block.whole.nodeGroups;
  }
  broadcastVector(comm, network.positions);
  broadcastVector(comm, network.velocities);
  broadcastVector(comm, network.masses);
  broadcastVector(comm, network.linkNodes);
  broadcastVector(comm, network.stiffness);
  broadcastVector(comm, network.restLength);
  Teuchos::broadcast(comm, 0, &network.dimension);
  Teuchos::broadcast(comm, 0, &network.numMassivePoints);
  return network;
}

std::vector<double> gatherAll(const Vector& v) {
  const auto source = v.getMap();
  const auto n = source->getGlobalNumElements();
  const auto everywhere = Teuchos::rcp(new Map(n, 0, source->getComm(), Tpetra::LocallyReplicated));
  Vector all(everywhere);
  all.doImport(v, Import(source, everywhere), Tpetra::INSERT);
  const auto view = all.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> result(n);
  for (size_t i = 0; i < n; ++i) result[i] = view(i, 0);
  return result;
}

}  // namespace hooke::test
