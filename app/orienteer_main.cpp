// `orienteer`: the Qt application (SPEC §3). All behaviour is in orienteer-ui/.
#include "orienteer/ui/orienteer_app.hpp"

int main(int argc, char** argv) { return orienteer::ui::runOrienteer(argc, argv); }
