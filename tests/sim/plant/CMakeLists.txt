stc_gtest(test_sim_plant SOURCES test_plant_step.cpp test_plant_noise.cpp test_run_sequence.cpp test_reduced_plant.cpp LIBS stc_sim stc_scenarios)
