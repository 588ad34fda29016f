stc_gtest(test_sim_flow SOURCES test_verification.cpp LIBS stc_sim)
