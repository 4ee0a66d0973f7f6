// Internal to siftvs::features: the line-distortion pair loop's data, its AVX2 kernel, and the steps
// that kernel shares with the portable one (LineDistortionMoments.cpp).
#ifndef SIFTVS_SRC_FEATURES_LINEDISTORTIONPAIRS_H
#define SIFTVS_SRC_FEATURES_LINEDISTORTIONPAIRS_H

namespace siftvs::detail
{

// the six pair sums of the current and desired points
struct PairSums
{
  double length = 0.0, alpha = 0.0, beta = 0.0;
  double desiredLength = 0.0, desiredAlpha = 0.0, desiredBeta = 0.0;
};


// per-point gradient accumulators (alpha x, y; beta x, y; length x, y), each of `count` entries, zeroed
struct PairGradients
{
  double *ax, *ay, *bx, *by, *lx, *ly;
};


// The pair loop over the band of pairs (i, j) with 0 <= i < rows and i < j <= min(i + band, count - 1),
// on `count` points: current (px, py), desired (qx, qy). band >= count - 1 gives all pairs i < j of
// the first `rows` rows; the ring of LineDistortionPairSelection is rows = n, band = k on arrays
// extended by k wrapped copies (count = n + k). Adds each pair's length gradients into g (zeroed by
// the caller) and returns the six sums. Portable: Eigen packets at the build's instruction set.
void accumulatePairsPortable(long rows, long count, long band, const double *px, const double *py, const double *qx,
                             const double *qy, PairGradients g, PairSums &out);


// true when the CPU runs AVX2 and FMA (checked once)
bool haveAvx2Fma();


// The band pair loop with AVX2 + FMA, 4 pairs per step; call only when haveAvx2Fma(). Same contract
// and results (to rounding) as accumulatePairsPortable.
void accumulatePairsAvx2(long rows, long count, long band, const double *px, const double *py, const double *qx,
                         const double *qy, PairGradients g, PairSums &out);


// The steps every kernel shares. They are always inlined, so in the AVX2 kernel they compile with
// its AVX2 + FMA target (as its own code would) and no out-of-line copy is ever made with AVX code;
// they use compiler builtins only, no library function. Each takes the kernel's arithmetic as Ops,
// on its value type V (double, or a packet of pairs), with a * b + c rounded as the kernel rounds it:
//   void addProduct(acc, a, b)   acc += a * b
//   void addTo(p, v)             adds v to the value(s) at p
//   void addProductTo(p, a, b)   adds a * b to the value(s) at p
// and, for packets, double sum(v) (the sum of the lanes); for single pairs double madd(a, b, c) = a * b + c
// and double floorLength(len) = max(len, kMinLength) with the NaN rule of the kernel's packets.

// DBL_MIN, the floor of a pair's length: a coincident pair (dx = dy = 0) gets the finite
// 1/kMinLength, so u = 0 without a branch
constexpr double kMinLength = 2.2250738585072014e-308;

// point i of a row, read once per row (the gradient stores could alias the arrays, so the compiler
// would reload them every step)
struct RowPoint
{
  double px, py, qx, qy;
};


// end (exclusive) of row i of the band: min(i + band, count - 1) + 1
[[gnu::always_inline]] inline long rowEnd(long i, long count, long band)
{
  return band < count - i ? i + band + 1 : count;
}


// Ops of single pairs in the portable kernel and the pair list: the product, then the sum, rounded
struct ScalarOps
{
  [[gnu::always_inline]] static double madd(double a, double b, double c) { return a * b + c; }
  [[gnu::always_inline]] static void addProduct(double &acc, double a, double b) { acc = madd(a, b, acc); }
  [[gnu::always_inline]] static void addTo(double *p, double v) { *p += v; }
  [[gnu::always_inline]] static void addProductTo(double *p, double a, double b) { *p = madd(a, b, *p); }
  // std::max(len, kMinLength): a NaN length stays NaN, as in Eigen's packets
  [[gnu::always_inline]] static double floorLength(double len) { return len < kMinLength ? kMinLength : len; }
};


// Ops of single pairs in the AVX2 kernel: every multiply-add rounded once (FMA), as GCC contracts
// that kernel's vector code (its default -ffp-contract=fast, kept for C++ under -std=c++17); call
// only under an FMA target
struct FusedScalarOps
{
  [[gnu::always_inline]] static double madd(double a, double b, double c) { return __builtin_fma(a, b, c); }
  [[gnu::always_inline]] static void addProduct(double &acc, double a, double b) { acc = madd(a, b, acc); }
  [[gnu::always_inline]] static void addTo(double *p, double v) { *p += v; }
  [[gnu::always_inline]] static void addProductTo(double *p, double a, double b) { *p = madd(a, b, *p); }
  // vmaxpd(len, kMinLength): a NaN length gives kMinLength, as in the kernel's packets
  [[gnu::always_inline]] static double floorLength(double len) { return len > kMinLength ? len : kMinLength; }
};


// The gradient update of a step of pairs (i, j), j = j0..j0+W-1 (W = 1 or a packet of V): with
// u = (p'_j - p'_i)/len, the six terms (c_alpha u, c_beta u, u; x and y) are d(c len)/d p'_j, added at
// j in the order of PairGradients, and summed into the row's accumulators row[6]; their negatives
// are the gradient at p'_i, which the caller subtracts once per row (subtractRow).
template <typename Ops, typename V>
[[gnu::always_inline]] inline void addPairGradients(const PairGradients &g, long j0, const V &cA, const V &cB,
                                                    const V &ux, const V &uy, V *row)
{
  Ops::addProductTo(g.ax + j0, cA, ux);
  Ops::addProductTo(g.ay + j0, cA, uy);
  Ops::addProductTo(g.bx + j0, cB, ux);
  Ops::addProductTo(g.by + j0, cB, uy);
  Ops::addTo(g.lx + j0, ux);
  Ops::addTo(g.ly + j0, uy);
  Ops::addProduct(row[0], cA, ux);
  Ops::addProduct(row[1], cA, uy);
  Ops::addProduct(row[2], cB, ux);
  Ops::addProduct(row[3], cB, uy);
  row[4] += ux;
  row[5] += uy;
}


// subtracts the row totals of the six gradient terms from point i (its side of the row's pairs)
[[gnu::always_inline]] inline void subtractRow(const PairGradients &g, long i, const double *total)
{
  g.ax[i] -= total[0];
  g.ay[i] -= total[1];
  g.bx[i] -= total[2];
  g.by[i] -= total[3];
  g.lx[i] -= total[4];
  g.ly[i] -= total[5];
}


// The pair (i, j) in scalar arithmetic, i the row point pi: adds its six terms to sums[6] (length,
// cA len, cB len, then the desired ones), and gives its weights cA = -(y^_i + y^_j),
// cB = -(x^_i + x^_j) and u = (p'_j - p'_i)/len (0 for a coincident pair, see kMinLength).
template <typename Ops>
[[gnu::always_inline]] inline void scalarPairTerms(const RowPoint &pi, long j, const double *px, const double *py,
                                                   const double *qx, const double *qy, double *sums, double &cA,
                                                   double &cB, double &ux, double &uy)
{
  const double dx = px[j] - pi.px, dy = py[j] - pi.py;
  const double dqx = qx[j] - pi.qx, dqy = qy[j] - pi.qy;
  const double len = __builtin_sqrt(Ops::madd(dx, dx, dy * dy));
  const double lenD = __builtin_sqrt(Ops::madd(dqx, dqx, dqy * dqy));
  cA = -(qy[j] + pi.qy);
  cB = -(qx[j] + pi.qx);
  sums[0] += len;
  Ops::addProduct(sums[1], cA, len);
  Ops::addProduct(sums[2], cB, len);
  sums[3] += lenD;
  Ops::addProduct(sums[4], cA, lenD);
  Ops::addProduct(sums[5], cB, lenD);
  const double inv = 1.0 / Ops::floorLength(len);
  ux = dx * inv;
  uy = dy * inv;
}


// The scalar tail of a row, the pairs (i, j) for j = begin..end-1 one at a time, after a kernel's
// packets: their six sums into sums[6], their gradients at j, their row terms into row[6].
template <typename Ops>
[[gnu::always_inline]] inline void accumulateRowTail(const RowPoint &pi, long begin, long end, const double *px,
                                                     const double *py, const double *qx, const double *qy,
                                                     const PairGradients &g, double *sums, double *row)
{
  for (long j = begin; j < end; ++j) {
    double cA, cB, ux, uy;
    scalarPairTerms<Ops>(pi, j, px, py, qx, qy, sums, cA, cB, ux, uy);
    addPairGradients<Ops>(g, j, cA, cB, ux, uy, row);
  }
}


// The six totals: each packet accumulator's lanes summed, plus the scalar tail's; written out, not
// looped, so that the accumulators stay in registers
template <typename Ops, typename V>
[[gnu::always_inline]] inline void totalsOf(const V *packets, const double *tail, double *total)
{
  total[0] = Ops::sum(packets[0]) + tail[0];
  total[1] = Ops::sum(packets[1]) + tail[1];
  total[2] = Ops::sum(packets[2]) + tail[2];
  total[3] = Ops::sum(packets[3]) + tail[3];
  total[4] = Ops::sum(packets[4]) + tail[4];
  total[5] = Ops::sum(packets[5]) + tail[5];
}

} // namespace siftvs::detail

#endif
