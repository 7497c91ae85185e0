// Running one command across machines with MPI (OpenMPI): each rank takes every size-th input and rank 0
// gathers the rows. Started only under mpirun (OMPI_COMM_WORLD_SIZE or PMI_SIZE above 1), so the same
// binary runs alone without an MPI runtime.
#pragma once

#include <string>
#include <vector>

namespace aisketch {

struct MpiWorld {
  int rank = 0, size = 1;
  bool active = false;
};

MpiWorld mpi_start(int* argc, char*** argv);
// At rank 0: every rank's text in rank order; elsewhere: empty.
std::vector<std::string> mpi_gather(const MpiWorld& world, const std::string& mine);
void mpi_finish(const MpiWorld& world);

}  // namespace aisketch
