# tests of sim/actuator: stc_gtest(test_sim_actuator SOURCES ... LIBS stc_sim)
