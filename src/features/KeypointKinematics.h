/*!
  \file KeypointKinematics.h
  \brief Interaction matrices of one SIFT keypoint's attributes: position, orientation, scale.

  All rows are in ViSP's convention: \f$ \dot a = L_a\, \mathbf v \f$ with the camera twist
  \f$ \mathbf v = (v_x, v_y, v_z, \omega_x, \omega_y, \omega_z) \f$ (m/s, rad/s) expressed in the
  current camera frame (x right, y down, z forward). The depth comes from a PlaneDepth,
  \f$ \rho = 1/Z = A x + B y + C \f$.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_KEYPOINTKINEMATICS_H
#define SIFTVS_SRC_FEATURES_KEYPOINTKINEMATICS_H

#include <siftvs/PlaneDepth.h>
#include <siftvs/Types.h>

namespace siftvs
{

/*!
  \brief Interaction matrix of a normalized image point with inverse depth \p rho (1/m):
  \f[ L_{\mathbf p} = \begin{bmatrix} -\rho & 0 & \rho x & xy & -(1+x^2) & y \\
                                        0 & -\rho & \rho y & 1+y^2 & -xy & -x \end{bmatrix}. \f]
*/
Matrix26 pointInteraction(double x, double y, double rho);

/*!
  \brief Interaction row of a keypoint orientation \f$ \varphi \f$ (rad, atan2(dy, dx) in the
  x-right, y-down frame) at (x, y) on the plane \p depth.

  The orientation is the direction of an infinitesimal image segment \f$ \mathbf d = (\cos\varphi,
  \sin\varphi) \f$; it turns with the gradient \f$ G = \partial \dot{\mathbf p}/\partial \mathbf p \f$
  of the image motion field: \f$ \dot\varphi = \mathbf d_\perp^\top G\, \mathbf d \f$,
  \f$ \mathbf d_\perp = (-\sin\varphi, \cos\varphi) \f$. On a fronto-parallel plane this is
  \f$ [0,\ 0,\ 0,\ cs\,y - s^2 x,\ cs\,x - c^2 y,\ -1] \f$: a rotation \f$ \omega_z \f$ turns every
  orientation by \f$ -\omega_z \f$. On a tilted plane (A, B) translations turn orientations too.
*/
Row6 orientationInteraction(double x, double y, double angle, const PlaneDepth &depth);

/*!
  \brief Interaction row of a keypoint scale \f$ \sigma = S/Z \f$ (S the physical blob size, the
  isotropic model; foreshortening ignored): \f$ L_\sigma = \sigma\,[0,\ 0,\ \rho,\ y,\ -x,\ 0] \f$.
*/
Row6 scaleInteraction(double x, double y, double scale, double rho);

//! Wraps an angle (rad) into (-pi, pi].
double wrapAngle(double angle);

} // namespace siftvs

#endif
