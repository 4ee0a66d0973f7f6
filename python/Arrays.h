// The numpy side of the bindings: grey images viewed without a copy, correspondences as two N x 4 arrays,
// poses as 4 x 4 arrays, twists as 6-vectors; every conversion checks its input first and refuses it with a
// siftvs::Exception (InvalidArgument) that names what was expected.
#ifndef SIFTVS_PYTHON_ARRAYS_H
#define SIFTVS_PYTHON_ARRAYS_H

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include <siftvs/SiftPoint.h>

namespace siftvs::python
{

namespace py = pybind11;

/*!
  A cv::Mat header over a numpy H x W uint8 C-contiguous array: the array's own pixels, not a copy (the
  caller keeps the array alive while the header is used). \p what names the argument in the error.
  \throw siftvs::Exception InvalidArgument for another dtype, a colour (H x W x C) image, another number of
  dimensions, a non-contiguous view or an empty image.
*/
cv::Mat greyView(const py::array &image, const char *what);

//! A copy of a grey ViSP image as a new H x W uint8 numpy array.
py::array_t<std::uint8_t> toNumpy(const vpImage<unsigned char> &image);

//! The correspondences as (current, desired): two N x 4 float64 arrays of x, y, scale, angle (normalized units, rad).
py::tuple toArrays(const Correspondences &correspondences);

/*!
  Correspondences from two N x 4 arrays (x, y, scale, angle per row) into \p out.
  \throw siftvs::Exception InvalidArgument when the shapes are not N x 4 and equal.
*/
void fromArrays(const py::array &current, const py::array &desired, Correspondences &out);

//! A 4 x 4 array as a pose. \throw siftvs::Exception InvalidArgument for another shape or a non-finite entry.
vpHomogeneousMatrix toPose(const py::array &matrix, const char *what);

//! A pose as a new 4 x 4 float64 array.
py::array_t<double> fromPose(const vpHomogeneousMatrix &pose);

//! A vector as a new float64 array.
py::array_t<double> fromVector(const vpColVector &v);

//! A 6-vector array as a twist. \throw siftvs::Exception InvalidArgument for another size or a non-finite entry.
vpColVector toTwist(const py::array &twist, const char *what);

} // namespace siftvs::python

#endif
