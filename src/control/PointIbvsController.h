/*!
  \file PointIbvsController.h
  \brief The baseline a ViSP user would write first: point-feature IBVS over every correspondence.

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_POINTIBVSCONTROLLER_H
#define SIFTVS_CONTROL_POINTIBVSCONTROLLER_H

#include <vector>

#include <visp3/visual_features/vpFeaturePoint.h>

#include "VispTaskController.h"

namespace siftvs::control
{

/*!
  \brief One vpFeaturePoint per correspondence (current x, y against desired x, y), depth Z* for
  all, vpServo::CURRENT interaction matrices; \f$ \mathbf v = -\lambda L^{+} \mathbf e \f$.
  error() has 2n rows. Needs at least 4 correspondences.
*/
class PointIbvsController : public VispTaskController
{
public:
  using VispTaskController::VispTaskController;

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  std::vector<std::string> featureNames() const override { return {}; }

private:
  std::vector<vpFeaturePoint> m_current, m_desired;
};

} // namespace siftvs::control

#endif
