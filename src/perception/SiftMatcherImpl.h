/*!
  \file SiftMatcherImpl.h
  \brief What a SiftMatcher holds (SiftMatcher::Impl): its settings, stages, per-frame buffers and tracking state,
  shared by the sources that implement it (SiftMatcher.cpp: detection and matching; SiftMatcherFollowing.cpp:
  following by alignment).

  Internal to siftvs::perception (src/perception/, not installed).
*/
#ifndef SIFTVS_PERCEPTION_SIFTMATCHERIMPL_H
#define SIFTVS_PERCEPTION_SIFTMATCHERIMPL_H

#include <chrono>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/perception/SiftMatcher.h>

#include "GeometricVerifier.h"
#include "GuidedMatcher.h"
#include "PatchFollower.h"
#include "PatchRefiner.h"
#include "RatioMatcher.h"
#include "Reference.h"
#include "SiftExtractor.h"
#include "SiftMatcherInternals.h"

namespace siftvs::perception
{

//! The clock of MatchStats' stage times.
using Clock = std::chrono::steady_clock;

//! Milliseconds between two steady_clock instants.
inline double msBetween(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

//! Pyramid levels the followed frame's coarse alignment goes up (PatchRefiner's coarseLevels).
constexpr int kCoarseLevels = 2;

//! The coarse alignment's gates, in full-size px, from the fine ones (SiftMatcherFollowing.cpp).
RefineOptions coarseAlignmentOptions(const RefineOptions &fine);

/*!
  What a SiftMatcher holds: its settings, the stages it runs, their per-frame buffers and the tracking state.
  Allocated once by the matcher's constructor (and copied with it); every member function of SiftMatcher
  that does work forwards to the one here of the same name.
*/
struct SiftMatcher::Impl
{
  //! The sub-objects validate their own options; px, py are checked here because normalization divides by them.
  Impl(const vpCameraParameters &cam, const SiftOptions &siftOptions, const MatchOptions &matchOptions);

  //! See SiftMatcher::setReference(std::shared_ptr<const Reference>).
  void setReference(std::shared_ptr<const Reference> reference);
  //! See SiftMatcher::resetTracking().
  void resetTracking();
  //! See SiftMatcher::referenceKeypoints().
  const std::vector<cv::KeyPoint> &referenceKeypoints() const;
  //! See SiftMatcher::lastPixelMatches().
  std::vector<PixelMatch> lastPixelMatches() const;

  //! Shared body of the match() overloads; \p conversionMs is the time already spent converting the input;
  //! \p given, when not null, holds the current image's keypoints and descriptors, not extracted again.
  void matchGray(const cv::Mat &gray, double conversionMs, Correspondences &out,
                 const ExtractedFeatures *given = nullptr);
  //! Whether this frame may be followed, or why it is detected (m_stats.detectReason).
  bool mayFollow(bool featuresGiven);
  //! The followed attempt: candidates aligned, verified, gated; true when the frame counts as followed.
  bool tryFollowed(const cv::Mat &gray);
  //! The prediction of a followed frame from the verified history.
  FollowPrediction followPrediction() const;
  //! The coarse alignment of the first candidates; corrects \p prediction's homography when enough agree.
  void correctCoarsely(FollowPrediction &prediction, const cv::Size &imageSize);
  //! After a returned frame: the follower's memory, the next prediction's plane and the re-detection schedule.
  void commitFollowing();
  //! Geometry::Fundamental: the dominant plane of the frame's correspondences (refined or detected) into the history.
  void commitPlane(bool refined);
  //! The homography the last frame's points are moved from (m_H1, or m_plane with relief).
  const cv::Matx33d &lastPlane() const;
  //! Extraction (or \p given's copy), then tracked or full matching; a TooFewCorrespondences throw also
  //! resets the tracking state.
  void extractAndMatch(const cv::Mat &gray, double conversionMs, Clock::time_point tStart,
                       const ExtractedFeatures *given);
  //! The correspondences of m_matches into m_corrBuffer, at the refined positions when \p refined.
  void fillCorrespondences(bool refined);
  //! Guided matching + verification + the acceptance checks; true when the frame counts as tracked.
  bool tryTracked(const cv::Size &imageSize);
  //! Full matching + verification; throws TooFewCorrespondences when too few survive.
  void matchFull();
  //! The homography predicted for this frame from the verified history.
  cv::Matx33d predictedModel() const;
  //! Refines every verified match into m_refinedMatches/m_refinedPatches; true when enough survive to be used.
  bool refineMatches(const cv::Mat &gray);
  //! Remembers this frame's verified model and inlier count for the next prediction.
  void commitTracking(const cv::Size &imageSize);
  //! Throws TooFewCorrespondences with the per-stage counts when \p count < \p needed.
  void requireAtLeast(std::size_t count, std::size_t needed, const char *stage) const;

  vpCameraParameters m_cam;
  MatchOptions m_matchOptions;
  SiftOptions m_requested;   //!< the constructor's SiftOptions (a reference must have been asked with these)
  SiftExtractor m_extractor; //!< detects the current images with the reference's detection options
  RatioMatcher m_ratioMatcher;
  IndexRatioMatcher m_indexMatcher;
  GuidedMatcher m_guidedMatcher;
  GeometricVerifier m_verifier;
  PatchRefiner m_refiner;
  PatchFollower m_follower;

  std::shared_ptr<const Reference> m_reference;

  cv::Mat m_grayBuffer; //!< colour-to-gray conversion buffer
  std::vector<cv::KeyPoint> m_curKeypoints;
  cv::Mat m_curDescriptors;
  std::vector<std::pair<int, int>> m_matches;
  cv::Mat m_model;
  Correspondences m_corrBuffer;                      //!< output buffer swapped with the caller's vector
  std::vector<std::pair<int, int>> m_refinedMatches; //!< the refined subset of m_matches (swapped in when used)
  std::vector<RefinedPatch> m_refinedPatches;        //!< one per refined match
  std::vector<cv::Point2d> m_refineTargets;          //!< per verified match: its reference keypoint, px
  std::vector<PatchGuess> m_refineGuesses;           //!< its initial guess in the current image
  std::vector<RefinedPatch> m_refineResults;         //!< its alignment (refined or not)
  MatchStats m_stats;

  // tracking state: the verified homographies of the last two frames (if they were consecutive successes)
  int m_history = 0; //!< how many of m_H1, m_H2 are valid (0, 1 or 2)
  cv::Matx33d m_H1;  //!< model of the previous frame
  cv::Matx33d m_H2;  //!< model of the frame before it
  std::size_t m_lastInliers = 0;
  double m_lastPredictionErrorPx = 0.0; //!< of the previous frame, 0 when it had no prediction
  cv::Matx33d m_prediction;             //!< this frame's prediction (valid when m_stats.guidedAttempted)

  // following state
  RefineOptions m_coarseOptions;             //!< the coarse alignment's gates (wider basin, looser precision)
  std::vector<cv::Point2d> m_coarseTargets;  //!< the coarse alignment's patches, reference px
  std::vector<PatchGuess> m_coarseGuesses;   //!< their guesses
  std::vector<RefinedPatch> m_coarseResults; //!< their alignments
  std::vector<unsigned char> m_coarseMask;   //!< its RANSAC mask
  std::vector<int> m_followIndex;            //!< per aligned patch of a followed attempt: its candidate number
  std::vector<RefinedPatch> m_followAligned; //!< the aligned patches of a followed attempt
  std::vector<cv::Point2f> m_planeRef;       //!< scratch of the homography fits (reference px)
  std::vector<cv::Point2f> m_planeCur;       //!< ... and current px
  std::vector<unsigned char> m_planeMask;    //!< ... their RANSAC mask
  // Geometry::Fundamental: the dominant plane's homography (RANSAC) of the last two returned frames, which stands
  // for the homography model in the prediction
  cv::Matx33d m_plane;                          //!< of the last returned frame
  cv::Matx33d m_planePrev;                      //!< of the frame before it
  int m_planeHistory = 0;                       //!< how many of them are valid (0, 1 or 2: consecutive frames)
  std::size_t m_detectedCount = 0;              //!< correspondences of the last detected frame (≤ follow.maxPatches)
  int m_followedInRow = 0;                      //!< followed frames since the last detected one
  DetectReason m_redetect = DetectReason::None; //!< set by a followed frame to have the next one detected
};

} // namespace siftvs::perception

#endif
