# Eigen's matrix exponential (unsupported/Eigen/MatrixFunctions) computes the reference zero-order hold.
stc_gtest(test_sim_actuator SOURCES test_ramp_model.cpp test_actuator_limits.cpp LIBS stc_sim Eigen3::Eigen)
