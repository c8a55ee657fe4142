// MPI ranks for demShear sweep, and nothing else: every state point is an
// independent serial-in-MPI run, so ranks only split the grid and agree
// when all points are done. Built without MPI (no DEMSHEAR_WITH_MPI), or
// started without mpirun, there is one rank and every call is trivial.
//
// MPI is initialised only when a launcher started the process (OpenMPI's
// OMPI_COMM_WORLD_SIZE, or PMI_SIZE / PMIX_RANK of other launchers): a
// plain `demShear sweep` never touches MPI.
#pragma once

namespace demShear {

class Ranks {
 public:
  /// Initialise MPI if launched by mpirun (call once, from main)
  Ranks(int& argc, char**& argv);
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  static int rank();       ///< this rank, 0 without MPI
  static int size();       ///< number of ranks, 1 without MPI
  static int localSize();  ///< ranks on this node (sharing its cores)
  /// Wait for every rank; returns the sum over the ranks of `count`
  static long sumOverRanks(long count);

 private:
  static bool active_;
};

}  // namespace demShear
