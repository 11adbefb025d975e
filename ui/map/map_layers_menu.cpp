#include "ui/map/map_layers_menu.hpp"

#include <QAction>
#include <QMenu>

#include "ui/map/map_widget.hpp"

namespace vizir::ui {

QMenu* addMapLayersMenu(QMenu* parent, MapWidget* map) {
  QMenu* menu = parent->addMenu(QObject::tr("Map &Layers"));
  menu->setObjectName(QStringLiteral("mapLayersMenu"));
  auto add = [&](const QString& text, const char* name, bool MapPaintOptions::*layer) {
    QAction* a = menu->addAction(text);
    a->setObjectName(QString::fromLatin1(name));
    a->setCheckable(true);
    a->setChecked(map->paintOptions().*layer);
    QObject::connect(a, &QAction::toggled, map, [map, layer](bool on) {
      MapPaintOptions o = map->paintOptions();
      o.*layer = on;
      map->setPaintOptions(o);
    });
  };
  add(QObject::tr("&Graticule"), "mapLayerGraticule", &MapPaintOptions::graticule);
  add(QObject::tr("&Night Side"), "mapLayerNight", &MapPaintOptions::night);
  add(QObject::tr("Ground &Track"), "mapLayerGroundTrack", &MapPaintOptions::groundTrack);
  add(QObject::tr("&Swath and Footprint"), "mapLayerSwath", &MapPaintOptions::swath);
  add(QObject::tr("T&argets"), "mapLayerTargets", &MapPaintOptions::targets);
  return menu;
}

QAction* mapLayerAction(QMenu* menu, const QString& name) {
  for (QAction* a : menu->actions())
    if (a->objectName() == name) return a;
  return nullptr;
}

}  // namespace vizir::ui
