stc_gtest(test_sim_gas
  SOURCES test_published.cpp test_inverses.cpp test_vectors.cpp test_errors.cpp test_reynolds.cpp
  LIBS stc_sim)
