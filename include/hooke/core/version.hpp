#pragma once
// What built this Hooke, for the provenance every summary records.

namespace hooke {

/// The project's version (CMakeLists.txt).
const char* version();

/// `git describe` of the source tree at build time ("-dirty" with uncommitted changes;
/// "unknown" outside a git clone).
const char* gitRevision();

}  // namespace hooke
