# sources of sim/actuator join stc_sim here: target_sources(stc_sim PRIVATE ...)
