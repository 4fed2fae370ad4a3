#pragma once
// The Drive panel (thesis §9.6.1, Figure 9.2; docs/ui.md "Drive mode"): mechanism behaviour in
// the window. With Drive mode on, a move of a driven DOF's slider is carried out by the
// mapmakers' drive (motion/drive.hpp) from the current configuration to the new driven values:
// the free DOFs move only as contact pushes them, the fixed ones stay. The bodies are put at the
// drive's end state, so the free sliders follow and, at a jam, the driven slider stops where the
// mechanism jammed.
//
// The panel shows the outcome of the last drive (reached, jammed in red, or why none ran), a
// log of the contact events — a pair of bodies that begins to touch, named as `cspace drive`
// names them (motion/drive_contacts.hpp), with the scene's interference test when it has one —
// and draws the states the drives passed through as a polyline in the C-space slice.
//
// A drive on an analytic map is exact; most take milliseconds, but a long one along a curved
// contact (traced chord by chord) can take most of a second, so drives run on a worker thread
// (DriveJob). Slider events that arrive while one runs are coalesced: when it ends, the latest
// of them is driven from where it ended. Over a cell-tree map the drive is approximate
// (motion/drive_cells.hpp) and a note under the outcome says so.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"

#include <QColor>
#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;

namespace orienteer::mapmakers {
class InterferenceChecker;
}

namespace orienteer::ui {

class ConfigurationModel;
class CSpaceSliceView;
class DriveJob;

struct DriveOutcome {
    enum class Kind {
        NotDriven, ///< no driven DOF changes: not a drive (the caller moves as usual)
        Started,   ///< a drive runs (or waits for the running one): driveEnded follows
        Reached,   ///< the driven DOFs reached their targets
        Jammed,    ///< no admissible motion advances the driven DOFs (result.t: where)
        Refused    ///< no drive ran (no map, a map of another kind, bad start): `message`
    } kind = Kind::NotDriven;
    mapmakers::DriveResult result;
    QString message;
};

class DrivePanel : public QWidget {
    Q_OBJECT
  public:
    /// Item data of a log row: the event's drive parameter t (double), and the two bodies
    /// ("a b"; empty on a jam row).
    static constexpr int kTRole = Qt::UserRole;
    static constexpr int kBodiesRole = Qt::UserRole + 1;

    /// Follows `model`; draws on `slice` (may be null). Both must outlive the panel.
    DrivePanel(ConfigurationModel* model, CSpaceSliceView* slice, QWidget* parent = nullptr);
    ~DrivePanel() override;

    /// Starts a drive from the current configuration: each driven DOF (roles, one per DOF)
    /// towards its value in `to`, free DOFs complying, fixed ones held. Returns NotDriven,
    /// Refused or Started; when the drive ends the bodies are placed at its end, the contact
    /// events logged, the trajectory extended and driveEnded emitted. While a drive runs, the
    /// request waits, replacing any that waited before it.
    DriveOutcome driveTo(const mapmakers::Configuration& to,
                         const std::vector<mapmakers::DriveRole>& roles);
    /// A drive runs or waits.
    bool busy() const;
    /// Blocks (processing events) until no drive runs or waits.
    void waitForDrives();
    /// The outcome of the last drive that ended (Reached, Jammed or Refused), or NotDriven.
    const DriveOutcome& lastOutcome() const { return last_; }
    /// Empties the log and the trajectory.
    void clear();

    QLabel* stateLabel() const { return state_; }
    /// What a drive over the map can claim (shown for cell-tree maps only).
    QLabel* noteLabel() const { return note_; }
    QListWidget* log() const { return log_; }
    QPushButton* clearButton() const { return clear_; }
    /// Every state the drives since the last clear passed through, in order.
    const std::vector<std::vector<double>>& trajectory() const { return trajectory_; }
    bool jammed() const { return jammed_; }
    static QColor jamColour();

  signals:
    void driveEnded(const orienteer::ui::DriveOutcome& outcome);

  private:
    void finish(const mapmakers::DriveResult& r, const mapmakers::DriveRequest& request);
    void fail(const QString& why);
    void startNext();
    DriveOutcome refuse(const QString& why);
    void showState(const QString& text, const QColor& fill);
    /// Appends the drive's contact events (and a jam row when `logJam`).
    void logDrive(const mapmakers::DriveResult& r, bool logJam);

    ConfigurationModel* model_;
    CSpaceSliceView* slice_;
    DriveJob* job_;
    mapmakers::DriveRequest running_;             ///< the drive the job runs
    std::optional<mapmakers::DriveRequest> next_; ///< the latest request that waits (from: unset)
    DriveOutcome last_;
    std::unique_ptr<mapmakers::InterferenceChecker> truth_; ///< null: names from the DOFs
    bool truthTried_ = false;
    std::vector<std::vector<double>> trajectory_;
    bool jammed_ = false;
    int drives_ = 0; ///< drives since the last clear, numbering the log's rows
    QLabel* state_ = nullptr;
    QLabel* note_ = nullptr;
    QListWidget* log_ = nullptr;
    QPushButton* clear_ = nullptr;
};

} // namespace orienteer::ui
