#pragma once
// A backend's description of its last failure, kept in a fixed buffer: it is set on the real-time path (a
// solver's exception text, a driver's error string), where nothing may allocate, and read by the loop after
// the run to name what failed. Longer texts are cut at the capacity.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace stc::hal {

class FaultText {
 public:
  static constexpr std::size_t kCapacity = 255;
  void set(std::string_view text) noexcept {
    n_ = std::min(text.size(), kCapacity);
    std::copy_n(text.data(), n_, buf_.data());
  }
  /// `a` then `b` (a prefix naming the call, then the library's own words).
  void set(std::string_view a, std::string_view b) noexcept {
    set(a);
    const std::size_t m = std::min(b.size(), kCapacity - n_);
    std::copy_n(b.data(), m, buf_.data() + n_);
    n_ += m;
  }
  void clear() noexcept { n_ = 0; }
  std::string_view view() const noexcept { return {buf_.data(), n_}; }

 private:
  std::array<char, kCapacity> buf_{};
  std::size_t n_ = 0;
};

}  // namespace stc::hal
