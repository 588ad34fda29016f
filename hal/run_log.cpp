// The run log's writer (hal/run_log.hpp holds the layout and the storage contract): the column table, in the order
// append() fills it, truth last; chunk buffers passed between the loop and one writer thread (the loop waits only when
// no buffer is free, counted as a stall); a write failure on that thread is reported at finish().
#include "hal/run_log.hpp"

#include "hal/h5_failure.hpp"

#include <hdf5.h>

#include <cerrno>

#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace stc::hal {
namespace {

using Kind = LogColumn::Kind;
using Column = LogColumn;

// The order of the columns is the order append() fills them (see fill()); the truth columns come last.
constexpr Column kColumns[] = {
    {"time_s", Kind::f64, 1, false, "the sample instant, s (the plant's clock, or the device's)"},
    {"readings/volts", Kind::f64, kChannels, false, "the channels as read: stations 1-14, P0, T0, phi_meas (the rig's channel map)"},
    {"readings/counts", Kind::i32, kChannels, false, "their ADC codes (INT32_MIN: no sample)"},
    {"sample/p_psia", Kind::f64, control::kStations, false, "the stations' pressures, psia, as the controller saw them (the volts through the calibration)"},
    {"sample/p0_psia", Kind::f64, 1, false, "the stagnation pressure, psia"},
    {"sample/t0_R", Kind::f64, 1, false, "the stagnation temperature, deg R"},
    {"actuator/phi_meas_deg", Kind::f64, 1, false, "the measured ramp angle, deg"},
    {"actuator/phi_cmd_deg", Kind::f64, 1, false, "the command computed from this sample, deg (played by the actuator over the next set)"},
    {"control/x_des_in", Kind::f64, 1, false, "the set point x_Des, in"},
    {"control/x_meas_in", Kind::f64, 1, false, "the controller's LE estimate, in (NaN when it has none)"},
    {"control/flags", Kind::i32, 1, false, "command flags: 1 clipped to the controller's range, 2 the safe command, 4 the LE estimate held"},
    {"control/le_flags", Kind::i32, 1, false, "the LE estimator's flags (docs/formats/run-log.md), in every mode"},
    {"loop/flags", Kind::i32, 1, false, "1 overrun, 2 late wake, 4 skipped (read during catch-up), 8 I/O error, 16 first of a set, 32 its write failed"},
    {"loop/wake_latency_s", Kind::f64, 1, false, "the sample's set: its wake after the deadline, s (loop clock)"},
    {"loop/exec_s", Kind::f64, 1, false, "the sample's set: wake to the end of its write, s (loop clock)"},
    {"control/residual_x_in", Kind::f64, 1, false, "the shock-train observer's measurement - output, in (Tables 6.4-6.6); NaN without one"},
    {"control/residual_phi_deg", Kind::f64, 1, false, "the ramp observer's measurement - output, deg; NaN without one"},
    {"control/u_i", Kind::f64, 1, false, "the integral state, u_NL units; NaN without one"},
    {"loop/exec_cpu_s", Kind::f64, 1, false, "the set's CPU time on the loop's thread, s (0 on the virtual clock, which keeps its logs byte-identical)"},
    {"control/stack_flags", Kind::i32, 1, false, "the control stack's flags (docs/formats/run-log.md); 0 outside stack mode"},
    {"control/x_ref_in", Kind::f64, 1, false, "the reference the stack tracked: x_Des, or the constraint layer's safe point, in; NaN outside stack mode"},
    {"truth/x_le_in", Kind::f64, 1, true, "simulated runs: the true leading edge, in"},
    {"truth/p_bp_psia", Kind::f64, 1, true, "the true back pressure at the P_BP port, psia"},
    {"truth/p0_psia", Kind::f64, 1, true, "the true stagnation pressure, psia"},
    {"truth/mdot_bleed_kg_s", Kind::f64, 1, true, "the mass flow out of the opened tap (Disturbance I), kg/s"},
    {"truth/formed", Kind::i32, 1, true, "1 while a shock train is formed in the duct"},
    {"truth/unstarted", Kind::i32, 1, true, "1 while the duct is unstarted"},
    {"truth/p_station_psia", Kind::f64, control::kStations, true, "the true wall pressure at the stations, psia"},
    {"actuator/phi_deg", Kind::f64, 1, true, "the ramp's true angle, deg"},
};
constexpr std::size_t kNumColumns = sizeof(kColumns) / sizeof(kColumns[0]);
/// The first truth column: the ones before it are written by every backend.
constexpr std::size_t first_truth() {
  std::size_t i = 0;
  while (i < kNumColumns && !kColumns[i].truth) ++i;
  return i;
}
constexpr std::size_t kFirstTruth = first_truth();
static_assert([] {
  for (std::size_t i = kFirstTruth; i < kNumColumns; ++i)
    if (!kColumns[i].truth) return false;
  return true;
}(), "the truth columns come last");

/// One chunk of rows, column by column (each column's values row-major).
struct Chunk {
  std::vector<std::vector<double>> f64;
  std::vector<std::vector<std::int32_t>> i32;
  std::size_t rows = 0;
  Chunk(std::size_t chunk_rows) : f64(kNumColumns), i32(kNumColumns) {
    for (std::size_t c = 0; c < kNumColumns; ++c) {
      if (kColumns[c].kind == Kind::f64)
        f64[c].resize(chunk_rows * kColumns[c].width);
      else
        i32[c].resize(chunk_rows * kColumns[c].width);
    }
  }
};

[[noreturn]] void h5fail(const std::string& path, const std::string& what) {
  note_hdf5_write_failure();  // the file may be open in a state HDF5 cannot close
  throw std::runtime_error("run log '" + path + "': " + what);
}

struct Plist {
  hid_t id;
  explicit Plist(hid_t cls) : id(H5Pcreate(cls)) {}
  ~Plist() { H5Pclose(id); }
};

/// Writes the attributes onto the file's root; false when HDF5 refused one.
bool write_attributes(hid_t file, const Attributes& a) {
  bool ok = true;
  auto put = [&](const std::string& k, hid_t type, const void* value) {
    const hid_t space = H5Screate(H5S_SCALAR);
    if (H5Aexists(file, k.c_str()) > 0) H5Adelete(file, k.c_str());
    const hid_t at = H5Acreate2(file, k.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    ok = ok && at >= 0 && H5Awrite(at, type, value) >= 0;
    if (at >= 0) H5Aclose(at);
    H5Sclose(space);
  };
  for (const auto& [k, v] : a.text) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, v.empty() ? 1 : v.size());
    const std::string s = v.empty() ? std::string(" ") : v;
    put(k, type, s.data());
    H5Tclose(type);
  }
  for (const auto& [k, v] : a.number) put(k, H5T_NATIVE_DOUBLE, &v);
  return ok;
}

}  // namespace

std::span<const LogColumn> run_log_columns() { return kColumns; }

struct RunLog::Impl {
  RunLogConfig cfg;
  std::size_t ncols = 0;  // columns written (truth ones only with cfg.truth)
  hid_t file = -1;
  std::vector<hid_t> ds;
  hsize_t written = 0;  // rows on disk

  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::unique_ptr<Chunk>> full, free;
  std::unique_ptr<Chunk> current;
  bool done = false;
  std::uint64_t stalls = 0;
  std::thread writer;
  bool finished = false;
  std::string error;  // a write failure in the writer thread, reported at finish()

  explicit Impl(const RunLogConfig& config) : cfg(config) {
    if (cfg.chunk_rows < 1 || cfg.chunk_rows > 100000) h5fail(cfg.path, "chunk_rows must be 1-100000");
    ncols = cfg.truth ? kNumColumns : kFirstTruth;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by return codes, here
    Plist fapl(H5P_FILE_ACCESS), fcpl(H5P_FILE_CREATE), gcpl(H5P_GROUP_CREATE), lcpl(H5P_LINK_CREATE);
    H5Pset_libver_bounds(fapl.id, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);  // SWMR needs the 1.10 format
    H5Pset_obj_track_times(fcpl.id, false);  // no timestamps anywhere: the same run, the same bytes
    H5Pset_obj_track_times(gcpl.id, false);
    H5Pset_create_intermediate_group(lcpl.id, 1);
    file = H5Fcreate(cfg.path.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id);
    if (file < 0) h5fail(cfg.path, "cannot create the file (does its folder exist and is it writable?)");
    if (!write_attributes(file, cfg.attributes)) h5fail(cfg.path, "cannot write the creation attributes");
    for (std::size_t c = 0; c < ncols; ++c) {
      const Column& col = kColumns[c];
      const std::string name = col.name;
      const auto slash = name.rfind('/');
      if (slash != std::string::npos) {
        const std::string group = name.substr(0, slash);
        if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0) {
          const hid_t g = H5Gcreate2(file, group.c_str(), lcpl.id, gcpl.id, H5P_DEFAULT);
          if (g < 0) h5fail(cfg.path, "cannot create group " + group);
          H5Gclose(g);
        }
      }
      const int rank = col.width > 1 ? 2 : 1;
      const hsize_t dims[2] = {0, col.width}, maxdims[2] = {H5S_UNLIMITED, col.width};
      const hsize_t chunk[2] = {cfg.chunk_rows, col.width};
      const hid_t space = H5Screate_simple(rank, dims, maxdims);
      Plist dcpl(H5P_DATASET_CREATE);
      H5Pset_chunk(dcpl.id, rank, chunk);
      if (cfg.deflate_level > 0) H5Pset_deflate(dcpl.id, static_cast<unsigned>(cfg.deflate_level));
      H5Pset_obj_track_times(dcpl.id, false);
      const hid_t type = col.kind == Kind::f64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
      const hid_t d = H5Dcreate2(file, col.name, type, space, lcpl.id, dcpl.id, H5P_DEFAULT);
      H5Sclose(space);
      if (d < 0) h5fail(cfg.path, std::string("cannot create dataset ") + col.name);
      ds.push_back(d);
    }
    if (H5Fstart_swmr_write(file) < 0) h5fail(cfg.path, "cannot start SWMR writing");
    for (std::size_t b = 0; b < std::max<std::size_t>(cfg.buffers, 2); ++b)
      free.push_back(std::make_unique<Chunk>(cfg.chunk_rows));
    current = std::move(free.front());
    free.pop_front();
    writer = std::thread([this] { write_loop(); });
  }

  void write_chunk(const Chunk& ch) {
    if (ch.rows == 0 || !error.empty()) return;
    const hsize_t m = ch.rows;
    for (std::size_t c = 0; c < ncols; ++c) {
      const Column& col = kColumns[c];
      const int rank = col.width > 1 ? 2 : 1;
      const hsize_t ext[2] = {written + m, col.width};
      bool ok = H5Dset_extent(ds[c], ext) >= 0;
      const hid_t fspace = H5Dget_space(ds[c]);
      const hsize_t start[2] = {written, 0}, count[2] = {m, col.width};
      ok = ok && H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr) >= 0;
      const hid_t mspace = H5Screate_simple(rank, count, nullptr);
      const void* buf = col.kind == Kind::f64 ? static_cast<const void*>(ch.f64[c].data())
                                              : static_cast<const void*>(ch.i32[c].data());
      ok = ok && H5Dwrite(ds[c], col.kind == Kind::f64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32, mspace, fspace,
                          H5P_DEFAULT, buf) >= 0;
      H5Sclose(mspace);
      H5Sclose(fspace);
      if (!ok) return fail(std::string("cannot write ") + col.name);
    }
    if (H5Fflush(file, H5F_SCOPE_LOCAL) < 0) return fail("cannot flush");  // SWMR readers see the rows now
    written += m;
  }

  /// The first write failure ends the writing (later chunks are dropped: the disk that refused one refuses the
  /// next) and is reported at finish(), with the rows the file holds.
  void fail(const std::string& what) {
    const int e = errno;
    note_hdf5_write_failure();
    error = what + " from row " + std::to_string(written) + (e ? std::string(" (") + std::strerror(e) + ")" : "") +
            "; the file holds the rows before it, readable as a killed run's";
  }

  void write_loop() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // this thread's HDF5 errors too are reported by return codes
    std::unique_lock<std::mutex> lock(mu);
    while (true) {
      cv.wait(lock, [this] { return done || !full.empty(); });
      if (full.empty() && done) break;
      std::unique_ptr<Chunk> ch = std::move(full.front());
      full.pop_front();
      lock.unlock();
      write_chunk(*ch);
      ch->rows = 0;
      lock.lock();
      free.push_back(std::move(ch));
      cv.notify_all();
    }
  }

  void hand_off() noexcept {
    std::unique_lock<std::mutex> lock(mu);
    full.push_back(std::move(current));
    cv.notify_all();
    if (free.empty()) {
      ++stalls;
      cv.wait(lock, [this] { return !free.empty(); });
    }
    current = std::move(free.front());
    free.pop_front();
  }

  static_assert(kFirstTruth == 21, "fill() writes columns 0-20, then the truth from 21: keep it in step with kColumns");
  void fill(const TickRecord& r) noexcept {
    Chunk& ch = *current;
    const std::size_t i = ch.rows;
    auto put = [&](std::size_t c, double v) { ch.f64[c][i] = v; };
    auto puti = [&](std::size_t c, std::int32_t v) { ch.i32[c][i] = v; };
    const Reading& rd = *r.reading;
    put(0, rd.sample.t_s);
    std::memcpy(&ch.f64[1][i * kChannels], rd.volts.data(), sizeof(double) * kChannels);
    std::memcpy(&ch.i32[2][i * kChannels], rd.counts.data(), sizeof(std::int32_t) * kChannels);
    std::memcpy(&ch.f64[3][i * control::kStations], rd.sample.p_psia.data(), sizeof(double) * control::kStations);
    put(4, rd.sample.p0_psia);
    put(5, rd.sample.t0_R);
    put(6, rd.sample.phi_meas_deg);
    put(7, r.command.phi_cmd_deg);
    put(8, r.x_des_in);
    put(9, r.estimates.x_meas_in);
    puti(10, static_cast<std::int32_t>(r.command.flags));
    puti(11, static_cast<std::int32_t>(r.estimates.le_flags));
    puti(12, static_cast<std::int32_t>(r.loop_flags));
    put(13, r.wake_latency_s);
    put(14, r.exec_s);
    put(15, r.estimates.residual_x_in);
    put(16, r.estimates.residual_phi_deg);
    put(17, r.estimates.u_i);
    put(18, r.exec_cpu_s);
    puti(19, static_cast<std::int32_t>(r.estimates.stack_flags));
    put(20, r.estimates.x_ref_in);
    if (ncols > kFirstTruth) {
      static const Truth none{};
      const Truth& t = r.truth ? *r.truth : none;
      put(21, t.x_le_in);
      put(22, t.p_bp_psia);
      put(23, t.p0_psia);
      put(24, t.mdot_bleed_kg_s);
      puti(25, t.formed ? 1 : 0);
      puti(26, t.unstarted ? 1 : 0);
      std::memcpy(&ch.f64[27][i * control::kStations], t.p_station_psia.data(), sizeof(double) * control::kStations);
      put(28, t.phi_deg);
    }
    if (++ch.rows == cfg.chunk_rows) hand_off();
  }

  void finish(const Attributes& a) {
    if (finished) return;
    finished = true;
    {
      std::unique_lock<std::mutex> lock(mu);
      if (current && current->rows) full.push_back(std::move(current));
      done = true;
      cv.notify_all();
    }
    writer.join();
    // HDF5 cannot close a file whose writes failed (it crashes trying): such a file is left to the process's end.
    if (!error.empty()) h5fail(cfg.path, error);
    for (hid_t d : ds) H5Dclose(d);
    ds.clear();
    const bool closed = H5Fclose(file) >= 0;
    file = -1;
    if (!closed) {
      note_hdf5_write_failure();
      h5fail(cfg.path, std::string("cannot close the file") + (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
    }
    // Reopen without SWMR to add the finishing attributes.
    Plist fapl(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl.id, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    const hid_t f = H5Fopen(cfg.path.c_str(), H5F_ACC_RDWR, fapl.id);
    if (f < 0) h5fail(cfg.path, "cannot reopen to finish");
    const bool written_ok = write_attributes(f, a);
    if (H5Fclose(f) < 0 || !written_ok) h5fail(cfg.path, "cannot write the finishing attributes");
  }
};

RunLog::RunLog(const RunLogConfig& config) : cfg_(config), impl_(std::make_unique<Impl>(config)) {}

RunLog::~RunLog() {
  try {
    if (impl_) impl_->finish({});
  } catch (...) {
  }
}

void RunLog::append(const TickRecord& r) noexcept {
  impl_->fill(r);
  ++rows_;
}

void RunLog::finish(const Attributes& attributes) { impl_->finish(attributes); }

std::uint64_t RunLog::stalls() const noexcept { return impl_->stalls; }

}  // namespace stc::hal
