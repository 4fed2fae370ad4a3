#include "bench/plot/bench_plot.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkCommand.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

namespace orienteer::bench::plot {

namespace {

template <class T> using Ptr = vtkSmartPointer<T>;

std::string libraryDefining(const char* symbol) {
    void* address = dlsym(RTLD_DEFAULT, symbol);
    Dl_info info{};
    if (address == nullptr || dladdr(address, &info) == 0 || info.dli_fname == nullptr) return {};
    return info.dli_fname;
}

// docs/architecture.md "Rendering": GL must resolve into libOSMesa and GLEW's lookups into the
// project's remedy library, or every picture is silently black.
void checkLinkOrder() {
    const std::string gl = libraryDefining("glClear");
    const std::string lookup = libraryDefining("glXGetProcAddressARB");
    if (gl.find("libOSMesa") == std::string::npos ||
        lookup.find("orienteer_glremedy") == std::string::npos)
        throw PlotError("bench plots need libOSMesa and liborienteer_glremedy first on the "
                        "executable's link line (glClear resolves into '" +
                        gl + "', glXGetProcAddressARB into '" + lookup + "')");
}

/// An OSMesa context (GL 3.2 core, RGBA, depth 24) on a buffer of its own, current for the
/// object's lifetime, with a vtkGenericOpenGLRenderWindow told so.
class Canvas {
  public:
    Canvas(int width, int height)
        : width_(width), height_(height),
          pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0) {
        checkLinkOrder();
        const int attributes[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  24,
                                  OSMESA_STENCIL_BITS,
                                  8,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  3,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  2,
                                  0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context_ == nullptr)
            throw PlotError("OSMesa refused an OpenGL 3.2 core-profile context (Debian package "
                            "libosmesa6)");
        makeCurrent();
        window_ = Ptr<vtkGenericOpenGLRenderWindow>::New();
        observer_ = Ptr<vtkCallbackCommand>::New();
        observer_->SetClientData(this);
        observer_->SetCallback(&Canvas::onWindowEvent);
        for (unsigned long event :
             {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
              vtkCommand::WindowSupportsOpenGLEvent, vtkCommand::WindowIsDirectEvent})
            window_->AddObserver(event, observer_);
        window_->SetMultiSamples(0);
        window_->SetSize(width, height);
        window_->SetIsDirect(true);
        window_->SetSupportsOpenGL(true);
        window_->SetIsCurrent(true);
        // VTK draws into its own framebuffer and blits it into OSMesa's (our buffer).
        window_->SetFrameBlitModeToBlitToCurrent();
        renderer_ = Ptr<vtkRenderer>::New();
        renderer_->SetBackground(1, 1, 1);
        window_->AddRenderer(renderer_);
    }
    ~Canvas() {
        makeCurrent();
        window_->Finalize();
        window_->RemoveObserver(observer_);
        renderer_ = nullptr;
        window_ = nullptr;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    vtkRenderer* renderer() const { return renderer_; }

    /// Renders and returns the picture, bottom row first (VTK's image order), alpha 255.
    Ptr<vtkImageData> render() {
        makeCurrent();
        window_->Render();
        glFinish();
        auto image = Ptr<vtkImageData>::New();
        image->SetDimensions(width_, height_, 1);
        image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
        auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
        std::memcpy(out, pixels_.data(), pixels_.size());
        for (std::size_t i = 3; i < pixels_.size(); i += 4)
            out[i] = 0xff;
        return image;
    }

  private:
    void makeCurrent() {
        if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_))
            throw PlotError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                            std::to_string(height_) + " buffer");
        OSMesaPixelStore(OSMESA_Y_UP, 1); // bottom row first, as vtkImageData
        if (window_) window_->SetIsCurrent(true);
    }
    static void onWindowEvent(vtkObject*, unsigned long event, void* self, void* data) {
        auto* owner = static_cast<Canvas*>(self);
        switch (event) {
        case vtkCommand::WindowMakeCurrentEvent:
            owner->makeCurrent();
            break;
        case vtkCommand::WindowIsCurrentEvent:
            *static_cast<bool*>(data) = OSMesaGetCurrentContext() == owner->context_;
            break;
        case vtkCommand::WindowSupportsOpenGLEvent:
        case vtkCommand::WindowIsDirectEvent:
            *static_cast<int*>(data) = 1;
            break;
        default:
            break;
        }
    }

    int width_, height_;
    std::vector<unsigned char> pixels_;
    OSMesaContext context_ = nullptr;
    Ptr<vtkGenericOpenGLRenderWindow> window_;
    Ptr<vtkRenderer> renderer_;
    Ptr<vtkCallbackCommand> observer_;
};

void styleAxis(vtkAxis* axis, const std::string& title) {
    axis->SetTitle(title);
    axis->GetTitleProperties()->SetFontSize(16);
    axis->GetTitleProperties()->BoldOff();
    axis->GetLabelProperties()->SetFontSize(13);
    axis->SetGridVisible(true);
}

/// Decades around [lo, hi] for a log axis (VTK's automatic range cuts curves at the ends).
void fixLogRange(vtkAxis* axis, double lo, double hi) {
    if (!(lo > 0) || !(hi >= lo)) return;
    // A little headroom: a point just under a decade is not drawn on the frame.
    const double a = std::pow(10.0, std::floor(std::log10(lo / 1.3)));
    double b = std::pow(10.0, std::ceil(std::log10(hi * 1.3)));
    if (b <= a) b = a * 10;
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetUnscaledRange(a, b);
}

} // namespace

Rgb colour(std::size_t i) {
    // Colour-blind-safe palette (Okabe & Ito), darkened yellow for a white background.
    static const Rgb kPalette[] = {{0, 114, 178},  {213, 94, 0},  {0, 158, 115}, {204, 121, 167},
                                   {86, 180, 233}, {230, 159, 0}, {0, 0, 0},     {170, 140, 0}};
    return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

std::string outputPath(const std::string& dir, const std::string& file) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw PlotError("--plot " + dir + ": cannot create the directory (" + ec.message() + ")");
    return dir + "/" + file;
}

void writePng(const Chart& chart, const std::string& path) {
    if (chart.width <= 0 || chart.height <= 0)
        throw PlotError(path + ": chart size must be positive");
    Canvas canvas(chart.width, chart.height);
    auto xy = Ptr<vtkChartXY>::New();
    xy->SetTitle(chart.title);
    xy->GetTitleProperties()->SetFontSize(18);
    xy->SetShowLegend(true);
    xy->GetLegend()->SetLabelSize(13);
    xy->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
    xy->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    styleAxis(xy->GetAxis(vtkAxis::BOTTOM), chart.xTitle);
    styleAxis(xy->GetAxis(vtkAxis::LEFT), chart.yTitle);

    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    double xlo = lo, xhi = -lo;
    bool integralX = true;                         // depths, counts: ticks on whole numbers only
    bool right = false;                            // a series on the right-hand axis
    std::vector<std::pair<double, double>> placed; // left-axis points, for the legend's corner
    std::size_t drawn = 0;
    for (const Series& s : chart.series) {
        if (s.x.size() != s.y.size())
            throw PlotError(path + ": series '" + s.name + "' has " + std::to_string(s.x.size()) +
                            " x values but " + std::to_string(s.y.size()) + " y values");
        auto table = Ptr<vtkTable>::New();
        auto xs = Ptr<vtkDoubleArray>::New();
        auto ys = Ptr<vtkDoubleArray>::New();
        xs->SetName("x");
        ys->SetName(s.name.c_str());
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!std::isfinite(s.y[i]) || (chart.logY && s.y[i] <= 0)) continue;
            xs->InsertNextValue(s.x[i]);
            ys->InsertNextValue(s.y[i]);
            if (!s.rightAxis) lo = std::min(lo, s.y[i]), hi = std::max(hi, s.y[i]);
            xlo = std::min(xlo, s.x[i]);
            xhi = std::max(xhi, s.x[i]);
            integralX = integralX && s.x[i] == std::round(s.x[i]);
        }
        if (xs->GetNumberOfTuples() == 0) continue;
        table->AddColumn(xs);
        table->AddColumn(ys);
        vtkPlot* p = xy->AddPlot(chart.pointsOnly ? vtkChart::POINTS : vtkChart::LINE);
        p->SetInputData(table, 0, 1);
        // A series drawn exactly over an earlier one says so in the legend.
        std::string label = s.name;
        for (const Series* e = chart.series.data(); e != &s; ++e)
            if (e->x == s.x && e->y == s.y && e->rightAxis == s.rightAxis) {
                label += " (= " + e->name + ")";
                break;
            }
        p->SetLabel(label);
        p->SetColor(s.rgb[0], s.rgb[1], s.rgb[2], 255);
        const float under =
            chart.layered
                ? 1.5f * static_cast<float>(chart.series.size() - 1 - (&s - chart.series.data()))
                : 0.0f;
        p->SetWidth((s.dashed ? 2.0f : 2.5f) + under);
        if (s.dashed) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
        if (auto* points = vtkPlotPoints::SafeDownCast(p)) {
            points->SetMarkerStyle(s.dashed ? vtkPlotPoints::CROSS : vtkPlotPoints::CIRCLE);
            points->SetMarkerSize((chart.pointsOnly ? 12.0f : 8.0f) + 0.5f * under);
        }
        if (s.rightAxis) {
            xy->SetPlotCorner(p, 1); // x bottom, y right
            right = true;
        } else {
            for (vtkIdType i = 0; i < xs->GetNumberOfTuples(); ++i)
                placed.emplace_back(xs->GetValue(i), ys->GetValue(i));
        }
        ++drawn;
    }
    if (drawn == 0) throw PlotError(path + ": '" + chart.title + "' has no points to draw");
    if (right) styleAxis(xy->GetAxis(vtkAxis::RIGHT), chart.y2Title);
    // The legend goes in the upper corner that fewer left-axis points reach.
    {
        const auto level = [&](double v) { return chart.logY ? std::log10(v) : v; };
        const double ylo = level(lo), yhi = level(hi);
        int leftHits = 0, rightHits = 0;
        for (const auto& [px, py] : placed) {
            const double u = xhi > xlo ? (px - xlo) / (xhi - xlo) : 0.5;
            const double v = yhi > ylo ? (level(py) - ylo) / (yhi - ylo) : 0.5;
            if (v < 0.6) continue;
            leftHits += u < 0.45;
            rightHits += u > 0.55;
        }
        xy->GetLegend()->SetHorizontalAlignment(
            leftHits > rightHits && !right ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
    }
    vtkAxis* y = xy->GetAxis(vtkAxis::LEFT);
    if (chart.logY) {
        y->SetLogScale(true);
        fixLogRange(y, lo, hi);
    }
    vtkAxis* x = xy->GetAxis(vtkAxis::BOTTOM);
    if (chart.xLabels.empty() && integralX && xhi - xlo <= 24) {
        auto positions = Ptr<vtkDoubleArray>::New();
        for (double at = xlo; at <= xhi; ++at)
            positions->InsertNextValue(at);
        x->SetCustomTickPositions(positions);
        x->SetBehavior(vtkAxis::FIXED);
        const double pad = xhi > xlo ? 0.02 * (xhi - xlo) : 0.5;
        x->SetRange(xlo - pad, xhi + pad);
    } else if (!chart.xLabels.empty()) {
        auto positions = Ptr<vtkDoubleArray>::New();
        auto labels = Ptr<vtkStringArray>::New();
        for (const auto& [at, text] : chart.xLabels) {
            positions->InsertNextValue(at);
            labels->InsertNextValue(text);
            xlo = std::min(xlo, at);
            xhi = std::max(xhi, at);
        }
        x->SetCustomTickPositions(positions, labels);
        x->GetLabelProperties()->SetOrientation(25);
        x->GetLabelProperties()->SetJustificationToRight();
        x->SetBehavior(vtkAxis::FIXED);
        x->SetRange(xlo - 0.5, xhi + 0.5);
    }

    auto actor = Ptr<vtkContextActor>::New();
    actor->GetScene()->AddItem(xy);
    canvas.renderer()->AddActor(actor);
    auto image = canvas.render();

    // Written beside the target then renamed: never a half-written PNG at `path`.
    const std::string partial = path + ".partial";
    auto writer = Ptr<vtkPNGWriter>::New();
    writer->SetFileName(partial.c_str());
    writer->SetInputData(image);
    writer->Write();
    std::error_code ec;
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(partial))
        throw PlotError(path + ": cannot write the PNG");
    std::filesystem::rename(partial, path, ec);
    if (ec) {
        std::filesystem::remove(partial, ec);
        throw PlotError(path + ": cannot write the PNG (" + ec.message() + ")");
    }
}

} // namespace orienteer::bench::plot
