# Warnings for the project's own targets (not for third-party headers, which come in as SYSTEM).
add_library(stc_warnings INTERFACE)
target_compile_options(stc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wdouble-promotion -Wformat=2)
# Deterministic floating point: no -ffast-math anywhere, and no FMA contraction, so the same input gives a
# bit-identical log whatever the optimisation level.
target_compile_options(stc_warnings INTERFACE -ffp-contract=off)
