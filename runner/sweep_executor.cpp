// ThreadExecutor (runner/sweep_executor.hpp): the pending runs in an OpenMP loop scheduled one at a time, `done` inside
// a named critical section; and the hook through which the MPI build installs its executor.
#include "runner/sweep_executor.hpp"

#include <omp.h>

namespace stc::runner {

namespace {
SweepExecutor* g_distributed = nullptr;
}

void set_distributed_executor(SweepExecutor* e) { g_distributed = e; }
SweepExecutor* distributed_executor() { return g_distributed; }

std::string ThreadExecutor::describe() const { return std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads"); }

void ThreadExecutor::run(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) {
  const auto n = static_cast<long long>(pending.size());
  // Dynamic: runs differ in length (an unstart stops early); one at a time keeps both cores busy to the end.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_)
  for (long long i = 0; i < n; ++i) {
    const std::uint64_t index = pending[static_cast<std::size_t>(i)];
    const std::vector<double> row = run(index);
#pragma omp critical(stc_sweep_done)
    done(index, row);
  }
}

}  // namespace stc::runner
