# tests of sim/flow: stc_gtest(test_sim_flow SOURCES ... LIBS stc_sim)
