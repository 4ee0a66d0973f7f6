// Correspondences from fuzzer bytes: any count, and point sets that are random, all on one line,
// all at one point, or copies of a few keypoints, with awkward values mixed in.
#ifndef SIFTVS_TEST_FUZZ_FUZZCORRESPONDENCES_H
#define SIFTVS_TEST_FUZZ_FUZZCORRESPONDENCES_H

#include <siftvs/SiftPoint.h>

#include "FuzzInput.h"

namespace siftvs::fuzz
{

//! Fills \p out (cleared first; its capacity is reused) with up to \p maxCount correspondences.
inline void readCorrespondences(FuzzInput &in, std::size_t maxCount, Correspondences &out)
{
  out.clear();
  const std::size_t count = in.choice(static_cast<unsigned int>(maxCount) + 1);
  const unsigned int shape = in.choice(4); // 0 random, 1 collinear, 2 coincident, 3 few distinct
  const double slope = in.inRange(-3.0, 3.0);
  for (std::size_t i = 0; i < count; ++i) {
    Correspondence c;
    for (SiftPoint *p : {&c.current, &c.desired}) {
      p->x = in.awkward(-0.6, 0.6);
      p->y = shape == 1 ? slope * p->x : in.awkward(-0.5, 0.5);
      p->scale = in.awkward(-0.001, 0.05);
      p->angle = in.awkward(-7.0, 7.0);
      if (shape == 2) {
        p->x = 0.1;
        p->y = -0.05;
      }
    }
    if (shape == 3 && i >= 3) {
      c = out[i % 3];
    }
    out.push_back(c);
  }
}

} // namespace siftvs::fuzz

#endif
