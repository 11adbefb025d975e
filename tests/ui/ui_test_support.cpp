#include "tests/ui/ui_test_support.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <stdexcept>

#include "core/mission/mission_json.hpp"
#include "ui/worker/mission_computation.hpp"

namespace vizir::ui::test {

void isolateSettings(const QTemporaryDir& dir) {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("VizirTest"));
  QCoreApplication::setApplicationName(QStringLiteral("vizir-ui-test"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.filePath("settings"));
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.filePath("settings"));
  QSettings().clear();
}

Mission sampleMission() {
  Mission m;
  m.orbit.raan_deg = 131.0;
  m.spacecraft.min_torque_N_m = 1e-7;
  RouteSpec track;
  track.kind = RouteKind::Track;
  track.law = LawKind::Alignment;
  track.start_s = 535.0;
  track.duration_s = 80.0;
  track.start_roll_deg = -30.0;
  track.start_pitch_deg = 20.0;
  RouteSpec ortho;
  ortho.kind = RouteKind::Orthodromic;
  ortho.law = LawKind::Optimal;
  ortho.start_s = 700.0;
  ortho.duration_s = 60.0;
  ortho.points_deg = {{55.0, 37.0}, {56.0, 38.5}};
  RouteSpec curve;
  curve.kind = RouteKind::Curve;
  curve.law = LawKind::RouteFollowing;
  curve.start_s = 900.0;
  curve.name = "river";
  curve.points_deg = {{54.0, 36.0}, {54.5, 36.8}, {55.2, 37.1}};
  m.routes = {track, ortho, curve};
  return m;
}

void writeMission(const Mission& m, const QString& path) {
  writeText(path, QByteArray::fromStdString(missionToJson(m)));
}

QString demoMissionPath() {
  const QString p = QStringLiteral(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  return QFileInfo::exists(p) ? p : QString();
}

ComputeResultPtr computeDemo() { return computeMission(loadMission(demoMissionPath().toStdString())); }

QByteArray readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw std::runtime_error("cannot read " + path.toStdString());
  return f.readAll();
}

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(text) != text.size())
    throw std::runtime_error("cannot write " + path.toStdString());
}

}  // namespace vizir::ui::test
