// View > Map Layers: one checkable entry per layer of MapPaintOptions (graticule, night side,
// ground track, swath and footprint, targets), each turning its layer on or off in the map.
#pragma once

class QMenu;
class QAction;
class QString;

namespace vizir::ui {

class MapWidget;

QMenu* addMapLayersMenu(QMenu* parent, MapWidget* map);
/// The entry of `menu` (from addMapLayersMenu) whose object name is `name` ("mapLayerTargets", ...).
QAction* mapLayerAction(QMenu* menu, const QString& name);

}  // namespace vizir::ui
