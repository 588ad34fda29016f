# sources of sim/integrator join stc_sim here: target_sources(stc_sim PRIVATE ...)
