#pragma once
// Output files are replaced atomically so that a crash, a full disk or a failing writer never
// leaves a half-written result where a user or a viewer (ParaView polling a .pvd) would read it.

#include <functional>
#include <ostream>
#include <string>

namespace hooke::output {

/// Writes `path` by letting `writer` fill a temporary file in the same folder, syncing it to disk
/// and renaming it over `path`. On an I/O failure the temporary is removed and a runtime_error
/// naming `path` and the system's reason is thrown; an exception from `writer` is rethrown
/// unchanged after the same clean-up. Either way an existing `path` is left untouched.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Creates `dir` and its missing parents and checks that files can be created in it, so that a
/// bad output folder is reported before the simulation runs rather than at its first output.
/// An empty `dir` means the current folder. Throws runtime_error naming `dir` and the reason.
void ensureDirectory(const std::string& dir);

}  // namespace hooke::output
