#pragma once
// How a sweep spreads its runs: OpenMP threads on one machine (ThreadExecutor), or MPI ranks
// (runner/sweep_mpi.cpp, the STC_MPI build's stc-mpi). Either way a run is a pure function of its index, and
// `done` is called on one thread of the coordinating process only (the one that writes the results), so the
// results do not depend on how the runs were spread.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace stc::runner {

using RunFn = std::function<std::vector<double>(std::uint64_t index)>;          ///< must not throw
using DoneFn = std::function<void(std::uint64_t index, const std::vector<double>& row)>;

class SweepExecutor {
 public:
  virtual ~SweepExecutor() = default;
  /// True in the process that writes results and prints (every process of the threaded sweep; rank 0 of MPI).
  virtual bool coordinator() const { return true; }
  virtual std::string describe() const = 0;  ///< "2 threads", "2 MPI ranks"
  virtual void run(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) = 0;
};

class ThreadExecutor final : public SweepExecutor {
 public:
  explicit ThreadExecutor(int threads) : threads_(threads) {}
  std::string describe() const override;
  void run(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) override;

 private:
  int threads_;
};

/// stc-mpi installs its executor here before parsing the command line; null: threads.
void set_distributed_executor(SweepExecutor* e);
SweepExecutor* distributed_executor();

}  // namespace stc::runner
