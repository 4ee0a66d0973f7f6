#include "PatchRefiner.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <Eigen/Dense>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpPixelMeterConversion.h>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

namespace
{

// Keys' cubic convolution weights (a = −1/2) of the taps −1, 0, 1, 2 at fraction t ∈ [0, 1]: exact for
// quadratics, so unlike bilinear interpolation it adds almost no blur that depends on the sample's phase
// (which the local affine map would absorb as a scale change, see the class)
inline void cubicWeights(float t, float w[4])
{
  const float t2 = t * t;
  const float t3 = t2 * t;
  w[0] = -0.5f * t3 + t2 - 0.5f * t;
  w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
  w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
  w[3] = 0.5f * t3 - 0.5f * t2;
}

// bicubic sample at (u, v) relative to \p base (the tap (−1, −1) of the origin pixel; \p step floats per row); the
// caller has checked that the 4×4 taps are inside the image
inline float bicubicAt(const float *base, std::ptrdiff_t step, float u, float v)
{
  const float fu = std::floor(u);
  const float fv = std::floor(v);
  float wx[4];
  float wy[4];
  cubicWeights(u - fu, wx);
  cubicWeights(v - fv, wy);
  const float *p = base + static_cast<std::ptrdiff_t>(fv) * step + static_cast<std::ptrdiff_t>(fu);
  float col[4];
  for (int i = 0; i < 4; ++i) {
    col[i] = wy[0] * p[i] + wy[1] * p[i + step] + wy[2] * p[i + 2 * step] + wy[3] * p[i + 3 * step];
  }
  return wx[0] * col[0] + wx[1] * col[1] + wx[2] * col[2] + wx[3] * col[3];
}

//! Sums over one row of the patch of the products the Gauss–Newton step needs (r = I − g·T − b).
struct RowSums
{
  float tur = 0.0f;   //!< Σ Tu·r
  float turDu = 0.0f; //!< Σ Tu·r·du
  float tvr = 0.0f;   //!< Σ Tv·r
  float tvrDu = 0.0f; //!< Σ Tv·r·du
  float i = 0.0f;     //!< Σ I
  float ii = 0.0f;    //!< Σ I²
  float it = 0.0f;    //!< Σ I·T
};

// one sample into the row sums (the scalar path, and the tail of the SSE one)
inline void addSample(RowSums &s, float I, float t, float tu, float tv, float du, float g, float b)
{
  const float r = I - g * t - b;
  const float ur = tu * r;
  const float vr = tv * r;
  s.tur += ur;
  s.turDu += ur * du;
  s.tvr += vr;
  s.tvrDu += vr * du;
  s.i += I;
  s.ii += I * I;
  s.it += I * t;
}

#if defined(__SSE2__)
// floor of four floats (SSE2 has only truncation), as integers and as floats
inline __m128 floor4(__m128 x, __m128i &xi)
{
  __m128i t = _mm_cvttps_epi32(x);
  const __m128 tf = _mm_cvtepi32_ps(t);
  const __m128 below = _mm_cmplt_ps(x, tf); // negative non-integers were truncated up
  t = _mm_add_epi32(t, _mm_castps_si128(below));
  xi = t;
  return _mm_sub_ps(tf, _mm_and_ps(below, _mm_set1_ps(1.0f)));
}

// the four Keys weights of four fractions, one vector per tap (lane = sample); the scalar formulas, same order
inline void cubicWeights4(__m128 t, __m128 w[4])
{
  const __m128 half = _mm_set1_ps(0.5f);
  const __m128 t2 = _mm_mul_ps(t, t);
  const __m128 t3 = _mm_mul_ps(t2, t);
  w[0] = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(-0.5f), t3), t2), _mm_mul_ps(half, t));
  w[1] =
      _mm_add_ps(_mm_sub_ps(_mm_mul_ps(_mm_set1_ps(1.5f), t3), _mm_mul_ps(_mm_set1_ps(2.5f), t2)), _mm_set1_ps(1.0f));
  w[2] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(-1.5f), t3), _mm_mul_ps(_mm_set1_ps(2.0f), t2)),
                    _mm_mul_ps(half, t));
  w[3] = _mm_sub_ps(_mm_mul_ps(half, t3), _mm_mul_ps(half, t2));
}

// horizontal sum of a vector
inline float sum4(__m128 x)
{
  const __m128 pairs = _mm_add_ps(x, _mm_movehl_ps(x, x));
  return _mm_cvtss_f32(_mm_add_ss(pairs, _mm_shuffle_ps(pairs, pairs, _MM_SHUFFLE(1, 1, 1, 1))));
}
#endif

//! Number of per-row moments of the reference patch (see referenceRowMoments()).
constexpr int kRowMoments = 19;

// the sums over one row of the reference patch that H0 is made of: (Tu², TuTv, Tv²)·(1, du, du²), (TuT, TvT, Tu,
// Tv)·(1, du), T², T, in that order; four samples at a time with SSE2, the rest one by one
void referenceRowMoments(const float *T, const float *Tu, const float *Tv, const float *du, int n,
                         float out[kRowMoments])
{
  int k = 0;
  for (int i = 0; i < kRowMoments; ++i) {
    out[i] = 0.0f;
  }
#if defined(__SSE2__)
  __m128 acc[kRowMoments];
  for (__m128 &a : acc) {
    a = _mm_setzero_ps();
  }
  for (; k + 4 <= n; k += 4) {
    const __m128 t = _mm_loadu_ps(T + k);
    const __m128 tu = _mm_loadu_ps(Tu + k);
    const __m128 tv = _mm_loadu_ps(Tv + k);
    const __m128 d = _mm_loadu_ps(du + k);
    const __m128 prods[5] = {_mm_mul_ps(tu, tu), _mm_mul_ps(tu, tv), _mm_mul_ps(tv, tv), _mm_mul_ps(tu, t),
                             _mm_mul_ps(tv, t)};
    for (int p = 0; p < 3; ++p) { // (1, du, du²)
      const __m128 pd = _mm_mul_ps(prods[p], d);
      acc[3 * p] = _mm_add_ps(acc[3 * p], prods[p]);
      acc[3 * p + 1] = _mm_add_ps(acc[3 * p + 1], pd);
      acc[3 * p + 2] = _mm_add_ps(acc[3 * p + 2], _mm_mul_ps(pd, d));
    }
    const __m128 lin[4] = {prods[3], prods[4], tu, tv};
    for (int p = 0; p < 4; ++p) { // (1, du)
      acc[9 + 2 * p] = _mm_add_ps(acc[9 + 2 * p], lin[p]);
      acc[10 + 2 * p] = _mm_add_ps(acc[10 + 2 * p], _mm_mul_ps(lin[p], d));
    }
    acc[17] = _mm_add_ps(acc[17], _mm_mul_ps(t, t));
    acc[18] = _mm_add_ps(acc[18], t);
  }
  for (int i = 0; i < kRowMoments; ++i) {
    out[i] = sum4(acc[i]);
  }
#endif
  for (; k < n; ++k) {
    const float t = T[k];
    const float tu = Tu[k];
    const float tv = Tv[k];
    const float d = du[k];
    const float prods[5] = {tu * tu, tu * tv, tv * tv, tu * t, tv * t};
    for (int p = 0; p < 3; ++p) {
      out[3 * p] += prods[p];
      out[3 * p + 1] += prods[p] * d;
      out[3 * p + 2] += prods[p] * d * d;
    }
    const float lin[4] = {prods[3], prods[4], tu, tv};
    for (int p = 0; p < 4; ++p) {
      out[9 + 2 * p] += lin[p];
      out[10 + 2 * p] += lin[p] * d;
    }
    out[17] += t * t;
    out[18] += t;
  }
}

#if defined(__SSE2__)
// apart so sampleRow() reads as sample-then-sum: the bicubic samples at four positions (lanes), relative to \p base
inline __m128 bicubic4(const float *base, std::ptrdiff_t step, __m128 u, __m128 v)
{
  __m128i ui;
  __m128i vi;
  const __m128 fu = _mm_sub_ps(u, floor4(u, ui));
  const __m128 fv = _mm_sub_ps(v, floor4(v, vi));
  __m128 wx[4];
  __m128 wy[4];
  cubicWeights4(fu, wx);
  cubicWeights4(fv, wy);
  alignas(16) int xs[4];
  alignas(16) int ys[4];
  alignas(16) float wys[4][4];
  _mm_store_si128(reinterpret_cast<__m128i *>(xs), ui);
  _mm_store_si128(reinterpret_cast<__m128i *>(ys), vi);
  for (int r = 0; r < 4; ++r) {
    _mm_store_ps(wys[r], wy[r]);
  }
  __m128 col[4]; // per sample: its four columns combined over the four rows
  for (int j = 0; j < 4; ++j) {
    const float *p = base + static_cast<std::ptrdiff_t>(ys[j]) * step + xs[j];
    __m128 c = _mm_mul_ps(_mm_loadu_ps(p), _mm_set1_ps(wys[0][j]));
    c = _mm_add_ps(c, _mm_mul_ps(_mm_loadu_ps(p + step), _mm_set1_ps(wys[1][j])));
    c = _mm_add_ps(c, _mm_mul_ps(_mm_loadu_ps(p + 2 * step), _mm_set1_ps(wys[2][j])));
    col[j] = _mm_add_ps(c, _mm_mul_ps(_mm_loadu_ps(p + 3 * step), _mm_set1_ps(wys[3][j])));
  }
  _MM_TRANSPOSE4_PS(col[0], col[1], col[2], col[3]); // now col[i] = tap i of the four samples
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(wx[0], col[0]), _mm_mul_ps(wx[1], col[1])),
                    _mm_add_ps(_mm_mul_ps(wx[2], col[2]), _mm_mul_ps(wx[3], col[3])));
}
#endif

// the samples k = 0…n−1 of one row at (u0 + k·au, v0 + k·av) relative to \p base: four at a time with SSE2
// (weights and sums across samples, taps per sample), the rest one by one
RowSums sampleRow(const float *base, std::ptrdiff_t step, float u0, float v0, float au, float av, int n, const float *T,
                  const float *Tu, const float *Tv, const float *du, float g, float b)
{
  RowSums s;
  int k = 0;
#if defined(__SSE2__)
  __m128 tur = _mm_setzero_ps();
  __m128 turDu = _mm_setzero_ps();
  __m128 tvr = _mm_setzero_ps();
  __m128 tvrDu = _mm_setzero_ps();
  __m128 si = _mm_setzero_ps();
  __m128 sii = _mm_setzero_ps();
  __m128 sit = _mm_setzero_ps();
  const __m128 gv = _mm_set1_ps(g);
  const __m128 bv = _mm_set1_ps(b);
  for (; k + 4 <= n; k += 4) {
    const __m128 kk = _mm_add_ps(_mm_set1_ps(static_cast<float>(k)), _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f));
    const __m128 u = _mm_add_ps(_mm_set1_ps(u0), _mm_mul_ps(kk, _mm_set1_ps(au)));
    const __m128 v = _mm_add_ps(_mm_set1_ps(v0), _mm_mul_ps(kk, _mm_set1_ps(av)));
    const __m128 I = bicubic4(base, step, u, v);
    const __m128 t = _mm_loadu_ps(T + k);
    const __m128 r = _mm_sub_ps(_mm_sub_ps(I, _mm_mul_ps(gv, t)), bv);
    const __m128 ur = _mm_mul_ps(_mm_loadu_ps(Tu + k), r);
    const __m128 vr = _mm_mul_ps(_mm_loadu_ps(Tv + k), r);
    const __m128 d = _mm_loadu_ps(du + k);
    tur = _mm_add_ps(tur, ur);
    turDu = _mm_add_ps(turDu, _mm_mul_ps(ur, d));
    tvr = _mm_add_ps(tvr, vr);
    tvrDu = _mm_add_ps(tvrDu, _mm_mul_ps(vr, d));
    si = _mm_add_ps(si, I);
    sii = _mm_add_ps(sii, _mm_mul_ps(I, I));
    sit = _mm_add_ps(sit, _mm_mul_ps(I, t));
  }
  s.tur = sum4(tur);
  s.turDu = sum4(turDu);
  s.tvr = sum4(tvr);
  s.tvrDu = sum4(tvrDu);
  s.i = sum4(si);
  s.ii = sum4(sii);
  s.it = sum4(sit);
#endif
  for (; k < n; ++k) {
    const float fk = static_cast<float>(k);
    addSample(s, bicubicAt(base, step, u0 + fk * au, v0 + fk * av), T[k], Tu[k], Tv[k], du[k], g, b);
  }
  return s;
}

// true when u ∈ [lo, hiU) and v ∈ [lo, hiV) (false for NaN)
inline bool inside(double u, double v, double lo, double hiU, double hiV)
{
  return u >= lo && u < hiU && v >= lo && v < hiV;
}

// wraps into (−π, π]
double wrapPi(double a)
{
  a = std::remainder(a, 2.0 * detail::kPi);
  return a <= -detail::kPi ? a + 2.0 * detail::kPi : a;
}

// the steps of PatchRefiner::refineWith(), below: one patch's layout, H0, the Gauss–Newton loop, the checks

using Matrix8 = Eigen::Matrix<double, 8, 8>;
using Vector8 = Eigen::Matrix<double, 8, 1>;
using Ldlt = Eigen::LDLT<Matrix8>;
using Corners = double[4][2]; //!< the offsets d of the patch's four corners

//! Where one patch lies: the reference pixels p = round(x_r) + k, k ∈ {−h…h}², at the offsets d = p − x_r.
struct PatchLayout
{
  int h = 0;          //!< half side, px
  int side = 0;       //!< 2h + 1
  double count = 0.0; //!< side², the samples
  long pu = 0;        //!< round(x_r.x), reference px
  long pv = 0;        //!< round(x_r.y)
  double ou = 0.0;    //!< pu − x_r.x, reference px
  double ov = 0.0;    //!< pv − x_r.y
};

//! The per-patch buffers of PatchRefiner::Scratch, row-major over the patch (du: one row).
struct PatchSamples
{
  float *T;  //!< reference samples
  float *Tu; //!< their derivatives along u
  float *Tv; //!< along v
  float *du; //!< the offsets du of one row
};

//! H0 = Σ J0 J0ᵀ (upper triangle), with Σ T and Σ T².
struct NormalSums
{
  double H[8][8] = {}; //!< upper triangle of H0
  double sT = 0.0;     //!< Σ T
  double sTT = 0.0;    //!< Σ T²
};

//! The Gauss–Newton iterate of one patch, and the correlation sums at its last linearisation.
struct Iterate
{
  cv::Point2d c;          //!< centre, current px
  cv::Matx22d A;          //!< local affine map
  double g = 1.0;         //!< gain
  double bias = 0.0;      //!< bias, grey levels
  double sI = 0.0;        //!< Σ I
  double sII = 0.0;       //!< Σ I²
  double sIT = 0.0;       //!< Σ I·T
  int it = 0;             //!< steps computed
  bool converged = false; //!< the last step was below convergencePx
};

// apart so refineWith() reads as its steps: the patch at round(x_r) and its du; false if T's taps leave the image
bool layOut(const cv::Point2d &xr, int h, const cv::Mat &reference, PatchLayout &l, float *du)
{
  // false too for a non-finite x_r; the five-tap derivatives need two more pixels on each side
  l.h = h;
  l.side = 2 * h + 1;
  l.count = static_cast<double>(l.side * l.side);
  if (!std::isfinite(xr.x) || !std::isfinite(xr.y)) {
    return false;
  }
  l.pu = std::lround(xr.x);
  l.pv = std::lround(xr.y);
  if (l.pu - h < 2 || l.pv - h < 2 || l.pu + h > reference.cols - 3 || l.pv + h > reference.rows - 3) {
    return false;
  }
  l.ou = static_cast<double>(l.pu) - xr.x;
  l.ov = static_cast<double>(l.pv) - xr.y;
  for (int ku = -h; ku <= h; ++ku) {
    du[ku + h] = static_cast<float>(ku + l.ou);
  }
  return true;
}

// apart so loadReference() reads as copy-then-sum: one row's moments \p m into H0, with the row's dv applied
void addRowMoments(const float m[kRowMoments], double dv, NormalSums &n)
{
  const float uu0 = m[0], uu1 = m[1], uu2 = m[2], uv0 = m[3], uv1 = m[4], uv2 = m[5], vv0 = m[6], vv1 = m[7],
              vv2 = m[8], ut0 = m[9], ut1 = m[10], vt0 = m[11], vt1 = m[12], u0 = m[13], u1 = m[14], v0 = m[15],
              v1 = m[16], tt = m[17], t0 = m[18];
  const double dv2 = dv * dv;
  double(&H)[8][8] = n.H;
  H[0][0] += uu0;
  H[0][1] += uv0;
  H[1][1] += vv0;
  H[0][2] += uu1;
  H[0][3] += dv * uu0;
  H[0][4] += uv1;
  H[0][5] += dv * uv0;
  H[1][2] += uv1;
  H[1][3] += dv * uv0;
  H[1][4] += vv1;
  H[1][5] += dv * vv0;
  H[2][2] += uu2;
  H[2][3] += dv * uu1;
  H[2][4] += uv2;
  H[2][5] += dv * uv1;
  H[3][3] += dv2 * uu0;
  H[3][4] += dv * uv1;
  H[3][5] += dv2 * uv0;
  H[4][4] += vv2;
  H[4][5] += dv * vv1;
  H[5][5] += dv2 * vv0;
  H[0][6] -= ut0;
  H[1][6] -= vt0;
  H[2][6] -= ut1;
  H[3][6] -= dv * ut0;
  H[4][6] -= vt1;
  H[5][6] -= dv * vt0;
  H[0][7] -= u0;
  H[1][7] -= v0;
  H[2][7] -= u1;
  H[3][7] -= dv * u0;
  H[4][7] -= v1;
  H[5][7] -= dv * v0;
  n.sTT += tt;
  n.sT += t0;
}

// apart so refineWith() reads as its steps: the patch's reference planes into s, and H0 summed from them by rows
void loadReference(const cv::Mat &reference, const PatchLayout &l, const PatchSamples &s, NormalSums &n)
{
  // dv is constant along a row, so each row sums products with 1, du, du² and the row's dv is applied to the sums
  const int h = l.h;
  const int side = l.side;
  for (int kv = -h; kv <= h; ++kv) {
    const float *px = reference.ptr<float>(static_cast<int>(l.pv) + kv) + 3 * (l.pu - h);
    const std::size_t base = static_cast<std::size_t>(kv + h) * static_cast<std::size_t>(side);
    for (int k = 0; k < side; ++k, px += 3) {
      s.T[base + static_cast<std::size_t>(k)] = px[0];
      s.Tu[base + static_cast<std::size_t>(k)] = px[1];
      s.Tv[base + static_cast<std::size_t>(k)] = px[2];
    }
    float m[kRowMoments];
    referenceRowMoments(s.T + base, s.Tu + base, s.Tv + base, s.du, side, m);
    addRowMoments(m, kv + l.ov, n);
  }
  n.H[6][6] = n.sTT;
  n.H[6][7] = n.sT;
  n.H[7][7] = l.count;
}

// apart so refineWith() reads as its steps: the flat-patch test's eigenvalue, of the structure tensor seen through A0
double translationLambdaMin(const cv::Matx22d &A0, const NormalSums &n, double count)
{
  // the smallest eigenvalue of the translation block of JᵀJ / N at the guess with unit gain: M S Mᵀ with M = A0⁻ᵀ
  const cv::Matx22d M = A0.inv().t();
  const cv::Matx22d S(n.H[0][0] / count, n.H[0][1] / count, n.H[0][1] / count, n.H[1][1] / count);
  const cv::Matx22d C = M * S * M.t();
  return 0.5 * (C(0, 0) + C(1, 1)) - std::sqrt(0.25 * (C(0, 0) - C(1, 1)) * (C(0, 0) - C(1, 1)) + C(0, 1) * C(0, 1));
}

// apart so refineWith() reads as its steps: H0 in full from its upper triangle, for the LDLᵀ factorisation
Matrix8 symmetric(const NormalSums &n)
{
  Matrix8 H0;
  for (int a = 0; a < 8; ++a) {
    for (int e = a; e < 8; ++e) {
      H0(a, e) = n.H[a][e];
      H0(e, a) = n.H[a][e];
    }
  }
  return H0;
}

// apart so gaussNewton() reads as its steps: whether every corner of the patch maps into [lo, hiU) × [lo, hiV) at x
bool cornersInside(const Iterate &x, const Corners &corners, double lo, double hiU, double hiV)
{
  for (const auto &d : corners) {
    if (!inside(x.c.x + x.A(0, 0) * d[0] + x.A(0, 1) * d[1], x.c.y + x.A(1, 0) * d[0] + x.A(1, 1) * d[1], lo, hiU,
                hiV)) {
      return false;
    }
  }
  return true;
}

// apart so gaussNewton() reads as its steps: e = Σ J0 r, r = I(c + A d) − g T − b, and the correlation sums, at x
void residualSums(const float *curData, std::ptrdiff_t curStep, const PatchLayout &l, const PatchSamples &s, Iterate &x,
                  double e[8])
{
  x.sI = 0.0;
  x.sII = 0.0;
  x.sIT = 0.0;
  const auto gf = static_cast<float>(x.g);
  const auto bf = static_cast<float>(x.bias);
  // sample positions relative to the integer pixel (ox, oy) near c, in float (|offset| < 4h px: 1e-5 px or better)
  const double ox = std::floor(x.c.x);
  const double oy = std::floor(x.c.y);
  const float *base = curData + (static_cast<std::ptrdiff_t>(oy) - 1) * curStep + (static_cast<std::ptrdiff_t>(ox) - 1);
  const int h = l.h;
  for (int kv = -h; kv <= h; ++kv) {
    const double dv = kv + l.ov;
    const std::size_t row = static_cast<std::size_t>(kv + h) * static_cast<std::size_t>(l.side);
    // the row's first sample, then steps of A's first column per sample
    const auto u0 = static_cast<float>(x.c.x - ox + x.A(0, 0) * (l.ou - h) + x.A(0, 1) * dv);
    const auto v0 = static_cast<float>(x.c.y - oy + x.A(1, 0) * (l.ou - h) + x.A(1, 1) * dv);
    const RowSums rs = sampleRow(base, curStep, u0, v0, static_cast<float>(x.A(0, 0)), static_cast<float>(x.A(1, 0)),
                                 l.side, s.T + row, s.Tu + row, s.Tv + row, s.du, gf, bf);
    e[0] += rs.tur;
    e[1] += rs.tvr;
    e[2] += rs.turDu;
    e[3] += dv * rs.tur;
    e[4] += rs.tvrDu;
    e[5] += dv * rs.tvr;
    x.sI += rs.i;
    x.sII += rs.ii;
    x.sIT += rs.it;
  }
}

// apart so gaussNewton() reads as its steps: moves x by δ0 in the current frame; returns the largest corner motion
double takeStep(const Vector8 &d0, const Corners &corners, Iterate &x)
{
  // the current-frame step maps δ0's translation and affine columns by A / g
  const cv::Matx22d Ag = x.A * (1.0 / x.g);
  const cv::Vec2d dc = Ag * cv::Vec2d(d0(0), d0(1));
  const cv::Vec2d dA0 = Ag * cv::Vec2d(d0(2), d0(4)); // column du: (A00, A10)
  const cv::Vec2d dA1 = Ag * cv::Vec2d(d0(3), d0(5)); // column dv: (A01, A11)
  x.c.x += dc[0];
  x.c.y += dc[1];
  x.A(0, 0) += dA0[0];
  x.A(1, 0) += dA0[1];
  x.A(0, 1) += dA1[0];
  x.A(1, 1) += dA1[1];
  x.g += d0(6);
  x.bias += d0(7);

  double step = 0.0;
  for (const auto &d : corners) {
    step = std::max(step, std::hypot(dc[0] + dA0[0] * d[0] + dA1[0] * d[1], dc[1] + dA0[1] * d[0] + dA1[1] * d[1]));
  }
  return step;
}

// apart so refineWith() reads as its steps: iterates x; false (out's status set) off the image or on a bad step
bool gaussNewton(const cv::Mat &current, const PatchLayout &l, const PatchSamples &s, const Ldlt &ldlt,
                 const NormalSums &n, const RefineOptions &o, const cv::Point2d &c0, Iterate &x, RefinedPatch &out)
{
  // the current image's valid region for the 4×4 bicubic taps (x − 1 … x + 2 with x = floor(u)), less a margin for
  // the float rounding of the sample positions (~1e-5 px), so that no tap can read past the buffer
  constexpr double kMargin = 1e-3;
  const double lo = 1.0 + kMargin;
  const double hiU = current.cols - 2.0 - kMargin;
  const double hiV = current.rows - 2.0 - kMargin;
  const int h = l.h;
  const Corners corners = {{l.ou - h, l.ov - h}, {l.ou + h, l.ov - h}, {l.ou - h, l.ov + h}, {l.ou + h, l.ov + h}};

  const auto *curData = current.ptr<float>(0);
  const auto curStep = static_cast<std::ptrdiff_t>(current.step1());
  while (x.it < o.maxIterations) {
    ++x.it;
    if (!cornersInside(x, corners, lo, hiU, hiV)) {
      out.c = x.c;
      out.A = x.A;
      out.iterations = x.it;
      out.status = RefineStatus::OutsideImage;
      return false;
    }
    double e[8] = {};
    residualSums(curData, curStep, l, s, x, e);
    // Σ T r and Σ r from the correlation sums
    e[6] = -(x.sIT - x.g * n.sTT - x.bias * n.sT);
    e[7] = -(x.sI - x.g * n.sT - x.bias * l.count);

    // reference-frame step δ0 = −H0⁻¹ e
    const Vector8 d0 = -ldlt.solve(Eigen::Map<const Vector8>(e));
    if (!d0.allFinite() || !(x.g != 0.0)) {
      out.status = RefineStatus::FlatPatch;
      out.iterations = x.it;
      return false;
    }
    if (takeStep(d0, corners, x) < o.convergencePx) {
      x.converged = true;
      break;
    }
    if (std::hypot(x.c.x - c0.x, x.c.y - c0.y) > 2.0 * o.maxShiftPx) {
      break; // diverging: no need to iterate further
    }
  }
  return true;
}

// apart so refineWith() reads as its steps: the predicted std of c along its worst direction, px
double positionSigmaPx(const Ldlt &ldlt, const Iterate &x, double varI, double zncc, double count)
{
  // residual variance σ_r² = var(I)(1 − ZNCC²)/(N − 8) (the part of I that g·T + b does not explain),
  // Cov(δ0) = σ_r² H0⁻¹, and c moves by A δ0_c / g
  const double residual = std::max(0.0, varI * (1.0 - zncc * zncc)) / (count - 8.0);
  const Vector8 cu = ldlt.solve(Vector8::Unit(0));
  const Vector8 cv = ldlt.solve(Vector8::Unit(1));
  const cv::Matx22d Ci(cu(0), cv(0), cu(1), cv(1));
  const cv::Matx22d C = x.A * Ci * x.A.t() * (residual / (x.g * x.g));
  const double lambdaMax =
      0.5 * (C(0, 0) + C(1, 1)) + std::sqrt(0.25 * (C(0, 0) - C(1, 1)) * (C(0, 0) - C(1, 1)) + C(0, 1) * C(0, 1));
  return std::sqrt(std::max(0.0, lambdaMax));
}

// apart so refineWith() reads as its steps: the acceptance checks after the loop, in the order the class documents
RefineStatus verdict(const RefineOptions &o, const cv::Point2d &c0, double det0, const Iterate &x,
                     const RefinedPatch &out)
{
  const double det = x.A(0, 0) * x.A(1, 1) - x.A(0, 1) * x.A(1, 0);
  if (std::hypot(x.c.x - c0.x, x.c.y - c0.y) > o.maxShiftPx) {
    return RefineStatus::ShiftTooLarge;
  }
  if (!x.converged) {
    return RefineStatus::NoConvergence;
  }
  if (!(det > 0.0) || std::abs(std::sqrt(det / det0) - 1.0) > o.maxScaleChange) {
    return RefineStatus::ScaleChangeTooLarge;
  }
  if (!(out.zncc >= o.minCorrelation)) {
    return RefineStatus::LowCorrelation; // before the gain: g has the sign of the correlation
  }
  if (!(x.g > 0.0)) {
    return RefineStatus::NonPositiveGain;
  }
  if (!(out.positionSigmaPx <= o.maxPositionSigmaPx)) {
    return RefineStatus::Uncertain;
  }
  return RefineStatus::Refined;
}

} // namespace

// names for logs
std::string toString(RefineStatus status) { return nameOf(status); }

// c0 = H(x_r); A0 = ∂H/∂x at x_r (quotient rule on the projective division)
PatchGuess guessFromHomography(const cv::Matx33d &H, const cv::Point2d &xr)
{
  const double w = H(2, 0) * xr.x + H(2, 1) * xr.y + H(2, 2);
  const double u = (H(0, 0) * xr.x + H(0, 1) * xr.y + H(0, 2)) / w;
  const double v = (H(1, 0) * xr.x + H(1, 1) * xr.y + H(1, 2)) / w;
  PatchGuess g;
  g.c = cv::Point2d(u, v);
  g.A = cv::Matx22d(H(0, 0) - u * H(2, 0), H(0, 1) - u * H(2, 1), H(1, 0) - v * H(2, 0), H(1, 1) - v * H(2, 1)) *
        (1.0 / w);
  return g;
}

// c0 = current position, A0 = s R(θ) from the sizes and the OpenCV angles (degrees, atan2(dv, du), v down)
PatchGuess guessFromKeypoints(const cv::KeyPoint &reference, const cv::KeyPoint &current)
{
  const double s = static_cast<double>(current.size) / static_cast<double>(reference.size);
  const double theta = detail::radians(static_cast<double>(current.angle) - static_cast<double>(reference.angle));
  const double cs = s * std::cos(theta);
  const double sn = s * std::sin(theta);
  PatchGuess g;
  g.c = cv::Point2d(current.pt.x, current.pt.y);
  g.A = cv::Matx22d(cs, -sn, sn, cs);
  return g;
}

// normalised position, scale through det A, angle through the rotation of the closest similarity
SiftPoint refinedSiftPoint(const RefinedPatch &patch, const SiftPoint &desired, const vpCameraParameters &cam)
{
  SiftPoint p;
  vpPixelMeterConversion::convertPoint(cam, patch.c.x, patch.c.y, p.x, p.y);
  const cv::Matx22d &A = patch.A;
  const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  p.scale = desired.scale * std::sqrt(det);
  // A in normalised axes: x = (u − u0)/px, y = (v − v0)/py, so A' = diag(1/px, 1/py) A diag(px, py)
  const double ratio = cam.get_py() / cam.get_px();
  const double a01 = A(0, 1) * ratio;
  const double a10 = A(1, 0) / ratio;
  p.angle = wrapPi(desired.angle + std::atan2(a10 - a01, A(0, 0) + A(1, 1)));
  return p;
}

// validates and sizes the per-patch scratch once
PatchRefiner::PatchRefiner(const RefineOptions &options, int coarseLevels)
  : m_options(options), m_coarseLevels(coarseLevels)
{
  validate(options);
  if (coarseLevels < 0 || coarseLevels > 4) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PatchRefiner: coarseLevels must be in [0, 4], got " + std::to_string(coarseLevels));
  }
  m_scratch.resize(1);
  sizeScratch(m_scratch[0]);
}

// one entry per patch sample and one offset per patch column
void PatchRefiner::sizeScratch(Scratch &scratch) const
{
  const int side = 2 * m_options.halfSizePx + 1;
  const auto n = static_cast<std::size_t>(side * side);
  for (std::vector<float> *v : {&scratch.T, &scratch.Tu, &scratch.Tv}) {
    v->resize(n);
  }
  scratch.du.resize(static_cast<std::size_t>(side));
}

namespace
{

// T and its five-tap derivatives, interleaved, of one float image into \p planes (CV_32FC3)
void makePlanes(const cv::Mat &source, cv::Mat &planes)
{
  const int rows = source.rows;
  const int cols = source.cols;
  planes.create(rows, cols, CV_32FC3);
  planes.setTo(cv::Scalar::all(0.0));
  for (int y = 0; y < rows; ++y) {
    const float *src = source.ptr<float>(y);
    float *dst = planes.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      dst[3 * x] = src[x];
    }
    if (y < 2 || y >= rows - 2) {
      continue;
    }
    const float *m1 = source.ptr<float>(y - 1);
    const float *m2 = source.ptr<float>(y - 2);
    const float *p1 = source.ptr<float>(y + 1);
    const float *p2 = source.ptr<float>(y + 2);
    for (int x = 2; x < cols - 2; ++x) {
      dst[3 * x + 1] = (8.0f * (src[x + 1] - src[x - 1]) - (src[x + 2] - src[x - 2])) * (1.0f / 12.0f);
      dst[3 * x + 2] = (8.0f * (p1[x] - m1[x]) - (p2[x] - m2[x])) * (1.0f / 12.0f);
    }
  }
}

// an image too small to halve again keeps a patch and its taps inside (2h + 1 + 4 px, with room to move)
bool halvable(const cv::Mat &image, int halfSizePx)
{
  const int needed = 2 * (2 * halfSizePx + 1 + 8);
  return image.cols >= needed && image.rows >= needed;
}

} // namespace

// T and its five-tap derivatives, interleaved, once per reference and level (cv::pyrDown: x_k = x_0 / 2^k)
void PatchRefiner::setReference(const cv::Mat &gray)
{
  if (gray.empty() || (gray.type() != CV_32FC1 && gray.type() != CV_8UC1)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PatchRefiner::setReference: the reference must be a non-empty CV_8UC1 or CV_32FC1 image");
  }
  gray.convertTo(m_referenceFloat, CV_32F);
  m_reference.resize(1);
  makePlanes(m_referenceFloat, m_reference[0]);
  const int levels = m_options.scaleLevels + m_coarseLevels;
  for (int level = 1; level <= levels && halvable(m_referenceFloat, m_options.halfSizePx); ++level) {
    cv::pyrDown(m_referenceFloat, m_referenceNext);
    cv::swap(m_referenceFloat, m_referenceNext);
    m_reference.emplace_back();
    makePlanes(m_referenceFloat, m_reference.back());
  }
  m_referenceFloat.release();
  m_referenceNext.release();
}

// 8-bit to float once per frame, into the reused buffer; the coarser levels are made when a patch needs them
void PatchRefiner::setCurrent(const cv::Mat &gray8)
{
  if (gray8.empty() || gray8.type() != CV_8UC1) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PatchRefiner::setCurrent: the current image must be a non-empty CV_8UC1 image");
  }
  if (m_current.empty()) {
    m_current.resize(1);
  }
  gray8.convertTo(m_current[0], CV_32F);
  m_currentLevels = 1;
}

// the levels up to \p level, each a pyrDown of the one before (reusing the buffers of earlier frames)
void PatchRefiner::ensureCurrentLevel(int level)
{
  while (m_currentLevels <= level &&
         halvable(m_current[static_cast<std::size_t>(m_currentLevels - 1)], m_options.halfSizePx)) {
    if (m_current.size() <= static_cast<std::size_t>(m_currentLevels)) {
      m_current.emplace_back();
    }
    cv::pyrDown(m_current[static_cast<std::size_t>(m_currentLevels - 1)],
                m_current[static_cast<std::size_t>(m_currentLevels)]);
    ++m_currentLevels;
  }
}

namespace
{
const cv::Mat kNoImage; // the planes and the current image before they are set
} // namespace

const cv::Mat &PatchRefiner::referencePlanes() const { return m_reference.empty() ? kNoImage : m_reference[0]; }

const cv::Mat &PatchRefiner::currentImage() const { return m_currentLevels == 0 ? kNoImage : m_current[0]; }

// the reference round(−log2 s) levels up when the current image shows the patch smaller, clamped to the levels there
// are; an enlarged patch stays on the full-size current image (the class says why)
std::pair<int, int> PatchRefiner::levelsFor(const cv::Matx22d &A) const
{
  const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  if (!(det > 0.0) || !std::isfinite(det) || m_options.scaleLevels == 0) {
    return {0, 0};
  }
  const double octaves = 0.5 * std::log2(det); // log2 s, s = sqrt(det A)
  if (octaves >= 0.0) {
    return {0, 0};
  }
  const int k = static_cast<int>(std::lround(std::min(-octaves, 8.0)));
  return {std::min({k, m_options.scaleLevels, static_cast<int>(m_reference.size()) - 1}), 0};
}

// each level up to level \p coarser at least and by \p coarser at most: a patch the scale already moved up is not
// taken to a level so small that the patch covers most of it (an 80×60 level of 640×480 gave wrong fits)
std::pair<int, int> PatchRefiner::levelsFor(const cv::Matx22d &A, int coarser) const
{
  const auto [l, m] = levelsFor(A);
  const int references = static_cast<int>(m_reference.size()) - 1;
  return {std::min({l + coarser, std::max(l, coarser), references}), std::min(m + coarser, std::max(m, coarser))};
}

// both images must be set before any patch is aligned
void PatchRefiner::requireImages() const
{
  if (m_reference.empty() || m_currentLevels == 0) {
    throw Exception(Exception::Code::NotInitialized,
                    "PatchRefiner::refine: call setReference() and setCurrent() first");
  }
}

bool PatchRefiner::refine(const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out)
{
  requireImages();
  ensureCurrentLevel(levelsFor(guess.A).second);
  return refineWith(m_scratch[0], xr, guess, out, 0, m_options);
}

// contiguous stripes of patches, one scratch each, so a stripe never shares buffers whichever thread runs it; a
// patch's result does not depend on its stripe, hence on the thread count
void PatchRefiner::refineAll(const std::vector<cv::Point2d> &xr, const std::vector<PatchGuess> &guesses,
                             std::vector<RefinedPatch> &out)
{
  refineAll(xr, guesses, out, 0, m_options);
}

// as the plain refineAll(), on levels \p coarser up and with \p options
void PatchRefiner::refineAll(const std::vector<cv::Point2d> &xr, const std::vector<PatchGuess> &guesses,
                             std::vector<RefinedPatch> &out, int coarser, const RefineOptions &options)
{
  if (coarser < 0 || coarser > m_coarseLevels) {
    throw Exception(Exception::Code::InvalidArgument, "PatchRefiner::refineAll: coarser must be in [0, " +
                                                          std::to_string(m_coarseLevels) + "], got " +
                                                          std::to_string(coarser));
  }
  if (&options != &m_options) {
    validate(options);
  }
  if (xr.size() != guesses.size()) {
    throw Exception(Exception::Code::InvalidArgument, "PatchRefiner::refineAll: " + std::to_string(xr.size()) +
                                                          " positions but " + std::to_string(guesses.size()) +
                                                          " guesses");
  }
  requireImages();
  const std::size_t count = xr.size();
  int deepest = 0;
  for (const PatchGuess &guess : guesses) {
    deepest = std::max(deepest, levelsFor(guess.A, coarser).second);
  }
  ensureCurrentLevel(deepest); // before the threads, which only read the levels
  out.resize(count);
  const std::size_t byWork = std::max<std::size_t>(1, count / kMinPatchesPerStripe);
  const std::size_t stripes = std::min(byWork, static_cast<std::size_t>(std::max(1, cv::getNumThreads())));
  while (m_scratch.size() < stripes) {
    m_scratch.emplace_back();
    sizeScratch(m_scratch.back());
  }
  const auto runStripe = [&](const cv::Range &range) {
    for (int stripe = range.start; stripe < range.end; ++stripe) {
      const auto s = static_cast<std::size_t>(stripe);
      for (std::size_t k = s * count / stripes; k < (s + 1) * count / stripes; ++k) {
        refineWith(m_scratch[s], xr[k], guesses[k], out[k], coarser, options);
      }
    }
  };
  if (stripes == 1) {
    runStripe(cv::Range(0, 1));
  }
  else {
    cv::parallel_for_(cv::Range(0, static_cast<int>(stripes)), runStripe, static_cast<double>(stripes));
  }
}

// the levels chosen from the guess; the options' pixel thresholds and the results converted between them
bool PatchRefiner::refineWith(Scratch &scratch, const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out,
                              int coarser, const RefineOptions &options) const
{
  auto [l, m] = levelsFor(guess.A, coarser);
  m = std::min(m, m_currentLevels - 1);
  if (l == 0 && m == 0) {
    return refineAt(scratch, m_reference[0], m_current[0], options, xr, guess, out);
  }
  // a level-k pixel x_k is the full-size x_0 = 2^k x_k (pyrDown's kernel is centred on the even pixels)
  const double refScale = std::ldexp(1.0, l); // full-size reference px per level-l px
  const double curScale = std::ldexp(1.0, m); // full-size current px per level-m px
  RefineOptions o = options;
  o.convergencePx /= curScale;
  o.maxShiftPx /= curScale;
  o.maxPositionSigmaPx /= curScale;
  o.minGradient *= curScale; // grey levels per level-m px for the same grey levels per full-size px
  const PatchGuess atLevels{guess.c * (1.0 / curScale), guess.A * (refScale / curScale)};
  const bool ok = refineAt(scratch, m_reference[static_cast<std::size_t>(l)], m_current[static_cast<std::size_t>(m)], o,
                           xr * (1.0 / refScale), atLevels, out);
  out.c *= curScale;
  out.A = out.A * (curScale / refScale);
  out.positionSigmaPx *= curScale;
  out.referenceLevel = l;
  out.currentLevel = m;
  return ok;
}

// Gauss–Newton with the Jacobian predicted from the reference (see the class), then the acceptance checks
bool PatchRefiner::refineAt(Scratch &scratch, const cv::Mat &reference, const cv::Mat &current, const RefineOptions &o,
                            const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out)
{
  out = RefinedPatch();
  out.c = guess.c;
  out.A = guess.A;
  const cv::Matx22d &A0 = guess.A;
  const double det0 = A0(0, 0) * A0(1, 1) - A0(0, 1) * A0(1, 0);
  if (!std::isfinite(guess.c.x) || !std::isfinite(guess.c.y) || !std::isfinite(A0(0, 0)) || !std::isfinite(A0(0, 1)) ||
      !std::isfinite(A0(1, 0)) || !std::isfinite(A0(1, 1)) || !(det0 > 0.0)) {
    out.status = RefineStatus::BadGuess;
    return false;
  }

  // the reference pixels p = round(x_r) + k, k ∈ {−h…h}², read without interpolation (their five-tap derivatives
  // need two more pixels on each side), at the offsets d = p − x_r (|d| ≤ h + 0.5 per axis)
  PatchLayout layout;
  if (!layOut(xr, o.halfSizePx, reference, layout, scratch.du.data())) {
    out.status = RefineStatus::OutsideImage;
    return false;
  }
  const PatchSamples samples{scratch.T.data(), scratch.Tu.data(), scratch.Tv.data(), scratch.du.data()};

  // H0 = Σ J0 J0ᵀ with J0 = [Tu, Tv, Tu·du, Tu·dv, Tv·du, Tv·dv, −T, −1], once per patch
  NormalSums sums;
  loadReference(reference, layout, samples, sums);
  const double count = layout.count;
  const double varT = sums.sTT - sums.sT * sums.sT / count;
  // flat patch: the translation block of JᵀJ / N; std(T) < 0.5 grey level also makes g and b inseparable
  if (!(translationLambdaMin(A0, sums, count) >= o.minGradient * o.minGradient) || !(varT > 0.25 * count)) {
    out.status = RefineStatus::FlatPatch;
    return false;
  }
  const Ldlt ldlt(symmetric(sums));
  const Vector8 D = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(D.minCoeff() > 1e-12 * D.maxCoeff())) {
    out.status = RefineStatus::FlatPatch;
    return false;
  }

  Iterate x;
  x.c = guess.c;
  x.A = A0;
  if (!gaussNewton(current, layout, samples, ldlt, sums, o, guess.c, x, out)) {
    return false;
  }
  out.c = x.c;
  out.A = x.A;
  out.gain = x.g;
  out.bias = x.bias;
  out.iterations = x.it;
  const double varI = x.sII - x.sI * x.sI / count;
  out.zncc = varI > 0.0 ? (x.sIT - x.sI * sums.sT / count) / std::sqrt(varI * varT) : 0.0;
  out.positionSigmaPx = positionSigmaPx(ldlt, x, varI, out.zncc, count);
  out.status = verdict(o, guess.c, det0, x, out);
  return out.status == RefineStatus::Refined;
}

} // namespace siftvs::perception
