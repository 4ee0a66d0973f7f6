// The C++ side of the Python module's tests: matches a reference and a current image (PGM files) with a
// default SiftMatcher and computes decoupled:full's 6DOF twist, as a C++ user would, and writes both as
// text with 17 significant digits (doubles round-trip exactly), for test_matching.py to compare bit for bit.
// Usage: reference_match REF.pgm CUR.pgm PX PY U0 V0 ZSTAR OUT.txt
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/perception/SiftMatcher.h>

int main(int argc, char **argv)
{
  if (argc != 9) {
    std::cerr << "usage: reference_match REF.pgm CUR.pgm PX PY U0 V0 ZSTAR OUT.txt\n";
    return 2;
  }
  try {
    const cv::Mat reference = cv::imread(argv[1], cv::IMREAD_GRAYSCALE);
    const cv::Mat current = cv::imread(argv[2], cv::IMREAD_GRAYSCALE);
    if (reference.empty() || current.empty()) {
      std::cerr << "reference_match: cannot read " << argv[1] << " or " << argv[2] << "\n";
      return 1;
    }
    vpCameraParameters cam;
    cam.initPersProjWithoutDistortion(std::stod(argv[3]), std::stod(argv[4]), std::stod(argv[5]), std::stod(argv[6]));
    siftvs::perception::SiftMatcher matcher(cam);
    matcher.setReference(reference);
    siftvs::Correspondences c;
    matcher.match(current, c);
    siftvs::control::ControllerConfig config;
    config.method = siftvs::control::Method::parse("decoupled:full");
    config.dof = 6;
    config.desiredDepth = std::stod(argv[7]);
    const auto controller = siftvs::control::makeController(config);
    const vpColVector &twist = controller->computeControlLaw(c);

    FILE *out = std::fopen(argv[8], "w");
    if (out == nullptr) {
      std::cerr << "reference_match: cannot write " << argv[8] << "\n";
      return 1;
    }
    std::fprintf(out, "%zu\n", c.size());
    for (const siftvs::Correspondence &k : c) {
      std::fprintf(out, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", k.current.x, k.current.y, k.current.scale,
                   k.current.angle, k.desired.x, k.desired.y, k.desired.scale, k.desired.angle);
    }
    for (unsigned int i = 0; i < 6; ++i) {
      std::fprintf(out, "%.17g%c", twist[i], i == 5 ? '\n' : ' ');
    }
    std::fclose(out);
  }
  catch (const std::exception &e) {
    std::cerr << "reference_match: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
