// `cspace check` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runCheck(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("check", err);
}

} // namespace orienteer::mapmakers::cli
