#include "CameraModel.h"

#include <siftvs/Exception.h>

#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include <cmath>
#include <string>

#include "Numeric.h"

namespace siftvs::sim
{
namespace
{

// Pose from a row-major 3x3 rotation and a translation (MuJoCo xmat / xpos layout).
vpHomogeneousMatrix poseFromMat(const mjtNum *pos, const mjtNum *mat)
{
  vpHomogeneousMatrix M;
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 3; ++c) {
      M[r][c] = mat[3 * r + c];
    }
    M[r][3] = pos[r];
  }
  return M;
}

} // namespace

// The formula of dm_control Camera.matrices() and MuJoCo's render_gl3 setView (reference 1).
vpCameraParameters cameraParameters(double fovyDeg, int width, int height)
{
  if (width <= 0 || height <= 0 || !(fovyDeg > 0.0 && fovyDeg < 180.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::cameraParameters: need width, height > 0 and 0 < fovy < 180 deg, got " +
                        std::to_string(width) + "x" + std::to_string(height) + ", fovy " + std::to_string(fovyDeg));
  }
  const double f = 0.5 * height / std::tan(detail::radians(0.5 * fovyDeg));
  return vpCameraParameters(f, f, 0.5 * (width - 1), 0.5 * (height - 1));
}

// Reads the camera's fovy from the model.
vpCameraParameters cameraParameters(const mjModel &m, int camId, int width, int height)
{
  if (camId < 0 || camId >= m.ncam) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::cameraParameters: no camera with id " + std::to_string(camId));
  }
  return cameraParameters(m.cam_fovy[camId], width, height);
}

// diag(1, -1, -1): its own inverse.
vpHomogeneousMatrix mujocoCameraToVision()
{
  vpHomogeneousMatrix M;
  M[1][1] = -1.0;
  M[2][2] = -1.0;
  return M;
}

// MuJoCo quaternions are (w, x, y, z); vpQuaternionVector takes (x, y, z, w).
vpHomogeneousMatrix poseFromPosQuat(const mjtNum pos[3], const mjtNum quat[4])
{
  mjtNum mat[9];
  mju_quat2Mat(mat, quat);
  return poseFromMat(pos, mat);
}

// Inverse of poseFromPosQuat, with a normalised quaternion.
void poseToPosQuat(const vpHomogeneousMatrix &M, mjtNum pos[3], mjtNum quat[4])
{
  mjtNum mat[9];
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 3; ++c) {
      mat[3 * r + c] = M[r][c];
    }
    pos[r] = M[r][3];
  }
  mju_mat2Quat(quat, mat);
  mju_normalize4(quat);
}

// cam_xmat holds the MuJoCo camera axes as columns; negating columns 2 and 3 gives the vision axes.
vpHomogeneousMatrix cameraPose(const mjData &d, int camId)
{
  return poseFromMat(d.cam_xpos + 3 * camId, d.cam_xmat + 9 * camId) * mujocoCameraToVision();
}

// cam_pos / cam_quat are relative to the camera's body.
vpHomogeneousMatrix cameraInBody(const mjModel &m, int camId)
{
  return poseFromPosQuat(m.cam_pos + 3 * camId, m.cam_quat + 4 * camId) * mujocoCameraToVision();
}

// Body frame from xpos / xmat.
vpHomogeneousMatrix bodyPose(const mjData &d, int bodyId)
{
  return poseFromMat(d.xpos + 3 * bodyId, d.xmat + 9 * bodyId);
}

// Geom frame from geom_xpos / geom_xmat.
vpHomogeneousMatrix geomPose(const mjData &d, int geomId)
{
  return poseFromMat(d.geom_xpos + 3 * geomId, d.geom_xmat + 9 * geomId);
}

} // namespace siftvs::sim
