#include <siftvs/sim/Scene.h>

#include <siftvs/Exception.h>

#include <string>

#include "CameraModel.h"
#include "ErrorHandler.h"

namespace siftvs::sim
{

// o = geom frame shifted to the +z face and turned 180 deg about x (y and z flipped).
TargetGeometry targetGeometry(const Model &model)
{
  const mjModel *m = model.model();
  const int geom = model.id(mjOBJ_GEOM, names::kTarget);
  if (m->geom_type[geom] != mjGEOM_BOX && m->geom_type[geom] != mjGEOM_PLANE) {
    throw Exception(Exception::Code::ModelError, "siftvs::sim::targetGeometry: geom 'target' must be a box or plane");
  }
  const mjtNum *size = m->geom_size + 3 * geom;
  const double halfThickness = m->geom_type[geom] == mjGEOM_BOX ? size[2] : 0.0;
  vpHomogeneousMatrix gMo = mujocoCameraToVision();
  gMo[2][3] = halfThickness;
  TargetGeometry target;
  target.wMo = geomPose(*model.data(), geom) * gMo;
  target.halfWidth = size[0];
  target.halfHeight = size[1];
  const int material = m->geom_matid[geom];
  target.textureId = material >= 0 ? m->mat_texid[material] : -1;
  return target;
}

// A scratch mjData keeps the caller's state intact.
vpHomogeneousMatrix referenceCameraPose(const Model &model, int camId, const std::string &keyframe)
{
  const mjModel *m = model.model();
  if (camId < 0 || camId >= m->ncam) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::referenceCameraPose: no camera with id " + std::to_string(camId));
  }
  const int key = model.id(mjOBJ_KEY, keyframe);
  DataPtr scratch = makeData(m);
  mjData *d = scratch.get();
  guardMujoco(Exception::Code::ModelError, "referenceCameraPose", [m, d, key] {
    mj_resetDataKeyframe(m, d, key);
    mj_kinematics(m, d);
    mj_camlight(m, d);
  });
  return cameraPose(*d, camId);
}

// Known names first, then the first camera.
int servoCameraId(const Model &model)
{
  for (const char *name : {names::kKatanaCamera, names::kFreeCamera}) {
    const int id = model.findId(mjOBJ_CAMERA, name);
    if (id >= 0) {
      return id;
    }
  }
  return model.model()->ncam > 0 ? 0 : -1;
}

} // namespace siftvs::sim
