# tests of sim/integrator: stc_gtest(test_sim_integrator SOURCES ... LIBS stc_sim)
