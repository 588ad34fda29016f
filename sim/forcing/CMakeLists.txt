# sim/forcing: seeds, the portable random stream, and the smooth Ornstein–Uhlenbeck forcing (docs/physics.md §6).
target_sources(stc_sim PRIVATE random_stream.cpp ornstein_uhlenbeck.cpp)
