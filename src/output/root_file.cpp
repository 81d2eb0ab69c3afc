#include "hooke/output/root_file.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/output/atomic_file.hpp"

#include <exception>
#include <new>

namespace hooke {

void writeFileOnRoot(const Teuchos::Comm<int>& comm, const std::string& path,
                     const std::function<void(std::ostream* out)>& body) {
  std::exception_ptr failure;
  if (comm.getRank() == 0) {
    // body is collective: once rank 0 is in it, an exception it raises is raised on every rank
    // alike, and must not be reported a second time below.
    bool entered = false, left = false;
    try {
      output::writeFileAtomically(path, [&](std::ostream& out) {
        entered = true;
        body(&out);
        left = true;
      });
    } catch (const std::bad_alloc&) {
      if (entered && !left) throw;
      failure = std::current_exception();
    } catch (const std::exception& e) {
      if (entered && !left) throw;
      failure = std::make_exception_ptr(OutputError(e.what()));
    }
    if (!entered) body(nullptr);
  } else {
    body(nullptr);
  }
  raiseFirstFailure(comm, failure);
}

}  // namespace hooke
