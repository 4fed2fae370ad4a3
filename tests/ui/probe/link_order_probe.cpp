// Built twice by tests/ui/CMakeLists.txt — once with OSMesa first, once with glvnd first — so
// link_order_probe_test can show that a wrong link order is an explained error, not a black
// picture. Prints the colour of a cleared 4x4 render, or the RenderError, and exits 0 / 1.
#include "orienteer/ui/offscreen_renderer.hpp"

#include <vtkRenderer.h>

#include <cstdio>
#include <exception>

int main() {
    try {
        orienteer::ui::OffscreenRenderer r(QSize(4, 4));
        r.renderer()->SetBackground(1, 0, 0);
        const QImage image = r.render();
        std::printf("pixel %08x\n", static_cast<unsigned>(image.pixel(1, 1)));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
