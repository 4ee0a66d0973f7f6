/*!
  \file SiftPoint.h
  \brief The measurement siftvs works on: a SIFT keypoint and a current/desired correspondence.
*/
#ifndef SIFTVS_SIFTPOINT_H
#define SIFTVS_SIFTPOINT_H

#include <vector>

namespace siftvs
{

/*!
  \brief One SIFT keypoint in ViSP's normalized image frame.

  Frame: x right, y down, origin at the principal point, unit = focal length
  (\f$ x = (u-u_0)/p_x,\ y = (v-v_0)/p_y \f$).
*/
struct SiftPoint
{
  double x = 0.0;     //!< normalized abscissa (dimensionless, x right)
  double y = 0.0;     //!< normalized ordinate (dimensionless, y down)
  double scale = 0.0; //!< keypoint scale in normalized units (pixel size / px); must be > 0
  double angle = 0.0; //!< orientation in rad, measured like atan2(dy, dx) in the x-right, y-down frame
};

//! \brief A matched pair: the keypoint seen now and the same keypoint in the reference (desired) image.
struct Correspondence
{
  SiftPoint current; //!< keypoint in the current image
  SiftPoint desired; //!< keypoint in the reference image, taken at the desired pose
};

//! The mutable set of correspondences of one iteration (its size may change on every call).
using Correspondences = std::vector<Correspondence>;

} // namespace siftvs

#endif
