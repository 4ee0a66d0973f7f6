/*!
  \file PoseTwist.h
  \brief ViSP's position-based law on a pose error, within speed limits: the one law of the controllers
  that estimate the pose to a key view (PlaneHomographyController, EssentialMatrixController).

  Internal to siftvs::control (src/control/, not installed).
*/
#ifndef SIFTVS_CONTROL_POSETWIST_H
#define SIFTVS_CONTROL_POSETWIST_H

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

namespace siftvs::control
{

//! The rows of a pose-based controller's error(): translation (m), then theta u (rad).
std::vector<std::string> poseErrorNames();

/*!
  \brief \f$ \mathbf v = \lambda\,{}^{c}\mathbf t_{c^*} \f$, \f$ \boldsymbol\omega = -\lambda\,\theta\mathbf u({}^{c^*}\mathbf R_c) \f$
  (current camera frame, m/s, rad/s), scaled down, direction kept, so that neither speed exceeds its limit.
  \param cRd \f$ {}^{c}\mathbf R_{c^*} \f$. \param ctd \f$ {}^{c}\mathbf t_{c^*} \f$ in units of \p metres (m per unit).
  \param[out] twist the twist (6). \param[out] error \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u({}^{c^*}\mathbf R_c)) \f$ (m, rad).
  \return false when the twist is not finite (nothing is then to be sent).
*/
bool poseTwist(const vpRotationMatrix &cRd, const vpTranslationVector &ctd, double metres, double gain,
               double maxLinear, double maxAngular, vpColVector &twist, vpColVector &error);

} // namespace siftvs::control

#endif
