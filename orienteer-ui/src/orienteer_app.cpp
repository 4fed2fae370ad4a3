#include "orienteer/ui/orienteer_app.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace orienteer::ui {

std::string orienteerHelp() {
    return R"(orienteer - walk through a configuration-space map (Orienteer)

Usage:
  orienteer [SCENE [--map MAP]]
      Open the application window on SCENE (and MAP, or build one from the window).
  orienteer SCENE [--map MAP] --at CONFIG --screenshot OUT.png [--size WxH]
      Headless: render the main window off-screen at CONFIG, write OUT.png, print
      "classification: <word>" and exit. Needs no display.
  orienteer --help
      This text.

CONFIG is a comma-separated list of DOF=value, e.g. "slider.x=1.5,slider.y=0,slider.theta=0.3".
Exit status: 0 success, 2 bad input (the message names the file, key or line), 1 other failure.
)";
}

int runOrienteer(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::cout << orienteerHelp();
            return 0;
        }
    }
    std::cerr << "orienteer: the application window is not implemented yet in this build\n";
    return 1;
}

} // namespace orienteer::ui
