target_sources(stc_sim PRIVATE plant.cpp)
