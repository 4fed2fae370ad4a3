#pragma once
// Command line of the `orienteer` program (docs/cspace.md "orienteer"):
//   orienteer [SCENE [--map MAP]]
//   orienteer SCENE [--map MAP] --at CONFIG --screenshot OUT.png [--size WxH]
//   ... --map MAP --drive "dof=value,..." [--free "dof,..."]: start in Drive mode and drive
#include <QSize>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace orienteer::ui {

/// Bad command line: exit status 2 with this one-line message.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct OrienteerArgs {
    bool help = false;
    std::optional<std::string> scene;
    std::optional<std::string> map;
    std::optional<std::string> at;         ///< CONFIG text, parsed against the scene later
    std::optional<std::string> screenshot; ///< OUT.png: headless mode
    std::optional<QSize> size;             ///< --size WxH (window or screenshot size)
    std::optional<std::string> drive;      ///< --drive "dof=value,...": Drive mode, driven DOFs
    std::optional<std::string> free;       ///< --free "dof,...": the free DOFs of --drive

    bool screenshotMode() const { return screenshot.has_value(); }
};

/// Parses the arguments after the program name. Options take their value as the next argument
/// or after '=' (--size=640x480). Throws UsageError for unknown options, missing or repeated
/// values, a second SCENE, --map/--at/--screenshot without SCENE, --screenshot without --at or
/// with a name not ending in .png, a bad --size, --drive without --map and --free without
/// --drive. `--help` / `-h` wins over everything.
OrienteerArgs parseOrienteerArgs(const std::vector<std::string>& args);

/// "WxH" with W and H whole numbers in [1, 16384]. Throws UsageError naming the text.
QSize parseWindowSize(std::string_view text);

} // namespace orienteer::ui
