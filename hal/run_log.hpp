#pragma once
// The run log (docs/design.md, "Scenarios, logs, reports"): one HDF5 file per run, one row per sample.
//
// Layout: one dataset per run_log_columns() entry, one row per sample ([n x width] when width > 1); the list is
// the one the writer, `stc export` and `stc schema run-log` (docs/reference/run-log.md) use.
// Root attributes: whatever the caller gives at creation (stc_version, git_revision, scenario text, seeds,
// ...) and at finish (samples, stop_reason, exit_code, loop statistics, final_command_deg).
//
// Storage: HDF5 1.10 file format with SWMR (single writer, multiple readers), so `h5py.File(path, "r",
// libver="latest", swmr=True)` or `h5dump` read it while it is being written; chunked datasets (chunk_rows
// rows, the whole row width) compressed with deflate. Rows are buffered per chunk and a full chunk is written
// and flushed by a writer thread (the loop only copies the row: no HDF5 call on the real-time path), so the
// file on disk is never more than one chunk (0.25 s at the default) behind the loop. Flushes happen at chunk
// boundaries only, counted in rows, and no object records a time: the same rows give the same bytes. After
// the last row the file is closed and reopened once (a plain, non-SWMR open) to add the finishing attributes,
// which SWMR cannot add to an open file.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hal/run_loop.hpp"

namespace stc::hal {

/// One dataset of the run log.
struct LogColumn {
  enum class Kind { f64, i32 };
  const char* name;  ///< the HDF5 path ("truth/x_le_in")
  Kind kind;
  std::size_t width;  ///< 1: a 1-D dataset; else [n × width]
  bool truth;         ///< written only with RunLogConfig::truth
  const char* meaning;
};
/// The run log's datasets in the order append() fills them (the truth ones last).
std::span<const LogColumn> run_log_columns();

struct Attributes {
  std::vector<std::pair<std::string, std::string>> text;
  std::vector<std::pair<std::string, double>> number;
  void add(std::string k, std::string v) { text.emplace_back(std::move(k), std::move(v)); }
  void add(std::string k, double v) { number.emplace_back(std::move(k), v); }
};

struct RunLogConfig {
  std::string path;
  std::size_t chunk_rows = 250;  ///< rows per HDF5 chunk and per flush (0.25 s at 1 kHz)
  int deflate_level = 4;         ///< 0–9
  bool truth = true;             ///< write the truth datasets (simulated runs)
  std::size_t buffers = 8;       ///< chunks buffered between the loop and the writer thread
  Attributes attributes;         ///< written at creation
};

class RunLog final : public TickSink {
 public:
  /// Creates (truncates) the file with every dataset empty; throws std::runtime_error naming the file.
  explicit RunLog(const RunLogConfig& config);
  ~RunLog() override;  ///< finishes with no extra attributes if finish() was not called
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  /// Copies the row. When the writer has fallen `buffers` chunks behind, waits for it (counted in stalls()).
  void append(const TickRecord& r) noexcept override;
  /// Writes the rows still buffered, closes the file and adds `attributes` to its root. Idempotent.
  void finish(const Attributes& attributes = {});
  std::uint64_t rows() const noexcept { return rows_; }
  std::uint64_t stalls() const noexcept;
  const std::string& path() const noexcept { return cfg_.path; }

 private:
  struct Impl;
  RunLogConfig cfg_;
  std::unique_ptr<Impl> impl_;
  std::uint64_t rows_ = 0;
};

}  // namespace stc::hal
