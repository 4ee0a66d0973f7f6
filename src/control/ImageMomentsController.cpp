#include "ImageMomentsController.h"

#include <vector>

#include <visp3/core/vpMomentCommon.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPoint.h>
#include <visp3/visual_features/vpFeatureMomentCommon.h>

namespace siftvs::control
{

// moment features of the current and desired point sets, L = (L(s) + L(s*))/2
const vpColVector &ImageMomentsController::computeControlLaw(const Correspondences &c)
{
  requireAtLeast(c, 5, "image moments");
  const auto start = Clock::now();
  std::vector<vpPoint> current(c.size()), desired(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    current[i].set_x(c[i].current.x);
    current[i].set_y(c[i].current.y);
    desired[i].set_x(c[i].desired.x);
    desired[i].set_y(c[i].desired.y);
  }
  vpMomentObject object(6), objectStar(6);
  object.setType(vpMomentObject::DISCRETE);
  objectStar.setType(vpMomentObject::DISCRETE);
  object.fromVector(current);
  objectStar.fromVector(desired);
  const double Zstar = settings().desiredDepth;
  // both databases are normalized by the desired object's surface, mu3 and alpha
  vpMomentCommon db(vpMomentCommon::getSurface(objectStar), vpMomentCommon::getMu3(objectStar),
                    vpMomentCommon::getAlpha(objectStar), Zstar);
  vpMomentCommon dbStar(vpMomentCommon::getSurface(objectStar), vpMomentCommon::getMu3(objectStar),
                        vpMomentCommon::getAlpha(objectStar), Zstar);
  vpFeatureMomentCommon features(db), featuresStar(dbStar);
  db.updateAll(object);
  dbStar.updateAll(objectStar);
  features.updateAll(0.0, 0.0, 1.0 / Zstar);
  featuresStar.updateAll(0.0, 0.0, 1.0 / Zstar);

  vpServo task;
  configure(task, vpServo::MEAN);
  task.addFeature(features.getFeatureGravityNormalized(), featuresStar.getFeatureGravityNormalized());
  task.addFeature(features.getFeatureAn(), featuresStar.getFeatureAn());
  if (settings().dof == 6) {
    task.addFeature(features.getFeatureCInvariant(), featuresStar.getFeatureCInvariant(),
                    vpFeatureMomentCInvariant::selectC4() | vpFeatureMomentCInvariant::selectC6());
  }
  task.addFeature(features.getFeatureAlpha(), featuresStar.getFeatureAlpha());
  return finish(task, start, Clock::now());
}


// row names of the moment error
std::vector<std::string> ImageMomentsController::featureNames() const
{
  if (settings().dof == 4) {
    return {"xn", "yn", "an", "alpha"};
  }
  return {"xn", "yn", "an", "C4", "C6", "alpha"};
}

} // namespace siftvs::control
