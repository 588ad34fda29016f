# sources of sim/flow join stc_sim here: target_sources(stc_sim PRIVATE ...)
