#pragma once
// How Open MPI starts, chosen before MPI_Init (which reads it from the environment). Its
// defaults suit a cluster: at MPI_Init every process probes the network fabrics (UCX), and a
// process started without mpirun starts a daemon in case it spawns others. On one machine
// neither is of use, and together they cost 0.3 s a process (docs/performance.md, "Start-up"),
// a third of the set-up of a 27 000-node lattice.

namespace hooke {

/// When every rank of the job runs on this machine (mpirun's OMPI_COMM_WORLD_LOCAL_SIZE is its
/// OMPI_COMM_WORLD_SIZE, or one process started without a launcher), selects Open MPI's
/// shared-memory point-to-point layer (pml ob1) and, for a process started alone, no daemon
/// (Hooke spawns no processes). An MCA parameter the environment already sets is kept, and
/// nothing is set under a launcher that says nothing of the machines (srun, another MPI's).
/// Call before MPI_Init.
void chooseLocalMpiTransport();

}  // namespace hooke
