#include "apps/corpus/mpi_shards.hpp"

#include <cstdlib>

#include <mpi.h>

namespace aisketch {

MpiWorld mpi_start(int* argc, char*** argv) {
  MpiWorld w;
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!size) size = std::getenv("PMI_SIZE");
  if (!size || std::atoi(size) <= 1) return w;
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  w.active = true;
  return w;
}

std::vector<std::string> mpi_gather(const MpiWorld& w, const std::string& mine) {
  if (!w.active) return {mine};
  int n = int(mine.size());
  std::vector<int> sizes(std::size_t(w.size)), offsets(std::size_t(w.size));
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (w.rank == 0) {
    int total = 0;
    for (int r = 0; r < w.size; ++r) offsets[std::size_t(r)] = total, total += sizes[std::size_t(r)];
    all.resize(std::size_t(total));
  }
  MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  if (w.rank == 0) {
    for (int r = 0; r < w.size; ++r)
      out.push_back(all.substr(std::size_t(offsets[std::size_t(r)]), std::size_t(sizes[std::size_t(r)])));
  }
  return out;
}

void mpi_finish(const MpiWorld& w) {
  if (w.active) MPI_Finalize();
}

}  // namespace aisketch
