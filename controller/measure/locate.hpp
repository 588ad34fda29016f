#pragma once
// The pure location rules of Ch IV / App B / App H, on one sample's per-station values. The estimators feed
// them; the tests check them with hand-computed numbers. All take the active stations (used and not failed),
// in upstream-to-downstream order, so a failed station is skipped: its neighbours are interpolated between,
// its value never enters.
#include <array>
#include <cstddef>
#include <cstdint>

#include "controller/measure/measure_config.hpp"
#include "controller/measure/sample.hpp"

namespace stc::control {

/// What a location carries besides x: the flag bits of LeEstimator::flags().
enum LeFlag : std::uint32_t {
  kLeOk = 0,
  kLeStationExcluded = 1u << 0,  ///< a used station was failed (or had no tare / a short window) and was skipped
  kLeNoCrossing = 1u << 1,       ///< edge rule: no station reached the level (EdgeRule::no_crossing_in)
  kLeFirstStation = 1u << 2,     ///< edge rule: the first active station already did (at_first_station_in)
  kLeLastStation = 1u << 3,      ///< σ: the maximum is at the last active station (App H.3: 24)
  kLeHeld = 1u << 4,             ///< σ assumption 3, or no estimate possible: the previous value is repeated
  kLeWarmingUp = 1u << 5,        ///< a window (σ, PSD) is not yet full for enough stations
  kLeTooFewStations = 1u << 6,   ///< fewer than 2 active stations (1 input for the polynomials): value held
  kLeProjected = 1u << 7,        ///< σ: the projection of Eq 4.10–4.12 was used
  kLeCapped = 1u << 8,           ///< σ: the projection was capped at x2 (App H.3's min)
  kLeOutsideArray = 1u << 9,     ///< template: the fitted LE lies outside the used stations (upstream of the first)
  kLeNoTrain = 1u << 10,         ///< template: the ramp is below the template's formation angle, no train formed
};

/// Where the LE is, as a state rather than a number: inside the used stations' span, upstream of the first
/// used station (towards the nozzle, the unstart side), downstream of the last (no station sees it), or no
/// shock train at all (the tare, a ramp below formation).
enum class LeState : std::uint8_t { in_array, upstream, beyond, no_train };
const char* to_string(LeState s) noexcept;

struct Located {
  double x_in;
  std::uint32_t flags;
};

/// App B / H.1–H.2: the first active station whose value is ≥ `level`; none → edges.no_crossing_in, the first
/// active one → edges.at_first_station_in, else linear interpolation (interp1) between it and the active station
/// before it. `n` ≥ 1 stations, indices into `v` and `x_in`.
Located first_crossing(const std::array<double, kStations>& v, const std::array<double, kStations>& x_in,
                       const std::array<std::size_t, kStations>& active, std::size_t n, double level,
                       const EdgeRule& edges);

/// The σ rule of App H.3 on normalised standard deviations s (s = σ_i / σ_ref). `prev_x1`/`prev_x2` carry the
/// (x1, x2) pair between samples (assumption 3 holds their midpoint); NaN before the first. n ≥ 2.
struct SigmaState {
  double x1_in;
  double x2_in;
};
Located sigma_locate(const std::array<double, kStations>& s, const std::array<double, kStations>& x_in,
                     const std::array<std::size_t, kStations>& active, std::size_t n, const SigmaParams& p,
                     const EdgeRule& edges, SigmaState& state);

/// The PSD rule (Eq 4.13–4.15, H.4): stations with Ψ ≥ split are "downstream", the rest "upstream"; no
/// downstream station → no_crossing_in, no upstream one → at_first_station_in (as App H.4's comments have it;
/// its code swaps the two), else the first crossing of mean(Ψ_up) + ξ (max(Ψ_down) − mean(Ψ_up)). n ≥ 2.
Located psd_locate(const std::array<double, kStations>& psi, const std::array<double, kStations>& x_in,
                   const std::array<std::size_t, kStations>& active, std::size_t n, double split, double xi,
                   const EdgeRule& edges);

}  // namespace stc::control
