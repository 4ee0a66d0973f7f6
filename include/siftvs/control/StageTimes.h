/*!
  \file StageTimes.h
  \brief Wall-clock time of each stage of one servo iteration.
*/
#ifndef SIFTVS_CONTROL_STAGETIMES_H
#define SIFTVS_CONTROL_STAGETIMES_H

namespace siftvs::control
{

/*!
  \brief Milliseconds spent in each stage of one iteration. The observer fills render, extract,
  match and verify; the loop fills features (features and interaction matrix) and control (control
  law and robot command). A stage that did not run is 0.
*/
struct StageTimes
{
  double render = 0.0;   //!< producing the camera image (simulator), ms
  double extract = 0.0;  //!< image conversion and keypoint extraction, ms
  double match = 0.0;    //!< descriptor matching, ms
  double verify = 0.0;   //!< geometric verification, then the correspondences' refinement when it runs, ms
  double features = 0.0; //!< visual features and interaction matrix, ms
  double control = 0.0;  //!< control law and robot command, ms
};

} // namespace siftvs::control

#endif
