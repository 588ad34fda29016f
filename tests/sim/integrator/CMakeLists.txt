# Tests of sim/integrator (the CVODE wrapper) against ODEs with exact solutions. They see only the wrapper's
# headers: SUNDIALS is a private dependency of stc_sim.
stc_gtest(test_sim_integrator
  SOURCES test_accuracy.cpp test_failures.cpp test_lifecycle.cpp test_no_alloc.cpp test_linear_solver.cpp
  LIBS stc_sim)

# The exceptions: the LAPACK band solver, an internal part of the wrapper, tested on its own against
# SUNDIALS' band solver. Its own binary, so that only this file includes SUNDIALS and links it directly.
stc_gtest(test_sim_integrator_lapack_band
  SOURCES test_lapack_band_solver.cpp
  LIBS stc_sim SUNDIALS::nvecserial SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband)

# The same exception for the optimised vector kernels, checked bit for bit against SUNDIALS' own.
stc_gtest(test_sim_integrator_vector_ops
  SOURCES test_serial_vector_ops.cpp
  LIBS stc_sim SUNDIALS::nvecserial)
