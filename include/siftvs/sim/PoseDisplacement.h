/*!
  \file PoseDisplacement.h
  \brief The one convention for "displace the camera from the scene's reference pose", shared by
  siftvs_render --pose and the servo application.

  A displacement (dx, dy, dz, rx, ry, rz) has translations in millimetres and rotations in degrees,
  all expressed in the reference camera frame c_ref (vision convention: x right, y down, z forward).
  It defines the displaced camera pose in the reference camera frame,
      cref_M_c = [ R  t ]   with  t = (dx, dy, dz) / 1000  (metres)
                 [ 0  1 ]         R = Rx(rx) * Ry(ry) * Rz(rz)
  i.e. the x-y-z Euler order of ViSP's vpRxyzVector: rotate about the reference x axis by rx, then
  about the new y axis by ry, then about the newest z axis by rz. The displaced camera's origin is at
  t in c_ref. The camera then starts at wMc = wMc_ref * cref_M_c.
  Example: (0, 0, -50, 0, 0, 10) moves the camera 50 mm back along its optical axis and turns it
  10 deg about that axis (the camera turns clockwise as seen along its view, so the scene appears
  to turn counter-clockwise in the image).
*/
#ifndef SIFTVS_SIM_POSEDISPLACEMENT_H
#define SIFTVS_SIM_POSEDISPLACEMENT_H

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>

namespace siftvs::sim
{

//! A camera displacement from its reference pose (see the file documentation).
struct Displacement
{
  double dx_mm = 0.0;  //!< translation along x of c_ref, mm
  double dy_mm = 0.0;  //!< translation along y of c_ref, mm
  double dz_mm = 0.0;  //!< translation along z of c_ref (optical axis), mm
  double rx_deg = 0.0; //!< first rotation, about x, deg
  double ry_deg = 0.0; //!< second rotation, about the new y, deg
  double rz_deg = 0.0; //!< third rotation, about the newest z, deg
};

//! cref_M_c of a displacement: t in metres, R = Rx(rx) Ry(ry) Rz(rz).
vpHomogeneousMatrix displacementToPose(const Displacement &displacement);

//! The displacement that displacementToPose() maps to cref_M_c (rotation angles in (-180, 180]).
Displacement poseToDisplacement(const vpHomogeneousMatrix &cref_M_c);

/*!
  \brief Parses "dx dy dz rx ry rz" (six numbers separated by blanks or commas).
  \throws siftvs::Exception InvalidArgument unless the text holds exactly six finite numbers
*/
Displacement parseDisplacement(const std::string &text);

/*!
  \brief The camera at \p centre looking at \p target (both 3 or more entries, m, in the reference camera
  frame): its optical axis through the target, its x axis the reference camera's x made orthogonal to that
  axis, then turned by \p roll (rad) about the axis; as cref_M_c. What the benchmark's look-at and
  hemisphere samplers and the ring key views use.
  \throws siftvs::Exception InvalidArgument when the target is the centre (within 1e-9 m), naming \p who
*/
vpHomogeneousMatrix lookAtPose(const vpColVector &centre, const vpColVector &target, double roll,
                               const char *who = "lookAtPose");

//! displacementToPose(parseDisplacement(text)).
vpHomogeneousMatrix displacementFromString(const std::string &text);

} // namespace siftvs::sim

#endif
