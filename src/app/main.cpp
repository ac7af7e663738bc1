// graspack: the command line (src/app/cli.cpp), with graspack's own algorithms.
#include "graspack/app/cli.hpp"

int main(int argc, char** argv) { return graspack::app::run_cli(argc, argv); }
