stc_gtest(test_controller_design SOURCES test_design.cpp LIBS stc_design)
stc_gtest(test_delay_lqg SOURCES test_delay_lqg.cpp LIBS stc_design)
stc_gtest(test_reference_governor SOURCES test_reference_governor.cpp LIBS stc_design)
