# stc_hal: the Daq interface, the sim / replay / comedi backends, the fixed-rate loop (the HAL/loop issue) and
# the run log writer (HDF5). The backend of stc-rig is chosen by STC_DAQ (checked in the top-level CMakeLists).
add_library(stc_hal h5_writer.cpp h5_reader.cpp)
target_link_libraries(stc_hal PUBLIC stc_core stc_controller stc_sim PRIVATE stc::hdf5 stc_warnings)
target_compile_definitions(stc_hal PUBLIC STC_DAQ_$<UPPER_CASE:${STC_DAQ}>=1)
