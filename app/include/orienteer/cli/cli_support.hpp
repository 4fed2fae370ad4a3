#pragma once
// Helpers shared by the `cspace` sub-commands: option parsing, scene loading and configuration
// input (docs/cspace.md "Configurations"), each turning bad input into a CliError (exit status 2)
// that names the file, line or key.
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace orienteer::cli {

/// Positional arguments and --options of one command line. `valued` options take the next
/// argument as their value (or --opt=value); `flags` take none. Unknown options → CliError.
struct ParsedArgs {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options; ///< "--at" → value; flags map to ""
    bool has(const std::string& opt) const { return options.count(opt) != 0; }
    std::optional<std::string> get(const std::string& opt) const;
};
ParsedArgs parseArgs(const Args& args, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags, const std::string& usage);

/// loadScene with SceneError turned into CliError.
Scene loadSceneArg(const std::string& path);

/// `--fix "param.w=1.2,h=3"` (docs/cspace.md "cspace map"): the design with those parameters
/// fixed (designAt()); names are param.<name> or the bare name. CliError for an unknown name, a
/// name given twice, a malformed number or a value outside the range.
Scene fixParametersArg(const Scene& scene, const std::string& text);

/// parseConfiguration with ConfigError turned into CliError ("--at: ...").
Configuration parseConfigArg(const Scene& scene, const std::string& text,
                             const std::string& option = "--at");

/// Reads a CSV of configurations: a header row of DOF names (full or unambiguous bare names, any
/// order, every DOF exactly once), then one configuration a line. Blank lines and lines starting
/// with '#' are skipped. Errors name the file and line: unknown / ambiguous / duplicate / missing
/// columns, wrong number of fields, malformed numbers, values out of range. Periodic values are
/// wrapped into their range (docs/scene-format.md "Periodic DOFs"), as parseConfigArg's.
std::vector<Configuration> readConfigCsv(const Scene& scene, const std::string& path);
/// The same from text; `sourceName` stands for the file in messages.
std::vector<Configuration> parseConfigCsv(const Scene& scene, const std::string& text,
                                          const std::string& sourceName);

/// A number option: finite double / non-negative integer; CliError naming the option otherwise.
double numberOption(const std::string& option, const std::string& value);
long long integerOption(const std::string& option, const std::string& value, long long min);

/// While alive, SIGINT and SIGTERM only set flag(), which a long command hands to its work as
/// the cancel flag: the work throws kernel::Cancelled at its next poll, and the command writes
/// nothing (`cspace map`, `cspace plan`). The previous handlers come back on destruction.
class CancelOnSignal {
  public:
    CancelOnSignal();
    ~CancelOnSignal();
    CancelOnSignal(const CancelOnSignal&) = delete;
    CancelOnSignal& operator=(const CancelOnSignal&) = delete;
    const std::atomic<bool>* flag() const;

  private:
    void (*previousInt_)(int);
    void (*previousTerm_)(int);
};

} // namespace orienteer::cli
