#include "orienteer/ui/offscreen_renderer.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cstring>
#include <stdexcept>

namespace orienteer::ui {

namespace {

constexpr const char* kLinkOrderAdvice =
    "off-screen rendering needs libOSMesa and liborienteer_glremedy before glvnd's "
    "libOpenGL/libGLX (and VTK's libGLEW) on the executable's link line; in CMake call "
    "orienteer_put_osmesa_first(<target>) before any other target_link_libraries() "
    "(docs/architecture.md \"Rendering\"). With the wrong order every picture is silently black.";

bool contains(const std::string& text, const char* part) {
    return text.find(part) != std::string::npos;
}

void requirePositive(QSize size) {
    if (size.width() <= 0 || size.height() <= 0)
        throw std::invalid_argument("OffscreenRenderer: size must be positive, got " +
                                    std::to_string(size.width()) + "x" +
                                    std::to_string(size.height()));
}

} // namespace

// Makes a renderer's context current on its own buffer for the scope's lifetime, then puts back
// whatever context (and buffer) was current before, or none. OSMesa keeps one current context a
// thread, so this is what lets several renderers interleave.
struct OffscreenRenderer::CurrentScope {
    explicit CurrentScope(OffscreenRenderer& owner) : owner_(owner) {
        previous_ = OSMesaGetCurrentContext();
        if (previous_ != nullptr && previous_ != owner_.context_) {
            GLint format = 0;
            if (!OSMesaGetColorBuffer(previous_, &width_, &height_, &format, &buffer_))
                previous_ = nullptr;
        }
        owner_.makeCurrent();
    }
    ~CurrentScope() {
        if (previous_ != nullptr && previous_ != owner_.context_ && buffer_ != nullptr)
            OSMesaMakeCurrent(previous_, buffer_, GL_UNSIGNED_BYTE, width_, height_);
        else
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    CurrentScope(const CurrentScope&) = delete;
    CurrentScope& operator=(const CurrentScope&) = delete;

    OffscreenRenderer& owner_;
    OSMesaContext previous_ = nullptr;
    void* buffer_ = nullptr;
    GLint width_ = 0;
    GLint height_ = 0;
};

std::string OffscreenRenderer::libraryDefining(const char* symbol) {
    void* address = dlsym(RTLD_DEFAULT, symbol);
    if (address == nullptr) return {};
    Dl_info info{};
    if (dladdr(address, &info) == 0 || info.dli_fname == nullptr) return {};
    return info.dli_fname;
}

void OffscreenRenderer::checkLinkOrder() {
    if (libraryDefining("orienteer_glremedy_present").empty())
        throw RenderError(std::string("the GLEW/GLX remedy library is not loaded; ") +
                          kLinkOrderAdvice);
    const std::string glClearLib = libraryDefining("glClear");
    if (!contains(glClearLib, "libOSMesa"))
        throw RenderError("glClear resolves into '" + glClearLib + "', not libOSMesa; " +
                          kLinkOrderAdvice);
    for (const char* interposed : {"glXGetProcAddressARB", "glXGetProcAddress", "glewInit"}) {
        const std::string lib = libraryDefining(interposed);
        if (!contains(lib, "orienteer_glremedy"))
            throw RenderError(std::string(interposed) + " resolves into '" + lib +
                              "', not liborienteer_glremedy; " + kLinkOrderAdvice);
    }
}

OffscreenRenderer::OffscreenRenderer(QSize size) : size_(size) {
    requirePositive(size);
    checkLinkOrder();

    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              2,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
        throw RenderError("OSMesa refused an OpenGL 3.2 core-profile context (RGBA, depth 24); "
                          "off-screen rendering needs Mesa's libOSMesa with llvmpipe "
                          "(Debian package libosmesa6)");
    pixels_.assign(static_cast<std::size_t>(size_.width()) * size_.height() * 4, 0);

    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    observer_ = vtkSmartPointer<vtkCallbackCommand>::New();
    observer_->SetClientData(this);
    observer_->SetCallback(&OffscreenRenderer::onWindowEvent);
    for (unsigned long event :
         {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
          vtkCommand::WindowSupportsOpenGLEvent, vtkCommand::WindowIsDirectEvent})
        window_->AddObserver(event, observer_);
    // MSAA off: reproducible pixels (docs/architecture.md "Rendering").
    window_->SetMultiSamples(0);
    window_->SetSize(size_.width(), size_.height());
    window_->SetIsDirect(true);
    window_->SetSupportsOpenGL(true);
    window_->SetIsCurrent(true);
    // VTK draws into its own framebuffer object; at the end of a frame it copies that into the
    // draw framebuffer then bound, which is OSMesa's default framebuffer (our buffer).
    window_->SetFrameBlitModeToBlitToCurrent();

    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    window_->AddRenderer(renderer_);
}

OffscreenRenderer::~OffscreenRenderer() {
    auto release = [this] {
        window_->RemoveObserver(observer_);
        renderer_ = nullptr;
        window_ = nullptr;
    };
    try {
        CurrentScope scope(*this);
        // Frees VTK's GL objects in this renderer's own context, then restores the previous one.
        window_->Finalize();
        release();
    } catch (const RenderError&) {
        // The context could not be made current: its GL objects die with it below.
        release();
    }
    OSMesaDestroyContext(context_);
}

vtkRenderer* OffscreenRenderer::renderer() const {
    return renderer_;
}

vtkRenderWindow* OffscreenRenderer::renderWindow() const {
    return window_;
}

void OffscreenRenderer::resize(QSize size) {
    requirePositive(size);
    if (size == size_) return;
    size_ = size;
    pixels_.assign(static_cast<std::size_t>(size_.width()) * size_.height() * 4, 0);
    window_->SetSize(size_.width(), size_.height());
}

void OffscreenRenderer::makeCurrent() {
    if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, size_.width(),
                           size_.height()))
        throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(size_.width()) + "x" +
                          std::to_string(size_.height()) + " buffer");
    // Top row first, like QImage.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    window_->SetIsCurrent(true);
}

bool OffscreenRenderer::isCurrent() const {
    if (OSMesaGetCurrentContext() != context_) return false;
    GLint width = 0, height = 0, format = 0;
    void* buffer = nullptr;
    return OSMesaGetColorBuffer(context_, &width, &height, &format, &buffer) &&
           buffer == pixels_.data();
}

void OffscreenRenderer::onWindowEvent(vtkObject*, unsigned long event, void* self, void* data) {
    auto* owner = static_cast<OffscreenRenderer*>(self);
    switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
        owner->makeCurrent();
        break;
    case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(data) = owner->isCurrent();
        break;
    case vtkCommand::WindowSupportsOpenGLEvent:
    case vtkCommand::WindowIsDirectEvent:
        *static_cast<int*>(data) = 1;
        break;
    default:
        break;
    }
}

QImage OffscreenRenderer::render() {
    CurrentScope scope(*this);
    window_->Render();
    glFinish();
    QImage image(pixels_.data(), size_.width(), size_.height(), size_.width() * 4,
                 QImage::Format_RGBX8888);
    QImage copy = image.copy();
    // The cleared background has alpha 0; RGBX promises 255 in the unused byte.
    const qsizetype bytes = copy.sizeInBytes();
    unsigned char* bits = copy.bits();
    for (qsizetype i = 3; i < bytes; i += 4)
        bits[i] = 0xff;
    return copy;
}

} // namespace orienteer::ui
