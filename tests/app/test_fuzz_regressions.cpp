// The fuzzers' findings as regression tests (docs/fuzzing.md): every input under tests/data/fuzz_regressions/
// TARGET/ is fed again to its reader through the fuzz targets' own feeds (fuzz/feed.hpp), in this ordinary
// build, and must give what its NAME.expect beside it says: `accept`, or a substring of the InputError's
// message. And every committed seed of fuzz/corpus/TARGET/ is a valid input, accepted whole (the fuzzers start
// from the readers' deep paths, not from their first refusal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/feed.hpp"

namespace stc::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The inputs of a folder, sorted, without the .expect files.
std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() != ".expect") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// "" when the feed accepted the input, else the InputError's message; any other exception fails the test.
std::string outcome(const std::string& target, const fs::path& input) {
  const std::vector<std::uint8_t> b = bytes_of(input);
  try {
    feed_named(target)(b.data(), b.size());
    return "";
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << input << ": not an InputError: " << e.what();
    return "";
  }
}

TEST(FuzzRegressions, EveryFindingGivesItsExpectedOutcome) {
  std::size_t n = 0;
  for (const std::string& target : feed_names())
    for (const fs::path& input : inputs_in(fs::path(STC_SOURCE_DIR) / "tests/data/fuzz_regressions" / target)) {
      std::ifstream ex(input.string() + ".expect");
      std::string expected;
      ASSERT_TRUE(std::getline(ex, expected)) << input << ": no " << input.filename().string() << ".expect beside it";
      const std::string got = outcome(target, input);
      if (expected == "accept") EXPECT_EQ(got, "") << input;
      else EXPECT_NE(got.find(expected), std::string::npos) << input << ": expected '" << expected << "' in '" << got << "'";
      ++n;
    }
  EXPECT_GT(n, 0u);
}

TEST(FuzzSeeds, EveryCommittedSeedIsAValidInput) {
  for (const std::string& target : feed_names()) {
    const auto seeds = inputs_in(fs::path(STC_SOURCE_DIR) / "fuzz/corpus" / target);
    EXPECT_FALSE(seeds.empty()) << target;
    for (const fs::path& seed : seeds) EXPECT_EQ(outcome(target, seed), "") << seed;
  }
}

}  // namespace
}  // namespace stc::fuzz
