#include <siftvs/sim/SceneSetup.h>

#include <algorithm>
#include <cmath>

#include <siftvs/Exception.h>
#include <siftvs/sim/FreeCameraRobot.h>
#include <siftvs/sim/KatanaRobot.h>

#include "CameraModel.h"
#include "ErrorHandler.h"
#include "ModelPaths.h"
#include "Texture.h"

#include "Numeric.h"

namespace siftvs::sim
{
namespace
{

constexpr const char *kKatanaJoint = "katana/motor1_pan"; // present in every model including the Katana


// the spec's camera, or the scene's servo camera when it names none
int cameraOf(const Model &model, const std::string &camera)
{
  const int id = camera.empty() ? servoCameraId(model) : model.id(mjOBJ_CAMERA, camera);
  if (id < 0) {
    throw Exception(Exception::Code::InvalidArgument, "the scene has no camera");
  }
  return id;
}


// the target's texture id, or why there is none
int targetTextureId(const Model &model)
{
  const int texture = targetGeometry(model).textureId;
  if (texture < 0) {
    throw Exception(Exception::Code::InvalidArgument, "the scene's target has no texture");
  }
  return texture;
}


// an id MuJoCo knows, or InvalidArgument
void requireTexture(const mjModel &m, int textureId)
{
  if (textureId < 0 || textureId >= m.ntex) {
    throw Exception(Exception::Code::InvalidArgument, "texture id " + std::to_string(textureId) +
                                                          " is not one of the " + std::to_string(m.ntex) +
                                                          " textures of the model");
  }
}

} // namespace


// log name of a robot kind
std::string toString(RobotKind kind) { return nameOf(kind); }


// shipped scene names, else a path
std::string resolveScenePath(const std::string &scene)
{
  if (scene == "katana") {
    return scenePath(SceneKind::Katana);
  }
  if (scene == "free") {
    return scenePath(SceneKind::FreeCamera);
  }
  if (scene == "objects") {
    return scenePath(SceneKind::Objects);
  }
  if (scene == "poster") {
    return scenePath(SceneKind::Poster);
  }
  if (scene == "tabletop") {
    return scenePath(SceneKind::Tabletop);
  }
  if (scene == "tabletop_b") {
    return scenePath(SceneKind::TabletopB);
  }
  if (scene == "sparse") {
    return scenePath(SceneKind::Sparse);
  }
  return scene;
}


// mocap body: free camera; the Katana's joints: Katana
RobotKind robotKindOf(const Model &model, int camId)
{
  const mjModel *m = model.model();
  if (camId < 0 || camId >= m->ncam) {
    throw Exception(Exception::Code::InvalidArgument, "the scene has no camera " + std::to_string(camId));
  }
  if (m->body_mocapid[m->cam_bodyid[camId]] >= 0) {
    return RobotKind::FreeCamera;
  }
  if (model.findId(mjOBJ_JOINT, kKatanaJoint) >= 0) {
    return RobotKind::Katana;
  }
  throw Exception(Exception::Code::InvalidArgument, std::string("camera '") + mj_id2name(m, mjOBJ_CAMERA, camId) +
                                                        "' is neither on a mocap body nor on the Katana");
}


// the model alone: what carries its camera
RobotKind robotKindOf(const SceneSpec &spec)
{
  installErrorHandlers();
  const Model model(resolveScenePath(spec.scene));
  return robotKindOf(model, cameraOf(model, spec.camera));
}


// a 5-joint arm has no sixth degree of freedom to servo
void requireServoableDof(RobotKind kind, int dof)
{
  if (kind == RobotKind::Katana && dof == 6) {
    throw Exception(Exception::Code::InvalidArgument,
                    "the Katana 6M180 has 5 joints: 6DOF servoing needs the free camera (scene free or poster, or "
                    "camera free_camera)");
  }
}


// model, texture, camera, kind, then the renderer (it uploads the textures)
SceneSetup::SceneSetup(const SceneSpec &spec) : m_spec(spec)
{
  installErrorHandlers();
  m_model = std::make_unique<Model>(resolveScenePath(spec.scene));
  if (!spec.texture.empty()) {
    const int texture = targetGeometry(*m_model).textureId;
    if (texture < 0) {
      throw Exception(Exception::Code::InvalidArgument,
                      "SceneSpec::texture: the scene's target has no texture to replace");
    }
    replaceTexture(*m_model->model(), texture, spec.texture);
  }
  m_cameraId = cameraOf(*m_model, spec.camera);
  m_kind = robotKindOf(*m_model, m_cameraId);
  m_renderer = std::make_unique<Renderer>(m_model->model(), spec.render);
  const mjModel *m = m_model->model();
  m_lightDiffuse.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  m_lightDir.assign(m->light_dir, m->light_dir + 3 * m->nlight);
  for (int i = 0; i < 3; ++i) {
    m_headlightDiffuse[i] = m->vis.headlight.diffuse[i];
  }
}


// intensity and azimuth of every light, from the scene's own values
void SceneSetup::setLightChange(double intensity, double azimuthDeg)
{
  if (!detail::isPositiveFinite(intensity) || !std::isfinite(azimuthDeg)) {
    throw Exception(Exception::Code::InvalidArgument, "light change: the intensity must be > 0 and finite");
  }
  mjModel *m = m_model->model();
  const double c = std::cos(detail::radians(azimuthDeg)), s = std::sin(detail::radians(azimuthDeg));
  for (int l = 0; l < m->nlight; ++l) {
    for (int i = 0; i < 3; ++i) {
      m->light_diffuse[3 * l + i] = static_cast<float>(intensity * m_lightDiffuse[3 * static_cast<std::size_t>(l) + i]);
    }
    const mjtNum *d0 = m_lightDir.data() + 3 * l;
    m->light_dir[3 * l] = c * d0[0] - s * d0[1];
    m->light_dir[3 * l + 1] = s * d0[0] + c * d0[1];
    m->light_dir[3 * l + 2] = d0[2];
  }
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.diffuse[i] = static_cast<float>(intensity * m_headlightDiffuse[i]);
  }
  m_model->forward(); // light_xdir follows light_dir
}


// the model's texels of the target, as an image
cv::Mat SceneSetup::targetTexture() const { return textureImage(*m_model->model(), targetTextureId(*m_model)); }


// the model's texels, then the renderer's copy of them
void SceneSetup::setTargetTexture(const cv::Mat &image)
{
  const int texture = targetTextureId(*m_model);
  replaceTexture(*m_model->model(), texture, image);
  m_renderer->uploadTexture(texture);
}


// the target's, then each textured non-plane geom's, once
std::vector<int> SceneSetup::objectTextureIds() const
{
  const mjModel *m = m_model->model();
  std::vector<int> ids{targetTextureId(*m_model)};
  for (int g = 0; g < m->ngeom; ++g) {
    const int material = m->geom_matid[g];
    const int texture = material >= 0 ? m->mat_texid[material] : -1;
    if (texture >= 0 && m->geom_type[g] != mjGEOM_PLANE && std::find(ids.begin(), ids.end(), texture) == ids.end()) {
      ids.push_back(texture);
    }
  }
  return ids;
}


// a copy of the model's texels
cv::Mat SceneSetup::texture(int textureId) const
{
  requireTexture(*m_model->model(), textureId);
  return textureImage(*m_model->model(), textureId);
}


// the model's texels, then the renderer's copy of them
void SceneSetup::setTexture(int textureId, const cv::Mat &image)
{
  requireTexture(*m_model->model(), textureId);
  replaceTexture(*m_model->model(), textureId, image);
  m_renderer->uploadTexture(textureId);
}


// the robot for the camera's kind
std::unique_ptr<control::Robot> SceneSetup::makeRobot(const KatanaOptions &katana)
{
  const std::string camera = mj_id2name(m_model->model(), mjOBJ_CAMERA, m_cameraId);
  if (m_kind == RobotKind::Katana) {
    KatanaOptions options = katana;
    options.cameraName = camera;
    return std::make_unique<KatanaRobot>(*m_model, options);
  }
  return std::make_unique<FreeCameraRobot>(*m_model, camera);
}


// the keyframe's camera pose, displaced in its own frame
vpHomogeneousMatrix SceneSetup::referencePose(const Displacement &offset) const
{
  return referenceCameraPose(*m_model, m_cameraId) * displacementToPose(offset);
}


// n^T P = d of the target plane in the camera frame; depth on the axis d / n_z
double SceneSetup::targetDepth(const vpHomogeneousMatrix &wMc) const
{
  const vpHomogeneousMatrix cMo = wMc.inverse() * target().wMo;
  const double nx = cMo[0][2], ny = cMo[1][2], nz = cMo[2][2];
  const double d = nx * cMo[0][3] + ny * cMo[1][3] + nz * cMo[2][3];
  if (!(d / nz > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "the target is not in front of the camera");
  }
  return d / nz;
}


// where the camera really is
vpHomogeneousMatrix SceneSetup::cameraPose() const { return sim::cameraPose(*m_model->data(), m_cameraId); }

} // namespace siftvs::sim
