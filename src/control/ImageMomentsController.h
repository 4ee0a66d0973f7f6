/*!
  \file ImageMomentsController.h
  \brief The other ViSP baseline: Tahri-Chaumette image moments of the matched points.

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_IMAGEMOMENTSCONTROLLER_H
#define SIFTVS_CONTROL_IMAGEMOMENTSCONTROLLER_H

#include "VispTaskController.h"

namespace siftvs::control
{

/*!
  \brief vpFeatureMomentCommon on the matched points as a discrete moment object: features
  [xn yn an alpha] in 4DOF and [xn yn an C4 C6 alpha] in 6DOF (the invariants of ViSP's
  servoMomentPoints example; with Px, Py instead of C4, C6 it diverged from a 20 deg roll). The
  desired object is rebuilt from the same correspondences every call, L = (L(s) + L(s*))/2
  (vpServo::MEAN: CURRENT fails from large starts). Needs at least 5 correspondences.
*/
class ImageMomentsController : public VispTaskController
{
public:
  using VispTaskController::VispTaskController;

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  std::vector<std::string> featureNames() const override;
};

} // namespace siftvs::control

#endif
