#include "ui/render/scene3d.hpp"

#include <Qt3DRender/QAbstractTexture>

#include <QMatrix4x4>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QSphereMesh>
#include <cmath>
#include <random>

namespace vizir::render {
namespace {

using Primitive = Qt3DRender::QGeometryRenderer::PrimitiveType;

QVector3D km(const Eigen::Vector3d& p_m) {
  return QVector3D(float(p_m.x() / kSceneUnit_m), float(p_m.y() / kSceneUnit_m),
                   float(p_m.z() / kSceneUnit_m));
}
QVector3D rgb(const Rgb& c) { return {c.r, c.g, c.b}; }

QMatrix4x4 toQt(const Eigen::Matrix3d& R) {
  QMatrix4x4 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = float(R(i, j));
  return m;
}

std::vector<QVector3D> kmPoints(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<QVector3D> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(km(p));
  return out;
}

Qt3DCore::QTransform* addCuboid(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material,
                                const QVector3D& size) {
  auto* e = new Qt3DCore::QEntity(parent);
  auto* mesh = new Qt3DExtras::QCuboidMesh(e);
  mesh->setXExtent(size.x());
  mesh->setYExtent(size.y());
  mesh->setZExtent(size.z());
  auto* t = new Qt3DCore::QTransform(e);
  e->addComponent(mesh);
  e->addComponent(material);
  e->addComponent(t);
  return t;
}

}  // namespace

Scene3D::Scene3D(Qt3DCore::QEntity* root, const SceneTextures& textures) : root_(root) {
  auto* earth = new Qt3DCore::QEntity(root_);
  auto* sphere = new Qt3DExtras::QSphereMesh(earth);
  sphere->setRadius(1.0f);
  sphere->setRings(96);
  sphere->setSlices(192);
  earth_material_ = makeEarthMaterial(textures.day, textures.night, earth);
  earth_transform_ = new Qt3DCore::QTransform(earth);
  earth->addComponent(sphere);
  earth->addComponent(earth_material_.material);
  earth->addComponent(earth_transform_);

  auto* thin = makeVertexColourMaterial(1.5f, 1.0f, root_);
  auto* thick = makeVertexColourMaterial(2.5f, 2.0f, root_);
  ground_lines_ = std::make_unique<VertexSet>(root_, thick, Primitive::Lines);
  eci_lines_ = std::make_unique<VertexSet>(root_, thin, Primitive::Lines);
  swath_ = std::make_unique<VertexSet>(root_, thin, Primitive::Triangles);
  stars_ = std::make_unique<VertexSet>(root_, thin, Primitive::Points);

  // Stars: a fixed random sky (seeded) on a sphere around the eye, brightness varied.
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> uni(0.25f, 1.0f);
  for (int i = 0; i < 3000; ++i) {
    QVector3D d(normal(rng), normal(rng), normal(rng));
    const float b = std::pow(uni(rng), 3.0f);
    stars_->add(d.normalized() * 2.0e5f, QVector3D(b, b, b * 1.05f));
  }
  stars_->upload();

  // The satellite, in camera axes (+Z boresight): a bus, two panels on +-Y turning about Y.
  satellite_ = new Qt3DCore::QEntity(root_);
  sat_transform_ = new Qt3DCore::QTransform(satellite_);
  satellite_->addComponent(sat_transform_);
  bus_material_ = makeLitMaterial(QColor(210, 180, 90), satellite_);
  panel_material_ = makeLitMaterial(QColor(60, 90, 200), satellite_);
  addCuboid(satellite_, bus_material_.material, {0.5f, 0.4f, 0.7f});
  for (int k = 0; k < 2; ++k) {
    panel_transform_[k] = addCuboid(satellite_, panel_material_.material, {0.5f, 1.0f, 0.03f});
  }
  sat_lines_ = std::make_unique<VertexSet>(satellite_, thick, Primitive::Lines);
  sat_lines_->add({0, 0, 0.35f}, {1.0f, 0.2f, 0.2f});  // boresight (+Z), in model size units
  sat_lines_->add({0, 0, 1.6f}, {1.0f, 0.2f, 0.2f});
  sat_lines_->add({0, 0, 0}, {0.6f, 0.6f, 0.6f});       // panel booms along +-Y
  sat_lines_->add({0, 1.0f, 0}, {0.6f, 0.6f, 0.6f});
  sat_lines_->add({0, 0, 0}, {0.6f, 0.6f, 0.6f});
  sat_lines_->add({0, -1.0f, 0}, {0.6f, 0.6f, 0.6f});
  sat_lines_->upload();
}

bool Scene3D::texturesSettled() const {
  for (const Qt3DRender::QAbstractTexture* t : {earth_material_.day, earth_material_.night}) {
    const auto st = t->status();
    if (st != Qt3DRender::QAbstractTexture::Ready && st != Qt3DRender::QAbstractTexture::Error)
      return false;
  }
  return true;
}

void Scene3D::update(const SceneState& s, const ViewSpec& view, double aspect,
                     Qt3DRender::QCamera* camera) {
  // Earth: ECI <- ECEF <- diag(a, a, b) <- Qt sphere (ECEF = (x, -z, y)).
  Eigen::Matrix3d P;
  P << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix3d M = s.R_eci_from_ecef *
                            Eigen::Vector3d(s.earth_a_m, s.earth_a_m, s.earth_b_m).asDiagonal() *
                            P / kSceneUnit_m;
  earth_transform_->setMatrix(toQt(M));
  const Eigen::Vector3d sun_ecef = s.R_eci_from_ecef.transpose() * s.sun_eci;
  earth_material_.sun_ecef->setValue(QVector3D(sun_ecef.x(), sun_ecef.y(), sun_ecef.z()));

  ground_lines_->transform()->setMatrix(toQt(s.R_eci_from_ecef));
  ground_lines_->clear();
  ground_lines_->addPolyline(kmPoints(s.ground_track.points_ecef_m), rgb(s.ground_track.colour),
                             false);
  for (const auto& r : s.routes) ground_lines_->addPolyline(kmPoints(r.points_ecef_m), rgb(r.colour), false);
  for (const auto& f : s.footprints)
    ground_lines_->addPolyline(kmPoints(f.points_ecef_m), rgb(f.colour), true);
  ground_lines_->upload();

  swath_->transform()->setMatrix(toQt(s.R_eci_from_ecef));
  swath_->clear();
  const Swath& w = s.swath;
  for (size_t i = 1; i < w.smear_px.size(); ++i) {
    const QVector3D c0 = rgb(smearColour(w.smear_px[i - 1], s.smear_scale_px));
    const QVector3D c1 = rgb(smearColour(w.smear_px[i], s.smear_scale_px));
    const QVector3D l0 = km(w.left_ecef_m[i - 1]), r0 = km(w.right_ecef_m[i - 1]);
    const QVector3D l1 = km(w.left_ecef_m[i]), r1 = km(w.right_ecef_m[i]);
    for (auto [p, c] : {std::pair{l0, c0}, {r0, c0}, {l1, c1}, {r0, c0}, {r1, c1}, {l1, c1}})
      swath_->add(p, c);
  }
  swath_->upload();

  eci_lines_->clear();
  eci_lines_->addPolyline(kmPoints(s.orbit_eci_m), {0.75f, 0.75f, 0.85f}, false);
  if (s.boresight_hits) {  // the line of sight to the ground
    eci_lines_->add(km(s.sat_r_eci_m), {1.0f, 0.25f, 0.25f});
    eci_lines_->add(km(s.toEci(s.boresight_ground_ecef_m)), {1.0f, 0.25f, 0.25f});
  }
  eci_lines_->upload();

  // Satellite: ECI <- camera axes, drawn at the view's model scale; panels face the Sun.
  const Eigen::Matrix3d R_eci_from_cam = s.q_cam_from_eci.conjugate().toRotationMatrix();
  QMatrix4x4 sat = toQt(R_eci_from_cam * (view.satellite_scale_m / kSceneUnit_m));
  sat.setColumn(3, QVector4D(km(s.sat_r_eci_m), 1.0f));
  sat_transform_->setMatrix(sat);
  const Eigen::Vector3d sun_cam = R_eci_from_cam.transpose() * s.sun_eci;
  const float panel_deg = float(std::atan2(sun_cam.x(), sun_cam.z()) * 180.0 / M_PI);
  for (int k = 0; k < 2; ++k) {
    panel_transform_[k]->setTranslation({0, k == 0 ? 0.75f : -0.75f, 0});
    panel_transform_[k]->setRotation(QQuaternion::fromAxisAndAngle(0, 1, 0, panel_deg));
  }
  const QVector3D sun(s.sun_eci.x(), s.sun_eci.y(), s.sun_eci.z());
  bus_material_.sun_world->setValue(sun);
  panel_material_.sun_world->setValue(sun);

  const CameraSetup c = cameraFor(view, s);
  stars_->transform()->setTranslation(km(c.eye_m));
  camera->lens()->setPerspectiveProjection(float(c.verticalFov_deg(aspect)), float(aspect),
                                           float(c.near_m / kSceneUnit_m),
                                           float(c.far_m / kSceneUnit_m));
  camera->setPosition(km(c.eye_m));
  camera->setViewCenter(km(c.centre_m));
  camera->setUpVector(QVector3D(c.up.x(), c.up.y(), c.up.z()));
}

}  // namespace vizir::render
