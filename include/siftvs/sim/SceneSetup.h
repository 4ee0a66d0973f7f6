/*!
  \file SceneSetup.h
  \brief The one scene set-up every siftvs program uses: model, replaced texture, servo camera,
  robot kind, renderer and reference pose; the target's texture read and changed at run time.
*/
#ifndef SIFTVS_SIM_SCENESETUP_H
#define SIFTVS_SIM_SCENESETUP_H

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/EnumNames.h>
#include <siftvs/control/Robot.h>
#include <siftvs/sim/KatanaArm.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>

namespace siftvs::sim
{

//! What carries the servo camera.
enum class RobotKind
{
  Katana,    //!< the Katana 6M180's eye-in-hand camera (4DOF servoing)
  FreeCamera //!< a camera on a mocap body (4DOF or 6DOF)
};

} // namespace siftvs::sim

//! The names of RobotKind, for logs.
template <>
struct siftvs::EnumNames<siftvs::sim::RobotKind>
{
  using E = siftvs::sim::RobotKind;                 //!< the enum named
  static constexpr const char *what = "robot kind"; //!< for error messages
  static constexpr std::array<EnumName<E>, 2> table = {
      {{E::Katana, "katana"}, {E::FreeCamera, "free camera"}}}; //!< one name each
};

namespace siftvs::sim
{

//! Name of a robot kind (EnumNames<RobotKind>: "katana", "free camera").
std::string toString(RobotKind kind);

//! A scene to set up.
struct SceneSpec
{
  std::string scene =
      "katana"; //!< "katana", "free", "objects", "poster", "tabletop", "tabletop_b", "sparse" (the shipped scenes) or an MJCF file
  std::string texture;  //!< image replacing the target's texture (PNG, JPEG, ...), or empty
  std::string camera;   //!< servo camera name; empty: eye_in_hand, else free_camera, else the first
  RenderOptions render; //!< image size and quality
};

//! The MJCF file of a scene name: "katana", "free", "objects", "poster", "tabletop", "tabletop_b" and "sparse" are the shipped scenes, anything else a path.
std::string resolveScenePath(const std::string &scene);

/*!
  \brief The one rule that tells what carries camera \p camId: a camera on a mocap body is a
  FreeCamera; one on the Katana (the model has joint "katana/motor1_pan") is the Katana.
  \throw siftvs::Exception InvalidArgument when it is neither.
*/
RobotKind robotKindOf(const Model &model, int camId);

/*!
  \brief What carries the servo camera of \p spec (its scene file and camera name only: no texture,
  no renderer), e.g. to refuse a run before anything is written.
  \throw siftvs::Exception as SceneSetup for a missing or bad model, or a scene without a usable camera.
*/
RobotKind robotKindOf(const SceneSpec &spec);

/*!
  \brief The one check of what a camera's carrier can servo: \p dof (4 or 6) on \p kind.
  \throw siftvs::Exception InvalidArgument "the Katana 6M180 has 5 joints: ..." for 6DOF on the Katana.
*/
void requireServoableDof(RobotKind kind, int dof);

/*!
  \brief A loaded scene ready to servo in: its Model, the target texture replaced, the servo
  camera and what carries it, and a Renderer (made after the texture, on this thread: render from
  this thread only). Reuse one SceneSetup for many runs (reset the robot with Robot::moveTo);
  parallel workers each make their own.
*/
class SceneSetup
{
public:
  /*!
    \throw siftvs::Exception IoError / ModelError for a missing or bad model file or texture,
    InvalidArgument for a scene without a usable camera or target, RenderError if OSMesa fails.
  */
  explicit SceneSetup(const SceneSpec &spec);

  //! The model and its simulation state.
  Model &model() { return *m_model; }
  //! The model and its simulation state.
  const Model &model() const { return *m_model; }
  //! The renderer of this scene.
  Renderer &renderer() { return *m_renderer; }
  //! The servo camera's id.
  int cameraId() const { return m_cameraId; }
  //! What carries it.
  RobotKind robotKind() const { return m_kind; }
  //! Intrinsics of the servo camera at the renderer's size.
  vpCameraParameters cameraParameters() const { return m_renderer->cameraParameters(m_cameraId); }
  //! The spec it was made from.
  const SceneSpec &spec() const { return m_spec; }

  //! A robot for the servo camera: KatanaRobot or FreeCameraRobot on this scene's model.
  std::unique_ptr<control::Robot> makeRobot(const KatanaOptions &katana = {});

  /*!
    \brief wMc_ref: the servo camera's pose at keyframe "reference", moved by \p offset (mm, deg, in
    that camera's frame; see PoseDisplacement.h).
  */
  vpHomogeneousMatrix referencePose(const Displacement &offset = {}) const;

  //! The target's geometry in the current state (wMo, half extents, texture id).
  TargetGeometry target() const { return targetGeometry(*m_model); }

  //! Depth of the target plane along the optical axis at the principal point seen from \p wMc, m.
  double targetDepth(const vpHomogeneousMatrix &wMc) const;

  //! The true pose of the servo camera in the simulation (what it renders from), wMc.
  vpHomogeneousMatrix cameraPose() const;

  /*!
    \brief Changes the lights from now on (for frames after the reference): every light's and the
    headlight's diffuse intensity times \p intensity (> 0), and every light's direction turned by
    \p azimuthDeg about the world's vertical. (1, 0) restores the scene's own lights.
  */
  void setLightChange(double intensity, double azimuthDeg);

  /*!
    \brief A copy of the target's texture as the model holds it now: 8-bit BGR, top row first, one
    pixel per texel (the texture's width x height in the model).
    \throw siftvs::Exception InvalidArgument when the scene's target has no texture.
  */
  cv::Mat targetTexture() const;

  /*!
    \brief Replaces the target's texture by \p image (8-bit grey, BGR or BGRA, as OpenCV stores it) and
    uploads it to the renderer: the frames rendered from now on show it (the reference image, if already
    taken, keeps the old one). The image is resized to the texture's width x height (area averaging when
    shrinking, bilinear when enlarging; an image of that size is copied as it is), so it covers the
    target exactly whatever its aspect ratio.
    \throw siftvs::Exception InvalidArgument when the scene's target has no texture, or the image is
    empty or not 8-bit with 1, 3 or 4 channels.
  */
  void setTargetTexture(const cv::Mat &image);

  /*!
    \brief The textures of the objects one looks at: the target's first, then every other texture on the
    material of a geom that is not a plane (boxes, cylinders, ...: a floor plane's is left out), each once,
    in the order of the geoms. The poster scene has only the target's; the tabletop, one per object.
  */
  std::vector<int> objectTextureIds() const;

  //! A copy of texture \p textureId as the model holds it now (as targetTexture(); a cube texture's six faces
  //! stacked, top face first). \throw siftvs::Exception InvalidArgument for an id that is not a texture.
  cv::Mat texture(int textureId) const;

  //! Replaces texture \p textureId by \p image and uploads it, as setTargetTexture() the target's.
  //! \throw siftvs::Exception InvalidArgument for an id that is not a texture, or a bad image.
  void setTexture(int textureId, const cv::Mat &image);

private:
  SceneSpec m_spec;
  std::unique_ptr<Model> m_model;
  int m_cameraId = -1;
  RobotKind m_kind = RobotKind::FreeCamera;
  std::unique_ptr<Renderer> m_renderer;
  std::vector<float> m_lightDiffuse; // the scene's own, 3 per light
  std::vector<mjtNum> m_lightDir;    // the scene's own, 3 per light
  float m_headlightDiffuse[3] = {0, 0, 0};
};

} // namespace siftvs::sim

#endif
