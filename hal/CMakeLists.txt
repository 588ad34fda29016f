# stc_hal: the Daq interface, the sim / replay / comedi backends, the fixed-rate loop and the run log
# (the HAL/loop issue). The backend of stc-rig is chosen by STC_DAQ (checked in the top-level CMakeLists).
add_library(stc_hal INTERFACE)
target_link_libraries(stc_hal INTERFACE stc_core stc_controller stc_sim)
target_compile_definitions(stc_hal INTERFACE STC_DAQ_$<UPPER_CASE:${STC_DAQ}>=1)
