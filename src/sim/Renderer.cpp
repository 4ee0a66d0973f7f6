#include <siftvs/sim/Renderer.h>

#include <siftvs/Exception.h>

#include <GL/osmesa.h>

#include <cstring>
#include <string>

#include "CameraModel.h"
#include "ErrorHandler.h"

namespace siftvs::sim
{
namespace
{

// OSMesa only backs the default framebuffer, which MuJoCo does not draw into (it renders into its
// own offscreen FBO sized by offwidth/offheight), so a small surface suffices.
constexpr int kSurfaceSize = 16;
constexpr int kQualitySamples = 4; // llvmpipe's maximum
constexpr int kMaxImageSide = 8192;

// Apart so the constructor reads as its steps: InvalidArgument before anything is installed or made.
void checkArguments(const mjModel *m, const RenderOptions &options)
{
  if (m == nullptr) {
    throw Exception(Exception::Code::InvalidArgument, "siftvs::sim::Renderer: null model");
  }
  if (options.width <= 0 || options.height <= 0 || options.width > kMaxImageSide || options.height > kMaxImageSide) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::Renderer: image size must be in 1.." + std::to_string(kMaxImageSide) + ", got " +
                        std::to_string(options.width) + "x" + std::to_string(options.height));
  }
}

// A shallow copy carries this renderer's buffer size and sample count without editing the model.
mjModel sizedCopy(const mjModel &m, const RenderOptions &options)
{
  mjModel sized = m;
  sized.vis.global.offwidth = options.width;
  sized.vis.global.offheight = options.height;
  sized.vis.quality.offsamples = options.quality ? kQualitySamples : 0;
  if (!options.quality) {
    sized.vis.quality.shadowsize = 0; // no shadow FBO at all
  }
  return sized;
}

} // namespace

// OSMesaDestroyContext.
void Renderer::ContextDeleter::operator()(osmesa_context *ctx) const noexcept { OSMesaDestroyContext(ctx); }

// Order matters: context current, then mjv_makeScene and mjr_makeContext (reference 1).
Renderer::Renderer(const mjModel *m, const RenderOptions &options) : m_model(m), m_options(options)
{
  checkArguments(m, options);
  installErrorHandlers();
  createContext();

  const std::size_t pixels = static_cast<std::size_t>(options.width) * options.height;
  m_rgbGl.resize(3 * pixels);
  m_depthGl.resize(pixels);
  m_rgbTop.resize(3 * pixels);
  m_depthTop.resize(pixels);

  mjv_defaultOption(&m_option);
  mjv_defaultCamera(&m_camera);
  mjv_defaultScene(&m_scene);
  mjr_defaultContext(&m_gl);

  makeMujocoContext(sizedCopy(*m, options));
  checkOffscreenBuffer();

  // Scene flags are set by mjv_makeScene, so they are changed after it.
  const mjtByte on = options.quality ? 1 : 0;
  m_scene.flags[mjRND_SHADOW] = on;
  m_scene.flags[mjRND_REFLECTION] = on;
  m_scene.flags[mjRND_SKYBOX] = on;
  m_scene.flags[mjRND_HAZE] = on;

  m_near = m->vis.map.znear * m->stat.extent;
  m_far = m->vis.map.zfar * m->stat.extent;
}

// Apart so the constructor reads as its steps: current before MuJoCo's first GL call, which GLAD binds to.
void Renderer::createContext()
{
  // A compatibility context: MuJoCo 2.2 draws with fixed-function GL 1.5 + ARB_framebuffer_object.
  m_context.reset(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr));
  if (!m_context) {
    throw Exception(Exception::Code::RenderError, "siftvs::sim::Renderer: OSMesaCreateContextExt failed");
  }
  m_surface.resize(static_cast<std::size_t>(4) * kSurfaceSize * kSurfaceSize);
  makeCurrent();
}

// Apart because the destructor does not run for a throwing constructor, so this step frees what it made itself.
void Renderer::makeMujocoContext(const mjModel &sized)
{
  mjvScene *scene = &m_scene;
  mjrContext *gl = &m_gl;
  const mjModel *sizedPtr = &sized;
  const int maxGeoms = m_options.maxGeoms;
  try {
    guardMujoco(Exception::Code::RenderError, "siftvs::sim::Renderer: mjv_makeScene",
                [sizedPtr, scene, maxGeoms] { mjv_makeScene(sizedPtr, scene, maxGeoms); });
    m_sceneMade = true;
    guardMujoco(Exception::Code::RenderError, "siftvs::sim::Renderer: mjr_makeContext", [sizedPtr, gl] {
      mjr_makeContext(sizedPtr, gl, mjFONTSCALE_50);
      mjr_setBuffer(mjFB_OFFSCREEN, gl);
    });
    m_glMade = true;
  }
  catch (...) {
    // The destructor does not run for a throwing constructor: free what was made here.
    if (m_glMade || m_gl.offFBO != 0) {
      mjr_freeContext(&m_gl);
    }
    mjv_freeScene(&m_scene); // safe on a defaulted scene, and frees a partly made one
    throw;
  }
}

// Apart so the constructor reads as its steps; MuJoCo can fall back silently, so what it made is checked and freed.
void Renderer::checkOffscreenBuffer()
{
  if (m_gl.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&m_gl);
    mjv_freeScene(&m_scene);
    throw Exception(Exception::Code::RenderError, "siftvs::sim::Renderer: the offscreen framebuffer is not available");
  }
  if (m_gl.offWidth != m_options.width || m_gl.offHeight != m_options.height) {
    mjr_freeContext(&m_gl);
    mjv_freeScene(&m_scene);
    throw Exception(Exception::Code::RenderError, "siftvs::sim::Renderer: MuJoCo made a " +
                                                      std::to_string(m_gl.offWidth) + "x" +
                                                      std::to_string(m_gl.offHeight) + " offscreen buffer");
  }
}

// mjr_freeContext must run with the owning context current.
Renderer::~Renderer()
{
  if (OSMesaGetCurrentContext() != m_context.get()) {
    OSMesaMakeCurrent(m_context.get(), m_surface.data(), GL_UNSIGNED_BYTE, kSurfaceSize, kSurfaceSize);
  }
  mjr_freeContext(&m_gl);
  mjv_freeScene(&m_scene);
}

// OSMesaMakeCurrent is skipped when this context already is current.
void Renderer::makeCurrent()
{
  if (OSMesaGetCurrentContext() == m_context.get()) {
    return;
  }
  if (!OSMesaMakeCurrent(m_context.get(), m_surface.data(), GL_UNSIGNED_BYTE, kSurfaceSize, kSurfaceSize)) {
    throw Exception(Exception::Code::RenderError, "siftvs::sim::Renderer: OSMesaMakeCurrent failed");
  }
}

// Intrinsics at this resolution.
vpCameraParameters Renderer::cameraParameters(int camId) const
{
  return siftvs::sim::cameraParameters(*m_model, camId, m_options.width, m_options.height);
}

// One mjv_updateScene + mjr_render + mjr_readPixels, all under one guard.
void Renderer::renderRaw(mjData *d, int camId, bool wantRgb, bool wantDepth)
{
  if (d == nullptr || camId < 0 || camId >= m_model->ncam) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::Renderer::render: null data or no camera with id " + std::to_string(camId));
  }
  makeCurrent();
  m_camera.type = mjCAMERA_FIXED;
  m_camera.fixedcamid = camId;
  const mjModel *m = m_model;
  mjvOption *opt = &m_option;
  mjvCamera *cam = &m_camera;
  mjvScene *scene = &m_scene;
  mjrContext *gl = &m_gl;
  unsigned char *rgb = wantRgb ? m_rgbGl.data() : nullptr;
  float *depth = wantDepth ? m_depthGl.data() : nullptr;
  const mjrRect viewport = {0, 0, m_options.width, m_options.height};
  guardMujoco(Exception::Code::RenderError, "siftvs::sim::Renderer::render", [=] {
    mjv_updateScene(m, d, opt, nullptr, cam, mjCAT_ALL, scene);
    mjr_render(viewport, scene, gl);
    mjr_readPixels(rgb, depth, viewport, gl);
  });
  const int error = mjr_getError();
  if (error != 0) {
    throw Exception(Exception::Code::RenderError, "siftvs::sim::Renderer::render: GL error " + std::to_string(error));
  }
}

// OpenGL's row 0 is the bottom row.
void Renderer::copyRgb(unsigned char *rgb) const
{
  const std::size_t row = static_cast<std::size_t>(3) * m_options.width;
  const int h = m_options.height;
  for (int v = 0; v < h; ++v) {
    std::memcpy(rgb + row * v, m_rgbGl.data() + row * (h - 1 - v), row);
  }
}

// z = n / (1 - d (1 - n / f)) for MuJoCo 2.2's standard (not reversed) depth (reference 1).
void Renderer::copyDepth(float *depth) const
{
  const int w = m_options.width;
  const int h = m_options.height;
  const double a = 1.0 - m_near / m_far;
  for (int v = 0; v < h; ++v) {
    const float *src = m_depthGl.data() + static_cast<std::size_t>(w) * (h - 1 - v);
    float *dst = depth + static_cast<std::size_t>(w) * v;
    for (int u = 0; u < w; ++u) {
      dst[u] = static_cast<float>(m_near / (1.0 - src[u] * a));
    }
  }
}

// Core entry point: either output may be null.
void Renderer::render(mjData *d, int camId, unsigned char *rgb, float *depth)
{
  renderRaw(d, camId, rgb != nullptr, depth != nullptr);
  if (rgb != nullptr) {
    copyRgb(rgb);
  }
  if (depth != nullptr) {
    copyDepth(depth);
  }
}

// RGB into a vpImage<vpRGBa> (alpha 255).
void Renderer::renderRgb(mjData *d, int camId, vpImage<vpRGBa> &I)
{
  render(d, camId, m_rgbTop.data(), nullptr);
  I.resize(static_cast<unsigned int>(m_options.height), static_cast<unsigned int>(m_options.width));
  const std::size_t n = m_rgbTop.size() / 3;
  vpRGBa *out = I.bitmap;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = vpRGBa(m_rgbTop[3 * i], m_rgbTop[3 * i + 1], m_rgbTop[3 * i + 2], vpRGBa::alpha_default);
  }
}

// Same weights as vpImageConvert::convert(vpRGBa -> unsigned char).
void Renderer::renderGray(mjData *d, int camId, vpImage<unsigned char> &I)
{
  render(d, camId, m_rgbTop.data(), nullptr);
  I.resize(static_cast<unsigned int>(m_options.height), static_cast<unsigned int>(m_options.width));
  const std::size_t n = m_rgbTop.size() / 3;
  unsigned char *out = I.bitmap;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<unsigned char>(0.2126 * m_rgbTop[3 * i] + 0.7152 * m_rgbTop[3 * i + 1] +
                                        0.0722 * m_rgbTop[3 * i + 2]);
  }
}

// Depth into a vpImage<float>.
void Renderer::renderDepth(mjData *d, int camId, vpImage<float> &Z)
{
  Z.resize(static_cast<unsigned int>(m_options.height), static_cast<unsigned int>(m_options.width));
  render(d, camId, nullptr, Z.bitmap);
}

// One pass for both.
void Renderer::renderRgbDepth(mjData *d, int camId, vpImage<vpRGBa> &I, vpImage<float> &Z)
{
  Z.resize(static_cast<unsigned int>(m_options.height), static_cast<unsigned int>(m_options.width));
  render(d, camId, m_rgbTop.data(), Z.bitmap);
  I.resize(static_cast<unsigned int>(m_options.height), static_cast<unsigned int>(m_options.width));
  const std::size_t n = m_rgbTop.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    I.bitmap[i] = vpRGBa(m_rgbTop[3 * i], m_rgbTop[3 * i + 1], m_rgbTop[3 * i + 2], vpRGBa::alpha_default);
  }
}

// BGR for OpenCV consumers.
void Renderer::renderBgr(mjData *d, int camId, cv::Mat &bgr)
{
  bgr.create(m_options.height, m_options.width, CV_8UC3);
  render(d, camId, bgr.data, nullptr);
  const std::size_t n = static_cast<std::size_t>(m_options.width) * m_options.height;
  for (std::size_t i = 0; i < n; ++i) {
    std::swap(bgr.data[3 * i], bgr.data[3 * i + 2]);
  }
}

// Depth as CV_32F.
void Renderer::renderDepth(mjData *d, int camId, cv::Mat &depth)
{
  depth.create(m_options.height, m_options.width, CV_32FC1);
  render(d, camId, nullptr, depth.ptr<float>());
}

// mjr_uploadTexture with this context current.
void Renderer::uploadTexture(int texId)
{
  if (texId < 0 || texId >= m_model->ntex) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::Renderer::uploadTexture: no texture with id " + std::to_string(texId));
  }
  makeCurrent();
  const mjModel *m = m_model;
  const mjrContext *gl = &m_gl;
  guardMujoco(Exception::Code::RenderError, "siftvs::sim::Renderer::uploadTexture",
              [m, gl, texId] { mjr_uploadTexture(m, gl, texId); });
}

} // namespace siftvs::sim
