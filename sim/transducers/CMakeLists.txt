# sim/transducers: stations, Table G.1, the ADC, the correlated fluctuation bands and the chain that turns the
# quasi-1D wall pressure into what the DAQ reads (docs/physics.md §6).
target_sources(stc_sim PRIVATE adc.cpp station_band.cpp transducer_chain.cpp wall_pressure.cpp)
