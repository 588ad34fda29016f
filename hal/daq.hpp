#pragma once
// The DAQ seam of the loop (docs/design.md, "The HAL and the loop"). A backend delivers one Reading per sample —
// the raw volts and ADC codes of the 17 channels of the rig's channel map (stations 1–14, P0, T0, φ_meas) and
// the Sample hal/ converted from them — and takes one Command per sample. The loop works in sets of N
// samples as the rig's LabVIEW routine did (§6.6): read N, step the controller N times, write N commands,
// which the actuator plays over the next set. Everything on the real-time path returns an IoStatus; nothing
// there throws or allocates. Construction and start() may throw (a missing device, a bad channel map).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "controller/control/controller.hpp"
#include "controller/measure/sample.hpp"

namespace stc::hal {

inline constexpr std::size_t kChannels = 17;  ///< stations 1–14 (14 = P_BP), P0, T0, φ_meas
namespace channel {
inline constexpr std::size_t kP0 = 14;
inline constexpr std::size_t kT0 = 15;
inline constexpr std::size_t kPhi = 16;
}  // namespace channel

/// Status codes on the real-time path (never exceptions there).
enum class IoStatus : std::uint8_t {
  ok = 0,
  late,          ///< the sample arrived, but after its deadline (a paced device reported an overflow)
  dropout,       ///< some channel delivered nothing (NaN in the Sample)
  end_of_data,   ///< a replay ran out of recorded samples
  device_error,  ///< the device failed; the loop goes to the safe state
  interrupted,   ///< a blocking read was interrupted by a signal (the loop checks its stop flag)
};
const char* to_string(IoStatus s) noexcept;

/// One sample as read.
struct Reading {
  std::array<double, kChannels> volts{};
  std::array<std::int32_t, kChannels> counts{};
  control::Sample sample;  ///< volts converted (Table G.1, T0 and φ scalings); NaN where nothing arrived
};

/// Ground truth, only where the backend knows it (the sim backend).
struct Truth {
  double x_le_in = 0.0;
  double p_bp_psia = 0.0;
  double p0_psia = 0.0;
  double phi_deg = 0.0;  ///< the ramp's true angle
  double mdot_bleed_kg_s = 0.0;
  bool formed = false;
  bool unstarted = false;
  std::array<double, control::kStations> p_station_psia{};
};

class Daq {
 public:
  virtual ~Daq() = default;
  virtual std::string_view name() const noexcept = 0;
  virtual double period_s() const noexcept = 0;
  /// True when the device itself paces the loop (a hardware-timed scan: read() blocks until the samples are
  /// there), so the loop must not sleep as well.
  virtual bool paced() const noexcept { return false; }
  /// Arms the acquisition with `initial` held on the actuator (the scan setup on hardware). May throw.
  virtual void start(const control::Command& initial) = 0;
  /// The next `out.size()` samples, in order. `truth`, when not empty, gets the truth at each (sim only).
  virtual IoStatus read(std::span<Reading> out, std::span<Truth> truth) noexcept = 0;
  /// The commands for the next set, one per sample (the actuator plays them in order).
  virtual IoStatus write(std::span<const control::Command> commands) noexcept = 0;
  /// Commands `c` at once and for every later sample (the safe state). Must be callable from another thread
  /// (the watchdog) while the loop is blocked; idempotent. device_error: the device did not confirm the
  /// command (the safe state may not have been reached).
  virtual IoStatus emergency(const control::Command& c) noexcept = 0;
  /// What the last failed read() or write() said (the solver's or the driver's message); empty when the
  /// backend has nothing to add to the status. Valid until the next call on the loop's thread.
  virtual std::string_view fault() const noexcept { return {}; }
  /// What the first failed emergency() said (from whichever thread called it); empty when none failed or the
  /// backend has nothing to add.
  virtual std::string_view emergency_fault() const noexcept { return {}; }
  virtual void stop() noexcept = 0;
  virtual bool has_truth() const noexcept { return false; }
};

}  // namespace stc::hal
