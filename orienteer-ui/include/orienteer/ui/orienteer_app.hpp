#pragma once
// The `orienteer` program (docs/cspace.md "orienteer"): the interactive window, or the headless
// screenshot mode.
#include <string>

namespace orienteer::ui {

/// The full `orienteer --help` text.
std::string orienteerHelp();

/// Runs `orienteer` with the process's arguments. Never throws; returns the exit status.
int runOrienteer(int argc, char** argv);

} // namespace orienteer::ui
