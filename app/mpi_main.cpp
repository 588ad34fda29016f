// `stc-mpi` (STC_MPI=ON): the `stc` command line with `stc sweep` spread over MPI ranks
// (`mpirun -n N stc-mpi sweep CAMPAIGN.yaml -o RESULTS.h5`, or a cluster's `srun`). Every other command runs
// on each rank as in `stc`; only rank 0 prints and writes. A failure on any rank aborts the job, so no rank
// waits forever for work that will not come.
#include <mpi.h>

#include "app/commands.hpp"
#include "hal/h5_failure.hpp"
#include "runner/sweep_mpi.hpp"

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  stc::runner::MpiExecutor ex(rank, size);
  stc::runner::set_distributed_executor(&ex);
  const int rc = stc::app::run_stc(argc, argv);
  if (rc != 0 && size > 1) MPI_Abort(MPI_COMM_WORLD, rc);
  MPI_Finalize();
  return stc::hal::exit_code_after_hdf5(rc);
}
