#pragma once
// The run log (docs/design.md, "Scenarios, logs, reports"): one HDF5 file per run, one row per sample.
//
// Layout (every dataset has one row per sample; [n × m] are 2-D):
//   time_s                       sample instant, s (the plant's clock, or the device's)
//   readings/volts [n × 17]      the channels as read (stations 1–14, P0, T0, φ_meas; Table G.1 map)
//   readings/counts [n × 17]     their ADC codes (int32; INT32_MIN: no sample)
//   sample/p_psia [n × 14], sample/p0_psia, sample/t0_R     the volts converted (what the controller saw)
//   actuator/phi_meas_deg        the measured ramp angle;  actuator/phi_cmd_deg  the command computed from
//                                this sample (played by the actuator over the next set)
//   control/x_des_in, control/x_meas_in (the controller's LE estimate, NaN when it has none),
//   control/flags (control::CommandFlag bits), control/le_flags (the estimator's LeFlag bits),
//   control/residual_x_in, control/residual_phi_deg (the observers' measurement − output, Tables 6.4–6.6),
//   control/u_i (the integral state, u_NL units); NaN where the controller has none
//   loop/flags (hal::LoopFlag bits), loop/wake_latency_s, loop/exec_s (the sample's set, loop clock)
//   truth/... (simulated runs): x_le_in, p_bp_psia, p0_psia, mdot_bleed_kg_s, formed, unstarted (int32),
//   truth/p_station_psia [n × 14]; actuator/phi_deg (the ramp's true angle)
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
#include <string>
#include <utility>
#include <vector>

#include "hal/run_loop.hpp"

namespace stc::hal {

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
