#pragma once
// Files written on rank 0 from data every rank sends: the collective form of
// output/atomic_file.hpp, for files rank 0 writes a chunk at a time (core/root_stream.hpp).

#include <Teuchos_Comm.hpp>

#include <functional>
#include <ostream>
#include <string>

namespace hooke {

/// Collective: writes `path` atomically on rank 0 (output/atomic_file.hpp) from what the
/// collective `body(out)` puts into `out`, null on the other ranks. The other ranks go through
/// `body` whether rank 0 could open the file or not, so none is left waiting; any failure is
/// raised on every rank as an OutputError, and an existing file is left as it was.
void writeFileOnRoot(const Teuchos::Comm<int>& comm, const std::string& path,
                     const std::function<void(std::ostream* out)>& body);

}  // namespace hooke
