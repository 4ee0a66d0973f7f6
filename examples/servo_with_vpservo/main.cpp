// How a ViSP application adds siftvs features to its own vpServo task.
//
// A synthetic textured plane stands in for the camera's SIFT matches (siftvs::perception gives the
// same Correspondences from real images). The six decoupled 6DOF features are added once as
// (s, s*) pairs; every iteration rebuilds them from that iteration's correspondences (their number
// may change), then vpServo computes the twist and vpSimulatorCamera applies it. The loop stops on
// its own commands; the simulator's true pose only checks the result: exits 0 when the camera
// settled within 0.5 mm / 0.5 deg of the goal, 1 otherwise.
#include <cmath>
#include <cstdlib>
#include <iostream>

#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/vs/vpServo.h>

#include <siftvs/siftvs.h>
#include <siftvs/synthetic/SyntheticScene.h>


int main()
{
  const double deg = M_PI / 180.0;
  const double Zstar = 0.3; // target depth at the desired pose (m)

  // the scene and the two poses: desired above the target, start displaced in 6DOF
  const siftvs::synthetic::SyntheticScene scene(siftvs::synthetic::SceneOptions{});
  const vpHomogeneousMatrix cdMo = siftvs::synthetic::frontoParallelPose(Zstar);
  const vpHomogeneousMatrix cMo0 =
      siftvs::synthetic::displacedPose(cdMo, 0.03, -0.02, 0.04, 8 * deg, -6 * deg, 30 * deg);

  // the features: each current feature is paired with its desired counterpart
  siftvs::FeatureWeightedCentroid centroid(siftvs::Weighting::Decoupled6Dof),
      centroidStar(siftvs::Weighting::Decoupled6Dof);
  // depth from the keypoints' spread about their centroid, the default of siftvs::control::makeController: on
  // real images it does not carry SIFT's per-keypoint scale errors (the paper's mean scale: ScaleMode::Mean)
  siftvs::FeatureMeanScale scale(siftvs::ScaleMode::Spread), scaleStar(siftvs::ScaleMode::Spread);
  siftvs::FeatureLineDistortion distortion, distortionStar;
  siftvs::FeatureMeanOrientation orientation, orientationStar;
  const siftvs::PlaneDepth depth = siftvs::PlaneDepth::constant(Zstar); // constant Z*, the usual IBVS choice

  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT); // s* moves with the dynamic weights: use L of the error
  const double lambda = 7.5;                       // 1/s: 0.3 per 40 ms iteration
  task.setLambda(lambda);
  task.addFeature(centroid, centroidStar);
  task.addFeature(scale, scaleStar);
  task.addFeature(distortion, distortionStar);
  task.addFeature(orientation, orientationStar);

  vpSimulatorCamera robot;
  robot.setSamplingTime(0.04);
  robot.setMaxRotationVelocity(10.0);
  robot.setPosition(cMo0.inverse()); // world frame = object frame

  // the loop stops on what the camera sees: when the commanded motion |v|/lambda (the remaining
  // displacement it estimates) stays below 0.1 mm and 0.1 deg; the true pose only checks the result
  siftvs::AlignedCorrespondences aligned;
  int quiet = 0;
  for (int k = 0; k < 100 && quiet < 3; ++k) {
    const vpHomogeneousMatrix cMo = robot.getPosition().inverse();
    vpColVector v;
    try {
      // one preparation (de-rotation) shared by all four features
      aligned.build(scene.correspondences(cMo, cdMo), depth);
      centroid.buildFrom(aligned, centroidStar);
      scale.buildFrom(aligned, scaleStar);
      distortion.buildFrom(aligned, distortionStar);
      orientation.buildFrom(aligned, orientationStar);
      v = task.computeControlLaw();
    }
    catch (const vpException &e) { // siftvs::Exception is a vpException
      std::cerr << "stopping the robot: " << e.what() << std::endl;
      robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.0));
      return EXIT_FAILURE;
    }
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
    const double linear = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / lambda;
    const double angular = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]) / lambda;
    quiet = linear < 0.1e-3 && angular < 0.1 * deg ? quiet + 1 : 0;
    if (quiet == 3) {
      std::cout << "settled after " << k + 1 << " iterations" << std::endl;
    }
  }
  robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.0));
  const vpHomogeneousMatrix cdMc = cdMo * robot.getPosition();
  const double t = cdMc.getTranslationVector().frobeniusNorm();
  const double r = std::sqrt(vpThetaUVector(cdMc.getRotationMatrix()).sumSquare());
  std::cout << "final pose error (ground truth): |t| = " << 1e3 * t << " mm, |theta u| = " << r / deg << " deg"
            << std::endl;
  if (quiet == 3 && t < 0.5e-3 && r < 0.5 * deg) {
    return EXIT_SUCCESS;
  }
  std::cerr << "did not converge to 0.5 mm / 0.5 deg" << std::endl;
  return EXIT_FAILURE;
}
