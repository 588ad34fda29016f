# tests of sim/forcing: stc_gtest(test_sim_forcing SOURCES ... LIBS stc_sim)
