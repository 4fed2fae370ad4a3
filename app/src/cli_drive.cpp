// `cspace drive MAP --from CONFIG --drive "dof=v,..." [--free "dof,..."] [--scene SCENE]`
// (docs/cspace.md "cspace drive"): the mechanism-behaviour trace of thesis §9.6.1 over a precise
// map, or approximately over a cell-tree map (motion/drive_cells.hpp; a `note:` line says so
// first): one line per contact event, then the end state, reached or jammed.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/motion/drive_cells.hpp"
#include "orienteer/mapmakers/motion/drive_contacts.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "cli_map_support.hpp"

#include <iomanip>
#include <sstream>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace drive MAP --from CONFIG --drive \"dof=value,...[;dof=value,...]\" "
                     "[--free \"dof,...\"] [--scene SCENE]";

std::size_t dofArg(const Scene& dofScene, const std::string& name, const std::string& option) {
    try {
        return dofScene.dofIndex(name);
    } catch (const ConfigError& e) {
        throw CliError(option + ": " + e.what());
    }
}

} // namespace

int runDrive(const Args& args, std::ostream& out, std::ostream& err) {
    const ParsedArgs p = parseArgs(args, {"--from", "--drive", "--free", "--scene"}, {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one MAP (usage: ") + kUsage + ")");
    if (!p.has("--from") || !p.has("--drive"))
        throw CliError(std::string("--from and --drive are required (usage: ") + kUsage + ")");
    const std::string& mapPath = p.positional.front();
    const LoadedMap m = loadMapArg(mapPath);
    const auto* map = dynamic_cast<const PreciseMap*>(m.map.get());
    const auto* cells = dynamic_cast<const CellTree*>(m.map.get());
    if (!map && !cells)
        throw CliError(mapPath + ": drive needs an analytic or a cell-tree map; a " +
                       m.map->method() + " map is neither");
    const Scene& dofs = m.dofScene;
    const Configuration from = parseConfigArg(dofs, *p.get("--from"), "--from");

    // Legs: `;` separates them (docs/cspace.md "cspace drive"); each starts where the last ended.
    std::vector<std::string> legs;
    {
        std::istringstream in(*p.get("--drive"));
        for (std::string leg; std::getline(in, leg, ';');)
            legs.push_back(leg);
        if (legs.empty()) legs.emplace_back();
    }
    std::vector<std::size_t> freeDofs;
    if (auto free = p.get("--free"))
        for (const std::string& name : splitList(*free))
            freeDofs.push_back(dofArg(dofs, name, "--free"));
    std::vector<DriveRequest> requests;
    for (std::size_t l = 0; l < legs.size(); ++l) {
        const std::string option =
            legs.size() > 1 ? "--drive leg " + std::to_string(l + 1) : "--drive";
        DriveRequest request{{},
                             std::vector<DriveRole>(dofs.dofs.size(), DriveRole::Fixed),
                             std::vector<double>(dofs.dofs.size(), 0.0)};
        for (const std::string& item : splitList(legs[l])) {
            const auto eq = item.find('=');
            if (eq == std::string::npos)
                throw CliError(option + ": expected dof=value, got '" + item + "'");
            const std::size_t k = dofArg(dofs, item.substr(0, eq), "--drive");
            if (request.roles[k] == DriveRole::Driven)
                throw CliError(option + ": " + dofs.dofs[k].fullName + " is given twice");
            try {
                request.target[k] =
                    parseNumber(item.substr(eq + 1), "--drive " + dofs.dofs[k].fullName);
            } catch (const ConfigError& e) {
                throw CliError(e.what());
            }
            request.roles[k] = DriveRole::Driven;
        }
        for (const std::size_t k : freeDofs) {
            if (request.roles[k] == DriveRole::Driven)
                throw CliError("--free: " + dofs.dofs[k].fullName +
                               " is driven; a DOF is driven, free or fixed");
            request.roles[k] = DriveRole::Free;
        }
        requests.push_back(std::move(request));
    }

    // Bodies in contact at an event: by the FCL route on the scene when given (exact), else the
    // moving bodies whose DOFs the new constraint's normal involves.
    std::optional<Scene> scene;
    std::optional<InterferenceChecker> truth;
    if (auto s = p.get("--scene")) {
        scene = loadSceneArg(*s);
        if (scene->contentHash != m.header.sceneHash)
            throw CliError("--scene " + *s + ": not the scene " + mapPath + " was built from");
        // Over cells an event's state is short of the contact (within a cell): the bodies are
        // named from the DOFs, not by the interference test, which would find none touching.
        if (!cells) truth.emplace(*scene, 1e-6 * scene->size());
    }

    const CancelOnSignal cancel;
    DriveOptions options;
    options.cancel = cancel.flag();
    // Leg l's events and end are at t = l + its own parameter.
    std::vector<DriveResult> results;
    std::vector<double> at = from.values;
    try {
        for (DriveRequest& request : requests) {
            request.from = at;
            results.push_back(map ? drive(*map, request, options)
                                  : drive(*cells, request, options));
            at = results.back().end;
            if (results.back().jammed) break;
        }
    } catch (const DriveInputError& e) {
        const std::string leg =
            requests.size() > 1 ? " (leg " + std::to_string(results.size() + 1) + ")" : "";
        throw CliError(std::string(e.what()) + leg);
    } catch (const kernel::Cancelled&) {
        err << "cspace drive: cancelled\n";
        return kExitFailure;
    }
    if (cells) out << "note: " << cellDriveNote(*cells) << "\n";
    // An event line is a pair of bodies that begins to touch (docs/cspace.md "cspace drive");
    // leg k's events are at k + t.
    for (std::size_t leg = 0; leg < results.size(); ++leg)
        for (const DriveContact& c :
             driveContacts(results[leg].events, dofs, truth ? &*truth : nullptr))
            out << "t=" << std::setprecision(12) << static_cast<double>(leg) + c.t << " contact "
                << c.a << " " << c.b << "\n";
    const DriveResult& r = results.back();
    out << "end: " << formatConfiguration(dofs, Configuration{r.end});
    if (r.jammed)
        out << " jammed at t=" << std::setprecision(12)
            << static_cast<double>(results.size() - 1) + r.t << "\n";
    else
        out << " reached\n";
    return kExitOk;
}

} // namespace orienteer::cli
