target_sources(stc_sim PRIVATE
  flow_config.cpp rig_laws.cpp geometry.cpp boundaries.cpp flow_rhs.cpp tare_profile.cpp captured_flow.cpp upstream_flow.cpp fitted_rhs.cpp fitted_flow.cpp steady.cpp leading_edge.cpp)
