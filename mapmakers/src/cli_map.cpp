// `cspace map` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runMap(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("map", err);
}

} // namespace orienteer::mapmakers::cli
