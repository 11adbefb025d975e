// The Qt 3D entity tree of the animation and its update from a SceneState. Scene units are
// kilometres (floats keep ~0.5 m at the Earth's radius); world axes are ECI.
#pragma once

#include <QString>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QCamera>
#include <memory>

#include "ui/render/materials.hpp"
#include "ui/render/scene_state.hpp"
#include "ui/render/vertex_set.hpp"
#include "ui/render/camera_setup.hpp"

namespace Qt3DCore {
class QTransform;
}

namespace vizir::render {

constexpr double kSceneUnit_m = 1000.0;

struct SceneTextures {
  QString day = QStringLiteral("/usr/share/xplanet/images/earth.jpg");
  QString night = QStringLiteral("/usr/share/xplanet/images/night.jpg");
};

class Scene3D {
 public:
  Scene3D(Qt3DCore::QEntity* root, const SceneTextures& textures = {});
  /// Places everything for `s` and points `camera` as `view` says (aspect = width / height).
  /// The Earth's images are uploaded (or failed to load): frames from now on are complete.
  bool texturesSettled() const;

  void update(const SceneState& s, const ViewSpec& view, double aspect,
              Qt3DRender::QCamera* camera);

 private:
  Qt3DCore::QEntity* root_;
  EarthMaterial earth_material_;
  Qt3DCore::QTransform* earth_transform_;
  std::unique_ptr<VertexSet> ground_lines_, eci_lines_, swath_, stars_, sat_lines_;
  Qt3DCore::QEntity* satellite_;
  Qt3DCore::QTransform* sat_transform_;
  Qt3DCore::QTransform *panel_transform_[2];
  LitMaterial bus_material_, panel_material_;
};

}  // namespace vizir::render
