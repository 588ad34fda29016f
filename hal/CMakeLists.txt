# stc_hal: the Daq interface, the sim / replay / comedi backends, the fixed-rate loop and the run log (HDF5).
# The backend of stc-rig is chosen by STC_DAQ (checked in the top-level CMakeLists); the comedi backend is
# compiled only in that build (comedilib headers), its fake-device tests with it.
add_library(stc_hal h5_failure.cpp h5_writer.cpp h5_reader.cpp
  channel_map.cpp sim_daq.cpp replay_daq.cpp clock.cpp run_loop.cpp run_log.cpp run_metrics.cpp signals.cpp
  realtime.cpp live_feed.cpp)
target_link_libraries(stc_hal PUBLIC stc_core stc_controller stc_control stc_sim PRIVATE stc::hdf5 stc_warnings)
target_compile_definitions(stc_hal PUBLIC STC_DAQ_$<UPPER_CASE:${STC_DAQ}>=1)
find_package(Threads REQUIRED)
target_link_libraries(stc_hal PUBLIC Threads::Threads)
if(STC_DAQ STREQUAL "comedi")
  target_sources(stc_hal PRIVATE comedi_daq.cpp comedi_device.cpp)
  target_link_libraries(stc_hal PUBLIC PkgConfig::COMEDI)
endif()
