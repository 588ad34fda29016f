# stc_control: the seam between the fixed-rate loop (hal/) and the control stack: the Controller interface, its
# Command, an open-loop controller that plays a ramp program and a plain integral loop on the measured LE (the
# `integral` controller mode). The Ch VI control stack (controller/stack, StackController) implements the same
# interface.
add_library(stc_control STATIC controller.cpp)
target_link_libraries(stc_control PUBLIC stc_core stc_measure PRIVATE stc_warnings)
target_include_directories(stc_control PUBLIC ${PROJECT_SOURCE_DIR})
