// libFuzzer target: each feature's buildFrom, error and interaction on arbitrary correspondences
// and depth planes. Invariant: finite values of the documented sizes, or a siftvs::Exception with a
// message.
#include <siftvs/FeatureLineDistortion.h>
#include <siftvs/FeatureMeanOrientation.h>
#include <siftvs/FeatureMeanScale.h>
#include <siftvs/FeatureWeightedCentroid.h>

#include "FuzzCorrespondences.h"
#include "FuzzInvariants.h"

using namespace siftvs;

namespace
{

//! Builds \p s and \p sStar, then checks error and both interaction matrices.
template <class Feature>
void exercise(Feature &s, Feature &sStar, const Correspondences &correspondences, const PlaneDepth &depth)
{
  try {
    s.buildFrom(correspondences, depth, sStar);
    const vpColVector e = s.error(sStar);
    fuzz::require(e.size() == s.getDimension(), "error of the wrong size");
    fuzz::requireFinite(e, "non-finite error");
    const vpMatrix L = s.interaction();
    fuzz::require(L.getRows() == s.getDimension() && L.getCols() == 6, "interaction of the wrong size");
    fuzz::requireFiniteMatrix(L, "non-finite interaction matrix");
    fuzz::requireFiniteMatrix(sStar.interaction(), "non-finite desired interaction matrix");
  }
  catch (const siftvs::Exception &e) {
    fuzz::requireClearReason(e);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  fuzz::FuzzInput in(data, size);
  const unsigned int which = in.choice(4);
  PlaneDepth depth{in.awkward(-5.0, 5.0), in.awkward(-5.0, 5.0), in.awkward(-1.0, 20.0)};
  Correspondences correspondences;
  fuzz::readCorrespondences(in, 48, correspondences);

  switch (which) {
  case 0: {
    const auto weighting = static_cast<Weighting>(in.choice(3));
    const auto normalization = static_cast<WeightNormalization>(in.choice(3));
    FeatureWeightedCentroid s(weighting, normalization), sStar(weighting, normalization);
    exercise(s, sStar, correspondences, depth);
    break;
  }
  case 1: {
    const auto mode = static_cast<ScaleMode>(in.choice(3)); // Mean, LogMean, Spread
    FeatureMeanScale s(mode), sStar(mode);
    exercise(s, sStar, correspondences, depth);
    break;
  }
  case 2: {
    FeatureLineDistortion s, sStar;
    try {
      s.setPairsPerKeypoint(in.choice(10));
    }
    catch (const siftvs::Exception &e) {
      fuzz::requireClearReason(e);
    }
    exercise(s, sStar, correspondences, depth);
    break;
  }
  default: {
    FeatureMeanOrientation s, sStar;
    exercise(s, sStar, correspondences, depth);
    break;
  }
  }
  return 0;
}
