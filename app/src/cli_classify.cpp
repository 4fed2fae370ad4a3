// `cspace classify MAP --at CONFIG | --batch CONFIGS.csv` (docs/cspace.md "cspace classify"): one
// word a configuration.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"

#include "cli_map_support.hpp"
#include "cluster/cluster.hpp"

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace classify MAP --at CONFIG | --batch CONFIGS.csv";
}

int runClassify(const Args& args, std::ostream& out, std::ostream&) {
    const ParsedArgs p = parseArgs(args, {"--at", "--batch"}, {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one MAP (usage: ") + kUsage + ")");
    if (p.has("--at") == p.has("--batch"))
        throw CliError(std::string("give exactly one of --at and --batch (usage: ") + kUsage + ")");
    const LoadedMap m = loadMapArg(p.positional.front());
    std::vector<Configuration> configs;
    if (auto at = p.get("--at"))
        configs.push_back(parseConfigArg(m.dofScene, *at));
    else
        configs = readConfigCsv(m.dofScene, *p.get("--batch"));
    std::vector<double> flat;
    for (const auto& q : configs)
        flat.insert(flat.end(), q.values.begin(), q.values.end());
    std::vector<Classification> answers(configs.size());
    try {
        if (cluster::ranks() > 1 && p.has("--batch")) // rows split across ranks, in order
            answers = cluster::classifyBatch(p.positional.front(), flat, m.header.dofs.size());
        else
            m.map->classifyBatch(flat, answers);
    } catch (const std::out_of_range& e) {
        throw CliError(std::string("configuration out of range: ") + e.what());
    }
    for (Classification c : answers)
        out << toString(c) << "\n";
    return kExitOk;
}

} // namespace orienteer::cli
