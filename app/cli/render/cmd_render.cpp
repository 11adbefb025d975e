// vizir-cli render SCENARIO --from T0 --to T1 --fps F --size WxH --view V --out DIR
//   [--video out.mp4] [--bench]
#include <QImageWriter>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/render/qt_headless.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/run_files.hpp"
#include "core/io/temp_registry.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"
#include "core/util/errors.hpp"
#include "ui/render/overlay.hpp"
#include "ui/render/osmesa_earth_baseline.hpp"
#include "ui/render/scene3d.hpp"
#include "ui/render/scene_builder.hpp"
#include "ui/render/scene_renderer.hpp"

namespace vizir::cli {
namespace {

namespace fs = std::filesystem;

bool haveFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

std::string framePath(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", k);
  return (dir / name).string();
}

// Overlay, PNG (fast zlib level: encoding costs more than rendering: doc/rendering.md), temp file,
// rename: a frame appears complete or not at all.
void finishFrame(QImage img, render::SceneState scene, std::string path) {
  render::paintOverlay(img, scene);
  const std::string tmp = path + ".tmp";
  registerTemporary(tmp);
  QImageWriter writer(QString::fromStdString(tmp), "png");
  writer.setQuality(90);  // Qt maps PNG quality q to zlib level (100 - q) * 9 / 100 ~ 1
  const bool written = writer.write(img);
  if (written) fs::rename(tmp, path);
  else fs::remove(tmp);
  unregisterTemporary(tmp);
  if (!written) throw std::runtime_error("cannot write " + tmp);
}

// The mission's view (its "view" section, else the orbit view); --view KIND replaces the kind,
// with the mission's camera values when it names the mission's kind, the kind's defaults
// otherwise. A free view needs its camera, so --view free only with a mission's free view.
ViewSpec viewFor(const Mission& mission, const std::optional<std::string>& option) {
  const ViewSpec own = missionView(mission);
  if (!option) return own;
  const auto kind = viewKindFromString(*option);
  if (!kind) throw InputError("--view '" + *option + "': expected orbit, chase, sensor or free");
  const auto view = viewWithKind(own, *kind);
  if (!view)
    throw InputError("--view free: the mission has no free view (its \"view\" section of kind "
                     "free gives the camera: free_eye_eci_m, free_centre_eci_m, free_up_eci)");
  return *view;
}

int runRender(const std::vector<std::string>& argv) {
  const Args args(argv, {"from", "to", "fps", "size", "view", "out", "video", "route", "shard"}, {"bench"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli render SCENARIO --out DIR (see --help)");
  RunFiles files;
  files.input(args.positional()[0]);
  if (const auto video = args.value("video")) files.external("video", *video);
  const Mission mission = loadMissionWithRoutes(args.positional()[0]);
  const double fps = args.number("fps", 25.0, 0.01, 240.0);
  const QSize size = parseSize("size", args.value("size").value_or("1280x720"));
  const ViewSpec view = viewFor(mission, args.value("view"));
  const fs::path out_dir = args.require("out");
  if (out_dir.empty()) throw InputError("option --out: the folder name is empty");
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw InputError("option --out " + out_dir.string() + ": is a file, not a folder for the frames");
  const auto video = args.value("video");
  if (video && !haveFfmpeg())
    throw InputError("--video " + *video + ": ffmpeg is not installed (apt-get install ffmpeg); "
                     "render the PNG frames without --video and encode them elsewhere");
  GuidanceOptions options;
  options.only_route = args.optionalInteger("route", 0, 1 << 20);
  const Progress progress = terminalProgress("render");
  const auto plan = computePlanOf(mission, args.positional()[0], options, progress);
  double first = 1e300, last = -1e300;
  for (const RouteGuidance& r : plan->routes()) first = std::min(first, r.t0_s), last = std::max(last, r.t1_s);
  const double t0 = args.number("from", first, 0.0, 1e9);
  const double t1 = args.number("to", last, 0.0, 1e9);
  if (t1 < t0) throw InputError("--to must not be before --from");
  const double frame_count = std::floor((t1 - t0) * fps + 1e-9) + 1.0;
  if (frame_count > kMaxRenderFrames)
    throw InputError("--fps/--from/--to: " + std::to_string(static_cast<long long>(frame_count)) +
                     " frames, beyond the limit of " +
                     std::to_string(static_cast<long long>(kMaxRenderFrames)) + " (README, Limits)");
  const int frames = static_cast<int>(frame_count);
  // --shard i/n: the i-th of n contiguous time ranges of the same frames, under the same names
  // (frame_K.png, K counted from --from), so the shards' folders together are the whole run.
  const auto [shard, shards] = args.shard("shard");
  if (shards > 1 && args.has("video"))
    throw InputError("--video and --shard: encode the video once the shards' frames are together");
  const int k_begin = static_cast<int>(int64_t(frames) * shard / shards);
  const int k_end = static_cast<int>(int64_t(frames) * (shard + 1) / shards);

  auto app = makeHeadlessApplication();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw InputError("--out " + out_dir.string() + ": cannot create the directory");
  const render::SceneBuilder builder(mission, plan, t0, t1);
  render::SceneRenderer renderer(size);

  QThreadPool pool;
  pool.setMaxThreadCount(std::max(1, QThread::idealThreadCount()));
  std::deque<QFuture<void>> inflight;
  const auto start = std::chrono::steady_clock::now();
  double render_s = 0.0;
  for (int k = k_begin; k < k_end; ++k) {
    const double t = t0 + k / fps;
    render::SceneState scene = builder.at(t);
    const auto r0 = std::chrono::steady_clock::now();
    QImage img = renderer.render(scene, view);
    render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    if (img.size() != size) throw std::runtime_error("the renderer returned no image");
    inflight.push_back(QtConcurrent::run(&pool, finishFrame, std::move(img), std::move(scene),
                                         framePath(out_dir, k)));
    while (int(inflight.size()) > 2 * pool.maxThreadCount()) {
      inflight.front().waitForFinished();  // rethrows an encoder's exception
      inflight.pop_front();
    }
    progress(double(k + 1 - k_begin) / (k_end - k_begin),
             "frame " + std::to_string(k + 1 - k_begin) + "/" + std::to_string(k_end - k_begin));
  }
  for (auto& f : inflight) f.waitForFinished();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  endProgress();
  if (args.has("bench")) {
    const int n = std::max(1, k_end - k_begin);
    const double render_ms = 1e3 * render_s / n;
    std::printf("render: %d frames %dx%d in %.2f s: %.1f frames/s including PNG "
                "(rendering %.1f ms/frame; %s)\n",
                k_end - k_begin, size.width(), size.height(), wall, (k_end - k_begin) / wall, render_ms,
                renderer.glDescription().toStdString().c_str());
    // The baseline in the same run: the scene's Earth alone by plain OpenGL on OSMesa.
    const render::SceneTextures textures;
    const auto base = render::osmesaEarthBaseline(size, std::clamp(n, 10, 100), QImage(textures.day),
                                                  QImage(textures.night));
    std::printf("baseline: the same Earth (sphere, textures, day/night shader) by plain OpenGL on OSMesa "
                "at %dx%d: %.1f ms/frame (%s)\n"
                "ratio: scene rendering / baseline = %.2f; PNG overlap: %.0f %% of the rendering-only rate\n",
                size.width(), size.height(), base.frame_ms, base.gl.c_str(), render_ms / base.frame_ms,
                100.0 * ((k_end - k_begin) / wall) / (1e3 / render_ms));
  }
  if (video) {
    const std::string tmp = *video + ".tmp.mp4";
    const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(fps) +
                            " -i '" + (out_dir / "frame_%05d.png").string() +
                            "' -pix_fmt yuv420p -c:v libx264 '" + tmp + "'";
    registerTemporary(tmp);
    const bool encoded = std::system(cmd.c_str()) == 0;
    if (encoded) fs::rename(tmp, *video);
    else fs::remove(tmp);
    unregisterTemporary(tmp);
    if (!encoded) throw std::runtime_error("ffmpeg failed: " + cmd);
  }
  return 0;
}

const CommandRegistration kRender{Command{
    "render", "headless frames of the 3D animation (PNG, optional mp4 through ffmpeg)",
    "usage: vizir-cli render SCENARIO --out DIR [--from T0] [--to T1] [--fps F] [--size WxH]\n"
    "                        [--view orbit|chase|sensor|free] [--route N] [--video out.mp4]\n"
    "                        [--shard i/n] [--bench]\n\n"
    "Renders the 3D animation (Earth lit by the Sun, orbit, ground track, satellite, line of\n"
    "sight, footprints, swath coloured by smear, routes, overlay) from T0 to T1 (seconds after\n"
    "the epoch; default: the routes' span) at F frames per second (default 25) into\n"
    "DIR/frame_00000.png ... (default size 1280x720). The camera is the scenario's \"view\"\n"
    "section (an orbit view when it has none); --view replaces its kind, keeping the scenario's\n"
    "camera values when the kind is the scenario's own (free: only then). No X server or GPU is\n"
    "needed: the project's osmesa Qt platform is loaded from <exe>/../plugins/platforms unless\n"
    "QT_QPA_PLATFORM is set. PNG encoding runs on worker threads. --video encodes the frames\n"
    "with ffmpeg (exit 2 when ffmpeg is not installed). --shard i/n renders only the i-th of n\n"
    "contiguous time ranges of those frames, with the same names (scripts/cluster/ runs the\n"
    "shards under GNU parallel or a Slurm job array). --bench prints frames per second.\n",
    runRender}};

}  // namespace
}  // namespace vizir::cli
