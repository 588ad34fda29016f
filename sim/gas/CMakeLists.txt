target_sources(stc_sim PRIVATE isentropic.cpp normal_shock.cpp fanno.cpp viscosity.cpp reynolds.cpp)
