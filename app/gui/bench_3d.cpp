#include "app/gui/bench_3d.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"
#include "ui/render/scene_renderer.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/worker/mission_computation.hpp"

namespace vizir::gui {

int runBench3d(const QString& mission_path, double seconds, QSize size, std::optional<double> t0_s) {
  Mission mission;
  try {
    mission = loadMission(mission_path.toStdString());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const auto result = ui::computeMission(mission);
  const double start = t0_s.value_or(mission.routes.empty() ? result->span_t0_s
                                                            : mission.routes.front().start_s);
  ui::SceneView view;
  if (!view.openGlAvailable()) {
    std::fprintf(stderr, "vizir: --bench-3d: no OpenGL on this platform\n");
    return 1;
  }
  view.show();
  QApplication::processEvents();
  view.resize(size.width(), size.height() + view.barHeight());  // the image area is WxH
  ui::TimeSource time;
  time.setSpan(result->span_t0_s, result->span_t1_s);
  time.setTime(start);
  time.setSpeed(10.0);
  QObject::connect(&time, &ui::TimeSource::timeChanged, &view, &ui::SceneView::setTime);
  view.setResult(result);
  view.setTime(start);
  // Warm up (the source is built, the textures uploaded), then measure while playing.
  if (!view.waitForCompleteFrames(3, 30000) || view.image().isNull()) {
    std::fprintf(stderr, "vizir: --bench-3d: the 3D view drew no frame within 30 s%s%s\n",
                 view.error().isEmpty() ? "" : ": ", qPrintable(view.error()));
    return 1;
  }
  const QSize frame = view.image().size();
  time.play();
  const int f0 = view.framesShown();
  QElapsedTimer clock;
  clock.start();
  QEventLoop loop;
  QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
  loop.exec();
  const double wall = clock.elapsed() * 1e-3;
  const int shown = view.framesShown() - f0;
  time.pause();
  const double t_end = time.time_s();
  if (!view.error().isEmpty()) std::fprintf(stderr, "vizir: --bench-3d: %s\n", qPrintable(view.error()));

  // Baseline: the frames one after the other through the CLI's renderer, same size and times.
  const auto source = ui::SceneSource::make(result);
  if (!source) return 1;  // not reached: the view drew frames from the same result
  render::SceneRenderer renderer(frame);
  renderer.render(source->builder().at(start), view.viewSettings());  // warm up
  const int n = std::max(10, shown / 2);
  clock.restart();
  for (int i = 0; i < n; ++i)
    renderer.render(source->builder().at(start + (t_end - start) * i / n), view.viewSettings());
  const double base_s = clock.elapsed() * 1e-3;
  std::printf("3D view %dx%d while playing: %d frames in %.2f s = %.1f frames/s; "
              "baseline renderer back to back: %.1f frames/s; ratio %.2f (%s)\n",
              frame.width(), frame.height(), shown, wall, shown / wall, n / base_s,
              (shown / wall) / (n / base_s), renderer.glDescription().toStdString().c_str());
  return 0;
}

}  // namespace vizir::gui
