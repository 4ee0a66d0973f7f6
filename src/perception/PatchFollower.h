/*!
  \file PatchFollower.h
  \brief Which reference patches a followed frame aligns, and where each is predicted: the candidate order, the
  per-keypoint motion state and the initial guesses (FollowOptions).

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_PATCHFOLLOWER_H
#define SIFTVS_PERCEPTION_PATCHFOLLOWER_H

#include <cstddef>
#include <utility>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include <siftvs/perception/Options.h>

#include "PatchRefiner.h"

namespace siftvs::perception
{

/*!
  \brief How the next frame is predicted from the verified ones, full-size pixels: \p H, the predicted reference →
  current homography of this frame (the model's, or with relief the dominant plane's), and \p M, the predicted
  motion of the last frame's image points into this one (H · H_last⁻¹). A point returned last frame is moved by M from
  where it was (so a point off the plane keeps its parallax), any other is sent by H from the reference.
*/
struct FollowPrediction
{
  cv::Matx33d H = cv::Matx33d::eye(); //!< reference → current pixels
  cv::Matx33d M = cv::Matx33d::eye(); //!< last frame → this frame pixels
};

/*!
  \brief The candidates of a followed frame and the memory of where each reference keypoint was.

  setReference() fixes the order in which reference keypoints become candidates: the reference image is cut into
  square cells of FollowOptions::orderCellPx, each cell's keypoints are ranked by SIFT response, and the order is
  the first of every cell (in raster order), then the second of every cell, and so on, so that any prefix spreads
  over the whole reference. select() walks that order and keeps every keypoint whose predicted patch lies inside
  the current image with FollowOptions::marginPx, up to maxPatches; commit() records the frame's returned
  correspondences (position and local map of each) for the next prediction. No allocation after setReference().
*/
class PatchFollower
{
public:
  //! \p options are validated by the caller (MatchOptions' validate()); \p halfSizePx is the patch's half side.
  PatchFollower(const FollowOptions &options, int halfSizePx);

  //! Orders the reference keypoints (full-size reference px) of an image of \p size; forgets every frame.
  void setReference(const std::vector<cv::KeyPoint> &keypoints, const cv::Size &size);

  //! Forgets the frames seen: nothing is followed until a frame is committed again.
  void reset();

  /*!
    \brief The candidates of a frame of \p size under \p prediction: targets() (reference px), guesses()
    (current px) and indices() (into the reference keypoints), in the candidate order, at most
    min(FollowOptions::maxPatches, \p limit) of them (a smaller \p limit: the first ones only, e.g. for the coarse
    alignment).
    \return how many of them were returned by the last committed frame (the retention gate's denominator).
  */
  std::size_t select(const FollowPrediction &prediction, const cv::Size &size,
                     std::size_t limit = static_cast<std::size_t>(-1));

  //! Reference positions of the candidates, px.
  const std::vector<cv::Point2d> &targets() const { return m_targets; }
  //! Their initial guesses in the current image.
  const std::vector<PatchGuess> &guesses() const { return m_guesses; }
  //! Their reference keypoint indices.
  const std::vector<int> &indices() const { return m_indices; }
  //! Whether candidate k was returned by the last committed frame.
  bool wasFollowed(std::size_t k) const
  {
    return m_hasFrame && m_seen[static_cast<std::size_t>(m_indices[k])] == m_frame;
  }

  /*!
    \brief Records a verified frame: \p patches[k] is where reference keypoint \p matches[k].second is now (current
    px, its local map). A frame without patches (refinement off or fallen back) still counts as a frame, so no point
    is moved from where it was before it.
  */
  void commit(const std::vector<std::pair<int, int>> &matches, const std::vector<RefinedPatch> &patches);

  //! Whether any frame was committed since the last reset().
  bool hasFrame() const { return m_hasFrame; }

private:
  //! The guess of reference keypoint \p i under \p prediction.
  PatchGuess guessOf(int i, const FollowPrediction &prediction) const;

  FollowOptions m_options;
  int m_halfSizePx;
  std::vector<cv::Point2d> m_referencePoints; //!< reference keypoint positions, px
  std::vector<int> m_order;                   //!< the candidate order (indices into the reference keypoints)
  // the state per reference keypoint
  std::vector<long> m_seen;     //!< the number of the frame it was last returned in
  std::vector<cv::Point2d> m_c; //!< its position then, current px
  std::vector<cv::Matx22d> m_A; //!< its local map then
  long m_frame = 0;             //!< number of the last committed frame, or of the last reset()
  bool m_hasFrame = false;      //!< a frame was committed since the last reset()
  // this frame's candidates
  std::vector<cv::Point2d> m_targets;
  std::vector<PatchGuess> m_guesses;
  std::vector<int> m_indices;
};

} // namespace siftvs::perception

#endif
