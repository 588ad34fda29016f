stc_gtest(test_hal_h5 SOURCES test_h5_reader.cpp LIBS stc_hal)
stc_gtest(test_hal_live_feed SOURCES test_live_feed.cpp LIBS stc_hal)
# The HAL and the loop: loop logic on a virtual clock, the run log, metrics and the channel map, the
# controller seam. The comedi backend's tests run against a fake device, in the comedi build only.
stc_gtest(test_hal_loop SOURCES test_run_loop.cpp test_control.cpp test_sim_daq.cpp LIBS stc_hal stc_control stc_scenarios)
stc_gtest(test_hal_run_log SOURCES test_run_log.cpp test_run_log_kill.cpp test_run_score.cpp test_metrics_channels.cpp LIBS stc_hal stc::hdf5)
# A fault through the run pipeline into the log (the fakes of fakes.hpp), in every build.
stc_gtest(test_hal_fault_log SOURCES test_fault_log.cpp LIBS stc_runner)
if(STC_DAQ STREQUAL "comedi")
  stc_gtest(test_hal_comedi SOURCES test_comedi_daq.cpp LIBS stc_hal stc_scenarios stc_runner)
endif()
