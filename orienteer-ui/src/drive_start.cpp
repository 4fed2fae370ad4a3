#include "orienteer/ui/drive_start.hpp"

#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/drive_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/window_screenshot.hpp"

#include <QAction>

#include <sstream>
#include <vector>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

std::size_t dofArg(const mm::Scene& scene, const std::string& name, const std::string& option) {
    try {
        return scene.dofIndex(name);
    } catch (const mm::ConfigError& e) {
        throw ScreenshotInputError(option + ": " + e.what());
    }
}

} // namespace

void startDrive(MainWindow& window, const std::string& drive,
                const std::optional<std::string>& free) {
    const mm::Scene& scene = window.model()->scene();
    std::vector<mm::DriveRole> roles(scene.dimension(), mm::DriveRole::Fixed);
    mm::Configuration to = window.model()->configuration();
    for (const std::string& item : mm::splitList(drive)) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw ScreenshotInputError("--drive: expected dof=value, got '" + item + "'");
        const std::size_t k = dofArg(scene, item.substr(0, eq), "--drive");
        if (roles[k] == mm::DriveRole::Driven)
            throw ScreenshotInputError("--drive: " + scene.dofs[k].fullName + " is given twice");
        try {
            to[k] = mm::parseNumber(item.substr(eq + 1), "--drive " + scene.dofs[k].fullName);
        } catch (const mm::ConfigError& e) {
            throw ScreenshotInputError(e.what());
        }
        roles[k] = mm::DriveRole::Driven;
    }
    if (free)
        for (const std::string& name : mm::splitList(*free)) {
            const std::size_t k = dofArg(scene, name, "--free");
            if (roles[k] == mm::DriveRole::Driven)
                throw ScreenshotInputError("--free: " + scene.dofs[k].fullName +
                                           " is driven; a DOF is driven, free or fixed");
            roles[k] = mm::DriveRole::Free;
        }
    if (!window.driveAction()->isEnabled())
        throw ScreenshotInputError("--drive needs --map MAP (an analytic map of the scene, or a "
                                   "cell-tree one for an approximate drive)");
    for (std::size_t k = 0; k < roles.size(); ++k)
        window.dofPanel()->setRole(k, roles[k]);
    window.driveAction()->setChecked(true);
    DrivePanel* panel = window.drivePanel();
    DriveOutcome outcome = panel->driveTo(to, roles);
    if (outcome.kind == DriveOutcome::Kind::Started) {
        panel->waitForDrives();
        outcome = panel->lastOutcome();
    }
    if (outcome.kind == DriveOutcome::Kind::Refused)
        throw ScreenshotInputError("--drive: " + outcome.message.toStdString());
}

} // namespace orienteer::ui
