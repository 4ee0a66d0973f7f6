// Servoing across large views through a visual memory, as a ViSP application does it.
//
// ViSP's vpImageSimulator shows a 0.8 x 0.6 m poster (a random texture made here) to a 640x480 camera;
// vpSimulatorCamera (through siftvs::control::SimulatorCameraRobot) is the robot.
//  1. The teach, a user's step: the camera is moved to key views on rings 25 and 50 deg about the
//     poster's normal (and to the goal, 0.6 m above its centre) and each image is saved with the pose the
//     robot reported, into a directory: view_N.png and poses.txt (one "tx ty tz tux tuy tuz" line per
//     image, wMc, m and rad). (ViSP's image simulator samples the texture without filtering, so views
//     much beyond 60 deg come out too aliased to match; the MuJoCo scenes have mipmaps.)
//  2. The memory is built from that directory: each image's SIFT reference, Z* and plane from its
//     pose and the goal's, the graph of which views match; saved (memory.json) and loaded back.
//  3. From a start 58 deg off the poster's normal, 0.75 m away and rolled 60 deg, the servo localizes
//     the first image among the key views, plans the route (straight to the goal when the goal view
//     matches well enough) and follows it: the paper's features for the last leg, the plane's homography
//     before it. It prints what the goal image alone gives from there, the route and the hand-overs.
// Exits 0 when the camera ends within 0.5 mm / 0.5 deg of the goal (the simulator's truth scores only).
// Usage: servo_across_views [DIR]   (default: a directory under the system's temporary directory)
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/robot/vpImageSimulator.h>

#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/SimulatorCameraRobot.h>
#include <siftvs/perception/MemoryObserver.h>
#include <siftvs/perception/SiftMatcher.h>
#include <siftvs/perception/VisualMemory.h>

namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kGoalDistance = 0.6; // m, camera to poster centre at the goal

// a texture SIFT finds plenty in: random blobs and bars of many sizes and grey levels
vpImage<unsigned char> randomTexture()
{
  cv::Mat t(600, 800, CV_8UC1, cv::Scalar(128));
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> x(0, 799), y(0, 599), r(3, 40), g(0, 255);
  for (int k = 0; k < 900; ++k) {
    if (k % 3 == 0) {
      cv::rectangle(t, cv::Rect(x(rng), y(rng), r(rng), r(rng)), cv::Scalar(g(rng)), cv::FILLED);
    }
    else {
      cv::circle(t, cv::Point(x(rng), y(rng)), r(rng), cv::Scalar(g(rng)), cv::FILLED);
    }
  }
  cv::GaussianBlur(t, t, cv::Size(3, 3), 0.8);
  vpImage<unsigned char> I;
  vpImageConvert::convert(t, I);
  return I;
}


// the poster's corners in its own frame (m), centred, z = 0
std::vector<vpPoint> posterCorners()
{
  return {vpPoint(-0.4, -0.3, 0), vpPoint(0.4, -0.3, 0), vpPoint(0.4, 0.3, 0), vpPoint(-0.4, 0.3, 0)};
}


// the camera at `distance` from the poster's centre, `offAxis` from its normal at `azimuth`, looking at
// the centre, x as the goal camera's made orthogonal (world frame = poster frame; the goal camera looks
// along +z from z = -0.6)
vpHomogeneousMatrix lookAtCentre(double offAxis, double azimuth, double distance, double roll = 0.0)
{
  const vpColVector c({distance * std::sin(offAxis) * std::cos(azimuth),
                       distance * std::sin(offAxis) * std::sin(azimuth), -distance * std::cos(offAxis)});
  vpColVector z = -c / c.frobeniusNorm(), x({1.0, 0.0, 0.0});
  x -= vpColVector::dotProd(x, z) * z;
  x /= x.frobeniusNorm();
  const vpColVector y = vpColVector::crossProd(z, x);
  vpRotationMatrix R;
  for (unsigned int i = 0; i < 3; ++i) {
    R[i][0] = x[i];
    R[i][1] = y[i];
    R[i][2] = z[i];
  }
  return vpHomogeneousMatrix(vpTranslationVector(c[0], c[1], c[2]), R * vpRotationMatrix(vpThetaUVector(0, 0, roll)));
}


// 1. the teach: images and the robot's poses into dir
void teach(vpImageSimulator &poster, const vpCameraParameters &cam, const std::filesystem::path &dir)
{
  std::filesystem::create_directories(dir);
  std::vector<vpHomogeneousMatrix> poses{lookAtCentre(0, 0, kGoalDistance)};
  for (const double offAxis : {25.0, 50.0}) {
    for (int k = 0; k < 8; ++k) {
      poses.push_back(lookAtCentre(offAxis * kDeg, k * 45 * kDeg, kGoalDistance));
    }
  }
  std::ofstream list(dir / "poses.txt");
  vpImage<unsigned char> I(480, 640);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poster.setCameraPosition(poses[i].inverse()); // cMo
    I = 0;
    poster.getImage(I, cam);
    cv::Mat image;
    vpImageConvert::convert(I, image);
    cv::imwrite((dir / ("view_" + std::to_string(i) + ".png")).string(), image);
    const vpPoseVector p(poses[i]);
    list << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << p[3] << ' ' << p[4] << ' ' << p[5] << '\n';
  }
}


// 2. the memory from the teach's directory: view 0 is the goal
std::shared_ptr<const siftvs::perception::VisualMemory> buildMemory(const std::filesystem::path &dir,
                                                                    const vpCameraParameters &cam)
{
  std::ifstream list(dir / "poses.txt");
  std::vector<siftvs::perception::KeyView> views;
  vpHomogeneousMatrix wMgoal;
  for (double p[6]; list >> p[0] >> p[1] >> p[2] >> p[3] >> p[4] >> p[5];) {
    const vpHomogeneousMatrix wMc(vpPoseVector(p[0], p[1], p[2], p[3], p[4], p[5]));
    if (views.empty()) {
      wMgoal = wMc;
    }
    siftvs::perception::KeyView view;
    const cv::Mat image =
        cv::imread((dir / ("view_" + std::to_string(views.size()) + ".png")).string(), cv::IMREAD_GRAYSCALE);
    vpImageConvert::convert(image, view.image);
    view.wMc = wMc;
    view.plane = siftvs::perception::desiredPlaneFromPoses(wMgoal, kGoalDistance, wMc);
    view.desiredDepth = 1.0 / view.plane->C;
    views.push_back(std::move(view));
  }
  const auto memory = siftvs::perception::VisualMemory::build(std::move(views), 0, cam);
  memory->save((dir / "memory").string());
  return siftvs::perception::VisualMemory::load((dir / "memory").string()); // as a later program would
}

} // namespace


int main(int argc, char **argv)
{
  try {
    const std::filesystem::path dir = argc > 1 ? std::filesystem::path(argv[1])
                                               : std::filesystem::temp_directory_path() / "siftvs_servo_across_views";
    vpCameraParameters cam;
    cam.initPersProjWithoutDistortion(502.3, 502.3, 319.5, 239.5);
    vpImageSimulator poster;
    poster.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    vpImage<unsigned char> texture = randomTexture();
    poster.init(texture, posterCorners());

    teach(poster, cam, dir);
    const auto memory = buildMemory(dir, cam);
    std::cout << memory->size() << " key views, " << memory->graph().links().size() << " links\n";

    // 3. the robot, its camera against the memory, the follower, the one loop
    const vpHomogeneousMatrix wMgoal = lookAtCentre(0, 0, kGoalDistance);
    siftvs::control::SimulatorCameraRobot robot(lookAtCentre(58 * kDeg, 200 * kDeg, 0.75, 60 * kDeg));
    {
      // what the goal image alone gives from there
      vpImage<unsigned char> first(480, 640, 0);
      poster.setCameraPosition(robot.pose().inverse());
      poster.getImage(first, cam);
      siftvs::perception::SiftMatcher alone(memory->reference(memory->goal()));
      try {
        alone.match(first);
        std::cout << "the goal image alone: " << alone.lastStats().inliers << " verified matches\n";
      }
      catch (const siftvs::Exception &e) {
        std::cout << "the goal image alone: " << e.getStringMessage() << "\n";
      }
    }
    siftvs::perception::MemoryObserver views(memory, [&](vpImage<unsigned char> &I) {
      I.resize(480, 640, 0);
      poster.setCameraPosition(robot.pose().inverse());
      poster.getImage(I, cam);
    });
    siftvs::control::ControllerConfig config;
    config.method = siftvs::control::Method::parse("decoupled:full"); // the last leg, to the goal
    config.dof = 6;
    siftvs::control::RouteFollower follower(views, siftvs::perception::routeControllers(memory, config));
    siftvs::control::LoopOptions options;
    options.maxIterations = 400;
    siftvs::control::ServoLoop loop(follower.observer(), follower.controller(), robot, options);
    siftvs::control::RunScorer scorer; // the simulator's truth scores; the loop never sees it
    loop.addListener(scorer);
    loop.setGroundTruth([&] { return wMgoal.inverse() * robot.pose(); });
    follower.reset();
    const siftvs::control::LoopOutcome outcome = loop.run();

    std::cout << "route:";
    for (const std::size_t v : follower.route()) {
      std::cout << ' ' << v;
    }
    std::cout << "; hand-overs at iterations:";
    for (const siftvs::control::HandOver &h : follower.handOvers()) {
      std::cout << ' ' << h.start << '-' << h.end;
    }
    const siftvs::control::RunScore &s = scorer.score();
    std::cout << "\n"
              << siftvs::control::toString(outcome.reason) << " after " << outcome.iterations
              << " iterations: " << 1e3 * s.finalTranslation << " mm, " << s.finalRotation / kDeg
              << " deg from the goal (" << (s.strictSuccess ? "converged" : "NOT converged") << ")" << std::endl;
    return s.strictSuccess ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch (const std::exception &e) {
    std::cerr << "servo_across_views: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
