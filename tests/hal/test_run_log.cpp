// The run log: rows written through the writer thread come back exactly (H5Reader), in chunks of the
// configured size, deflate-compressed, with the creation and finishing attributes; the same rows give the
// same bytes; a log is readable (SWMR) before it is finished.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "hal/h5_reader.hpp"
#include "hal/run_log.hpp"

namespace stc::hal {
namespace {

std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("stc_test_runlog_" + name)).string();
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Writes `n` rows whose every value is a function of the row index.
void write_rows(RunLog& log, std::size_t n, bool truth) {
  Reading rd;
  Truth tr;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = static_cast<double>(k);
    for (std::size_t c = 0; c < kChannels; ++c) {
      rd.volts[c] = x + 0.01 * static_cast<double>(c);
      rd.counts[c] = static_cast<std::int32_t>(1000 * k + c);
    }
    rd.sample.t_s = 1e-3 * x;
    for (std::size_t i = 0; i < control::kStations; ++i) rd.sample.p_psia[i] = 3.0 + x + 0.1 * static_cast<double>(i);
    rd.sample.p0_psia = 23.0 + x;
    rd.sample.t0_R = 520.0;
    rd.sample.phi_meas_deg = 0.5 * x;
    tr.x_le_in = 24.0 - 0.01 * x;
    tr.formed = k % 2;
    tr.unstarted = k == 5;
    TickRecord r;
    r.k = k;
    r.reading = &rd;
    r.truth = truth ? &tr : nullptr;
    r.command.phi_cmd_deg = 17.0 + x;
    r.command.flags = static_cast<std::uint32_t>(k % 3);
    r.estimates.x_meas_in = 12.0 + x;
    r.x_des_in = 15.0;
    r.loop_flags = k % 7 == 0 ? static_cast<std::uint32_t>(kLoopSetStart) : 0u;
    log.append(r);
  }
}

TEST(RunLog, RowsComeBackExactlyWithAttributes) {
  const std::string p = tmp("rows.h5");
  RunLogConfig c;
  c.path = p;
  c.chunk_rows = 7;
  c.buffers = 2;  // the loop waits for the writer now and then: rows must still arrive in order
  c.attributes.add("scenario", std::string("name: x\nduration_s: 1\n"));
  c.attributes.add("seed", 42.0);
  {
    RunLog log(c);
    write_rows(log, 23, true);  // three full chunks and a partial one
    Attributes fin;
    fin.add("samples", 23.0);
    fin.add("stop_reason", std::string("completed"));
    log.finish(fin);
    EXPECT_EQ(log.rows(), 23u);
  }
  H5Reader r(p);
  const auto t = r.read_vector("time_s");
  ASSERT_EQ(t.size(), 23u);
  const H5Table v = r.read("readings/volts");
  ASSERT_EQ(v.columns, 17u);
  const H5Table counts = r.read("readings/counts");
  const auto cmd = r.read_vector("actuator/phi_cmd_deg");
  const auto formed = r.read_vector("truth/formed");
  const auto flags = r.read_vector("loop/flags");
  for (std::size_t k = 0; k < 23; ++k) {
    EXPECT_EQ(t[k], 1e-3 * static_cast<double>(k));
    EXPECT_EQ(v.at(k, 16), static_cast<double>(k) + 0.16);
    EXPECT_EQ(counts.at(k, 3), 1000.0 * static_cast<double>(k) + 3);
    EXPECT_EQ(cmd[k], 17.0 + static_cast<double>(k));
    EXPECT_EQ(formed[k], static_cast<double>(k % 2));
    EXPECT_EQ(flags[k], k % 7 == 0 ? 16.0 : 0.0);
  }
  EXPECT_EQ(r.read("sample/p_psia").at(22, 13), 3.0 + 22 + 0.1 * 13);
  EXPECT_EQ(r.read_vector("truth/unstarted")[5], 1.0);
  EXPECT_EQ(r.attribute_string("scenario"), "name: x\nduration_s: 1\n");
  EXPECT_EQ(r.attribute_number("seed"), 42.0);
  EXPECT_EQ(r.attribute_number("samples"), 23.0);
  EXPECT_EQ(r.attribute_string("stop_reason"), "completed");

  // Chunked 7 rows × the row width, deflate.
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "readings/volts", H5P_DEFAULT);
  const hid_t pl = H5Dget_create_plist(d);
  hsize_t chunk[2] = {0, 0};
  EXPECT_EQ(H5Pget_layout(pl), H5D_CHUNKED);
  H5Pget_chunk(pl, 2, chunk);
  EXPECT_EQ(chunk[0], 7u);
  EXPECT_EQ(chunk[1], 17u);
  EXPECT_GT(H5Pget_nfilters(pl), 0);
  unsigned flags_out = 0, cd[4];
  size_t ncd = 4;
  EXPECT_EQ(H5Pget_filter2(pl, 0, &flags_out, &ncd, cd, 0, nullptr, nullptr), H5Z_FILTER_DEFLATE);
  H5Pclose(pl);
  H5Dclose(d);
  H5Fclose(f);
  std::filesystem::remove(p);
}

TEST(RunLog, SameRowsSameBytes) {
  RunLogConfig c;
  c.chunk_rows = 10;
  c.attributes.add("scenario", std::string("same"));
  for (const char* n : {"a.h5", "b.h5"}) {
    c.path = tmp(n);
    RunLog log(c);
    write_rows(log, 95, true);
    Attributes fin;
    fin.add("samples", 95.0);
    log.finish(fin);
  }
  const std::string a = bytes(tmp("a.h5")), b = bytes(tmp("b.h5"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two logs of the same rows differ";
  std::filesystem::remove(tmp("a.h5"));
  std::filesystem::remove(tmp("b.h5"));
}

TEST(RunLog, WithoutTruthThereIsNoTruthGroup) {
  RunLogConfig c;
  c.path = tmp("notruth.h5");
  c.truth = false;
  {
    RunLog log(c);
    write_rows(log, 3, false);
  }  // the destructor finishes
  H5Reader r(c.path);
  EXPECT_TRUE(r.has("time_s"));
  EXPECT_FALSE(r.has("truth/x_le_in"));
  EXPECT_EQ(r.read_vector("control/x_meas_in")[2], 14.0);
  std::filesystem::remove(c.path);
}

TEST(RunLog, AnUnwritableFolderIsAClearError) {
  RunLogConfig c;
  c.path = "/nonexistent_dir_stc/run.h5";
  try {
    RunLog log(c);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_stc/run.h5"), std::string::npos);
  }
}

}  // namespace
}  // namespace stc::hal
