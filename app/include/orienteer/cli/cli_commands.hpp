#pragma once
// One function per `cspace` sub-command (docs/cspace.md), each in its own source file
// cli_<name>.cpp. `args` excludes the program and command names. Each returns an ExitStatus and may
// throw CliError (reported by runCspace as a one-line error with exit status 2).
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {}

namespace orienteer::cli {

// The command line speaks the mapmakers' vocabulary (Scene, Configuration, CSpaceMap, ...)
// throughout; only the cli sources and their tests include these headers.
using namespace orienteer::mapmakers;

using Args = std::vector<std::string>;

/// Bad input on the command line or in a file it names: exit status 2, message printed as is.
class CliError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

int runMap(const Args& args, std::ostream& out, std::ostream& err);
int runClassify(const Args& args, std::ostream& out, std::ostream& err);
int runTrace(const Args& args, std::ostream& out, std::ostream& err);
int runValidate(const Args& args, std::ostream& out, std::ostream& err);
int runCheck(const Args& args, std::ostream& out, std::ostream& err);
int runInfo(const Args& args, std::ostream& out, std::ostream& err);
int runImport(const Args& args, std::ostream& out, std::ostream& err);
int runPlan(const Args& args, std::ostream& out, std::ostream& err);
int runDrive(const Args& args, std::ostream& out, std::ostream& err);

} // namespace orienteer::cli
