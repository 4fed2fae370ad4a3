// `orienteer`: the Qt application (docs/cspace.md "orienteer"). All behaviour is in orienteer-ui/.
#include "orienteer/ui/orienteer_app.hpp"

int main(int argc, char** argv) { return orienteer::ui::runOrienteer(argc, argv); }
