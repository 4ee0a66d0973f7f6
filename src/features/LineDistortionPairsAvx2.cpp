// The line-distortion pair loop with AVX2 + FMA, chosen at run time (LineDistortionMoments.cpp).
// Only compiler builtins and vector-extension arithmetic are used, under a function-level target
// attribute: no inline library function gets instantiated with AVX code here, so the linker can
// never hand an AVX instantiation to a caller on a CPU without it. The steps shared with the
// portable kernel (LineDistortionPairs.h: the gradient update, the scalar tail) are always inlined
// into this kernel, so they too compile with its target only inside it.
#include "LineDistortionPairs.h"

namespace siftvs::detail
{

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)

namespace
{

typedef double Vec4 __attribute__((vector_size(32)));                      // 4 doubles
typedef double Vec4Unaligned __attribute__((vector_size(32), aligned(8))); // for loads/stores anywhere

// 4 doubles from p (any alignment)
__attribute__((target("avx2,fma"))) inline Vec4 load(const double *p)
{
  return *reinterpret_cast<const Vec4Unaligned *>(p);
}

// Ops of a packet of 4 pairs (LineDistortionPairs.h): plain vector arithmetic, which the compiler
// contracts to FMA once inlined into the kernel
struct PacketOps
{
  [[gnu::always_inline]] static void addProduct(Vec4 &acc, const Vec4 &a, const Vec4 &b) { acc += a * b; }
  [[gnu::always_inline]] static void addTo(double *p, const Vec4 &v)
  {
    *reinterpret_cast<Vec4Unaligned *>(p) = *reinterpret_cast<const Vec4Unaligned *>(p) + v;
  }
  [[gnu::always_inline]] static void addProductTo(double *p, const Vec4 &a, const Vec4 &b) { addTo(p, a * b); }
  [[gnu::always_inline]] static double sum(const Vec4 &v) { return (v[0] + v[1]) + (v[2] + v[3]); }
};


// The 4 pairs (i, j..j+3), i the row point pi: their six sums into sums[6], their gradients at j
// and their row terms into row[6] (the shared update); the vector form of scalarPairTerms.
__attribute__((target("avx2,fma"), always_inline)) inline void
accumulatePacket(const RowPoint &pi, long j, const double *px, const double *py, const double *qx, const double *qy,
                 const PairGradients &g, Vec4 *sums, Vec4 *row)
{
  const Vec4 tiny = {kMinLength, kMinLength, kMinLength, kMinLength}; // coincident pairs: u = 0
  const Vec4 one = {1.0, 1.0, 1.0, 1.0};
  const Vec4 qxj = load(qx + j), qyj = load(qy + j);
  const Vec4 dx = load(px + j) - pi.px, dy = load(py + j) - pi.py;
  const Vec4 dqx = qxj - pi.qx, dqy = qyj - pi.qy;
  const Vec4 len = __builtin_ia32_sqrtpd256(dx * dx + dy * dy);
  const Vec4 lenD = __builtin_ia32_sqrtpd256(dqx * dqx + dqy * dqy);
  const Vec4 cA = -(qyj + pi.qy), cB = -(qxj + pi.qx);
  sums[0] += len;
  sums[1] += cA * len;
  sums[2] += cB * len;
  sums[3] += lenD;
  sums[4] += cA * lenD;
  sums[5] += cB * lenD;
  const Vec4 inv = one / __builtin_ia32_maxpd256(len, tiny);
  const Vec4 ux = dx * inv, uy = dy * inv;
  addPairGradients<PacketOps>(g, j, cA, cB, ux, uy, row);
}

} // namespace


// true when the CPU runs AVX2 and FMA
bool haveAvx2Fma()
{
  static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return have;
}


// row i against j = i+1..min(i+band, count-1): 4 pairs per step, then the shared scalar tail; the
// row's gradient totals go to point i
__attribute__((target("avx2,fma"))) void accumulatePairsAvx2(long rows, long count, long band, const double *px,
                                                             const double *py, const double *qx, const double *qy,
                                                             PairGradients g, PairSums &out)
{
  Vec4 sums[6] = {};
  double tail[6] = {0, 0, 0, 0, 0, 0};
  for (long i = 0; i < rows; ++i) {
    const long n = rowEnd(i, count, band);
    const RowPoint pi{px[i], py[i], qx[i], qy[i]};
    Vec4 row[6] = {};
    double rowTail[6] = {0, 0, 0, 0, 0, 0};
    long j = i + 1;
    for (; j + 4 <= n; j += 4) {
      accumulatePacket(pi, j, px, py, qx, qy, g, sums, row);
    }
    accumulateRowTail<FusedScalarOps>(pi, j, n, px, py, qx, qy, g, tail, rowTail);
    double total[6];
    totalsOf<PacketOps>(row, rowTail, total);
    subtractRow(g, i, total);
  }
  double total[6];
  totalsOf<PacketOps>(sums, tail, total);
  out = PairSums{total[0], total[1], total[2], total[3], total[4], total[5]};
}

#else

// no AVX2 kernel on this platform
bool haveAvx2Fma() { return false; }


// never called: haveAvx2Fma() is false
void accumulatePairsAvx2(long, long, long, const double *, const double *, const double *, const double *,
                         PairGradients, PairSums &)
{}

#endif

} // namespace siftvs::detail
