#pragma once
// What the sim DAQ backend needs of a plant, sample by sample (hal/sim_daq.hpp): the seam behind which the
// quasi-1D plant (sim/plant/plant.hpp) and the reduced-order plant (sim/plant/reduced_plant.hpp) are
// interchangeable (scenario key plant.model).
#include "sim/flow/flow_truth.hpp"
#include "sim/transducers/transducer_chain.hpp"

namespace stc::sim {

class SampledPlant {
 public:
  virtual ~SampledPlant() = default;
  /// At rest under `command_deg` at t = 0 (the started tare flow); the noise streams start afresh unless
  /// `keep_transducers`.
  virtual void reset(double command_deg, bool keep_transducers = false) = 0;
  /// One sample: the command issued at t_k is held (through the actuator's delay) until t_{k+1}.
  virtual void step(double command_deg) = 0;
  /// What the DAQ read at the end of the last step: the 14 transducers, P0, T0, φ_meas.
  virtual const DaqFrame& read() const = 0;
  virtual double time_s() const = 0;
  virtual FlowTruth truth() const = 0;
  virtual double phi_deg() const = 0;  ///< the ramp's true angle now
};

}  // namespace stc::sim
