#include "ui/render/materials.hpp"

#include <QUrl>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QLineWidth>
#include <Qt3DRender/QPointSize>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

namespace vizir::render {
namespace {

using namespace Qt3DRender;

QMaterial* materialFromShaders(const char* vs, const char* fs, Qt3DCore::QNode* parent,
                               QRenderPass** pass_out = nullptr) {
  auto* material = new QMaterial(parent);
  auto* effect = new QEffect(material);
  auto* technique = new QTechnique(effect);
  technique->graphicsApiFilter()->setApi(QGraphicsApiFilter::OpenGL);
  technique->graphicsApiFilter()->setProfile(QGraphicsApiFilter::CoreProfile);
  technique->graphicsApiFilter()->setMajorVersion(3);
  technique->graphicsApiFilter()->setMinorVersion(3);
  auto* pass = new QRenderPass(technique);
  auto* program = new QShaderProgram(pass);
  program->setVertexShaderCode(vs);
  program->setFragmentShaderCode(fs);
  pass->setShaderProgram(program);
  technique->addRenderPass(pass);
  effect->addTechnique(technique);
  material->setEffect(effect);
  if (pass_out) *pass_out = pass;
  return material;
}

// A plain RGBA8 2D texture from the image file (QTextureImage: mirrored, so t = 1 is the top).
QAbstractTexture* texture(const QString& path, Qt3DCore::QNode* parent) {
  auto* t = new QTexture2D(parent);
  t->setFormat(QAbstractTexture::RGBA8_UNorm);
  auto* image = new QTextureImage(t);
  image->setSource(QUrl::fromLocalFile(path));
  t->addTextureImage(image);
  t->setGenerateMipMaps(false);  // the longitude seam (atan) would pick the smallest mip level
  t->setMinificationFilter(QAbstractTexture::Linear);
  t->setMagnificationFilter(QAbstractTexture::Linear);
  t->wrapMode()->setX(QTextureWrapMode::Repeat);
  t->wrapMode()->setY(QTextureWrapMode::ClampToEdge);
  return t;
}

// The mesh is Qt's unit sphere (Y up); the model matrix maps it to the ellipsoid in ECI via
// ECEF = (x, -z, y), so the vertex shader recovers the ECEF direction of each vertex.
constexpr const char* kEarthVs = R"(#version 330 core
in vec3 vertexPosition;
uniform mat4 modelViewProjection;
out vec3 dirEcef;
void main() {
  dirEcef = vec3(vertexPosition.x, -vertexPosition.z, vertexPosition.y);
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

// Longitude and latitude per fragment (no seam in the interpolation); the image's row 0 is
// the north (QTextureLoader mirrors, so t = 1 is the top). Day side: Lambert with a little
// ambient; night side: the city lights; blended over +-5 deg of solar elevation.
constexpr const char* kEarthFs = R"(#version 330 core
in vec3 dirEcef;
uniform sampler2D dayTexture;
uniform sampler2D nightTexture;
uniform vec3 sunEcef;
out vec4 fragColor;
const float PI = 3.14159265358979;
void main() {
  vec3 n = normalize(dirEcef);
  vec2 uv = vec2(atan(n.y, n.x) / (2.0 * PI) + 0.5, 0.5 + asin(clamp(n.z, -1.0, 1.0)) / PI);
  float mu = dot(n, normalize(sunEcef));
  vec3 day = textureLod(dayTexture, uv, 0.0).rgb * (0.25 + 0.75 * max(mu, 0.0));
  vec3 night = textureLod(nightTexture, uv, 0.0).rgb * 0.8 + vec3(0.01, 0.01, 0.03);
  fragColor = vec4(mix(night, day, smoothstep(-0.087, 0.087, mu)), 1.0);
})";

constexpr const char* kColourVs = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexColor;
uniform mat4 modelViewProjection;
out vec3 colour;
void main() {
  colour = vertexColor;
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

constexpr const char* kColourFs = R"(#version 330 core
in vec3 colour;
out vec4 fragColor;
void main() { fragColor = vec4(colour, 1.0); })";

constexpr const char* kLitVs = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 modelViewProjection;
uniform mat3 modelNormalMatrix;
out vec3 normalWorld;
void main() {
  normalWorld = modelNormalMatrix * vertexNormal;
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

constexpr const char* kLitFs = R"(#version 330 core
in vec3 normalWorld;
uniform vec3 sunWorld;
uniform vec3 baseColour;
out vec4 fragColor;
void main() {
  float mu = max(dot(normalize(normalWorld), normalize(sunWorld)), 0.0);
  fragColor = vec4(baseColour * (0.3 + 0.7 * mu), 1.0);
})";

}  // namespace

const char* earthVertexShader() { return kEarthVs; }
const char* earthFragmentShader() { return kEarthFs; }

EarthMaterial makeEarthMaterial(const QString& day_path, const QString& night_path,
                                Qt3DCore::QNode* parent) {
  EarthMaterial m;
  m.material = materialFromShaders(kEarthVs, kEarthFs, parent);
  m.day = texture(day_path, m.material);
  m.night = texture(night_path, m.material);
  m.material->addParameter(new QParameter("dayTexture", m.day));
  m.material->addParameter(new QParameter("nightTexture", m.night));
  m.sun_ecef = new QParameter("sunEcef", QVector3D(1, 0, 0));
  m.material->addParameter(m.sun_ecef);
  return m;
}

QMaterial* makeVertexColourMaterial(float line_width_px, float point_size_px,
                                    Qt3DCore::QNode* parent) {
  QRenderPass* pass = nullptr;
  QMaterial* m = materialFromShaders(kColourVs, kColourFs, parent, &pass);
  auto* lw = new QLineWidth(pass);
  lw->setValue(line_width_px);
  pass->addRenderState(lw);
  auto* ps = new QPointSize(pass);
  ps->setSizeMode(QPointSize::Fixed);
  ps->setValue(point_size_px);
  pass->addRenderState(ps);
  return m;
}

LitMaterial makeLitMaterial(const QColor& colour, Qt3DCore::QNode* parent) {
  LitMaterial m;
  m.material = materialFromShaders(kLitVs, kLitFs, parent);
  m.material->addParameter(
      new QParameter("baseColour", QVector3D(colour.redF(), colour.greenF(), colour.blueF())));
  m.sun_world = new QParameter("sunWorld", QVector3D(1, 0, 0));
  m.material->addParameter(m.sun_world);
  return m;
}

}  // namespace vizir::render
