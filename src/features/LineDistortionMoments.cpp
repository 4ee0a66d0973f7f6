#include "LineDistortionMoments.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <siftvs/Exception.h>

#include "LineDistortionPairs.h"

namespace siftvs
{
namespace
{

// resizes an array only when it grows: capacity is kept between calls
void ensureSize(Eigen::ArrayXd &a, Eigen::Index n)
{
  if (a.size() < n) {
    a.resize(n);
  }
}

// max and sqrt for scalars and Eigen packets, so pairTerms reads the same for both
inline double maxOf(double a, double b) { return std::max(a, b); }
inline double sqrtOf(double a) { return std::sqrt(a); }
template <int N>
Eigen::Array<double, N, 1> maxOf(const Eigen::Array<double, N, 1> &a, const Eigen::Array<double, N, 1> &b)
{
  return a.max(b);
}
template <int N>
Eigen::Array<double, N, 1> sqrtOf(const Eigen::Array<double, N, 1> &a)
{
  return a.sqrt();
}


// One pair (i, j): adds its terms to the sums and gradients. Templated on the value type so the
// same code runs on Eigen packets of kChunk pairs and on single tail pairs.
template <typename V>
inline void pairTerms(const V &dx, const V &dy, const V &dqx, const V &dqy, const V &cA, const V &cB, V *sum, V &ux,
                      V &uy)
{
  const V len = sqrtOf(V(dx * dx + dy * dy));
  const V lenD = sqrtOf(V(dqx * dqx + dqy * dqy));
  sum[0] += len;
  sum[1] += cA * len;
  sum[2] += cB * len;
  sum[3] += lenD;
  sum[4] += cA * lenD;
  sum[5] += cB * lenD;
  // u = (p'_j - p'_i)/len: d len/d p'_j = u, d len/d p'_i = -u. A coincident pair has dx = dy = 0,
  // so the finite 1/DBL_MIN gives u = 0 without a branch
  const V inv = V(1.0) / maxOf(len, V(std::numeric_limits<double>::min()));
  ux = dx * inv;
  uy = dy * inv;
}


// the AVX2 + FMA kernel where the CPU has it (4 pairs per instruction), else the portable one
void accumulatePairs(Eigen::Index rows, Eigen::Index count, Eigen::Index band, const double *px, const double *py,
                     const double *qx, const double *qy, detail::PairGradients g, detail::PairSums &out)
{
  const long r = static_cast<long>(rows), c = static_cast<long>(count), b = static_cast<long>(band);
  if (detail::haveAvx2Fma()) {
    detail::accumulatePairsAvx2(r, c, b, px, py, qx, qy, g, out);
  }
  else {
    detail::accumulatePairsPortable(r, c, b, px, py, qx, qy, g, out);
  }
}


// An explicit list of pairs (duplicated desired keypoints: rare), one pair at a time.
void accumulatePairList(const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs, const double *px,
                        const double *py, const double *qx, const double *qy, detail::PairGradients g,
                        detail::PairSums &out)
{
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (const auto &[i, j] : pairs) {
    const double cA = -(qy[j] + qy[i]), cB = -(qx[j] + qx[i]);
    double ux, uy;
    pairTerms<double>(px[j] - px[i], py[j] - py[i], qx[j] - qx[i], qy[j] - qy[i], cA, cB, sums, ux, uy);
    g.ax[j] += cA * ux;
    g.ay[j] += cA * uy;
    g.bx[j] += cB * ux;
    g.by[j] += cB * uy;
    g.lx[j] += ux;
    g.ly[j] += uy;
    g.ax[i] -= cA * ux;
    g.ay[i] -= cA * uy;
    g.bx[i] -= cB * ux;
    g.by[i] -= cB * uy;
    g.lx[i] -= ux;
    g.ly[i] -= uy;
  }
  out = detail::PairSums{sums[0], sums[1], sums[2], sums[3], sums[4], sums[5]};
}

} // namespace


namespace detail
{

// The band pair loop: row i against j = i+1..min(i+band, count-1), in fixed-size Eigen chunks
// (explicit SIMD packets at the build's instruction set, portable) and a scalar tail.
void accumulatePairsPortable(long rows, long count, long band, const double *px, const double *py, const double *qx,
                             const double *qy, detail::PairGradients g, detail::PairSums &out)
{
  constexpr int kChunk = 8;
  using Chunk = Eigen::Array<double, kChunk, 1>;
  using CMap = Eigen::Map<const Chunk, Eigen::Unaligned>;
  using Map = Eigen::Map<Chunk, Eigen::Unaligned>;
  Chunk sums[6];
  for (Chunk &c : sums) {
    c.setZero();
  }
  double tail[6] = {0, 0, 0, 0, 0, 0};
  for (long i = 0; i < rows; ++i) {
    const double pxi = px[i], pyi = py[i], qxi = qx[i], qyi = qy[i];
    const long n = band < count - i ? i + band + 1 : count; // end of row i
    Chunk rowSums[6];
    for (Chunk &c : rowSums) {
      c.setZero();
    }
    double rowTail[6] = {0, 0, 0, 0, 0, 0};
    long j = i + 1;
    for (; j + kChunk <= n; j += kChunk) {
      const Chunk qyj = CMap(qy + j), qxj = CMap(qx + j);
      const Chunk cA = -(qyj + qyi), cB = -(qxj + qxi);
      Chunk ux, uy;
      pairTerms<Chunk>(CMap(px + j) - pxi, CMap(py + j) - pyi, qxj - qxi, qyj - qyi, cA, cB, sums, ux, uy);
      Map(g.ax + j) += cA * ux;
      Map(g.ay + j) += cA * uy;
      Map(g.bx + j) += cB * ux;
      Map(g.by + j) += cB * uy;
      Map(g.lx + j) += ux;
      Map(g.ly + j) += uy;
      rowSums[0] += cA * ux;
      rowSums[1] += cA * uy;
      rowSums[2] += cB * ux;
      rowSums[3] += cB * uy;
      rowSums[4] += ux;
      rowSums[5] += uy;
    }
    for (; j < n; ++j) {
      const double cA = -(qy[j] + qyi), cB = -(qx[j] + qxi);
      double ux, uy;
      pairTerms<double>(px[j] - pxi, py[j] - pyi, qx[j] - qxi, qy[j] - qyi, cA, cB, tail, ux, uy);
      g.ax[j] += cA * ux;
      g.ay[j] += cA * uy;
      g.bx[j] += cB * ux;
      g.by[j] += cB * uy;
      g.lx[j] += ux;
      g.ly[j] += uy;
      rowTail[0] += cA * ux;
      rowTail[1] += cA * uy;
      rowTail[2] += cB * ux;
      rowTail[3] += cB * uy;
      rowTail[4] += ux;
      rowTail[5] += uy;
    }
    g.ax[i] -= rowSums[0].sum() + rowTail[0];
    g.ay[i] -= rowSums[1].sum() + rowTail[1];
    g.bx[i] -= rowSums[2].sum() + rowTail[2];
    g.by[i] -= rowSums[3].sum() + rowTail[3];
    g.lx[i] -= rowSums[4].sum() + rowTail[4];
    g.ly[i] -= rowSums[5].sum() + rowTail[5];
  }
  out = detail::PairSums{sums[0].sum() + tail[0], sums[1].sum() + tail[1], sums[2].sum() + tail[2],
                         sums[3].sum() + tail[3], sums[4].sum() + tail[4], sums[5].sum() + tail[5]};
}

} // namespace detail


// pair sums over the selected pairs of de-rotated current and desired points, and their gradients
void LineDistortionMoments::compute(const AlignedCorrespondences &aligned)
{
  const std::size_t count = aligned.size();
  if (count < 2) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "LineDistortion: " + std::to_string(count) + " correspondences, at least 2 needed");
  }
  LineDistortionPairSelection &pairs = m_pairsScratch;
  pairs.select(aligned, m_pairsPerKeypoint);
  const bool ring = pairs.kind() == LineDistortionPairSelection::Kind::Ring;
  const Eigen::Index n = static_cast<Eigen::Index>(count);
  // a ring is laid out in ring order, followed by its first k points again, so that the pairs
  // (r, r + d), d = 1..k, are contiguous bands; the other kinds use the input order
  const Eigen::Index wrap = ring ? static_cast<Eigen::Index>(pairs.ringOffsets()) : 0;
  const Eigen::Index padded = n + wrap;
  for (Eigen::ArrayXd *a : {&m_px, &m_py, &m_qx, &m_qy, &m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
    ensureSize(*a, padded);
  }
  // input index of the point at array position r
  const auto source = [&](Eigen::Index r) {
    return ring ? std::size_t{pairs.order()[static_cast<std::size_t>(r % n)]} : static_cast<std::size_t>(r);
  };
  for (Eigen::Index r = 0; r < padded; ++r) {
    const std::size_t i = source(r);
    m_px[r] = aligned.derotated(i).x();
    m_py[r] = aligned.derotated(i).y();
    m_qx[r] = aligned.desired(i).x();
    m_qy[r] = aligned.desired(i).y();
  }
  for (Eigen::ArrayXd *g : {&m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
    g->head(padded).setZero();
  }

  detail::PairSums sums;
  const detail::PairGradients gradients{m_gAx.data(), m_gAy.data(), m_gBx.data(),
                                        m_gBy.data(), m_gLx.data(), m_gLy.data()};
  switch (pairs.kind()) {
  case LineDistortionPairSelection::Kind::AllPairs:
    accumulatePairs(n, n, n, m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    break;
  case LineDistortionPairSelection::Kind::Ring:
    accumulatePairs(n, padded, wrap, m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    for (Eigen::ArrayXd *g : {&m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
      g->head(wrap) += g->segment(n, wrap); // the wrapped copies are the first k points
    }
    break;
  case LineDistortionPairSelection::Kind::List:
    accumulatePairList(pairs.pairList(), m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    break;
  }
  const double sumL = sums.length, sumAlpha = sums.alpha, sumBeta = sums.beta;
  const double sumLd = sums.desiredLength, sumAlphaD = sums.desiredAlpha, sumBetaD = sums.desiredBeta;
  if (!(sumL > 0.0) || !(sumLd > 0.0)) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    "LineDistortion: the selected pairs have total line length 0 (coincident points)");
  }
  const double alpha = sumAlpha / sumL;
  const double beta = sumBeta / sumL;
  Row6 LA = Row6::Zero(), LB = Row6::Zero();
  for (Eigen::Index r = 0; r < n; ++r) {
    const Matrix26 &Lp = aligned.derotatedInteraction(source(r));
    LA += (m_gAx[r] - alpha * m_gLx[r]) * Lp.row(0) + (m_gAy[r] - alpha * m_gLy[r]) * Lp.row(1);
    LB += (m_gBx[r] - beta * m_gLx[r]) * Lp.row(0) + (m_gBy[r] - beta * m_gLy[r]) * Lp.row(1);
  }
  m_alpha = alpha;
  m_beta = beta;
  m_desiredAlpha = sumAlphaD / sumLd;
  m_desiredBeta = sumBetaD / sumLd;
  m_alphaL = LA / sumL;
  m_betaL = LB / sumL;
  std::swap(m_pairs, m_pairsScratch);
}

} // namespace siftvs
