#include "orienteer/ui/build_map_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace orienteer::ui {

namespace {

bool usesDepthAndThreads(const std::string& method) {
    return method != "analytic";
}

} // namespace

BuildMapDialog::BuildMapDialog(const std::string& preferred, QWidget* parent) : QDialog(parent) {
    setWindowTitle("Build map");
    auto* form = new QFormLayout(this);
    method_ = new QComboBox(this);
    for (const std::string& m : MapBuildJob::methods())
        method_->addItem(QString::fromStdString(m));
    form->addRow("Method", method_);
    depth_ = new QSpinBox(this);
    depth_->setRange(-1, 16);
    depth_->setValue(-1);
    depth_->setSpecialValueText("default");
    form->addRow("C-space depth", depth_);
    workspaceDepth_ = new QSpinBox(this);
    workspaceDepth_->setRange(-1, 16);
    workspaceDepth_->setValue(-1);
    workspaceDepth_->setSpecialValueText("default");
    form->addRow("Workspace depth", workspaceDepth_);
    threads_ = new QSpinBox(this);
    threads_->setRange(0, 256);
    threads_->setSpecialValueText("all cores");
    form->addRow("Threads", threads_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(method_, &QComboBox::currentIndexChanged, this, &BuildMapDialog::methodChanged);
    setMethod(preferred);
    methodChanged();
}

bool BuildMapDialog::setMethod(const std::string& method) {
    const int i = method_->findText(QString::fromStdString(method));
    if (i < 0) return false;
    method_->setCurrentIndex(i);
    return true;
}

void BuildMapDialog::methodChanged() {
    const bool on = usesDepthAndThreads(method_->currentText().toStdString());
    const QString why = on ? QString() : "analytic maps are exact: depths and threads do not apply";
    for (QSpinBox* box : {depth_, workspaceDepth_, threads_}) {
        box->setEnabled(on);
        box->setToolTip(why);
    }
}

MapBuildRequest BuildMapDialog::request() const {
    MapBuildRequest r;
    r.method = method_->currentText().toStdString();
    if (usesDepthAndThreads(r.method)) {
        r.depth = depth_->value();
        r.workspaceDepth = workspaceDepth_->value();
        r.threads = static_cast<unsigned>(threads_->value());
    }
    return r;
}

} // namespace orienteer::ui
