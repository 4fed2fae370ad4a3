#pragma once
// File ▸ Build map…: the method and, for the omnimodel methods (thesis ch. 5), the C-space
// depth, the workspace depth and the thread count. `analytic` (the precise map of ch. 6) has
// none of these, so the three are disabled while it is chosen and enabled again for the others.
#include "orienteer/ui/map_build_job.hpp"

#include <QDialog>

#include <string>

class QComboBox;
class QSpinBox;

namespace orienteer::ui {

class BuildMapDialog : public QDialog {
    Q_OBJECT
  public:
    /// Offers MapBuildJob::methods(), `preferred` chosen when it is one of them.
    explicit BuildMapDialog(const std::string& preferred, QWidget* parent = nullptr);

    /// Chooses a method by name; false when the dialog does not offer it.
    bool setMethod(const std::string& method);
    /// What the dialog's fields ask for (depths and threads left at their defaults for
    /// analytic, which ignores them).
    MapBuildRequest request() const;

    QComboBox* methodBox() const { return method_; }
    QSpinBox* depthBox() const { return depth_; }
    QSpinBox* workspaceDepthBox() const { return workspaceDepth_; }
    QSpinBox* threadsBox() const { return threads_; }

  private:
    void methodChanged();

    QComboBox* method_ = nullptr;
    QSpinBox* depth_ = nullptr;
    QSpinBox* workspaceDepth_ = nullptr;
    QSpinBox* threads_ = nullptr;
};

} // namespace orienteer::ui
