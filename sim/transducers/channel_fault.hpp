#pragma once
// Transducer/channel failures the DAQ can see, for testing the measurement and the loop's fault handling.
namespace stc::sim {

enum class ChannelFault {
  none,
  stuck,         ///< holds the last value it delivered before the fault (the first sample's, if set before any)
  dropout,       ///< no sample: volts NaN, counts Adc::kNoCounts
  out_of_range,  ///< the amplifier railed: the ADC's top code (v_max − LSB)
};

}  // namespace stc::sim
