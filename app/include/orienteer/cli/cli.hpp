#pragma once
// The `cspace` command line (docs/cspace.md). Lives in the library, not in app/, so the CLI tests
// can drive it in-process as well as through the executable.
#include <ostream>
#include <string>
#include <vector>

namespace orienteer::cli {

/// Exit statuses of docs/cspace.md "Exit status".
enum ExitStatus : int {
    kExitOk = 0,
    kExitFailure = 1,
    kExitBadInput = 2,
    kExitNoPath = 3,    ///< `cspace plan`: the map proves that no safe path exists
    kExitUndecided = 4, ///< `cspace plan`: neither found nor disproved within its limits
};

/// Runs `cspace args...` (args excludes the program name). Never throws.
int runCspace(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The `cspace` program: runCspace, or under mpirun (in a build with MPI) the command across
/// the ranks (docs/cluster.md).
int runCspaceProgram(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The full `cspace --help` text.
std::string cspaceHelp();

} // namespace orienteer::cli
