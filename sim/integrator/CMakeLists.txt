# sim/integrator: the CVODE wrapper — the only code that includes SUNDIALS. SUNDIALS is linked PRIVATE: its
# headers stay out of every other target's include path, so nothing else can come to depend on it.
target_sources(stc_sim PRIVATE cvode_integrator.cpp lapack_band_solver.cpp serial_vector_ops.cpp)
target_link_libraries(stc_sim PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixband
                                      SUNDIALS::sunlinsolband)
# LAPACK's dgbtrf/dgbtrs for the band Newton matrix (lapack_band_solver.cpp): Debian's SUNDIALS has no LAPACK
# band module and its own band LU is built unoptimised. Which LAPACK/BLAS runs is Debian's alternatives'
# choice (reference, ATLAS, OpenBLAS); all share the Fortran LP64 interface declared there.
find_package(LAPACK REQUIRED)
target_link_libraries(stc_sim PRIVATE LAPACK::LAPACK)
