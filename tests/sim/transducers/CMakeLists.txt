stc_gtest(test_sim_transducers
  SOURCES test_calibration_adc.cpp test_fluctuations.cpp test_transducer_chain.cpp test_wall_pressure.cpp
  LIBS stc_sim)
