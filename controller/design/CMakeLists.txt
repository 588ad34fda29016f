# stc_design: the Ch VI design tools — discrete state-space models from ARX/transfer-function coefficients,
# controllability and observability, Ackermann pole placement (deadbeat), the deadbeat observers, discrete LQR
# and the steady-state Kalman gain, delay augmentation, the reference governor's rows. Eigen only.
add_library(stc_design STATIC state_space.cpp pole_placement.cpp riccati.cpp delay_lqg.cpp reference_governor.cpp)
target_link_libraries(stc_design PUBLIC stc_core Eigen3::Eigen PRIVATE stc_warnings)
target_include_directories(stc_design PUBLIC ${PROJECT_SOURCE_DIR})
