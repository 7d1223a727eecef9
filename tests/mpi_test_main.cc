// gtest main for tests that touch MPI or PETSc: MPI (and PETSc) must be
// initialised exactly once per process, before any test runs.
#include <deal.II/base/mpi.h>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
