#pragma once
// Seeds of a run's random streams. A run has one 64-bit scenario seed; every stochastic process draws from its
// own generator, seeded from (scenario seed, stream id) by a counter-based mix, so that
//  - streams are independent (SplitMix64's output function is a bijective 64-bit avalanche: neighbouring ids
//    give unrelated seeds), and
//  - a stream's values do not depend on which other streams exist or how much they were used (adding a new
//    disturbance does not shift the throat noise of an old scenario).
// Campaigns derive per-run scenario seeds the same way: derive_seed(campaign_seed, run_index).
#include <cstdint>

namespace stc::sim {

/// SplitMix64's increment (2⁶⁴/φ, odd).
inline constexpr std::uint64_t kSplitMix64Gamma = 0x9E3779B97F4A7C15ULL;

/// SplitMix64's output function (Steele, Lea & Flood, OOPSLA 2014; Vigna's reference splitmix64.c):
/// the output for generator state z. splitmix64_mix(k · gamma) is the k-th output of the generator seeded 0.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// One step of SplitMix64 from state x: the generator's output for state x + gamma. Every counter-based draw
/// of stc (the streams' seeds here, the campaigns' runs, the reduced plant's normal table) mixes with this one.
constexpr std::uint64_t splitmix64(std::uint64_t x) { return splitmix64_mix(x + kSplitMix64Gamma); }

/// A uniform deviate in (0, 1) from 64 random bits: their top 53, shifted by half an ulp so that log() never
/// sees 0.
constexpr double unit_open_interval(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

/// The seed of stream `stream_id` in a run seeded `scenario_seed`: output number stream_id + 1 of a SplitMix64
/// generator whose starting state is mix(scenario_seed). Hashing the scenario seed first keeps
/// (s, id) and (s + gamma, id − 1) from colliding, which plain SplitMix64 counters would do.
constexpr std::uint64_t derive_seed(std::uint64_t scenario_seed, std::uint64_t stream_id) {
  return splitmix64_mix(splitmix64_mix(scenario_seed) + kSplitMix64Gamma * (stream_id + 1));
}

/// Stream ids of the plant's processes. Never renumber one: a scenario's seed must keep its meaning.
namespace stream {
inline constexpr std::uint64_t kThroatArea = 1;   ///< n_A, the throat-area noise (docs/physics.md §6)
inline constexpr std::uint64_t kP0Regulator = 2;  ///< the P0 regulator noise
inline constexpr std::uint64_t kTransducers = 3;  ///< the transducer chain (it derives its own sub-streams)
}  // namespace stream

}  // namespace stc::sim
