stc_gtest(test_controller_design SOURCES test_design.cpp LIBS stc_design)
