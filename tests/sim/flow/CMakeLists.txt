stc_gtest(test_sim_flow SOURCES test_verification.cpp test_calibrated.cpp test_leading_edge.cpp test_fitted.cpp LIBS stc_sim stc_scenarios)
