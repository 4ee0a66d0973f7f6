#include <siftvs/sim/FreeCamera.h>

#include <siftvs/Exception.h>

#include <visp3/core/vpExponentialMap.h>

#include <cmath>

#include "CameraModel.h"

#include "Numeric.h"

namespace siftvs::sim
{

// Reads the initial pose from the current state.
FreeCamera::FreeCamera(Model &model, const std::string &cameraName) : m_model(&model)
{
  const mjModel *m = model.model();
  m_cameraId = model.id(mjOBJ_CAMERA, cameraName);
  const int body = m->cam_bodyid[m_cameraId];
  m_mocapId = m->body_mocapid[body];
  if (m_mocapId < 0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::FreeCamera: camera '" + cameraName + "' is not attached to a mocap body");
  }
  m_cMb = cameraInBody(*m, m_cameraId).inverse();
  model.forward();
  m_wMc = cameraPose(*model.data(), m_cameraId);
}

// wMb = wMc * cMb.
void FreeCamera::setPose(const vpHomogeneousMatrix &wMc)
{
  m_wMc = wMc;
  mjData *d = m_model->data();
  poseToPosQuat(m_wMc * m_cMb, d->mocap_pos + 3 * m_mocapId, d->mocap_quat + 4 * m_mocapId);
  m_model->forward();
}

// vpSimulatorCamera::setVelocity(CAMERA_FRAME): saturate, then right-multiply the exponential map.
void FreeCamera::applyTwist(const vpColVector &v_c, double dt)
{
  if (v_c.size() != 6 || !detail::isPositiveFinite(dt)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::FreeCamera::applyTwist: need a 6-vector and dt > 0");
  }
  double scale = 1.0;
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v_c[i])) {
      throw Exception(Exception::Code::InvalidArgument, "siftvs::sim::FreeCamera::applyTwist: non-finite twist");
    }
    const double vmax = std::fabs(i < 3 ? m_maxTranslation : m_maxRotation);
    const double vi = std::fabs(v_c[i]);
    if (vi > vmax && vmax / vi < scale) {
      scale = vmax / vi;
    }
  }
  setPose(m_wMc * vpExponentialMap::direct(v_c * scale, dt));
}

} // namespace siftvs::sim
