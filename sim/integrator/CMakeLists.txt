# sim/integrator: the CVODE wrapper — the only code that includes SUNDIALS. SUNDIALS is linked PRIVATE: its
# headers stay out of every other target's include path, so nothing else can come to depend on it.
target_sources(stc_sim PRIVATE cvode_integrator.cpp)
target_link_libraries(stc_sim PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixband
                                      SUNDIALS::sunlinsolband)
