# Validation: the calibration of the plant and (later) reproductions of the dissertation's tables.
# Slow runs carry the CTest label `validation` and are not part of `make test`.
find_package(Ceres REQUIRED)
add_executable(calibrate_static calibrate_static.cpp)
target_link_libraries(calibrate_static PRIVATE stc_sim stc_version CLI11::CLI11 Ceres::ceres OpenMP::OpenMP_CXX stc_warnings)
