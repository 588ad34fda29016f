# sources of sim/forcing join stc_sim here: target_sources(stc_sim PRIVATE ...)
