// What the map shows, independent of how it is drawn: the mission's routes (the document's
// current points, so edits appear at once), the latest computation (ground track, traces,
// swaths), the current time with what belongs to it (sub-solar point, each array's footprint,
// the swath swept so far), the selection and the targets' verdicts. The painter reads it; the
// widget edits the view.
#pragma once

#include <QImage>
#include <QObject>
#include <optional>
#include <vector>

#include "core/mission/mission.hpp"
#include "ui/map/map_view.hpp"
#include "core/planning/route_curvature_marks.hpp"
#include "core/planning/route_visibility.hpp"
#include "ui/targets/target_verdicts.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class MapModel : public QObject {
  Q_OBJECT

 public:
  /// Debian's xplanet-images day map (NASA Blue Marble, public domain).
  static constexpr const char* kDayImagePath = "/usr/share/xplanet/images/earth.jpg";

  explicit MapModel(QObject* parent = nullptr);

  /// Null when the image is missing: the painter uses a plain ocean colour.
  const QImage& dayImage() const { return day_; }
  /// Why there is no day image ("" when there is one).
  const QString& dayImageProblem() const { return dayProblem_; }

  const Mission& mission() const { return mission_; }
  const ComputeResultPtr& result() const { return result_; }
  double time_s() const { return t_s_; }
  /// Sub-solar point at the current time (needs a result for the clock and Earth rotation).
  const std::optional<GeoDeg>& subSolar() const { return subSolar_; }
  /// Route whose guidance is active now, and each array's left/centre/right ground points.
  int activeRoute() const { return active_; }
  const std::vector<std::vector<GeoTimePoint>>& footprint() const { return footprint_; }

  int selectedRoute() const { return selRoute_; }
  int selectedPoint() const { return selPoint_; }
  /// Points of a route shown while it is dragged (overrides the mission's until cleared).
  void setPreview(int route, std::vector<LatLonDeg> points);
  void clearPreview();
  std::vector<LatLonDeg> pointsOf(int route) const;

  /// The selected route's visibility (route_visibility.hpp) over the computed span, for the
  /// current points (the preview while dragging): windows on the ground track, and each point's
  /// smallest off-nadir angle during the route's span. route -1: nothing selected with points,
  /// or no computed orbit yet.
  struct Visibility {
    int route = -1;
    std::vector<TimeWindow> windows;
    std::vector<double> point_off_nadir_deg;
  };
  const Visibility& visibility() const { return visibility_; }
  /// Curvature marks of each route (route_curvature_marks.hpp; nullopt but for curve routes of
  /// three points or more), for the current points (the preview while dragging). Computed when
  /// the mission, the result or a preview changes, never while painting.
  const std::optional<RouteCurvatureMarks>& curvatureMarks(int route) const;
  /// Each mission target's verdict for the Targets layer (the Targets dock's latest result).
  const std::vector<TargetStatus>& targetStatuses() const { return targetStatuses_; }
  /// t snapped into the nearest window in which `points` are seen (t itself when none).
  double snapStart(const std::vector<LatLonDeg>& points, double height_m, double t_s) const;
  /// The start of a route being drawn (core/planning/route_start.hpp: the visibility window
  /// nearest to where it was drawn that holds the whole route), whole seconds inside the window;
  /// nullopt without a computed orbit or when no window holds it.
  std::optional<double> drawnRouteStart(const RouteSpec& spec, const std::vector<LatLonDeg>& points) const;

 public slots:
  void setMission(const vizir::Mission& m);
  void setResult(const vizir::ui::ComputeResultPtr& r);
  void setTime(double t_s);
  void select(int route, int point = -1);
  void setTargetStatuses(const std::vector<vizir::ui::TargetStatus>& status);

 signals:
  void changed();
  void selectionChanged(int route, int point);

 private:
  void updateInstant();
  void updateVisibility();
  void updateCurvature(int route);  ///< -1: every route

  QImage day_;
  QString dayProblem_;
  Mission mission_;
  ComputeResultPtr result_;
  /// The orbit a drawn route's start is searched on: the result's span widened by an orbit on
  /// each side (a route may be drawn on a pass the routes do not cover yet), built on demand.
  mutable std::shared_ptr<const GuidanceEnvironment> startEnv_;
  mutable const ComputeResult* startEnvOf_ = nullptr;
  mutable double startT0_s_ = 0.0, startT1_s_ = 0.0;
  double t_s_ = 0.0;
  std::optional<GeoDeg> subSolar_;
  int active_ = -1;
  std::vector<std::vector<GeoTimePoint>> footprint_;
  int selRoute_ = -1, selPoint_ = -1;
  int previewRoute_ = -1;
  std::vector<LatLonDeg> preview_;
  Visibility visibility_;
  std::vector<std::optional<RouteCurvatureMarks>> curvature_;
  std::vector<TargetStatus> targetStatuses_;
};

}  // namespace vizir::ui
