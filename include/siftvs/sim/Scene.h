/*!
  \file Scene.h
  \brief What the servo loop needs to know about a scene: its servo camera, its reference camera
  pose and the target's geometry (ground truth for cMo).

  Conventions shared by the shipped scenes (models/README.md): the target is a body and geom named
  "target" (a thin box whose +z face carries texture "target"); keyframe "reference" puts the servo
  camera in its reference pose; the servo camera is "eye_in_hand" (Katana) or "free_camera".
*/
#ifndef SIFTVS_SIM_SCENE_H
#define SIFTVS_SIM_SCENE_H

#include <siftvs/sim/Model.h>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>

namespace siftvs::sim
{

//! Names used by the shipped scenes.
namespace names
{
constexpr const char *kTarget = "target";            //!< target body, geom, texture and material
constexpr const char *kReferenceKey = "reference";   //!< keyframe of the reference pose
constexpr const char *kKatanaCamera = "eye_in_hand"; //!< Katana eye-in-hand camera
constexpr const char *kFreeCamera = "free_camera";   //!< mocap camera (and its body)
} // namespace names

/*!
  \brief The planar target in a vision-friendly frame o.

  o has its origin at the centre of the textured face, x along the texture's columns (left to right),
  y along its rows (top to bottom) and z into the target (opposite to the face normal). So a
  texture pixel (u, v) of a W x H texture sits at X = (2 (u + 0.5) / W - 1) halfWidth,
  Y = (2 (v + 0.5) / H - 1) halfHeight, Z = 0 in o, and a camera looking at the face with cMo of
  identity rotation sees the texture upright.
*/
struct TargetGeometry
{
  vpHomogeneousMatrix wMo; //!< pose of o in the world, metres
  double halfWidth = 0.0;  //!< half-extent along x of o, metres
  double halfHeight = 0.0; //!< half-extent along y of o, metres
  int textureId = -1;      //!< the target's texture id (SceneSetup::setTargetTexture() replaces it), or -1
};

//! The target geometry from geom "target" of the current state (its kinematics must be up to date).
TargetGeometry targetGeometry(const Model &model);

/*!
  \brief wMc_ref: pose of camera camId at keyframe "reference" (or the given one), vision convention.

  Computed on a scratch mjData, so the model's state is not touched.
  \throws siftvs::Exception InvalidArgument if the keyframe or camera does not exist
*/
vpHomogeneousMatrix referenceCameraPose(const Model &model, int camId,
                                        const std::string &keyframe = names::kReferenceKey);

//! The servo camera of a scene: "eye_in_hand", else "free_camera", else camera 0; -1 if none.
int servoCameraId(const Model &model);

} // namespace siftvs::sim

#endif
