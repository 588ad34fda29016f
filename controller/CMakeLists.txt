# stc_controller: measurement (measure/), identification (sysid/), design (design/) and the per-sample
# control stack. Knows nothing of SUNDIALS, YAML or hardware. Sources arrive with the measurement,
# identification and control issues; until then the target carries only the include path.
add_library(stc_controller INTERFACE)
target_link_libraries(stc_controller INTERFACE stc_core Eigen3::Eigen)
