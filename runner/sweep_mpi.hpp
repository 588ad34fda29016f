#pragma once
// The sweep over MPI ranks (STC_MPI=ON, `mpirun -n N stc-mpi sweep ...` or `srun`): dynamic distribution.
// Rank 0 hands out run indexes one at a time on request, runs them itself on a second thread too, gathers the
// rows and alone writes the results; every other rank asks, runs, returns the row with its next request.
// Only rank 0's main thread calls MPI (MPI_THREAD_FUNNELED). It polls with a short sleep instead of blocking
// in MPI_Recv, whose busy wait would take a core from the runs.
#include "runner/sweep_executor.hpp"

namespace stc::runner {

class MpiExecutor final : public SweepExecutor {
 public:
  MpiExecutor(int rank, int size) : rank_(rank), size_(size) {}
  bool coordinator() const override { return rank_ == 0; }
  std::string describe() const override;
  void run(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) override;

 private:
  void coordinate(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done);
  void work(const RunFn& run);
  int rank_, size_;
};

}  // namespace stc::runner
