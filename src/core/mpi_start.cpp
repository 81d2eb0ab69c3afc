#include "hooke/core/mpi_start.hpp"

#include <cstdlib>
#include <cstring>

namespace hooke {

namespace {

bool isSet(const char* name) { return std::getenv(name) != nullptr; }

}  // namespace

void chooseLocalMpiTransport() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  // A launcher other than Open MPI's (SLURM's srun, a PMI of another MPI) may have placed the
  // ranks anywhere: its choice of transport stands.
  const bool alone = !size && !isSet("PMIX_RANK") && !isSet("PMI_RANK") && !isSet("SLURM_PROCID");
  if (!alone && !(size && local && std::strcmp(size, local) == 0)) return;
  constexpr int kKeep = 0;  // setenv's "do not overwrite"
  setenv("OMPI_MCA_pml", "ob1", kKeep);
  if (alone) setenv("OMPI_MCA_ess_singleton_isolated", "1", kKeep);
}

}  // namespace hooke
