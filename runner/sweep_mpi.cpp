// MpiExecutor (runner/sweep_mpi.hpp holds the protocol): a worker sends its last row with each request and gets an
// index or an empty message; rank 0 shares one atomic counter between its own run thread and the ranks it serves,
// polling with MPI_Iprobe and a 500 µs sleep.
#include "runner/sweep_mpi.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>

namespace stc::runner {

namespace {
constexpr int kTagAsk = 1;   // worker → root: [previous index, its row...] or [] on the first request
constexpr int kTagWork = 2;  // root → worker: [index], or [] when there is nothing left
}  // namespace

std::string MpiExecutor::describe() const { return std::to_string(size_) + (size_ == 1 ? " MPI rank" : " MPI ranks"); }

void MpiExecutor::run(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) {
  if (rank_ == 0) coordinate(pending, run, done);
  else work(run);
}

void MpiExecutor::work(const RunFn& run) {
  std::vector<double> msg;  // the previous result: index then row (doubles hold indexes exactly below 2^53)
  for (;;) {
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_DOUBLE, 0, kTagAsk, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, kTagWork, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_UNSIGNED_LONG_LONG, &n);
    unsigned long long index = 0;
    MPI_Recv(&index, n, MPI_UNSIGNED_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (n == 0) return;
    const std::vector<double> row = run(index);
    msg.assign(1, static_cast<double>(index));
    msg.insert(msg.end(), row.begin(), row.end());
  }
}

void MpiExecutor::coordinate(const std::vector<std::uint64_t>& pending, const RunFn& run, const DoneFn& done) {
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::deque<std::pair<std::uint64_t, std::vector<double>>> local_rows;
  std::atomic<bool> local_finished{false};
  std::thread local([&] {  // rank 0 runs too: with 2 ranks on 2 cores both cores work
    for (std::size_t k; (k = next.fetch_add(1)) < pending.size();) {
      std::vector<double> row = run(pending[k]);
      std::lock_guard<std::mutex> lock(mu);
      local_rows.emplace_back(pending[k], std::move(row));
    }
    local_finished = true;
  });
  auto flush_local = [&] {
    std::deque<std::pair<std::uint64_t, std::vector<double>>> rows;
    {
      std::lock_guard<std::mutex> lock(mu);
      rows.swap(local_rows);
    }
    for (const auto& [i, row] : rows) done(i, row);
  };
  int active = size_ - 1;
  std::vector<double> buf;
  while (active > 0 || !local_finished) {
    flush_local();
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    int n = 0;
    MPI_Get_count(&st, MPI_DOUBLE, &n);
    buf.resize(static_cast<std::size_t>(n));
    MPI_Recv(buf.data(), n, MPI_DOUBLE, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (n > 0) done(static_cast<std::uint64_t>(buf[0]), std::vector<double>(buf.begin() + 1, buf.end()));
    const std::size_t k = next.fetch_add(1);
    if (k < pending.size()) {
      const unsigned long long index = pending[k];
      MPI_Send(&index, 1, MPI_UNSIGNED_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_UNSIGNED_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
      --active;
    }
  }
  local.join();
  flush_local();
}

}  // namespace stc::runner
