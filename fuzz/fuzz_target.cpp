// A libFuzzer target: compiled once per reader with STC_FUZZ_TARGET naming its feed (fuzz/CMakeLists.txt), so
// every target is the same loop — the input to the reader, only a return or an InputError accepted.
#include <cstddef>
#include <cstdint>

#include "fuzz/feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const stc::fuzz::Feed feed = stc::fuzz::feed_named(STC_FUZZ_TARGET);
  stc::fuzz::expect_clean(STC_FUZZ_TARGET, [&] { feed(data, size); });
  return 0;
}
