#pragma once
// `orienteer SCENE --map MAP --drive "dof=value,..." [--free "dof,..."]` (docs/cspace.md
// "orienteer", docs/ui.md "Drive mode"): the window starts in Drive mode with those DOFs driven
// and free (the rest fixed) and drives the mechanism to the values, as `cspace drive` does.
#include <optional>
#include <string>

namespace orienteer::ui {

class MainWindow;

/// Throws ScreenshotInputError naming the option: an unknown DOF, a bad number, a DOF driven
/// twice or both driven and free, no map (Drive mode needs one), or a drive refused (its reason).
void startDrive(MainWindow& window, const std::string& drive,
                const std::optional<std::string>& free);

} // namespace orienteer::ui
