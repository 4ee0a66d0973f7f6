/*!
  \file PointStageController.h
  \brief A SIFT-moment servo that hands over to point IBVS near the goal (FinalStage::Points).

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_POINTSTAGECONTROLLER_H
#define SIFTVS_CONTROL_POINTSTAGECONTROLLER_H

#include <memory>
#include <vector>

#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

/*!
  \brief Runs the moment servo until the median distance of the correspondences to their desired positions,
  \f$ \operatorname{med}_i \|\mathbf x_i - \mathbf x_i^*\| \f$ (normalized image coordinates), falls below a
  threshold, then point IBVS over all of them until startRun(): the moment features' straight, decoupled path,
  and the least-squares end of all the points (docs/tabletop.md, "Precision").

  error() and featureNames() stay the moment servo's (its features are computed at every iteration, so logs
  keep their columns); gain() and lastTimings() are those of the stage that drives.
*/
class PointStageController : public TwistController
{
public:
  /*!
    \param moments the SIFT-moment controller of the way there
    \param handOverError the median distance at which \p points takes over, normalized image coordinates (> 0)
    \param points point IBVS over every correspondence
    \throw siftvs::Exception InvalidArgument for a null controller or a threshold that is not finite and > 0.
  */
  PointStageController(std::unique_ptr<TwistController> moments, double handOverError,
                       std::unique_ptr<TwistController> points);

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  void startRun() override;
  const vpColVector &error() const override { return m_moments->error(); }
  std::vector<std::string> featureNames() const override { return m_moments->featureNames(); }
  ControllerTimings lastTimings() const override { return m_timings; }
  double gain() const override { return m_onPoints ? m_points->gain() : m_moments->gain(); }
  //! Whether point IBVS drives (from the iteration the correspondences came near until startRun()).
  bool onPoints() const { return m_onPoints; }

private:
  std::unique_ptr<TwistController> m_moments;
  std::unique_ptr<TwistController> m_points;
  double m_handOverError;
  bool m_onPoints = false;
  std::vector<double> m_distances; // of one call, kept to reuse its storage
  ControllerTimings m_timings;
};

} // namespace siftvs::control

#endif
