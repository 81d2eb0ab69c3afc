#pragma once
// Where a run may write. Every output name is checked before the first step: it stays inside
// Output/Directory, no two outputs share a file, none overwrites an input of the run, and the
// folders exist and are writable. A lock keeps two runs out of one folder, and temporaries a
// killed run left behind are removed.

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <utility>
#include <vector>

namespace hooke::output {

/// Every file the run writes, as (key, path) pairs: Output's files, the .pvd, the checkpoint.
/// Throws InputError when a name leaves Output/Directory (absolute, or through ".."), when two
/// outputs (or a frame of the VTK series) share a file, or when one is among `inputs`.
std::vector<std::pair<std::string, std::string>> checkedOutputPaths(
    const Teuchos::ParameterList& output, const std::string& checkpointName,
    const std::vector<std::string>& inputs);

/// Holds Output/Directory for this process until destroyed (an advisory lock on the folder,
/// which the system releases however the process ends). Throws InputError when another process
/// holds it; where the file system has no locks, holds nothing.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& directory);
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();

 private:
  int fd_ = -1;
};

/// Removes the temporaries of atomic writes (name.tmp.PID) and folder probes in `folder` whose
/// process is gone, or all of them when `exclusive` (this run holds the folder's lock).
void removeStaleTemporaries(const std::string& folder, bool exclusive);

}  // namespace hooke::output
