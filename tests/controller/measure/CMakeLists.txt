# Tests of controller/measure: synthetic pressure profiles with an exact leading edge (and a synthetic
# template for the template method), the location
# rules with hand-computed numbers, Welch against scipy vectors (tests/vectors/gen_welch.py), failed stations.
stc_gtest(test_controller_measure
  SOURCES test_welch.cpp test_locate.cpp test_ratio_rise.cpp test_sigma_psd.cpp test_polynomial_tare.cpp
          test_config.cpp test_template.cpp
  LIBS stc_measure)
# Its own binary: it replaces the global operator new to count allocations.
stc_gtest(test_controller_measure_noalloc SOURCES test_no_alloc.cpp LIBS stc_measure)
