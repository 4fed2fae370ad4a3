// `cspace classify` (SPEC §3).
#include "orienteer/mapmakers/cli_commands.hpp"

namespace orienteer::mapmakers::cli {

int runClassify(const Args&, std::ostream&, std::ostream& err) {
    return notImplemented("classify", err);
}

} // namespace orienteer::mapmakers::cli
