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

constexpr int kChunk = 8; // pairs per step of the portable kernel
using Chunk = Eigen::Array<double, kChunk, 1>;
using ChunkMap = Eigen::Map<const Chunk, Eigen::Unaligned>;


// Ops of a chunk of kChunk pairs (LineDistortionPairs.h): Eigen packets, the product then the sum
struct ChunkOps
{
  static void addProduct(Chunk &acc, const Chunk &a, const Chunk &b) { acc += a * b; }
  static void addTo(double *p, const Chunk &v) { Eigen::Map<Chunk, Eigen::Unaligned>(p) += v; }
  static void addProductTo(double *p, const Chunk &a, const Chunk &b)
  {
    Eigen::Map<Chunk, Eigen::Unaligned>(p) += a * b;
  }
  static double sum(const Chunk &v) { return v.sum(); }
};


// The kChunk pairs (i, j..j+kChunk-1) as Eigen packets, i the row point pi: their six sums into
// sums[6], their gradients at j and their row terms into row[6] (the shared update); the packet
// form of scalarPairTerms.
inline void accumulateChunk(const detail::RowPoint &pi, long j, const double *px, const double *py, const double *qx,
                            const double *qy, const detail::PairGradients &g, Chunk *sums, Chunk *row)
{
  const Chunk qyj = ChunkMap(qy + j), qxj = ChunkMap(qx + j);
  const Chunk cA = -(qyj + pi.qy), cB = -(qxj + pi.qx);
  const Chunk dx = ChunkMap(px + j) - pi.px, dy = ChunkMap(py + j) - pi.py, dqx = qxj - pi.qx, dqy = qyj - pi.qy;
  const Chunk len = Chunk(dx * dx + dy * dy).sqrt();
  const Chunk lenD = Chunk(dqx * dqx + dqy * dqy).sqrt();
  sums[0] += len;
  sums[1] += cA * len;
  sums[2] += cB * len;
  sums[3] += lenD;
  sums[4] += cA * lenD;
  sums[5] += cB * lenD;
  // u = (p'_j - p'_i)/len: d len/d p'_j = u, d len/d p'_i = -u. A coincident pair has dx = dy = 0,
  // so the finite 1/DBL_MIN gives u = 0 without a branch
  const Chunk inv = Chunk(1.0) / len.max(Chunk(std::numeric_limits<double>::min()));
  const Chunk ux = dx * inv, uy = dy * inv;
  detail::addPairGradients<ChunkOps>(g, j, cA, cB, ux, uy, row);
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


// An explicit list of pairs (duplicated desired keypoints: rare), one pair at a time: each pair is
// a row of its own, its gradient terms subtracted at i at once.
void accumulatePairList(const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs, const double *px,
                        const double *py, const double *qx, const double *qy, detail::PairGradients g,
                        detail::PairSums &out)
{
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (const auto &[i, j] : pairs) {
    double cA, cB, ux, uy;
    detail::scalarPairTerms<detail::ScalarOps>({px[i], py[i], qx[i], qy[i]}, j, px, py, qx, qy, sums, cA, cB, ux, uy);
    // -0 is the exact identity of +: the row then holds this pair's terms bit for bit
    double row[6] = {-0.0, -0.0, -0.0, -0.0, -0.0, -0.0};
    detail::addPairGradients<detail::ScalarOps>(g, j, cA, cB, ux, uy, row);
    detail::subtractRow(g, i, row);
  }
  out = detail::PairSums{sums[0], sums[1], sums[2], sums[3], sums[4], sums[5]};
}

} // namespace


namespace detail
{

// The band pair loop: row i against j = i+1..min(i+band, count-1), in fixed-size Eigen chunks
// (explicit SIMD packets at the build's instruction set, portable), then the shared scalar tail; the
// row's gradient totals go to point i.
void accumulatePairsPortable(long rows, long count, long band, const double *px, const double *py, const double *qx,
                             const double *qy, detail::PairGradients g, detail::PairSums &out)
{
  Chunk sums[6];
  for (Chunk &c : sums) {
    c.setZero();
  }
  double tail[6] = {0, 0, 0, 0, 0, 0};
  for (long i = 0; i < rows; ++i) {
    const long n = rowEnd(i, count, band);
    const RowPoint pi{px[i], py[i], qx[i], qy[i]};
    Chunk row[6];
    for (Chunk &c : row) {
      c.setZero();
    }
    double rowTail[6] = {0, 0, 0, 0, 0, 0};
    long j = i + 1;
    for (; j + kChunk <= n; j += kChunk) {
      accumulateChunk(pi, j, px, py, qx, qy, g, sums, row);
    }
    accumulateRowTail<ScalarOps>(pi, j, n, px, py, qx, qy, g, tail, rowTail);
    double total[6];
    totalsOf<ChunkOps>(row, rowTail, total);
    subtractRow(g, i, total);
  }
  double total[6];
  totalsOf<ChunkOps>(sums, tail, total);
  out = PairSums{total[0], total[1], total[2], total[3], total[4], total[5]};
}

} // namespace detail


// input index of the point at array position r: ring order (the first k again after n) for a
// ring, the input order otherwise
std::size_t LineDistortionMoments::sourceIndex(const LineDistortionPairSelection &pairs, Eigen::Index r, Eigen::Index n)
{
  return pairs.kind() == LineDistortionPairSelection::Kind::Ring
             ? std::size_t{pairs.order()[static_cast<std::size_t>(r % n)]}
             : static_cast<std::size_t>(r);
}


// The structure-of-arrays copies of the points (padded: n plus the ring's k wrapped copies), and
// the gradients zeroed. A ring is laid out in ring order, followed by its first k points again, so
// that the pairs (r, r + d), d = 1..k, are contiguous bands; the other kinds use the input order.
void LineDistortionMoments::layOutPoints(const AlignedCorrespondences &aligned,
                                         const LineDistortionPairSelection &pairs, Eigen::Index padded)
{
  const Eigen::Index n = static_cast<Eigen::Index>(aligned.size());
  for (Eigen::ArrayXd *a : {&m_px, &m_py, &m_qx, &m_qy, &m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
    ensureSize(*a, padded);
  }
  for (Eigen::Index r = 0; r < padded; ++r) {
    const std::size_t i = sourceIndex(pairs, r, n);
    m_px[r] = aligned.derotated(i).x();
    m_py[r] = aligned.derotated(i).y();
    m_qx[r] = aligned.desired(i).x();
    m_qy[r] = aligned.desired(i).y();
  }
  for (Eigen::ArrayXd *g : {&m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
    g->head(padded).setZero();
  }
}


// the six pair sums and the per-point gradients over the selection's pairs, by its kind
detail::PairSums LineDistortionMoments::accumulateSelected(const LineDistortionPairSelection &pairs, Eigen::Index n,
                                                           Eigen::Index wrap)
{
  detail::PairSums sums;
  const detail::PairGradients gradients{m_gAx.data(), m_gAy.data(), m_gBx.data(),
                                        m_gBy.data(), m_gLx.data(), m_gLy.data()};
  switch (pairs.kind()) {
  case LineDistortionPairSelection::Kind::AllPairs:
    accumulatePairs(n, n, n, m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    break;
  case LineDistortionPairSelection::Kind::Ring:
    accumulatePairs(n, n + wrap, wrap, m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    for (Eigen::ArrayXd *g : {&m_gAx, &m_gAy, &m_gBx, &m_gBy, &m_gLx, &m_gLy}) {
      g->head(wrap) += g->segment(n, wrap); // the wrapped copies are the first k points
    }
    break;
  case LineDistortionPairSelection::Kind::List:
    accumulatePairList(pairs.pairList(), m_px.data(), m_py.data(), m_qx.data(), m_qy.data(), gradients, sums);
    break;
  }
  return sums;
}


// pair sums over the selected pairs of de-rotated current and desired points, and their gradients
// chained with the points' interaction matrices into the two rows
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
  const Eigen::Index wrap = ring ? static_cast<Eigen::Index>(pairs.ringOffsets()) : 0;
  layOutPoints(aligned, pairs, n + wrap);
  const detail::PairSums sums = accumulateSelected(pairs, n, wrap);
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
    const Matrix26 &Lp = aligned.derotatedInteraction(sourceIndex(pairs, r, n));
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
