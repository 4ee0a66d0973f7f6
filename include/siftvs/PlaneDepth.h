/*!
  \file PlaneDepth.h
  \brief The depth model used in interaction matrices: a plane in inverse-depth form.
*/
#ifndef SIFTVS_PLANEDEPTH_H
#define SIFTVS_PLANEDEPTH_H

namespace siftvs
{

/*!
  \brief Inverse depth of the observed surface as a plane in the current camera frame,
  \f$ 1/Z(x,y) = A\,x + B\,y + C \f$ (x, y normalized, Z in metres along the optical axis).

  This is ViSP's convention for moment features (vpFeatureMomentCommon::updateAll(A, B, C)).
  A constant depth \f$ Z \f$ is \f$ A = B = 0,\ C = 1/Z \f$; a plane with unit normal
  \f$ \mathbf n \f$ and \f$ \mathbf n^\top \mathbf P = d \f$ in the camera frame has
  \f$ (A, B, C) = (n_x, n_y, n_z)/d \f$. The gradient (A, B) is what lets keypoint orientations
  feel translations on a tilted target.
*/
struct PlaneDepth
{
  double A = 0.0; //!< coefficient of x, in 1/m
  double B = 0.0; //!< coefficient of y, in 1/m
  double C = 1.0; //!< inverse depth at the principal point, in 1/m

  //! A fronto-parallel plane at depth \p Z (m), Z > 0.
  static PlaneDepth constant(double Z) { return PlaneDepth{0.0, 0.0, 1.0 / Z}; }

  //! Inverse depth 1/Z (1/m) at normalized image point (x, y).
  double inverseDepth(double x, double y) const { return A * x + B * y + C; }
};

} // namespace siftvs

#endif
