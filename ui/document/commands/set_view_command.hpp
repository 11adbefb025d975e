// Sets the mission's "view" section (the 3D view's camera: drag, wheel, view kind). Consecutive
// changes of one gesture (a drag, a burst of wheel steps) merge into one undo step.
#pragma once

#include <QUndoCommand>
#include <optional>

#include "core/mission/mission.hpp"

namespace vizir::ui {

class MissionDocument;

class SetViewCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x56494557;  // "VIEW"

  /// `gesture` numbers the user's gestures: commands of the same gesture merge.
  SetViewCommand(MissionDocument* doc, const ViewSpec& after, quint64 gesture);
  void undo() override;
  void redo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  MissionDocument* doc_;
  std::optional<ViewSpec> before_;
  ViewSpec after_;
  quint64 gesture_;
};

}  // namespace vizir::ui
