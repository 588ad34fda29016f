// `stc`: the command line (app/cli.cpp).
#include "app/commands.hpp"

int main(int argc, char** argv) { return stc::app::run_stc(argc, argv); }
