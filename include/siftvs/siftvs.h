/*!
  \file siftvs.h
  \brief Umbrella header of siftvs::features: every public feature-library header (the features'
  internals live beside their sources and are not installed).
*/
#ifndef SIFTVS_SIFTVS_H
#define SIFTVS_SIFTVS_H

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/Exception.h>
#include <siftvs/FeatureLineDistortion.h>
#include <siftvs/FeatureMeanOrientation.h>
#include <siftvs/FeatureMeanScale.h>
#include <siftvs/FeatureWeightedCentroid.h>
#include <siftvs/MomentServo.h>
#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftFeature.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/TwistLimits.h>
#include <siftvs/Types.h>

#endif
