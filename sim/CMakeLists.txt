# stc_sim: the plant. gas/ holds the pure gas-dynamics functions; the solver, the integrator wrapper (the only
# code that includes SUNDIALS), the actuator and the transducer chain join it in the plant issues.
add_library(stc_sim
  gas/checks.cpp
  gas/isentropic.cpp
  gas/normal_shock.cpp
  gas/fanno.cpp
  gas/viscosity.cpp
  gas/reynolds.cpp)
target_link_libraries(stc_sim PUBLIC stc_core PRIVATE stc_warnings)
