#pragma once
// A bounded single-producer single-consumer ring of trivially copyable values, lock-free: one thread pushes, one
// thread pops, and neither ever waits, allocates or calls the system. A push into a full ring is refused (and
// counted by the caller), never blocking: the producer is a fixed-rate loop that must not be held up by a slow
// reader. Head and tail sit on their own cache lines so that the two threads do not share one.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

namespace stc {

template <class T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "values are copied between threads byte for byte");

 public:
  /// Producer only. False when the ring is full (the value is dropped).
  bool push(const T& v) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= Capacity) return false;
    slots_[head & (Capacity - 1)] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  /// Consumer only. False when the ring is empty.
  bool pop(T& v) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    v = slots_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  static constexpr std::size_t kLine = 64;
  alignas(kLine) std::atomic<std::uint64_t> head_{0};
  alignas(kLine) std::atomic<std::uint64_t> tail_{0};
  alignas(kLine) std::array<T, Capacity> slots_{};
};

}  // namespace stc
