# sources of sim/transducers join stc_sim here: target_sources(stc_sim PRIVATE ...)
