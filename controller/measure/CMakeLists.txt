# stc_measure: the six leading-edge methods of Ch IV and the model-based template method, the tare, the failed-station screen and the
# Welch PSD with MATLAB pwelch's defaults. FFTW3 is private (no FFTW type in a header); no SUNDIALS, YAML or
# HDF5 here.
add_library(stc_measure STATIC
  measure_config.cpp station_screen.cpp tare.cpp locate.cpp welch.cpp
  ratio_rise.cpp sigma.cpp psd.cpp polynomial.cpp factory.cpp le_template.cpp template_estimator.cpp)
target_link_libraries(stc_measure PUBLIC stc_core Eigen3::Eigen PRIVATE PkgConfig::FFTW3 stc_warnings)
