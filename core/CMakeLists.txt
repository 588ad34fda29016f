# stc_core: the few header-only pieces every layer shares — unit conversions (the one place they live) and
# the error types that carry a bad input to exit code 2. No dependencies, no state.
add_library(stc_core INTERFACE)
target_include_directories(stc_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(stc_core INTERFACE stc_warnings)
