// `cspace trace` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runTrace(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("trace", err);
}

} // namespace orienteer::mapmakers::cli
