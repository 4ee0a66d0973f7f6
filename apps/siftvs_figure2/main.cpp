// siftvs_figure2: the paper's Figure 2 on rendered images with real SIFT matches. The reference
// view is shifted so that most keypoints lie in the right half of the image (the conventional
// centroid ~120 px right of the principal point); the camera is then moved laterally by dx at
// several depth offsets, and the u-components (px, about the principal point) of the conventional
// (uniform) and the weighted (Decoupled4Dof) centroids are written for the current and the
// reference view: series,z_offset_mm,dx_mm,current_u_px,desired_u_px.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/Exception.h>
#include <siftvs/FeatureWeightedCentroid.h>
#include <siftvs/experiments/RenderedObserver.h>
#include <siftvs/perception/SiftMatcher.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/SceneSetup.h>

#include "Usage.h"

namespace
{

using namespace siftvs;

//! Command-line settings.
struct Settings
{
  std::string out;
  std::string texture;
  int width = 640;
  int height = 480;
  double shiftPx = 120.0;
  double rangeMm = 40.0;
  double stepMm = 4.0;
  std::vector<double> zOffsets = {-40.0, 0.0, 40.0};
};


// what one figure needs: the free-camera scene, its camera, a matcher and the rendered view
struct Bench
{
  explicit Bench(const Settings &s)
    : scene(sim::SceneSpec{"free", s.texture, "", sim::RenderOptions{s.width, s.height, false, 2000}}),
      robot(scene.makeRobot()),
      matcher(scene.cameraParameters()),
      observer(scene, matcher)
  {}

  // the grey image at wMc
  const cv::Mat &viewAt(const vpHomogeneousMatrix &wMc)
  {
    robot->moveTo(wMc);
    return observer.renderGray();
  }

  sim::SceneSetup scene;
  std::unique_ptr<control::Robot> robot;
  perception::SiftMatcher matcher;
  experiments::RenderedObserver observer;
};


// The keypoints' centroid, not the target centre, must sit shiftPx right of the principal point:
// the camera's leftward offset by the secant method on the reference keypoints. Leaves the
// matcher's reference at the returned pose.
vpHomogeneousMatrix placeReference(Bench &bench, double shiftPx)
{
  const vpCameraParameters cam = bench.scene.cameraParameters();
  const vpHomogeneousMatrix wMcScene = bench.scene.referencePose();
  const auto referenceAt = [&](double offsetMm) {
    const vpHomogeneousMatrix wMc = wMcScene * sim::displacementToPose(sim::Displacement{-offsetMm, 0, 0, 0, 0, 0});
    bench.matcher.setReference(bench.viewAt(wMc));
    double sum = 0.0;
    for (const cv::KeyPoint &k : bench.matcher.referenceKeypoints()) {
      sum += k.pt.x - cam.get_u0();
    }
    return std::make_pair(wMc, sum / static_cast<double>(bench.matcher.referenceKeypoints().size()) - shiftPx);
  };
  const double Z = bench.scene.targetDepth(wMcScene);
  double a = 0.0, b = 1e3 * shiftPx * Z / cam.get_px();
  double fa = referenceAt(a).second, fb = referenceAt(b).second;
  for (int k = 0; k < 8 && std::abs(fb) > 1.0 && fb != fa; ++k) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = referenceAt(b).second;
  }
  const vpHomogeneousMatrix wMcRef = referenceAt(b).first;
  std::cout << "siftvs_figure2: reference camera " << b << " mm left of the scene's; keypoint centroid " << fb + shiftPx
            << " px right of the principal point" << std::endl;
  if (std::abs(fb) > 5.0) {
    std::cerr << "siftvs_figure2: warning: could not place the keypoint centroid at " << shiftPx << " px" << std::endl;
  }
  return wMcRef;
}


// the two centroids at every (dz, dx), as CSV rows
void writeSeries(Bench &bench, const vpHomogeneousMatrix &wMcRef, const Settings &s, std::ostream &csv)
{
  const double px = bench.scene.cameraParameters().get_px();
  const double Z = bench.scene.targetDepth(wMcRef);
  csv << "series,z_offset_mm,dx_mm,current_u_px,desired_u_px\n";
  AlignedCorrespondences aligned;
  for (double dz : s.zOffsets) {
    bench.matcher.resetTracking(); // a jump to another series: no prediction from the last view
    for (double dx = -s.rangeMm; dx <= s.rangeMm + 1e-9; dx += s.stepMm) {
      FeatureWeightedCentroid uniform(Weighting::Uniform), uniformStar(Weighting::Uniform);
      FeatureWeightedCentroid weighted(Weighting::Decoupled4Dof), weightedStar(Weighting::Decoupled4Dof);
      try {
        const Correspondences c =
            bench.matcher.match(bench.viewAt(wMcRef * sim::displacementToPose(sim::Displacement{dx, 0, dz, 0, 0, 0})));
        aligned.build(c, PlaneDepth::constant(Z));
        uniform.buildFrom(aligned, uniformStar);
        weighted.buildFrom(aligned, weightedStar);
      }
      catch (const Exception &e) { // one view without enough matches: a gap in the curve, not the end
        std::cerr << "siftvs_figure2: skipping dz " << dz << " mm, dx " << dx << " mm: " << e.what() << std::endl;
        continue;
      }
      csv << "conventional," << dz << ',' << dx << ',' << px * uniform.get_x() << ',' << px * uniformStar.get_x()
          << '\n';
      csv << "weighted," << dz << ',' << dx << ',' << px * weighted.get_x() << ',' << px * weightedStar.get_x() << '\n';
    }
  }
}

} // namespace


int main(int argc, char **argv)
{
  CLI::App app{"siftvs_figure2: centroid u-component against the lateral error (the paper's Figure 2)"};
  Settings s;
  app.add_option("--out", s.out, "CSV file to write")->required();
  app.add_option("--texture", s.texture, "replacement target texture")->check(CLI::ExistingFile);
  app.add_option("--width", s.width, "image width, px")->check(siftvs::apps::between(64, 4096));
  app.add_option("--height", s.height, "image height, px")->check(siftvs::apps::between(48, 4096));
  app.add_option("--shift", s.shiftPx,
                 "how far right of the principal point the target centre is in the reference, px");
  app.add_option("--range", s.rangeMm, "lateral errors from -range to +range, mm")->check(siftvs::apps::above(0.0));
  app.add_option("--step", s.stepMm, "lateral step, mm")->check(siftvs::apps::above(0.0));
  app.add_option("--z-offsets", s.zOffsets, "depth offsets of the camera, mm (positive: closer)");
  try {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError &e) {
    return siftvs::apps::exitOnParseError(app, e, "siftvs_figure2");
  }
  try {
    Bench bench(s);
    const vpHomogeneousMatrix wMcRef = placeReference(bench, s.shiftPx);
    std::ofstream csv(s.out);
    if (!csv) {
      throw Exception(Exception::Code::IoError, "cannot write " + s.out);
    }
    writeSeries(bench, wMcRef, s, csv);
    std::cout << "siftvs_figure2: wrote " << s.out << std::endl;
    return 0;
  }
  catch (const std::exception &e) {
    std::cerr << "siftvs_figure2: " << e.what() << std::endl;
    return 1;
  }
}
