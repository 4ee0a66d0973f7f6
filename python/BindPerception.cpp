// siftvs.Camera and siftvs.SiftMatcher: numpy grey images in (viewed, not copied; the GIL released while
// SIFT runs), correspondences out as two N x 4 arrays, the stats as a dict.
#include <cmath>
#include <string>

#include <pybind11/stl.h>

#include <visp3/core/vpCameraParameters.h>

#include <siftvs/EnumNames.h>
#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "Arrays.h"
#include "Bindings.h"

namespace siftvs::python
{
namespace
{

using perception::MatchOptions;
using perception::SiftMatcher;
using perception::SiftOptions;

// intrinsics a person can read back; refused before ViSP sees them
vpCameraParameters camera(double px, double py, double u0, double v0)
{
  for (const double v : {px, py, u0, v0}) {
    if (!std::isfinite(v)) {
      throw Exception(Exception::Code::InvalidArgument, "Camera: px, py, u0, v0 must be finite numbers");
    }
  }
  if (!(px > 0.0 && py > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "Camera: the focal lengths px, py must be > 0 pixels");
  }
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(px, py, u0, v0);
  return cam;
}


// the stats a user reads first, by their C++ names in snake case
py::dict statsDict(const perception::MatchStats &s)
{
  py::dict d;
  d["reference_keypoints"] = s.referenceKeypoints;
  d["keypoints"] = s.keypoints;
  d["ratio_matches"] = s.ratioMatches;
  d["mutual_matches"] = s.mutualMatches;
  d["inliers"] = s.inliers;
  d["path"] = perception::toString(s.path);
  d["detection_scale"] = s.detectionScale;
  d["refined"] = s.refined;
  d["extract_ms"] = s.extractMs;
  d["match_ms"] = s.matchMs;
  d["verify_ms"] = s.verifyMs;
  return d;
}

} // namespace


void bindPerception(py::module_ &m)
{
  py::class_<vpCameraParameters>(m, "Camera", R"doc(
Pinhole intrinsics without distortion, in pixels (ViSP's vpCameraParameters): px, py the focal lengths,
u0, v0 the principal point (column, row). siftvs.Error (invalid argument) for a non-finite value or a
focal length <= 0.)doc")
      .def(py::init(&camera), py::arg("px"), py::arg("py"), py::arg("u0"), py::arg("v0"))
      .def_property_readonly("px", &vpCameraParameters::get_px)
      .def_property_readonly("py", &vpCameraParameters::get_py)
      .def_property_readonly("u0", &vpCameraParameters::get_u0)
      .def_property_readonly("v0", &vpCameraParameters::get_v0)
      .def("__repr__", [](const vpCameraParameters &c) {
        return "siftvs.Camera(px=" + std::to_string(c.get_px()) + ", py=" + std::to_string(c.get_py()) +
               ", u0=" + std::to_string(c.get_u0()) + ", v0=" + std::to_string(c.get_v0()) + ")";
      });

  py::class_<SiftMatcher>(m, "SiftMatcher", R"doc(
SIFT correspondences between a reference image (taken at the desired pose) and current images of the same
camera. Images are H x W uint8 numpy arrays, grey, C-contiguous; they are read in place (no copy) and the
GIL is released while SIFT and the matching run, so other Python threads go on.

After a verified frame the next one is followed by aligning the reference keypoints' patches where they are
predicted, without SIFT detection (follow=True). match() returns (current, desired): two N x 4 float64
arrays of keypoints, one row per correspondence, x y in ViSP's normalized image coordinates (x right, y
down, origin at the principal point), scale = size / sqrt(px py), angle in rad.

Keywords (the C++ SiftOptions and MatchOptions): downscale (detection image scale, (0, 1]), max_features
(strongest keypoints kept, 0 = all), sparse_keypoints (a reference with fewer keypoints is detected at
full resolution; 0 = never), geometry ('homography', 'fundamental', 'none'), min_matches, refine, follow.)doc")
      .def(py::init([](const vpCameraParameters &cam, double downscale, int maxFeatures, int sparseKeypoints,
                       const std::string &geometry, int minMatches, bool refine, bool follow) {
             SiftOptions sift;
             sift.downscale = downscale;
             sift.maxFeatures = maxFeatures;
             sift.sparseKeypoints = sparseKeypoints;
             MatchOptions match;
             match.geometry = parseName<perception::Geometry>(geometry);
             match.minMatches = minMatches;
             match.refine.enabled = refine;
             match.follow.enabled = follow && refine;
             return SiftMatcher(cam, sift, match);
           }),
           py::arg("camera"), py::kw_only(), py::arg("downscale") = SiftOptions().downscale,
           py::arg("max_features") = SiftOptions().maxFeatures,
           py::arg("sparse_keypoints") = SiftOptions().sparseKeypoints,
           py::arg("geometry") = nameOf(MatchOptions().geometry), py::arg("min_matches") = MatchOptions().minMatches,
           py::arg("refine") = MatchOptions().refine.enabled, py::arg("follow") = MatchOptions().follow.enabled)
      .def(
          "set_reference",
          [](SiftMatcher &matcher, const py::array &image) {
            const cv::Mat view = greyView(image, "set_reference: image");
            py::gil_scoped_release released;
            matcher.setReference(view);
          },
          py::arg("image"),
          "Extracts the reference image's SIFT keypoints (H x W uint8, grey). siftvs.Error (too few "
          "correspondences) for a blank image.")
      .def(
          "match",
          [](SiftMatcher &matcher, const py::array &image) {
            const cv::Mat view = greyView(image, "match: image");
            Correspondences c;
            {
              py::gil_scoped_release released;
              matcher.match(view, c);
            }
            return toArrays(c);
          },
          py::arg("image"),
          "Correspondences of the current image with the reference: (current, desired), two N x 4 arrays "
          "(x, y, scale, angle). siftvs.Error (too few correspondences) when fewer than min_matches verify.")
      .def("reset_tracking", &SiftMatcher::resetTracking,
           "Forget the last frames: the next match() detects and matches in full.")
      .def_property_readonly(
          "stats", [](const SiftMatcher &matcher) { return statsDict(matcher.lastStats()); },
          "The last match()'s counts and times (ms), as a dict.")
      .def_property_readonly(
          "camera", [](const SiftMatcher &matcher) { return matcher.cameraParameters(); }, "The intrinsics.")
      .def_property_readonly("has_reference", &SiftMatcher::hasReference, "Whether set_reference() succeeded.");

  m.def(
      "_image_view_address",
      [](const py::array &image) { return reinterpret_cast<std::uintptr_t>(greyView(image, "image").data); },
      "The address of the pixels match() and set_reference() read for this array (tests: no copy is made).");
}

} // namespace siftvs::python
