// The Targets dock's content: a bar (Load GeoJSON…, the span "from"/"to" in seconds from the
// epoch, Opportunities, Plan, a progress bar and a cancel button), the mission's targets (name,
// kind, priority, editable, its windows on a timeline of the span (window_bands_delegate.hpp: a
// click selects the window), status: the verdict or, after a Plan, "planned" or "not planned",
// core's reason in its tooltip), and every window (target, start and end UTC, duration, least off-nadir
// angle, the Sun's elevation, the law, the smear, the verdict) of the latest computation;
// selecting a window asks for the time of its least off-nadir angle. It shows what it is given
// and emits what the user asks for: TargetsFeature does the rest.
#pragma once

#include <QWidget>

#include "ui/targets/targets_session.hpp"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QToolButton;

namespace vizir::ui {

class WindowBandsDelegate;

class TargetsDockWidget : public QWidget {
  Q_OBJECT

 public:
  /// The scenario's rule for a priority (mission_validate.cpp): a whole number in [0, 1000].
  static constexpr int kMaxPriority = 1000;
  enum TargetColumn { kName, kKind, kPriority, kWindows, kStatus, kTargetColumns };
  enum WindowColumn { kTarget, kStartUtc, kEndUtc, kDuration, kOffNadir, kSun, kLaw, kSmear, kVerdict, kWindowColumns };

  explicit TargetsDockWidget(QWidget* parent = nullptr);

  QTableWidget* targetsTable() const { return targets_; }
  QTableWidget* windowsTable() const { return windows_; }
  QPushButton* loadButton() const { return load_; }
  QPushButton* opportunitiesButton() const { return opportunities_; }
  QPushButton* planButton() const { return plan_; }
  QToolButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QDoubleSpinBox* fromBox() const { return from_; }
  QDoubleSpinBox* toBox() const { return to_; }
  QLabel* stateLabel() const { return state_; }

 public slots:
  /// The document's targets (the list follows every edit).
  void setMission(const vizir::Mission& mission);
  /// The latest computation (null: none); `stale` when the mission has changed since.
  void setRun(const vizir::ui::TargetsRunPtr& run, bool stale);
  void setBusy(bool busy);
  void setProgress(double fraction, const QString& stage);
  /// The window's time: the red line across the targets' windows.
  void setTime(double t_s);

 signals:
  void loadRequested();
  void opportunitiesRequested(double t0_s, double t1_s);
  void planRequested(double t0_s, double t1_s);
  void cancelRequested();
  void priorityEdited(int target, int priority);
  void windowSelected(double t_s);

 private:
  void fillTargets();
  void fillWindows();
  void updateButtons();
  bool eventFilter(QObject* watched, QEvent* event) override;

  Mission mission_;
  TargetsRunPtr run_;
  bool stale_ = false;
  bool busy_ = false;
  bool filling_ = false;
  QPushButton* load_;
  QDoubleSpinBox* from_;
  QDoubleSpinBox* to_;
  QPushButton* opportunities_;
  QPushButton* plan_;
  QToolButton* cancel_;
  QProgressBar* progress_;
  QLabel* state_;
  QTableWidget* targets_;
  QTableWidget* windows_;
  WindowBandsDelegate* bands_;
};

}  // namespace vizir::ui
