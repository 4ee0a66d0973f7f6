/*!
  \file Renderer.h
  \brief Off-screen rendering of MuJoCo cameras with OSMesa (software GL; no X11, GLFW or EGL).

  Images are returned in the vision layout: top row first, u to the right, v down; pixel (u, v) is
  the ray through the camera-frame point ((u - u0) / px, (v - v0) / py, 1) of cameraParameters().
  Depth is metric: the z coordinate along the optical axis in metres (not the range along the ray).
*/
#ifndef SIFTVS_SIM_RENDERER_H
#define SIFTVS_SIM_RENDERER_H

#include <mujoco/mujoco.h>
#include <opencv2/core/mat.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <memory>
#include <vector>

struct osmesa_context;

namespace siftvs::sim
{

//! Rendering settings; the defaults are the fast ones.
struct RenderOptions
{
  int width = 640;  //!< image width, pixels
  int height = 480; //!< image height, pixels
  /*! false (fast): no multisampling, shadows, reflections, skybox or haze; RGB and depth then match
      pixel for pixel. true: 4x multisampling, shadows, reflections and skybox (slower, and depth
      is resolved from one sample, so it can differ from RGB by a pixel at edges). */
  bool quality = false;
  int maxGeoms = 2000; //!< capacity of the abstract scene (mjv_makeScene)
};

/*!
  \brief Renders cameras of one model into preallocated buffers.

  Owns an OSMesa context, which it creates and makes current before MuJoCo's first
  mjr_makeContext (GLAD binds GL once per process, to the context current at that time), plus the
  mjvScene and mjrContext. Every call makes its context current first, so several renderers may
  coexist in a thread; one renderer must be used from one thread. The model must outlive the
  renderer; after changing a texture in it, call uploadTexture().
*/
class Renderer
{
public:
  /*!
    \param m       model to render; its vis.global.off* and vis.quality.offsamples are not modified
                   (the renderer passes MuJoCo a shallow copy with its own size and sample count)
    \param options size and quality
    \throws siftvs::Exception InvalidArgument for a bad size, RenderError if the OSMesa context or
            MuJoCo's GL context cannot be created (message includes MuJoCo's)
  */
  explicit Renderer(const mjModel *m, const RenderOptions &options = {});
  //! Frees MuJoCo's GL resources with this context current, then the context.
  ~Renderer();
  Renderer(const Renderer &) = delete;
  Renderer &operator=(const Renderer &) = delete;

  //! Image width in pixels.
  int width() const noexcept { return m_options.width; }
  //! Image height in pixels.
  int height() const noexcept { return m_options.height; }
  //! The settings in use.
  const RenderOptions &options() const noexcept { return m_options; }

  //! Intrinsics of camera camId at this renderer's resolution.
  vpCameraParameters cameraParameters(int camId) const;

  /*!
    \brief Renders camera camId of state d (its kinematics must be up to date, e.g. after mj_forward).
    \param d     the simulation state to draw
    \param camId the camera
    \param rgb   3 * width * height bytes, RGB, top row first; or null
    \param depth width * height floats, metres along the optical axis, top row first; or null.
                 Where nothing is hit the value is zFar() (or about 0.7 zFar() behind the skybox):
                 isNoHit() tells those pixels.
    \throws siftvs::Exception InvalidArgument for a bad camId, RenderError on a GL error
  */
  void render(mjData *d, int camId, unsigned char *rgb, float *depth);

  //! Colour image into I (resized if needed).
  void renderRgb(mjData *d, int camId, vpImage<vpRGBa> &I);
  //! Grey image (Rec. 709 weights, as vpImageConvert; OpenCV's BGR2GRAY uses Rec. 601) into I.
  void renderGray(mjData *d, int camId, vpImage<unsigned char> &I);
  //! Metric depth into Z.
  void renderDepth(mjData *d, int camId, vpImage<float> &Z);
  //! Colour and depth from one rendering pass.
  void renderRgbDepth(mjData *d, int camId, vpImage<vpRGBa> &I, vpImage<float> &Z);
  //! Colour image as an OpenCV 8UC3 matrix in OpenCV's BGR channel order.
  void renderBgr(mjData *d, int camId, cv::Mat &bgr);
  //! Metric depth as an OpenCV 32FC1 matrix.
  void renderDepth(mjData *d, int camId, cv::Mat &depth);

  //! Re-uploads texture texId of the model to the GL context after its texels changed.
  void uploadTexture(int texId);

  //! Near clipping distance in metres (vis.map.znear * stat.extent).
  double zNear() const noexcept { return m_near; }
  //! Far clipping distance in metres (vis.map.zfar * stat.extent): the depth of empty pixels.
  double zFar() const noexcept { return m_far; }
  /*!
    Whether \p depth (metres, from render()) is a pixel where nothing was hit: at or beyond kNoHitFraction
    zFar(), since MuJoCo draws its skybox at about 0.7 zFar() and leaves empty pixels at zFar().
  */
  bool isNoHit(float depth) const noexcept { return depth >= kNoHitFraction * m_far; }
  //! The fraction of zFar() from which a depth is no hit (isNoHit()): just in front of the skybox.
  static constexpr double kNoHitFraction = 0.69;

private:
  //! Deleter of an OSMesa context.
  struct ContextDeleter
  {
    //! OSMesaDestroyContext.
    void operator()(osmesa_context *ctx) const noexcept;
  };

  //! Creates the OSMesa context and its small surface, and makes it current.
  void createContext();
  //! mjv_makeScene and mjr_makeContext (offscreen buffer selected) from \p sized; frees both if either throws.
  void makeMujocoContext(const mjModel &sized);
  //! Frees the scene and GL context, and throws RenderError, unless the offscreen buffer is current and sized as asked.
  void checkOffscreenBuffer();
  //! Makes this renderer's context current (cheap when it already is).
  void makeCurrent();
  //! Renders into m_rgbGl / m_depthGl (bottom row first, raw depth in [0, 1]).
  void renderRaw(mjData *d, int camId, bool wantRgb, bool wantDepth);
  //! Copies m_rgbGl into rgb, flipping rows.
  void copyRgb(unsigned char *rgb) const;
  //! Converts m_depthGl into metres into depth, flipping rows.
  void copyDepth(float *depth) const;

  const mjModel *m_model;
  RenderOptions m_options;
  std::unique_ptr<osmesa_context, ContextDeleter> m_context;
  std::vector<unsigned char> m_surface; // OSMesa's own buffer; MuJoCo draws into its FBO
  std::vector<unsigned char> m_rgbGl;   // mjr_readPixels output, bottom row first
  std::vector<float> m_depthGl;         // raw depth, bottom row first
  std::vector<unsigned char> m_rgbTop;  // scratch for the vpImage/cv::Mat outputs
  std::vector<float> m_depthTop;
  mjvScene m_scene;
  mjrContext m_gl;
  mjvOption m_option;
  mjvCamera m_camera;
  bool m_sceneMade = false;
  bool m_glMade = false;
  double m_near = 0.0;
  double m_far = 0.0;
};

} // namespace siftvs::sim

#endif
