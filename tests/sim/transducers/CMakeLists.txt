# tests of sim/transducers: stc_gtest(test_sim_transducers SOURCES ... LIBS stc_sim)
