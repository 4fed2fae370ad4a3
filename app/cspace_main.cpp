// `cspace`: mapmaking, queries and validation (docs/cspace.md). All behaviour is in the
// orienteer_cli library (app/src/cli_*.cpp).
#include "orienteer/cli/cli.hpp"

#include <iostream>

int main(int argc, char** argv) {
    return orienteer::cli::runCspaceProgram(std::vector<std::string>(argv + 1, argv + argc),
                                            std::cout, std::cerr);
}
