// docs/architecture.md "Rendering": libOSMesa and the GLEW/GLX remedy must come before glvnd on the
// link line, or plain GL calls go to glvnd. This executable is linked with
// orienteer_put_osmesa_first.
#include "orienteer/ui/offscreen_renderer.hpp"
#include "util/run_process.hpp"

#include <GL/gl.h>
#include <dlfcn.h>

#include <gtest/gtest.h>

#include <string>

using orienteer::ui::OffscreenRenderer;

namespace {
std::string libraryOf(const void* address) {
    Dl_info info{};
    return dladdr(address, &info) && info.dli_fname ? info.dli_fname : "";
}
} // namespace

TEST(LinkOrder, GlClearResolvesIntoOSMesa) {
    // The address this executable itself calls, independent of the class under test.
    void (*clear)(GLbitfield) = &glClear;
    EXPECT_NE(libraryOf(reinterpret_cast<const void*>(clear)).find("libOSMesa"), std::string::npos)
        << libraryOf(reinterpret_cast<const void*>(clear));
    EXPECT_NE(OffscreenRenderer::libraryDefining("glClear").find("libOSMesa"), std::string::npos);
}

TEST(LinkOrder, RemedyInterposesGlxAndGlew) {
    void* present = dlsym(RTLD_DEFAULT, "orienteer_glremedy_present");
    ASSERT_NE(present, nullptr) << "liborienteer_glremedy is not loaded";
    EXPECT_EQ(reinterpret_cast<int (*)()>(present)(), 1);
    for (const char* symbol :
         {"orienteer_glremedy_present", "glXGetProcAddressARB", "glXGetProcAddress", "glewInit"})
        EXPECT_NE(OffscreenRenderer::libraryDefining(symbol).find("liborienteer_glremedy"),
                  std::string::npos)
            << symbol << " resolves into " << OffscreenRenderer::libraryDefining(symbol);
    EXPECT_NO_THROW(OffscreenRenderer::checkLinkOrder());
}

TEST(LinkOrder, WrongOrderIsAnExplainedErrorNotABlackPicture) {
    const auto good = orienteer::test::runProgram("ui_probe_osmesa_first", {});
    EXPECT_EQ(good.status, 0) << good.err;
    EXPECT_EQ(good.out, "pixel ffff0000\n"); // the red background, not black
    const auto bad = orienteer::test::runProgram("ui_probe_glvnd_first", {});
    EXPECT_EQ(bad.status, 1) << bad.out;
    EXPECT_NE(bad.err.find("glClear resolves into"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("libOpenGL"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("orienteer_put_osmesa_first"), std::string::npos) << bad.err;
    EXPECT_TRUE(bad.out.empty()) << bad.out;
}
