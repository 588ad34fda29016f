stc_gtest(test_hal_h5 SOURCES test_h5_reader.cpp LIBS stc_hal)
