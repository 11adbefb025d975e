// The most general edit: the whole mission before and after. Finer commands (move a waypoint,
// change an orbit field) will sit beside it, one class a file, and may merge by id.
#pragma once

#include <QUndoCommand>

#include "core/mission/mission.hpp"

namespace vizir::ui {

class MissionDocument;

class ReplaceMissionCommand : public QUndoCommand {
 public:
  ReplaceMissionCommand(MissionDocument* doc, Mission after, const QString& text,
                        QUndoCommand* parent = nullptr);
  void undo() override;
  void redo() override;

 private:
  MissionDocument* doc_;
  Mission before_;
  Mission after_;
};

}  // namespace vizir::ui
