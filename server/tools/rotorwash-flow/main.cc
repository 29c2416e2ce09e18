// rotorwash-flow: the command-line flow tool. Runs the free-vortex wake of one
// hovering aircraft and writes the mean and peak air velocity at the points of
// a CSV file (see rotorwash-flow --help and rw/server/flow_tool.h).
#include <iostream>
#include <string>
#include <vector>

#include "flow_tool.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return rw::tools::RunFlowTool(args, std::cout, std::cerr);
}
