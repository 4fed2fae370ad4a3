#pragma once
// Off-screen VTK rendering into a QImage through OSMesa (docs/architecture.md "Rendering"): one
// rendering path on every machine, no display needed, identical pixels everywhere.
#include <QImage>
#include <QSize>

#include <vtkSmartPointer.h>

#include <stdexcept>
#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkGenericOpenGLRenderWindow;
class vtkObject;
class vtkRenderer;
class vtkRenderWindow;
struct osmesa_context;

namespace orienteer::ui {

/// Thrown when off-screen rendering cannot work: no OSMesa context, or an executable whose link
/// order lets glvnd (not OSMesa and the GLEW/GLX remedy) answer GL calls.
class RenderError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Owns an OSMesa context (GL 3.2+ core, RGBA, depth 24), its pixel buffer and a
/// vtkGenericOpenGLRenderWindow bound to them, with one vtkRenderer filling the window.
/// Several may be alive at once: each makes its own context current while it works with VTK
/// and restores whatever was current before.
class OffscreenRenderer {
  public:
    /// Throws RenderError if the link order is wrong (see checkLinkOrder) or OSMesa refuses the
    /// context; std::invalid_argument if the size is not positive.
    explicit OffscreenRenderer(QSize size);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
    OffscreenRenderer(OffscreenRenderer&&) = delete;
    OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;

    /// The scene: add actors, set the background and camera here.
    vtkRenderer* renderer() const;
    vtkRenderWindow* renderWindow() const;

    QSize size() const { return size_; }
    /// New buffer size for the next render(). std::invalid_argument if not positive.
    void resize(QSize size);

    /// Renders the scene and returns a deep copy of the buffer, top row first,
    /// Format_RGBX8888 (the background's alpha is 0, so alpha is not meaningful).
    QImage render();

    /// Checks that this process resolves glClear into libOSMesa and glXGetProcAddressARB /
    /// glewInit into the remedy library. Throws RenderError naming the culprit otherwise.
    static void checkLinkOrder();
    /// The shared object that this process's global symbol `symbol` resolves into ("" if none).
    static std::string libraryDefining(const char* symbol);

  private:
    struct CurrentScope;
    static void onWindowEvent(vtkObject* caller, unsigned long event, void* self, void* data);
    void makeCurrent();
    bool isCurrent() const;

    QSize size_;
    std::vector<unsigned char> pixels_;
    osmesa_context* context_ = nullptr;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkCallbackCommand> observer_;
};

} // namespace orienteer::ui
