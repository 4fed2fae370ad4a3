// `cspace info` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runInfo(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("info", err);
}

} // namespace orienteer::mapmakers::cli
