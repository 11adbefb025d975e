#include "ui/render/vertex_set.hpp"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QMaterial>

namespace vizir::render {

using Qt3DCore::QAttribute;

VertexSet::VertexSet(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material,
                     Qt3DRender::QGeometryRenderer::PrimitiveType primitive)
    : entity_(new Qt3DCore::QEntity(parent)) {
  auto* geometry = new Qt3DCore::QGeometry(entity_);
  buffer_ = new Qt3DCore::QBuffer(geometry);
  const uint stride = 6 * sizeof(float);
  position_ = new QAttribute(buffer_, QAttribute::defaultPositionAttributeName(), QAttribute::Float,
                             3, 0, 0, stride, geometry);
  colour_ = new QAttribute(buffer_, QAttribute::defaultColorAttributeName(), QAttribute::Float, 3,
                           0, 3 * sizeof(float), stride, geometry);
  geometry->addAttribute(position_);
  geometry->addAttribute(colour_);
  renderer_ = new Qt3DRender::QGeometryRenderer(entity_);
  renderer_->setGeometry(geometry);
  renderer_->setPrimitiveType(primitive);
  renderer_->setVertexCount(0);
  transform_ = new Qt3DCore::QTransform(entity_);
  entity_->addComponent(renderer_);
  entity_->addComponent(material);
  entity_->addComponent(transform_);
}

void VertexSet::add(const QVector3D& p, const QVector3D& c) {
  data_.insert(data_.end(), {p.x(), p.y(), p.z(), c.x(), c.y(), c.z()});
}

void VertexSet::addPolyline(const std::vector<QVector3D>& pts, const QVector3D& c, bool closed) {
  for (size_t i = 1; i < pts.size(); ++i) {
    add(pts[i - 1], c);
    add(pts[i], c);
  }
  if (closed && pts.size() > 2) {
    add(pts.back(), c);
    add(pts.front(), c);
  }
}

void VertexSet::upload() {
  const uint n = static_cast<uint>(data_.size() / 6);
  // An empty buffer is not drawn; keep one degenerate vertex so the attribute stays valid.
  if (n == 0) data_.assign(6, 0.0f);
  buffer_->setData(QByteArray(reinterpret_cast<const char*>(data_.data()),
                              static_cast<qsizetype>(data_.size() * sizeof(float))));
  position_->setCount(std::max(n, 1u));
  colour_->setCount(std::max(n, 1u));
  renderer_->setVertexCount(static_cast<int>(n));
  entity_->setEnabled(n > 0);
}

}  // namespace vizir::render
