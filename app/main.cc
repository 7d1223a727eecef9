#include "app/cli.h"

#include <deal.II/base/mpi.h>

int main(int argc, char** argv)
{
  // MPI (and PETSc) start once for the process.  They get no arguments:
  // PETSc would otherwise try to read our --options as its own.
  int mpi_argc = 1;
  char* mpi_argv_storage[] = {argv[0], nullptr};
  char** mpi_argv = mpi_argv_storage;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(mpi_argc, mpi_argv, 1);
  return beltsim::app::run_cli(argc, argv);
}
