# The house rules that a tool can check: no function over 80 lines outside tests, bench and fuzz, but the
# numerical kernels named in long_functions_allowed.txt (measured by libclang on this build's compile commands).
add_test(NAME house.function_lengths
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/function_lengths.py --build ${PROJECT_BINARY_DIR})
set_tests_properties(house.function_lengths PROPERTIES LABELS house TIMEOUT 600)
