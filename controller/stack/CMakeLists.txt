# stc_stack: the per-sample control stack of Ch VI (measure → observers → deadbeat + integral → inverse map →
# limits), allocation-free after construction, no exceptions on the hot path.
add_library(stc_stack STATIC control_stack.cpp unstart_detector.cpp stack_controller.cpp scheduled_feedback.cpp)
target_link_libraries(stc_stack PUBLIC stc_measure stc_sysid stc_design stc_control PRIVATE stc_warnings)
