// `cspace validate` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runValidate(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("validate", err);
}

} // namespace orienteer::mapmakers::cli
