// vizir-cli map-frame SCENARIO --at-time T --size WxH --out map.png
// The GUI's 2D map (ui/map: MapModel + paintMap, the same painter as the window) at one time,
// painted into a QImage and written atomically.
#include <QBuffer>
#include <QImage>
#include <QPainter>

#include "app/cli/command.hpp"
#include "app/cli/render/qt_headless.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "ui/worker/mission_computation.hpp"

namespace vizir::cli {
namespace {

int runMapFrame(const std::vector<std::string>& argv) {
  const Args args(argv, {"at-time", "size", "out", "lon"}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli map-frame SCENARIO --out map.png (see --help)");
  const std::string out = args.require("out");
  RunFiles files;
  files.input(args.positional()[0]);
  files.output("out", out);
  const Mission mission = loadMission(args.positional()[0]);
  const QSize size = parseSize("size", args.value("size").value_or("1280x640"));
  const double lon = args.number("lon", 0.0, -180.0, 180.0);
  auto result = ui::computeMission(mission);
  const double t = args.number("at-time", mission.routes.empty() ? 0.0 : mission.routes.front().start_s,
                               result->span_t0_s, result->span_t1_s);

  auto app = makeHeadlessApplication();
  ui::MapModel model;
  model.setMission(mission);
  model.setResult(result);
  model.setTime(t);
  ui::MapView view;
  view.setSize(QSizeF(size));
  view.fitWorld(lon);
  QImage img(size, QImage::Format_RGB32);
  img.fill(Qt::black);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    ui::paintMap(p, view, model);
  }
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!img.save(&buffer, "PNG")) throw std::runtime_error("PNG encoding failed");
  files.write(out, png.toStdString());
  files.commit();
  for (const std::string& e : result->errors) std::fprintf(stderr, "map-frame: %s\n", e.c_str());
  return 0;
}

const CommandRegistration kMapFrame{Command{
    "map-frame", "the 2D map picture at one time (PNG, the GUI's map painter)",
    "usage: vizir-cli map-frame SCENARIO --out map.png [--at-time T] [--size WxH] [--lon L]\n\n"
    "Paints the GUI's map (day image, night side and sub-solar point, graticule, ground track,\n"
    "routes, boresight traces, swath so far, footprints) at T seconds after the epoch (default:\n"
    "the first route's start; within the computed span) into a WxH PNG (default 1280x640),\n"
    "centred on longitude L (default 0). The file is written atomically. Route problems are\n"
    "printed on stderr; the picture shows the routes out of reach in red.\n",
    runMapFrame}};

}  // namespace
}  // namespace vizir::cli
