#include "ui/report/report_writer.hpp"

#include <QApplication>
#include <QBuffer>
#include <QPainter>
#include <QPdfWriter>
#include <QTabWidget>
#include <QTextDocument>
#include <QUrl>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/earth/constants.hpp"
#include "core/guidance/optimal/imv_map.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/planning/route_figures.hpp"
#include "core/simulation/monte_carlo.hpp"
#include "core/util/errors.hpp"
#include "ui/imv/imv_map_canvas.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "ui/plots/plots_panel.hpp"
#include "ui/render/overlay.hpp"
#include "ui/render/scene_builder.hpp"
#include "ui/render/scene_renderer.hpp"

namespace vizir::ui {
namespace {

namespace fs = std::filesystem;

std::string pngBytes(const QImage& img) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!img.save(&buffer, "PNG")) throw std::runtime_error("PNG encoding failed");
  return bytes.toStdString();
}

std::string esc(const std::string& text) {
  return QString::fromStdString(text).toHtmlEscaped().toStdString();
}

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return std::isnan(v) ? "&ndash;" : "&infin;";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The route's map: the window's painter, centred on the route's ground trace with a margin.
QImage mapPicture(const ComputeResultPtr& result, int route, QSize size) {
  MapModel model;
  model.setMission(result->mission);
  model.setResult(result);
  const RouteOutcome& r = result->routes.at(static_cast<size_t>(route));
  model.setTime(0.5 * (r.t0_s + r.t1_s));
  model.select(route);
  MapView view;
  view.setSize(QSizeF(size));
  view.fitWorld();
  double lat_min = 90, lat_max = -90, lon_min = 540, lon_max = -540;
  for (const RouteGround& g : r.ground)
    for (const GeoTimePoint& p : g.trace) {
      lat_min = std::min(lat_min, p.lat_deg), lat_max = std::max(lat_max, p.lat_deg);
      lon_min = std::min(lon_min, p.lon_deg), lon_max = std::max(lon_max, p.lon_deg);
    }
  if (lat_min <= lat_max) {
    view.setCentre(0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max));
    const double dpp = std::max({(lon_max - lon_min) / size.width(), (lat_max - lat_min) / size.height(), 0.002}) * 3.0;
    view.zoomAt(QPointF(size.width() / 2.0, size.height() / 2.0), std::min(dpp, MapView::kMaxZoomDegPerPx) / view.degPerPx());
  }
  QImage img(size, QImage::Format_RGB32);
  img.fill(Qt::black);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  paintMap(p, view, model);
  return img;
}

// The Plots dock's charts of one route, one picture a tab.
std::vector<std::pair<std::string, QImage>> plotPictures(PlotsPanel& panel, int route) {
  panel.setSelectedRoute(route);
  QApplication::processEvents();
  std::vector<std::pair<std::string, QImage>> out;
  QTabWidget* tabs = panel.tabs();
  for (int i = 0; i < tabs->count(); ++i) {
    tabs->setCurrentIndex(i);
    QApplication::processEvents();
    out.emplace_back(tabs->tabText(i).toStdString(), tabs->currentWidget()->grab().toImage());
  }
  return out;
}

// The IMV maps dock's picture at t: the optimal law's transverse residual at the reference
// array's edges over +-40 degrees of pitch and roll, the guidance's attitude marked.
QImage imvMapPicture(const ComputeResult& result, const RouteOutcome& r, double t_s, QSize size) {
  ImvMapOptions o;
  o.law = MapLaw::Optimal;
  o.grid_deg = 40.0;
  o.step_deg = 2.0;
  o.reference_array = r.guidance->reference_array;
  o.t_s = t_s;
  auto grid = std::make_shared<const ImvMapGrid>(makeImvMapGrid(computeImvMap(*result.environment, o), o));
  ImvMapCanvas canvas;
  canvas.setAttribute(Qt::WA_DontShowOnScreen);
  canvas.resize(size);
  canvas.setGrid(grid);
  canvas.setQuantity(ImvMapQuantity::Transverse);
  const GuidanceSample s = r.sampleAt(t_s);
  canvas.setMarker(std::make_pair(s.angles.pitch_rad * kRadToDeg, s.angles.roll_rad * kRadToDeg));
  canvas.show();
  QApplication::processEvents();
  return canvas.grab().toImage();
}

// Every scalar of the mission file as "section/key = value" rows (routes have their own table).
void flatten(const nlohmann::ordered_json& j, const std::string& path, std::string& rows) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!(path.empty() && it.key() == "routes")) flatten(it.value(), path.empty() ? it.key() : path + "/" + it.key(), rows);
  } else if (j.is_array() && !j.empty() && (j.front().is_object() || j.front().is_array()) && path != "spacecraft/inertia_kg_m2") {
    for (size_t k = 0; k < j.size(); ++k) flatten(j[k], path + "/" + std::to_string(k), rows);
  } else {
    rows += "<tr><td>" + esc(path) + "</td><td>" + esc(j.dump()) + "</td></tr>\n";
  }
}

struct Picture {
  std::string file;  ///< name in DIR
  QImage image;
};

}  // namespace

void writeReport(const ComputeResultPtr& result, const std::string& mission_path, const std::string& dir,
                 const ReportOptions& options, const Progress& progress) {
  if (!result || !result->computation || !result->computation->plan)
    throw InputError(mission_path + ": no route has an answer: nothing to report" +
                     (result && !result->errors.empty() ? " (" + result->errors.front() + ")" : std::string()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError("--report " + dir + ": cannot create the folder");
  const Mission& mission = result->mission;
  const MissionPlan& computed = *result->computation;
  const std::vector<RouteFigures> figures = routeFigures(mission, computed);
  const int width = options.picture_width;
  const QSize picture(width, width / 2), half(width / 2, width * 2 / 5);
  std::vector<Picture> pictures;
  auto picture_ref = [&](const std::string& name, QImage img, int shown_width) {
    pictures.push_back({name, std::move(img)});
    return "<img src=\"" + name + "\" width=\"" + std::to_string(shown_width) + "\"/>";
  };

  std::string html;
  const std::string title = fs::path(mission_path).stem().string();
  html += "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"/><title>Vizir report: " + esc(title) +
          "</title>\n<style>body{font-family:'DejaVu Sans',sans-serif;font-size:10pt;margin:2em;} "
          "table{border-collapse:collapse;} td,th{border:1px solid #999;padding:2px 6px;text-align:left;} "
          "th{background:#eee;} .pass{color:#1a7f37;} .marginal{color:#b07800;} .fail{color:#c02020;} "
          "h2{margin-top:1.5em;border-bottom:1px solid #999;}</style></head><body>\n";
  html += "<h1>Vizir report: " + esc(title) + "</h1>\n<p>Mission file <code>" + esc(mission_path) +
          "</code>, epoch " + esc(mission.epoch_utc) + ".</p>\n";

  // Routes table.
  html += "<h2>Routes</h2>\n<table><tr><th>#</th><th>name</th><th>kind</th><th>law</th><th>start, s</th>"
          "<th>duration, s</th><th>off-nadir, deg</th><th>guidance smear, px</th><th>closed-loop smear, px</th>"
          "<th>verdict</th></tr>\n";
  for (const RouteFigures& f : figures) {
    html += "<tr><td>" + std::to_string(f.route_index) + "</td><td>" + esc(f.name) + "</td><td>" + f.kind +
            "</td><td>" + f.law + "</td><td>" + num(f.start_s, 6) + "</td><td>" + num(f.duration_s, 5) + "</td><td>" +
            (f.computed ? num(f.off_nadir_min_deg, 3) + " &ndash; " + num(f.off_nadir_max_deg, 3) : "") + "</td><td>" +
            (f.computed ? num(f.guidance_smear_px, 3) : "") + "</td><td>" + (f.simulated ? num(f.sim_smear_px, 3) : "") +
            "</td><td class=\"" + (f.computed ? f.verdict : std::string("fail")) + "\">" + esc(f.verdict) + "</td></tr>\n";
  }
  html += "</table>\n<p>Smear: 002 §1.2 asks for at most 0.3&ndash;0.5 px (pass up to 0.3, marginal up to "
          "0.5); the verdict is the closed loop's when simulated.</p>\n";

  // What was refused or warned.
  if (!result->errors.empty() || !result->warnings.empty()) {
    html += "<h2>Refused and warned</h2>\n<ul>\n";
    for (const std::string& e : result->errors) html += "<li class=\"fail\">" + esc(mission_path + ": " + e) + "</li>\n";
    for (const std::string& w : result->warnings) html += "<li class=\"marginal\">" + esc(mission_path + ": " + w) + "</li>\n";
    html += "</ul>\n";
  }

  // Each computed route.
  PlotsPanel plots;
  plots.setAttribute(Qt::WA_DontShowOnScreen);
  plots.resize(width, width * 9 / 20);
  plots.setResult(result);
  plots.show();
  auto plan = result->full_plan;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::SceneBuilder> builder;
  if (plan && render::openGlAvailable()) {
    builder = std::make_unique<render::SceneBuilder>(mission, plan, result->span_t0_s, result->span_t1_s);
    renderer = std::make_unique<render::SceneRenderer>(picture);
  }
  const ViewSpec view = missionView(mission);
  int done = 0;
  for (const RouteFigures& f : figures) {
    progress(double(done++) / std::max<size_t>(1, figures.size()), "route " + std::to_string(f.route_index));
    const std::string label = "Route " + std::to_string(f.route_index) + (f.name.empty() ? "" : " &laquo;" + esc(f.name) + "&raquo;");
    html += "<h2>" + label + "</h2>\n";
    if (!f.computed) {
      html += "<p class=\"fail\">" + esc(f.error) + "</p>\n";
      continue;
    }
    for (const std::string& w : f.warnings) html += "<p class=\"marginal\">" + esc(w) + "</p>\n";
    const RouteOutcome& r = result->routes.at(static_cast<size_t>(f.route_index));
    const double mid = 0.5 * (r.t0_s + r.t1_s);
    const std::string stem = "route" + std::to_string(f.route_index);
    html += "<table><tr><th>off-nadir</th><td>" + num(f.off_nadir_min_deg, 4) + " &ndash; " + num(f.off_nadir_max_deg, 4) +
            " deg</td></tr><tr><th>worst smear (guidance)</th><td>" + num(f.guidance_smear_px, 3) + " px</td></tr>";
    if (f.simulated)
      html += "<tr><th>worst smear (closed loop)</th><td>" + num(f.sim_smear_px, 3) + " px</td></tr><tr><th>attitude error</th><td>" +
              num(f.max_attitude_error_arcsec, 3) + " arcsec (000 §3.3 bound " + num(f.bound_attitude_error_arcsec, 3) +
              ")</td></tr><tr><th>rate error</th><td>" + num(f.max_rate_error_deg_s, 3) + " deg/s (bound " +
              num(f.bound_rate_error_deg_s, 3) + ")</td></tr><tr><th>pointing error</th><td>" + num(f.max_pointing_error_m, 3) +
              " m</td></tr><tr><th>saturated</th><td>" + num(100.0 * f.saturated_fraction, 3) + " % of the time</td></tr>";
    html += "</table>\n<p>Map at t = " + num(mid, 6) + " s:<br/>" + picture_ref(stem + "_map.png", mapPicture(result, f.route_index, picture), width) + "</p>\n";
    if (renderer) {
      render::SceneState scene = builder->at(mid);
      QImage frame = renderer->render(scene, view);
      if (!frame.isNull()) {
        render::paintOverlay(frame, scene);
        html += "<p>3D view at t = " + num(mid, 6) + " s:<br/>" + picture_ref(stem + "_3d.png", frame, width) + "</p>\n";
      }
    } else {
      html += "<p>3D view: no OpenGL on this platform (run on the osmesa platform or a display).</p>\n";
    }
    int k = 0;
    for (auto& [tab, img] : plotPictures(plots, f.route_index))
      html += "<p>" + esc(tab) + ":<br/>" + picture_ref(stem + "_plot" + std::to_string(k++) + ".png", img, width) + "</p>\n";
    html += "<p>IMV map at t = " + num(mid, 6) + " s (optimal law, transverse residual at the reference array's edges, "
            "mm/s; the cross is the guidance's attitude):<br/>" +
            picture_ref(stem + "_imv_map.png", imvMapPicture(*result, r, mid, half), width / 2) + "</p>\n";
  }

  // Monte Carlo.
  if (options.monte_carlo_runs > 0 && plan) {
    progress(0.95, "Monte Carlo");
    const auto runs = runMonteCarlo(mission, *plan, MonteCarloSpread{}, options.monte_carlo_runs, options.seed, 0, 1, 0, progress);
    const auto j = nlohmann::json::parse(monteCarloPercentilesJson(runs));
    html += "<h2>Monte Carlo</h2>\n<p>" + std::to_string(options.monte_carlo_runs) + " runs from seed " +
            std::to_string(options.seed) + " (spreads as <code>vizir-cli simulate --monte-carlo</code>'s defaults): " +
            std::to_string(j.value("ok", 0)) + " succeeded, " + std::to_string(j.value("failed", 0)) + " failed.</p>\n<table><tr><th>figure</th>";
    for (const char* p : {"mean", "min", "p50", "p90", "p95", "p99", "max"}) html += std::string("<th>") + p + "</th>";
    html += "</tr>\n";
    if (j.contains("figures"))
      for (auto it = j["figures"].begin(); it != j["figures"].end(); ++it) {
        html += "<tr><td>" + esc(it.key()) + "</td>";
        for (const char* p : {"mean", "min", "p50", "p90", "p95", "p99", "max"})
          html += "<td>" + (it.value().contains(p) && it.value()[p].is_number() ? num(it.value()[p].get<double>()) : std::string()) + "</td>";
        html += "</tr>\n";
      }
    html += "</table>\n";
  }

  // Parameters.
  std::string rows;
  flatten(nlohmann::ordered_json::parse(missionToJson(mission)), "", rows);
  html += "<h2>Mission parameters</h2>\n<table><tr><th>key</th><th>value</th></tr>\n" + rows + "</table>\n";
  html += "<p>Written by Vizir from the computation the window shows (the guidance and closed loop of "
          "<code>vizir-cli guidance</code> and <code>simulate</code>).</p>\n</body></html>\n";

  // Files: the pictures, the HTML, and the PDF of the same document (pictures as resources).
  progress(0.98, "writing");
  RunFiles files;
  const fs::path d(dir);
  for (const Picture& p : pictures) files.output("report", (d / p.file).string());
  files.output("report", (d / "report.html").string());
  files.output("report", (d / "report.pdf").string());
  QTextDocument doc;
  for (const Picture& p : pictures) doc.addResource(QTextDocument::ImageResource, QUrl(QString::fromStdString(p.file)), p.image);
  doc.setHtml(QString::fromStdString(html));
  QByteArray pdf;
  {
    QBuffer buffer(&pdf);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(150);
    writer.setTitle(QString::fromStdString("Vizir report: " + title));
    writer.setCreator(QStringLiteral("Vizir"));
    doc.setPageSize(QSizeF(writer.width(), writer.height()));
    doc.print(&writer);
  }
  for (const Picture& p : pictures) files.write((d / p.file).string(), pngBytes(p.image));
  files.write((d / "report.html").string(), html);
  files.write((d / "report.pdf").string(), pdf.toStdString());
  files.commit();
  progress(1.0, "done");
}

}  // namespace vizir::ui
