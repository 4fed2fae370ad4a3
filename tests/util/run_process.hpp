#pragma once
// Runs a program of build/bin with arguments and captures exit status, stdout and stderr, so CLI
// tests check exactly what a user at a shell would see.
#include <string>
#include <vector>

namespace orienteer::test {

struct ProcessResult {
    int status = -1; ///< exit status, or -1 when the process did not exit normally
    std::string out;
    std::string err;
};

/// Runs `ORIENTEER_BIN_DIR/program args...` with stdin from /dev/null.
ProcessResult runProgram(const std::string& program, const std::vector<std::string>& args,
                         const std::vector<std::string>& extraEnv = {});
/// The same for an executable named by its path (e.g. mpirun).
ProcessResult runExecutable(const std::string& exe, const std::vector<std::string>& args,
                            const std::vector<std::string>& extraEnv = {});

} // namespace orienteer::test
