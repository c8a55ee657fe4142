#include "Ranks.hpp"

#include <cstdlib>
#include <initializer_list>

#ifdef DEMSHEAR_WITH_MPI
#include <mpi.h>
#endif

namespace demShear {

bool Ranks::active_ = false;

namespace {
bool launchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

Ranks::Ranks(int& argc, char**& argv) {
#ifdef DEMSHEAR_WITH_MPI
  if (launchedByMpirun()) {
    int provided = 0;
    // the threads of a rank never call MPI
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    active_ = true;
  }
#else
  (void)argc;
  (void)argv;
  (void)launchedByMpirun;
#endif
}

Ranks::~Ranks() {
#ifdef DEMSHEAR_WITH_MPI
  if (active_) MPI_Finalize();
#endif
}

int Ranks::rank() {
  int r = 0;
#ifdef DEMSHEAR_WITH_MPI
  if (active_) MPI_Comm_rank(MPI_COMM_WORLD, &r);
#endif
  return r;
}

int Ranks::size() {
  int s = 1;
#ifdef DEMSHEAR_WITH_MPI
  if (active_) MPI_Comm_size(MPI_COMM_WORLD, &s);
#endif
  return s;
}

int Ranks::localSize() {
  int s = 1;
#ifdef DEMSHEAR_WITH_MPI
  if (active_) {
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &s);
    MPI_Comm_free(&node);
  }
#endif
  return s;
}

long Ranks::sumOverRanks(long count) {
  long total = count;
#ifdef DEMSHEAR_WITH_MPI
  if (active_) MPI_Allreduce(&count, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
#endif
  return total;
}

}  // namespace demShear
