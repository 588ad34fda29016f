// ParsedFileCache (scenarios/parsed_file_cache.hpp): a file is parsed once while its bytes stay the same, again
// after an edit, and a failed parse is not remembered.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "scenarios/parsed_file_cache.hpp"

namespace stc::scenario {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

class ParsedFileCacheTest : public ::testing::Test {
 protected:
  fs::path file = fs::temp_directory_path() / ("stc_cache_" + std::to_string(::getpid()) + ".txt");
  int parses = 0;
  ParsedFileCache<std::string> cache;
  std::string get() {
    return cache.get(file.string(), "file", [&](const std::string& p) {
      ++parses;
      std::ifstream in(p);
      std::string line;
      std::getline(in, line);
      if (line == "bad") throw std::runtime_error("cannot parse");
      return line;
    });
  }
  void TearDown() override { fs::remove(file); }
};

TEST_F(ParsedFileCacheTest, ParsesOnceWhileTheBytesStayTheSame) {
  write(file, "one\n");
  EXPECT_EQ(get(), "one");
  EXPECT_EQ(get(), "one");
  EXPECT_EQ(parses, 1);
}

TEST_F(ParsedFileCacheTest, AnEditedFileIsParsedAgain) {
  write(file, "one\n");
  EXPECT_EQ(get(), "one");
  write(file, "two\n");  // same size class, other bytes
  EXPECT_EQ(get(), "two");
  EXPECT_EQ(parses, 2);
}

TEST_F(ParsedFileCacheTest, AFailedParseIsRaisedEachTime) {
  write(file, "bad\n");
  EXPECT_THROW(get(), std::runtime_error);
  EXPECT_THROW(get(), std::runtime_error);
  EXPECT_EQ(parses, 2);
  write(file, "good\n");
  EXPECT_EQ(get(), "good");
}

TEST_F(ParsedFileCacheTest, AMissingFileIsAnInputErrorNamingTheParameter) {
  try {
    get();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "file");
  }
  EXPECT_EQ(parses, 0);
}

}  // namespace
}  // namespace stc::scenario
