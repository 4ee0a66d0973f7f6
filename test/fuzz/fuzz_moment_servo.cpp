// libFuzzer target: MomentServo::computeControlLaw on arbitrary correspondences, schemes,
// controllers and options, several calls in a row (the set may change size on every call).
// Invariant: a finite twist within the speed limits, or a siftvs::Exception with a message.
#include <siftvs/MomentServo.h>

#include "FuzzCorrespondences.h"
#include "FuzzInvariants.h"

#include <cmath>

using namespace siftvs;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  fuzz::FuzzInput in(data, size);
  const auto scheme = static_cast<Scheme>(in.choice(4));
  const auto controller = in.choice(2) == 0 ? Controller::FullInteraction : Controller::OneToOne;
  MomentServo servo(scheme, controller);
  const double maxLinear = in.inRange(0.01, 2.0);
  const double maxAngular = in.inRange(0.01, 3.0);
  try {
    servo.setLambda(in.inRange(0.01, 5.0));
    servo.setDesiredDepth(in.inRange(0.05, 2.0));
    servo.setVelocityLimits(maxLinear, maxAngular);
    const auto depthMode = static_cast<DepthMode>(in.choice(4));
    servo.setDepthMode(depthMode);
    if (depthMode == DepthMode::UserPlane) { // any plane, as fuzz_features gives the features
      servo.setDepthPlane(PlaneDepth{in.awkward(-5.0, 5.0), in.awkward(-5.0, 5.0), in.awkward(-1.0, 20.0)});
    }
    servo.setScaleMode(static_cast<ScaleMode>(in.choice(3))); // Mean, LogMean, Spread
    servo.setOutlierRejection(in.choice(2) == 1);
    servo.setLineDistortionPairsPerKeypoint(in.choice(12));
  }
  catch (const siftvs::Exception &e) {
    fuzz::requireClearReason(e);
    return 0;
  }

  Correspondences correspondences;
  const unsigned int calls = 1 + in.choice(3);
  for (unsigned int call = 0; call < calls; ++call) {
    fuzz::readCorrespondences(in, 64, correspondences);
    try {
      const vpColVector &v = servo.computeControlLaw(correspondences);
      fuzz::require(v.size() == 6, "twist of size other than 6");
      fuzz::requireFinite(v, "non-finite twist");
      const double linear = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double angular = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
      fuzz::require(linear <= maxLinear * (1 + 1e-9) && angular <= maxAngular * (1 + 1e-9),
                    "twist above the speed limits");
      fuzz::requireFinite(servo.error(), "non-finite error");
    }
    catch (const siftvs::Exception &e) {
      fuzz::requireClearReason(e);
    }
  }
  return 0;
}
