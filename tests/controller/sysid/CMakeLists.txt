# System identification (controller/sysid): APRBS, least squares, ARX/NARX/FROLS, Hammerstein, c2d,
# continuous output-error fits, order searches (determinism across thread counts), CSV input.
stc_gtest(test_controller_sysid
  SOURCES test_aprbs.cpp test_least_squares.cpp test_narx.cpp test_hammerstein.cpp test_c2d.cpp
          test_continuous_fit.cpp test_order_search.cpp test_signal_table.cpp test_static_branch.cpp
  LIBS stc_sysid OpenMP::OpenMP_CXX)
target_include_directories(test_controller_sysid PRIVATE ${PROJECT_SOURCE_DIR})
# MODEL.yaml (scenarios/model_file): the file `stc identify` writes, read back.
stc_gtest(test_sysid_model_file SOURCES test_model_file.cpp LIBS stc_scenarios)
