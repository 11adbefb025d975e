#include "ui/render/osmesa_earth_baseline.hpp"

#include <GL/osmesa.h>

#include <QMatrix4x4>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ui/render/materials.hpp"

namespace vizir::render {
namespace {

// GL 3.3 core entry points, every one through OSMesaGetProcAddress.
struct Gl {
  using Enum = unsigned int;
  void (*Viewport)(int, int, int, int);
  void (*ClearColor)(float, float, float, float);
  void (*Clear)(unsigned);
  void (*Enable)(Enum);
  void (*Finish)();
  void (*ReadPixels)(int, int, int, int, Enum, Enum, void*);
  const unsigned char* (*GetString)(Enum);
  unsigned (*CreateShader)(Enum);
  void (*ShaderSource)(unsigned, int, const char* const*, const int*);
  void (*CompileShader)(unsigned);
  void (*GetShaderiv)(unsigned, Enum, int*);
  void (*GetShaderInfoLog)(unsigned, int, int*, char*);
  unsigned (*CreateProgram)();
  void (*AttachShader)(unsigned, unsigned);
  void (*BindAttribLocation)(unsigned, unsigned, const char*);
  void (*LinkProgram)(unsigned);
  void (*GetProgramiv)(unsigned, Enum, int*);
  void (*UseProgram)(unsigned);
  int (*GetUniformLocation)(unsigned, const char*);
  void (*Uniform1i)(int, int);
  void (*Uniform3f)(int, float, float, float);
  void (*UniformMatrix4fv)(int, int, unsigned char, const float*);
  void (*GenVertexArrays)(int, unsigned*);
  void (*BindVertexArray)(unsigned);
  void (*GenBuffers)(int, unsigned*);
  void (*BindBuffer)(Enum, unsigned);
  void (*BufferData)(Enum, long, const void*, Enum);
  void (*VertexAttribPointer)(unsigned, int, Enum, unsigned char, int, const void*);
  void (*EnableVertexAttribArray)(unsigned);
  void (*DrawElements)(Enum, int, Enum, const void*);
  void (*GenTextures)(int, unsigned*);
  void (*BindTexture)(Enum, unsigned);
  void (*ActiveTexture)(Enum);
  void (*TexImage2D)(Enum, int, int, int, int, int, Enum, Enum, const void*);
  void (*TexParameteri)(Enum, Enum, int);
};

template <class F>
void resolve(F& f, const char* name) {
  f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
  if (!f) throw std::runtime_error(std::string("OSMesa has no ") + name);
}

Gl loadGl() {
  Gl g{};
#define VIZIR_GL(name) resolve(g.name, "gl" #name)
  VIZIR_GL(Viewport); VIZIR_GL(ClearColor); VIZIR_GL(Clear); VIZIR_GL(Enable); VIZIR_GL(Finish);
  VIZIR_GL(ReadPixels); VIZIR_GL(GetString); VIZIR_GL(CreateShader); VIZIR_GL(ShaderSource);
  VIZIR_GL(CompileShader); VIZIR_GL(GetShaderiv); VIZIR_GL(GetShaderInfoLog); VIZIR_GL(CreateProgram);
  VIZIR_GL(AttachShader); VIZIR_GL(BindAttribLocation); VIZIR_GL(LinkProgram); VIZIR_GL(GetProgramiv);
  VIZIR_GL(UseProgram); VIZIR_GL(GetUniformLocation); VIZIR_GL(Uniform1i); VIZIR_GL(Uniform3f);
  VIZIR_GL(UniformMatrix4fv); VIZIR_GL(GenVertexArrays); VIZIR_GL(BindVertexArray); VIZIR_GL(GenBuffers);
  VIZIR_GL(BindBuffer); VIZIR_GL(BufferData); VIZIR_GL(VertexAttribPointer);
  VIZIR_GL(EnableVertexAttribArray); VIZIR_GL(DrawElements); VIZIR_GL(GenTextures); VIZIR_GL(BindTexture);
  VIZIR_GL(ActiveTexture); VIZIR_GL(TexImage2D); VIZIR_GL(TexParameteri);
#undef VIZIR_GL
  return g;
}

constexpr unsigned kVertexShader = 0x8B31, kFragmentShader = 0x8B30, kCompileStatus = 0x8B81,
                   kLinkStatus = 0x8B82, kArrayBuffer = 0x8892, kElementBuffer = 0x8893,
                   kStaticDraw = 0x88E4, kFloat = 0x1406, kUnsignedInt = 0x1405, kTriangles = 0x0004,
                   kTexture2D = 0x0DE1, kTexture0 = 0x84C0, kRgba = 0x1908, kUnsignedByte = 0x1401,
                   kMinFilter = 0x2801, kMagFilter = 0x2800, kLinear = 0x2601, kWrapS = 0x2802,
                   kWrapT = 0x2803, kRepeat = 0x2901, kClampToEdge = 0x812F, kDepthTest = 0x0B71,
                   kColourBit = 0x4000, kDepthBit = 0x0100, kRenderer = 0x1F01, kVersion = 0x1F02;

unsigned compile(const Gl& gl, unsigned kind, const char* source) {
  const unsigned s = gl.CreateShader(kind);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  int ok = 0;
  gl.GetShaderiv(s, kCompileStatus, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("baseline shader: ") + log);
  }
  return s;
}

// Qt's QSphereMesh layout: rings x slices quads on the unit sphere, Y up.
void sphere(int rings, int slices, std::vector<float>& xyz, std::vector<unsigned>& index) {
  for (int i = 0; i <= rings; ++i) {
    const double phi = M_PI * (double(i) / rings - 0.5);
    for (int j = 0; j <= slices; ++j) {
      const double lambda = 2.0 * M_PI * j / slices;
      xyz.insert(xyz.end(), {float(std::cos(phi) * std::cos(lambda)), float(std::sin(phi)),
                             float(-std::cos(phi) * std::sin(lambda))});
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const unsigned a = i * (slices + 1) + j, b = a + slices + 1;
      index.insert(index.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
}

unsigned upload(const Gl& gl, const QImage& image, int unit) {
  const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888).mirrored();  // t = 1 at the top
  unsigned t = 0;
  gl.GenTextures(1, &t);
  gl.ActiveTexture(kTexture0 + unit);
  gl.BindTexture(kTexture2D, t);
  gl.TexImage2D(kTexture2D, 0, kRgba, rgba.width(), rgba.height(), 0, kRgba, kUnsignedByte, rgba.constBits());
  gl.TexParameteri(kTexture2D, kMinFilter, kLinear);
  gl.TexParameteri(kTexture2D, kMagFilter, kLinear);
  gl.TexParameteri(kTexture2D, kWrapS, kRepeat);
  gl.TexParameteri(kTexture2D, kWrapT, kClampToEdge);
  return t;
}

}  // namespace

BaselineTiming osmesaEarthBaseline(QSize size, int frames, const QImage& day, const QImage& night) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa gives no OpenGL 3.3 core context");
  std::vector<unsigned char> buffer(size_t(size.width()) * size.height() * 4);
  std::vector<unsigned char> readback(buffer.size());
  BaselineTiming out;
  try {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), kUnsignedByte, size.width(), size.height()))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    const Gl gl = loadGl();
    out.gl = std::string(reinterpret_cast<const char*>(gl.GetString(kRenderer))) + ", " +
             reinterpret_cast<const char*>(gl.GetString(kVersion));
    const unsigned program = gl.CreateProgram();
    gl.AttachShader(program, compile(gl, kVertexShader, earthVertexShader()));
    gl.AttachShader(program, compile(gl, kFragmentShader, earthFragmentShader()));
    gl.BindAttribLocation(program, 0, "vertexPosition");
    gl.LinkProgram(program);
    int linked = 0;
    gl.GetProgramiv(program, kLinkStatus, &linked);
    if (!linked) throw std::runtime_error("baseline program does not link");
    gl.UseProgram(program);

    std::vector<float> xyz;
    std::vector<unsigned> index;
    sphere(96, 192, xyz, index);
    unsigned vao = 0, vbo = 0, ibo = 0;
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, &vbo);
    gl.BindBuffer(kArrayBuffer, vbo);
    gl.BufferData(kArrayBuffer, long(xyz.size() * sizeof(float)), xyz.data(), kStaticDraw);
    gl.VertexAttribPointer(0, 3, kFloat, 0, 0, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.GenBuffers(1, &ibo);
    gl.BindBuffer(kElementBuffer, ibo);
    gl.BufferData(kElementBuffer, long(index.size() * sizeof(unsigned)), index.data(), kStaticDraw);
    upload(gl, day, 0);
    upload(gl, night, 1);
    gl.Uniform1i(gl.GetUniformLocation(program, "dayTexture"), 0);
    gl.Uniform1i(gl.GetUniformLocation(program, "nightTexture"), 1);
    gl.Uniform3f(gl.GetUniformLocation(program, "sunEcef"), 1.0f, 0.3f, 0.2f);
    const int mvp = gl.GetUniformLocation(program, "modelViewProjection");
    gl.Viewport(0, 0, size.width(), size.height());
    gl.Enable(kDepthTest);
    gl.ClearColor(0.0f, 0.0f, 0.02f, 1.0f);

    // The orbit view's framing: the Earth (radius 1) seen from 1.7 radii, 45 degrees of field.
    auto draw = [&](int k) {
      QMatrix4x4 m;
      m.perspective(45.0f, float(size.width()) / size.height(), 0.1f, 10.0f);
      const float a = 0.01f * k;
      m.lookAt(QVector3D(1.7f * std::cos(a), 0.4f, 1.7f * std::sin(a)), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
      gl.UniformMatrix4fv(mvp, 1, 0, m.constData());
      gl.Clear(kColourBit | kDepthBit);
      gl.DrawElements(kTriangles, int(index.size()), kUnsignedInt, nullptr);
      gl.ReadPixels(0, 0, size.width(), size.height(), kRgba, kUnsignedByte, readback.data());
      gl.Finish();
    };
    for (int k = 0; k < 3; ++k) draw(k);
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) draw(k + 3);
    out.frames = frames;
    out.frame_ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                   std::max(1, frames);
    out.last = QImage(readback.data(), size.width(), size.height(), QImage::Format_RGBA8888).mirrored();
  } catch (...) {
    OSMesaDestroyContext(ctx);
    throw;
  }
  OSMesaDestroyContext(ctx);
  return out;
}

}  // namespace vizir::render
