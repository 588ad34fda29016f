// `stc`: the command line (app/cli.cpp).
#include "app/commands.hpp"
#include "hal/h5_failure.hpp"

int main(int argc, char** argv) { return stc::hal::exit_code_after_hdf5(stc::app::run_stc(argc, argv)); }
