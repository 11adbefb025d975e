// A Qt 3D entity drawing coloured vertices as lines, points or triangles, whose vertices can be
// replaced every frame (one interleaved position + colour buffer).
#pragma once

#include <QVector3D>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QTransform;
}  // namespace Qt3DCore

namespace vizir::render {

class VertexSet {
 public:
  VertexSet(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material,
            Qt3DRender::QGeometryRenderer::PrimitiveType primitive);
  void clear() { data_.clear(); }
  void add(const QVector3D& p, const QVector3D& colour);
  /// A polyline as separate segments (several polylines share one buffer).
  void addPolyline(const std::vector<QVector3D>& points, const QVector3D& colour, bool closed);
  void upload();  ///< sends the vertices added since clear()
  Qt3DCore::QEntity* entity() const { return entity_; }
  Qt3DCore::QTransform* transform() const { return transform_; }

 private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QTransform* transform_;
  Qt3DRender::QGeometryRenderer* renderer_;
  Qt3DCore::QBuffer* buffer_;
  Qt3DCore::QAttribute *position_, *colour_;
  std::vector<float> data_;
};

}  // namespace vizir::render
