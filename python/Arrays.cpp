#include "Arrays.h"

#include <cmath>
#include <string>

#include <siftvs/Exception.h>

namespace siftvs::python
{
namespace
{

// a refusal naming the argument
[[noreturn]] void refuse(const char *what, const std::string &why)
{
  throw Exception(Exception::Code::InvalidArgument, std::string(what) + ": " + why);
}


// a float64 C-contiguous copy (or the array itself) of any real array, shape kept
py::array_t<double, py::array::c_style | py::array::forcecast> asDoubles(const py::array &a, const char *what)
{
  if (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u') {
    refuse(what, "must be an array of real numbers, got dtype " + std::string(py::str(a.dtype())));
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

} // namespace


// the pixels in place: the array must already be what OpenCV reads as CV_8UC1
cv::Mat greyView(const py::array &image, const char *what)
{
  if (image.ndim() == 3) {
    refuse(what, "a colour image (H x W x " + std::to_string(image.shape(2)) +
                     "): give the grey image, H x W uint8 (e.g. cv2.cvtColor(image, cv2.COLOR_BGR2GRAY))");
  }
  if (image.ndim() != 2) {
    refuse(what, "must be a grey image, H x W uint8, got " + std::to_string(image.ndim()) + " dimensions");
  }
  if (!image.dtype().is(py::dtype::of<std::uint8_t>())) {
    refuse(what, "must be uint8 grey levels, got dtype " + std::string(py::str(image.dtype())) +
                     " (convert it with numpy.clip(a, 0, 255).astype(numpy.uint8))");
  }
  if (!(image.flags() & py::array::c_style)) {
    refuse(what, "a non-contiguous view (a slice or a transpose): pass numpy.ascontiguousarray(image)");
  }
  if (image.shape(0) == 0 || image.shape(1) == 0) {
    refuse(what, "an empty image");
  }
  return cv::Mat(static_cast<int>(image.shape(0)), static_cast<int>(image.shape(1)), CV_8UC1,
                 const_cast<void *>(image.data()), static_cast<std::size_t>(image.strides(0)));
}


// one allocation, one copy
py::array_t<std::uint8_t> toNumpy(const vpImage<unsigned char> &image)
{
  py::array_t<std::uint8_t> out(
      {static_cast<py::ssize_t>(image.getHeight()), static_cast<py::ssize_t>(image.getWidth())});
  std::copy(image.bitmap, image.bitmap + image.getSize(), out.mutable_data());
  return out;
}


// rows of x, y, scale, angle
py::tuple toArrays(const Correspondences &correspondences)
{
  const auto n = static_cast<py::ssize_t>(correspondences.size());
  py::array_t<double> current({n, py::ssize_t{4}});
  py::array_t<double> desired({n, py::ssize_t{4}});
  double *c = current.mutable_data();
  double *d = desired.mutable_data();
  for (const Correspondence &k : correspondences) {
    *c++ = k.current.x;
    *c++ = k.current.y;
    *c++ = k.current.scale;
    *c++ = k.current.angle;
    *d++ = k.desired.x;
    *d++ = k.desired.y;
    *d++ = k.desired.scale;
    *d++ = k.desired.angle;
  }
  return py::make_tuple(current, desired);
}


// the shapes first; the values are the features' to check (they refuse NaN and non-positive scales)
void fromArrays(const py::array &current, const py::array &desired, Correspondences &out)
{
  const auto c = asDoubles(current, "current");
  const auto d = asDoubles(desired, "desired");
  if (c.ndim() != 2 || c.shape(1) != 4) {
    refuse("current", "must be N x 4 (x, y, scale, angle per keypoint)");
  }
  if (d.ndim() != 2 || d.shape(1) != 4 || d.shape(0) != c.shape(0)) {
    refuse("desired", "must be N x 4 with as many rows as current (" + std::to_string(c.shape(0)) + ")");
  }
  out.resize(static_cast<std::size_t>(c.shape(0)));
  const double *pc = c.data();
  const double *pd = d.data();
  for (Correspondence &k : out) {
    k.current = SiftPoint{pc[0], pc[1], pc[2], pc[3]};
    k.desired = SiftPoint{pd[0], pd[1], pd[2], pd[3]};
    pc += 4;
    pd += 4;
  }
}


// row-major 4 x 4, every entry finite
vpHomogeneousMatrix toPose(const py::array &matrix, const char *what)
{
  const auto m = asDoubles(matrix, what);
  if (m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4) {
    refuse(what, "must be a 4 x 4 homogeneous matrix");
  }
  vpHomogeneousMatrix M;
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int k = 0; k < 4; ++k) {
      const double v = m.at(r, k);
      if (!std::isfinite(v)) {
        refuse(what, "has a non-finite entry");
      }
      M[r][k] = v;
    }
  }
  return M;
}


py::array_t<double> fromPose(const vpHomogeneousMatrix &pose)
{
  py::array_t<double> out({py::ssize_t{4}, py::ssize_t{4}});
  auto o = out.mutable_unchecked<2>();
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int k = 0; k < 4; ++k) {
      o(r, k) = pose[r][k];
    }
  }
  return out;
}


py::array_t<double> fromVector(const vpColVector &v)
{
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data, v.data + v.size(), out.mutable_data());
  return out;
}


vpColVector toTwist(const py::array &twist, const char *what)
{
  const auto t = asDoubles(twist, what);
  if (t.size() != 6) {
    refuse(what, "must have 6 entries (v_x, v_y, v_z, w_x, w_y, w_z)");
  }
  vpColVector v(6);
  for (unsigned int i = 0; i < 6; ++i) {
    v[i] = t.data()[i];
    if (!std::isfinite(v[i])) {
      refuse(what, "has a non-finite entry");
    }
  }
  return v;
}

} // namespace siftvs::python
