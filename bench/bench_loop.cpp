// The fixed-rate loop's own cost per tick (the target: ≤ 5 µs): everything but the plant and the controller —
// the set bookkeeping, schedule, statistics, the volts → Sample conversion of the channel map, the Daq calls
// and the run log's row copy (its HDF5 writing runs on the writer thread, which this measures only through
// the rare waits for a free chunk). The Daq hands out fixed volts; the controller returns a constant.
// With the live view (arg 2), each row also goes into hal::LiveFeed's ring, drained by a second thread (the
// live server's pump; what the server and its browsers then do runs on other threads). The bench's loop runs
// ~10^4 times faster than real time, so that thread drains every 1 ms instead of every 20 ms: the ring (8192)
// then never fills (live_dropped 0), and the drains take the ring's lines in bulk, as the real pump does.
//   build/.../bench/stc_bench_loop --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "hal/channel_map.hpp"
#include "hal/clock.hpp"
#include "hal/live_feed.hpp"
#include "hal/realtime.hpp"
#include "hal/run_log.hpp"
#include "hal/run_loop.hpp"

namespace {

using namespace stc;

class NullDaq final : public hal::Daq {
 public:
  hal::ChannelMap map;
  std::array<double, hal::kChannels> volts{};
  std::uint64_t k = 0;
  NullDaq() {
    for (std::size_t c = 0; c < hal::kChannels; ++c) volts[c] = 0.5 + 0.01 * static_cast<double>(c);
  }
  std::string_view name() const noexcept override { return "null"; }
  double period_s() const noexcept override { return 1e-3; }
  void start(const control::Command&) override {}
  hal::IoStatus read(std::span<hal::Reading> out, std::span<hal::Truth> truth) noexcept override {
    for (std::size_t j = 0; j < out.size(); ++j) {
      out[j].volts = volts;
      map.to_sample(static_cast<double>(++k) * 1e-3, out[j].volts, out[j].sample);
      if (j < truth.size()) truth[j].x_le_in = 12.0;
    }
    return hal::IoStatus::ok;
  }
  hal::IoStatus write(std::span<const control::Command>) noexcept override { return hal::IoStatus::ok; }
  hal::IoStatus emergency(const control::Command&) noexcept override { return hal::IoStatus::ok; }
  void stop() noexcept override {}
  bool has_truth() const noexcept override { return true; }
};

class ConstController final : public control::Controller {
 public:
  std::string_view name() const noexcept override { return "const"; }
  void reset() noexcept override {}
  control::Command step(const control::Sample& s, double) noexcept override {
    control::Command c;
    c.phi_cmd_deg = 17.0 + 0.0 * s.p0_psia;
    return c;
  }
  control::Command safe_command() const noexcept override { return {}; }
  const control::Estimates& estimates() const noexcept override { return e_; }

 private:
  control::Estimates e_{};
};

/// The run log and the live feed, as `stc run --live` hands the rows to both.
class Both final : public hal::TickSink {
 public:
  Both(hal::TickSink* log, hal::TickSink* live) : log_(log), live_(live) {}
  void append(const hal::TickRecord& r) noexcept override {
    if (log_) log_->append(r);
    if (live_) live_->append(r);
  }

 private:
  hal::TickSink* log_;
  hal::TickSink* live_;
};

/// Arg 0: samples per set; arg 1: 1 = with the run log (truth included), 0 = without; arg 2: 1 = with the live
/// feed (and a thread draining it).
void BM_LoopOverheadPerTick(benchmark::State& state) {
  const auto n_set = static_cast<std::size_t>(state.range(0));
  const bool with_log = state.range(1) != 0;
  const bool with_live = state.range(2) != 0;
  constexpr std::uint64_t kTicks = 20000;
  const std::string path = (std::filesystem::temp_directory_path() / "stc_bench_loop.h5").string();
  hal::keep_freed_memory();  // as the run commands do
  for (auto _ : state) {
    state.PauseTiming();
    NullDaq daq;
    ConstController ctl;
    hal::VirtualClock clock;
    hal::LoopConfig cfg;
    cfg.samples_per_set = n_set;
    cfg.samples = kTicks;
    cfg.x_des = {{0.0, 12.0}, {10.0, 15.0}};
    std::unique_ptr<hal::RunLog> log;
    if (with_log) {
      hal::RunLogConfig rc;
      rc.path = path;
      // Enough chunks that the loop never waits for the writer: at 1 kHz the writer has 250 ms per chunk;
      // here the loop runs ~10^4 times faster than real time, so the writer's throughput is not the point.
      rc.buffers = kTicks / rc.chunk_rows + 2;
      log = std::make_unique<hal::RunLog>(rc);
    }
    hal::LiveFeed feed(1000.0);
    std::atomic<bool> done{false};
    std::thread pump;
    if (with_live)
      pump = std::thread([&feed, &done] {
        hal::LiveSample x;
        while (!done.load(std::memory_order_relaxed)) {
          while (feed.pop(x)) benchmark::DoNotOptimize(x.t_s);
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      });
    Both sinks(log.get(), with_live ? &feed : nullptr);
    state.ResumeTiming();
    const auto s = hal::run_loop(daq, ctl, clock, cfg, &sinks);
    benchmark::DoNotOptimize(s.samples);
    state.PauseTiming();
    done = true;
    if (pump.joinable()) pump.join();
    state.counters["live_dropped"] = static_cast<double>(feed.dropped());
    log.reset();  // the final flush and close are not per-tick work
    state.ResumeTiming();
  }
  state.counters["ns_per_tick"] =
      benchmark::Counter(static_cast<double>(kTicks) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoopOverheadPerTick)
    ->Args({1, 0, 0})->Args({1, 1, 0})->Args({20, 1, 0})->Args({1, 1, 1})->Args({20, 1, 1})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
