# sim/actuator: the ramp actuator of Eq 3.1 — model (ODE right-hand side), exact per-sample segments, the
# command's transport delay, and the sample-by-sample stepper for use outside CVODE.
target_sources(stc_sim PRIVATE ramp_actuator.cpp actuator_segment.cpp command_delay.cpp
                               delayed_ramp_actuator.cpp)
