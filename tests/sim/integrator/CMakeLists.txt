# Tests of sim/integrator (the CVODE wrapper) against ODEs with exact solutions. They see only the wrapper's
# headers: SUNDIALS is a private dependency of stc_sim.
stc_gtest(test_sim_integrator
  SOURCES test_accuracy.cpp test_failures.cpp test_lifecycle.cpp test_no_alloc.cpp
  LIBS stc_sim)
