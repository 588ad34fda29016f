// The run-log reader returns exactly what the writer wrote, and names the file and object when it cannot.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "hal/h5_reader.hpp"
#include "hal/h5_writer.hpp"

namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("stc_test_" + name)).string();
}

TEST(H5Reader, RoundTripsWhatTheWriterWrote) {
  const std::string path = temp_file("roundtrip.h5");
  {
    stc::hal::H5Writer w(path);
    w.write("time_s", std::vector<double>{0.0, 0.001, 0.002});
    w.write("truth/p_station_psia", std::vector<double>{1, 2, 3, 4, 5, 6}, 3);
    w.write("readings/counts", std::vector<std::int32_t>{-5, 7});
    w.attribute("seed", 42.0);
    w.attribute("ramp_program", std::string("0:17,1:19"));
  }
  const stc::hal::H5Reader r(path);
  EXPECT_TRUE(r.has("time_s"));
  EXPECT_TRUE(r.has("truth/p_station_psia"));
  EXPECT_FALSE(r.has("truth"));  // a group, not a dataset
  EXPECT_FALSE(r.has("nothing/here"));
  EXPECT_EQ(r.read_vector("time_s"), (std::vector<double>{0.0, 0.001, 0.002}));
  const auto t = r.read("truth/p_station_psia");
  EXPECT_EQ(t.rows, 2u);
  EXPECT_EQ(t.columns, 3u);
  EXPECT_EQ(t.at(1, 2), 6.0);
  EXPECT_EQ(r.read_column("truth/p_station_psia", 1), (std::vector<double>{2, 5}));
  EXPECT_EQ(r.read_vector("readings/counts"), (std::vector<double>{-5, 7}));
  EXPECT_EQ(r.attribute_number("seed"), 42.0);
  EXPECT_EQ(r.attribute_string("ramp_program"), "0:17,1:19");
  std::filesystem::remove(path);
}

TEST(H5Reader, MissingThingsAreInputErrorsNamingThem) {
  const std::string path = temp_file("missing.h5");
  { stc::hal::H5Writer w(path); w.write("a/x", std::vector<double>{1, 2, 3, 4}, 2); }
  const stc::hal::H5Reader r(path);
  try {
    (void)r.read_vector("truth/x_le_in");
    FAIL();
  } catch (const stc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truth/x_le_in"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)r.read_vector("a/x"), stc::InputError);  // two columns
  EXPECT_THROW((void)r.read_column("a/x", 2), stc::InputError);
  EXPECT_THROW((void)r.attribute_number("seed"), stc::InputError);
  EXPECT_THROW(stc::hal::H5Reader(temp_file("does_not_exist.h5")), stc::InputError);
  std::filesystem::remove(path);
}

}  // namespace
