#pragma once
// Writes small scenes (XML and data files) into a fresh folder and loads them, so tests state
// their inputs in full beside their assertions.

#include "hooke/problem/step_problem.hpp"
#include "hooke/scene/scene.hpp"

#include <Teuchos_Comm.hpp>

#include <string>
#include <vector>

namespace hooke::test {

/// A folder under the system's temporary directory, unique to this process and rank count,
/// created empty and removed at destruction (by rank 0).
class ScratchDir {
 public:
  ScratchDir(const std::string& name, const Teuchos::Comm<int>& comm);
  ~ScratchDir();
  const std::string& path() const { return path_; }
  /// Writes `text` to path()/name on rank 0 and waits for it on every rank.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
  const Teuchos::Comm<int>& comm_;
};

/// An XML parameter list document from sublists written as XML fragments.
std::string sceneXml(const std::string& body);

/// The Output sublist that sends a test's outputs to dir/out.
std::string outputSublist(const ScratchDir& dir);

/// x y z of every node gathered on every rank, in global order.
std::vector<double> gatherAll(const Vector& v);

/// The network of `scene` (rank 0's whole one, or every rank's block joined) on every rank: its
/// arrays, dimension and massive points, for tests that check it everywhere.
Network wholeNetwork(const Scene& scene, const Teuchos::Comm<int>& comm);

}  // namespace hooke::test
