# stc_sysid: system identification (Ch V, App C–D) — the APRBS excitation, least squares by column-pivoted QR,
# polynomial static maps and their inverses, ARX/NARX (explicit terms, FROLS), Hammerstein composition,
# continuous models fitted output-error (Ceres), c2d, prediction, metrics and the order searches (OpenMP).
# Knows nothing of SUNDIALS, YAML or HDF5.
if(NOT TARGET Ceres::ceres)
  find_package(Ceres REQUIRED)
endif()
add_library(stc_sysid STATIC
  aprbs.cpp least_squares.cpp terms.cpp polynomial.cpp static_branch.cpp narx.cpp frols.cpp hammerstein.cpp metrics.cpp
  transfer_function.cpp continuous_fit.cpp order_search.cpp signal_table.cpp)
target_link_libraries(stc_sysid PUBLIC stc_core Eigen3::Eigen PRIVATE Ceres::ceres OpenMP::OpenMP_CXX stc_warnings)
# Results must not depend on the number of threads: the order searches parallelise over models (each fit
# serial), and Eigen's own OpenMP splitting of products (whose blocking depends on the thread count) is off.
target_compile_definitions(stc_sysid PRIVATE EIGEN_DONT_PARALLELIZE)
