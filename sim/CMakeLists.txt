# stc_sim: the plant. Each subfolder adds its sources to the one library (target_sources in its own
# CMakeLists.txt) so that the folders show the architecture:
#   gas/          pure gas-dynamics functions
#   integrator/   the CVODE wrapper — the only code that includes SUNDIALS
#   flow/         geometry, the quasi-1D finite-volume right-hand side, boundaries, the plant
#   actuator/     the ramp actuator (Eq 3.1) as continuous states
#   forcing/      smooth stochastic forcing (Ornstein–Uhlenbeck, exact AR(1) + cubic Hermite)
#   transducers/  the transducer chain: pressure → fluctuation → amplifier volts → ADC counts
#   plant/        the plant sample by sample: actuator + flow (+ forcing, transducers, run sequence)
add_library(stc_sim)
target_link_libraries(stc_sim PUBLIC stc_core PRIVATE stc_warnings)
# The plant's kernels at -O3 in the optimised builds: 9-11 % faster per sample (BENCHMARKS.md) and bit for bit
# the -O2 results, because IEEE semantics stay (no -ffast-math; stc_warnings' -ffp-contract=off applies).
target_compile_options(stc_sim PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
foreach(part gas integrator flow actuator forcing transducers plant)
  add_subdirectory(${part})
endforeach()
