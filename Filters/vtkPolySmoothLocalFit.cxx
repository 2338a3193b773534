#include "vtkPolySmoothLocalFit.h"

#include "vtkPolySmoothNormals.h"

// vtk_eigen.h is not in every VTK install; the project links Eigen3 directly.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace polysmooth
{

namespace
{
void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Normal equations from moments. With (s, t) = (u, v) / radius, (A^T A)(a, b) =
// sum s^(pa+pb) t^(qa+qb) depends only on the summed exponents: the moments of order <= 2M
// (28 sums for a cubic instead of 55) give the normal equations of every order up to M, so
// a fit that falls back to a lower order reuses them.
struct Moments
{
  int Order = 0; // the highest fit order these sums serve; 0: none
  int NumberOfPoints = 0;
  double Radius = 1.0;
  double ST[NumberOfCoefficients(2 * MaximumOrder)]; // sum s^p t^q,   p + q <= 2 Order
  double HST[MaximumCoefficients];                   // sum h s^p t^q, p + q <= Order
  double HH;                                         // sum h^2
};

// SIMD across points: lane l of every sum adds the points k = l, l + 4, l + 8, ... in order, and
// the four lanes are added last as (l0 + l1) + (l2 + l3); the same operations in every clone and
// at every thread count. Points past the end enter as s = t = h = 0, which adds nothing to any
// sum but the count s^0 t^0, and that one is the exact number of points.
constexpr int Lanes = 4;
#if defined(__GNUC__)
typedef double Pack __attribute__((vector_size(Lanes * sizeof(double))));
#else
struct Pack
{
  double V[Lanes] = {};
  double& operator[](int l) { return this->V[l]; }
  double operator[](int l) const { return this->V[l]; }
  Pack operator*(const Pack& o) const
  {
    Pack r;
    for (int l = 0; l < Lanes; ++l)
    {
      r.V[l] = this->V[l] * o.V[l];
    }
    return r;
  }
  Pack operator+(const Pack& o) const
  {
    Pack r;
    for (int l = 0; l < Lanes; ++l)
    {
      r.V[l] = this->V[l] + o.V[l];
    }
    return r;
  }
  Pack operator-(const Pack& o) const
  {
    Pack r;
    for (int l = 0; l < Lanes; ++l)
    {
      r.V[l] = this->V[l] - o.V[l];
    }
    return r;
  }
  Pack operator/(const Pack& o) const
  {
    Pack r;
    for (int l = 0; l < Lanes; ++l)
    {
      r.V[l] = this->V[l] / o.V[l];
    }
    return r;
  }
  Pack& operator+=(const Pack& o)
  {
    for (int l = 0; l < Lanes; ++l)
    {
      this->V[l] += o.V[l];
    }
    return *this;
  }
};
#endif

// Packs filled through references: returned by value, a 32-byte vector would change the ABI of
// the baseline clone.
inline void Set(Pack& p, double x0, double x1, double x2, double x3)
{
#if defined(__GNUC__)
  p = Pack{ x0, x1, x2, x3 };
#else
  p[0] = x0;
  p[1] = x1;
  p[2] = x2;
  p[3] = x3;
#endif
}

inline void Splat(Pack& p, double x)
{
  Set(p, x, x, x, x);
}

// The coordinates of four points as three packs (all x, all y, all z): the (x, y) of each
// point in one 16-byte load and two interleaves, rather than eight loads into lanes.
inline void Gather(const double* const x[Lanes], Pack out[3])
{
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
  typedef double Pair __attribute__((vector_size(2 * sizeof(double))));
  Pair xy[Lanes];
  for (int l = 0; l < Lanes; ++l)
  {
    std::memcpy(&xy[l], x[l], sizeof(Pair));
  }
  const Pack even = __builtin_shufflevector(xy[0], xy[2], 0, 1, 2, 3); // x0 y0 x2 y2
  const Pack odd = __builtin_shufflevector(xy[1], xy[3], 0, 1, 2, 3);  // x1 y1 x3 y3
  out[0] = __builtin_shufflevector(even, odd, 0, 4, 2, 6);
  out[1] = __builtin_shufflevector(even, odd, 1, 5, 3, 7);
  Set(out[2], x[0][2], x[1][2], x[2][2], x[3][2]);
#else
  for (int c = 0; c < 3; ++c)
  {
    Set(out[c], x[0][c], x[1][c], x[2][c], x[3][c]);
  }
#endif
}

inline double LaneSum(const Pack& p)
{
  return (p[0] + p[1]) + (p[2] + p[3]);
}

// Lane by lane: the larger of a and b (a when either is NaN), as std::max(a, b).
inline void MaxInto(Pack& a, const Pack& b)
{
#if defined(__GNUC__)
  a = a < b ? b : a;
#else
  for (int l = 0; l < Lanes; ++l)
  {
    a[l] = std::max(a[l], b[l]);
  }
#endif
}

// The erosion test of four neighbours with normals (nx, ny, nz) making cosines c with the
// median normal, of which the first @p valid are real: 1.0 in the lanes of the kept ones, 0.0
// in the others. Eroded: the angle to the median normal strictly greater than the threshold
// (when eroding), or an undefined normal (likewise), or a back-facing neighbour (always: it
// cannot lie on a height field over the tangent plane).
inline void KeepFactors(const Pack n[3], const Pack& c, double cosine, bool erode, int valid,
  Pack& keep)
{
#if defined(__GNUC__)
  typedef long long Mask __attribute__((vector_size(Lanes * sizeof(long long))));
  const Pack zero = { 0.0, 0.0, 0.0, 0.0 };
  const Pack one = { 1.0, 1.0, 1.0, 1.0 };
  const Pack threshold = { cosine, cosine, cosine, cosine };
  const Mask lane = { 0, 1, 2, 3 };
  const Mask eroding = { -erode, -erode, -erode, -erode };
  const Mask defined = (n[0] != zero) | (n[1] != zero) | (n[2] != zero);
  const Mask eroded = (lane >= valid) | (eroding & (~defined | (c < threshold))) | (c < zero);
  keep = (Pack)(~eroded & (Mask)one);
#else
  for (int l = 0; l < Lanes; ++l)
  {
    const bool defined = n[0][l] != 0.0 || n[1][l] != 0.0 || n[2][l] != 0.0;
    const bool eroded =
      l >= valid || (erode && (!defined || c[l] < cosine)) || c[l] < 0.0;
    keep[l] = eroded ? 0.0 : 1.0;
  }
#endif
}

// Inlined into the multiversioned callers, so that each clone has its own copy.
#if defined(__GNUC__)
#define POLYSMOOTH_INLINE inline __attribute__((always_inline))
#else
#define POLYSMOOTH_INLINE inline
#endif

// Loops to unroll fully: rolled, GCC vectorises pieces of them through memory (and stalls on
// store forwarding) or keeps run-time index arithmetic.
#if defined(__GNUC__) && !defined(__clang__)
#define POLYSMOOTH_UNROLL _Pragma("GCC unroll 32")
#else
#define POLYSMOOTH_UNROLL
#endif

// The sums of order <= 2M, four points at a time, indexed as the coefficients (CoefficientIndex).
template <int M>
struct MomentLanes
{
  static constexpr int Powers = 2 * M + 1; // s^0 .. s^2M
  Pack ST[NumberOfCoefficients(2 * M)];    // entry 0, the count, unused
  Pack HST[NumberOfCoefficients(M)];
  Pack HH;

  MomentLanes()
  {
    for (Pack& p : this->ST)
    {
      Splat(p, 0.0);
    }
    for (Pack& p : this->HST)
    {
      Splat(p, 0.0);
    }
    Splat(this->HH, 0.0);
  }

  void Add(const Pack& s, const Pack& t, const Pack& h)
  {
    // Each power the product of the last by s (or t), as a plain loop computes them.
    Pack sp[Powers], tp[Powers];
    sp[1] = s;
    tp[1] = t;
    POLYSMOOTH_UNROLL
    for (int e = 2; e < Powers; ++e)
    {
      sp[e] = sp[e - 1] * s;
      tp[e] = tp[e - 1] * t;
    }
    POLYSMOOTH_UNROLL
    for (int p = 0; p < Powers; ++p)
    {
      POLYSMOOTH_UNROLL
      for (int q = (p == 0 ? 1 : 0); p + q < Powers; ++q)
      {
        this->ST[CoefficientIndex(p, q)] += p == 0 ? tp[q] : (q == 0 ? sp[p] : sp[p] * tp[q]);
      }
    }
    POLYSMOOTH_UNROLL
    for (int p = 0; p <= M; ++p)
    {
      const Pack hs = p == 0 ? h : h * sp[p];
      POLYSMOOTH_UNROLL
      for (int q = 0; p + q <= M; ++q)
      {
        this->HST[CoefficientIndex(p, q)] += q == 0 ? hs : hs * tp[q];
      }
    }
    this->HH += h * h;
  }

  void Store(int count, Moments& out) const
  {
    out.ST[0] = count;
    for (int k = 1; k < NumberOfCoefficients(2 * M); ++k)
    {
      out.ST[k] = LaneSum(this->ST[k]);
    }
    for (int k = 0; k < NumberOfCoefficients(M); ++k)
    {
      out.HST[k] = LaneSum(this->HST[k]);
    }
    out.HH = LaneSum(this->HH);
  }
};

// Moments up to order 2M of the n points (u[k Stride], v[k Stride], h[k Stride]), counted as
// @p count points (points at the origin may be left out of the arrays: they add to the count
// only).
template <int M, int Stride>
POLYSMOOTH_MULTIVERSION void AccumulateMoments(const double* u, const double* v, const double* h,
  int n, int count, double radius, Moments& out)
{
  MomentLanes<M> lanes;
  Pack inverse;
  Splat(inverse, 1.0 / radius);
  auto at = [](const double* x, int k) { return x + k * Stride; };
  int k = 0;
  for (; k + Lanes <= n; k += Lanes)
  {
    Pack s, t, w;
    Set(s, *at(u, k), *at(u, k + 1), *at(u, k + 2), *at(u, k + 3));
    Set(t, *at(v, k), *at(v, k + 1), *at(v, k + 2), *at(v, k + 3));
    Set(w, *at(h, k), *at(h, k + 1), *at(h, k + 2), *at(h, k + 3));
    lanes.Add(s * inverse, t * inverse, w);
  }
  if (k < n)
  {
    double tail[3][Lanes] = {};
    for (int l = 0; k + l < n; ++l)
    {
      tail[0][l] = *at(u, k + l);
      tail[1][l] = *at(v, k + l);
      tail[2][l] = *at(h, k + l);
    }
    Pack s, t, w;
    Set(s, tail[0][0], tail[0][1], tail[0][2], tail[0][3]);
    Set(t, tail[1][0], tail[1][1], tail[1][2], tail[1][3]);
    Set(w, tail[2][0], tail[2][1], tail[2][2], tail[2][3]);
    lanes.Add(s * inverse, t * inverse, w);
  }
  lanes.Store(count, out);
  out.Order = M;
  out.NumberOfPoints = count;
  out.Radius = radius;
}

// Radius > 0 and finite, order 1..6, count >= NumberOfCoefficients(order).
template <int Stride>
void ComputeMoments(int order, const double* u, const double* v, const double* h, int n,
  int count, double radius, Moments& out)
{
  switch (order)
  {
    case 1:
      AccumulateMoments<1, Stride>(u, v, h, n, count, radius, out);
      break;
    case 2:
      AccumulateMoments<2, Stride>(u, v, h, n, count, radius, out);
      break;
    case 3:
      AccumulateMoments<3, Stride>(u, v, h, n, count, radius, out);
      break;
    case 4:
      AccumulateMoments<4, Stride>(u, v, h, n, count, radius, out);
      break;
    case 5:
      AccumulateMoments<5, Stride>(u, v, h, n, count, radius, out);
      break;
    default:
      AccumulateMoments<6, Stride>(u, v, h, n, count, radius, out);
      break;
  }
}

// The steps of the solve with the LDL^T factors that FixedLDLT writes out itself (more than 8
// unknowns), once for one system (T = double) and for four side by side (T = Pack, one system
// a lane): the same operations in the same order, a branch of the scalar code a select per
// lane, so that a lane's results are the scalar code's to the last bit. m(i, j) is entry (i, j)
// of the factors: L below the diagonal, D on it.
POLYSMOOTH_INLINE void Constant(double& x, double value)
{
  x = value;
}

POLYSMOOTH_INLINE void Constant(Pack& x, double value)
{
  Splat(x, value);
}

// x = value where test is not zero (Eigen skips a column of the lower solve whose x is zero).
POLYSMOOTH_INLINE void AssignIfNonZero(const double& test, const double& value, double& x)
{
  if (test != 0.0)
  {
    x = value;
  }
}

POLYSMOOTH_INLINE void AssignIfNonZero(const Pack& test, const Pack& value, Pack& x)
{
#if defined(__GNUC__)
  const Pack zero = { 0.0, 0.0, 0.0, 0.0 };
  x = test != zero ? value : x;
#else
  for (int l = 0; l < Lanes; ++l)
  {
    x[l] = test[l] != 0.0 ? value[l] : x[l];
  }
#endif
}

// x = D^+ x for one pivot d: pivots down to the smallest normal number are inverted, smaller
// ones (and NaN) give zero.
POLYSMOOTH_INLINE void ApplyPseudoInversePivot(const double& d, double& x)
{
  if (std::abs(d) > std::numeric_limits<double>::min())
  {
    x /= d;
  }
  else
  {
    x = 0.0;
  }
}

POLYSMOOTH_INLINE void ApplyPseudoInversePivot(const Pack& d, Pack& x)
{
#if defined(__GNUC__)
  const Pack zero = { 0.0, 0.0, 0.0, 0.0 };
  Pack tiny;
  Splat(tiny, std::numeric_limits<double>::min());
  const Pack magnitude = d < zero ? zero - d : d;
  const Pack quotient = x / d;
  x = magnitude > tiny ? quotient : zero;
#else
  for (int l = 0; l < Lanes; ++l)
  {
    ApplyPseudoInversePivot(d[l], x[l]);
  }
#endif
}

// Eigen's vectorised sum of a run-time sized expression with two-lane packets: two packet
// accumulators over groups of four, a last pair, the lanes added, an odd element last.
template <typename T>
POLYSMOOTH_INLINE void PacketSum(const T* e, int size, T& sum)
{
  const int pairs = (size / 2) * 2;
  const int quads = (size / 4) * 4;
  if (pairs == 0)
  {
    sum = e[0];
    return;
  }
  T p00 = e[0], p01 = e[1];
  if (pairs > 2)
  {
    T p10 = e[2], p11 = e[3];
    POLYSMOOTH_UNROLL
    for (int i = 4; i < quads; i += 4)
    {
      p00 += e[i];
      p01 += e[i + 1];
      p10 += e[i + 2];
      p11 += e[i + 3];
    }
    p00 += p10;
    p01 += p11;
    if (pairs > quads)
    {
      p00 += e[quads];
      p01 += e[quads + 1];
    }
  }
  sum = p00 + p01;
  for (int i = pairs; i < size; ++i)
  {
    sum += e[i];
  }
}

constexpr int TriangularPanel = 8; // Eigen's EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH

// x = L^-1 x, by panels from the top, as Eigen's column-major unit-lower solve.
template <int K, typename T, typename Factors>
POLYSMOOTH_INLINE void SolveUnitLower(Factors&& m, T* x)
{
  T minusOne;
  Constant(minusOne, -1.0);
  POLYSMOOTH_UNROLL
  for (int begin = 0; begin < K; begin += TriangularPanel)
  {
    const int end = std::min(K, begin + TriangularPanel);
    POLYSMOOTH_UNROLL
    for (int i = begin; i < end; ++i)
    {
      POLYSMOOTH_UNROLL
      for (int j = i + 1; j < end; ++j)
      {
        AssignIfNonZero(x[i], x[j] - x[i] * m(j, i), x[j]);
      }
    }
    POLYSMOOTH_UNROLL
    for (int j = end; j < K; ++j)
    {
      T c;
      Constant(c, 0.0);
      POLYSMOOTH_UNROLL
      for (int col = begin; col < end; ++col)
      {
        c = m(j, col) * x[col] + c;
      }
      x[j] = c * minusOne + x[j];
    }
  }
}

// x = L^-T x, by panels from the bottom, as Eigen's row-major unit-upper solve of L^T:
// U(i, j) = L(j, i).
template <int K, typename T, typename Factors>
POLYSMOOTH_INLINE void SolveUnitUpperOfTranspose(Factors&& m, T* x)
{
  T minusOne;
  Constant(minusOne, -1.0);
  POLYSMOOTH_UNROLL
  for (int end = K; end > 0; end -= TriangularPanel)
  {
    const int begin = std::max(0, end - TriangularPanel);
    if (end < K)
    {
      POLYSMOOTH_UNROLL
      for (int row = begin; row < end; ++row)
      {
        // Two-lane packets over pairs of columns, the lanes added, an odd column last.
        T lane0, lane1;
        Constant(lane0, 0.0);
        Constant(lane1, 0.0);
        int j = end;
        POLYSMOOTH_UNROLL
        for (; j + 2 <= K; j += 2)
        {
          lane0 = m(j, row) * x[j] + lane0;
          lane1 = m(j + 1, row) * x[j + 1] + lane1;
        }
        T c = lane0 + lane1;
        POLYSMOOTH_UNROLL
        for (; j < K; ++j)
        {
          c += m(j, row) * x[j];
        }
        x[row] += minusOne * c;
      }
    }
    POLYSMOOTH_UNROLL
    for (int i = end - 1; i >= begin; --i)
    {
      const int count = end - 1 - i;
      if (count > 0)
      {
        T e[TriangularPanel];
        POLYSMOOTH_UNROLL
        for (int j = 0; j < count; ++j)
        {
          e[j] = m(i + 1 + j, i) * x[i + 1 + j];
        }
        T sum;
        PacketSum(e, count, sum);
        x[i] = x[i] - sum;
      }
    }
  }
}

// Eigen's diagonal pivoting: each pivot is the largest in magnitude of the diagonal entries no
// earlier step has changed yet (the first one on ties), so the whole permutation follows from
// the diagonal. Step k swaps rows k and transpositions[k]; perm[k] is the row of the matrix
// that ends up as row k.
template <int K, typename Diagonal>
POLYSMOOTH_INLINE void DiagonalPivots(Diagonal&& diagonalEntry, int perm[K], int transpositions[K])
{
  double diagonal[K];
  POLYSMOOTH_UNROLL
  for (int i = 0; i < K; ++i)
  {
    perm[i] = i;
    diagonal[i] = std::abs(diagonalEntry(i));
  }
  POLYSMOOTH_UNROLL
  for (int k = 0; k < K; ++k)
  {
    int biggest = k;
    POLYSMOOTH_UNROLL
    for (int i = k + 1; i < K; ++i)
    {
      biggest = diagonal[i] > diagonal[biggest] ? i : biggest;
    }
    transpositions[k] = biggest;
    std::swap(diagonal[k], diagonal[biggest]);
    std::swap(perm[k], perm[biggest]);
  }
}

// P A P^T = L D L^T with diagonal pivoting (L unit lower, D diagonal) for a fixed-size
// symmetric matrix given by its lower triangle, and the solve with it. These are the operations
// of Eigen 3.4's LDLT<Matrix, Lower> (ldlt_inplace<Lower>::unblocked, _solve_impl_transposed,
// the triangular solves in panels of 8 and their matrix-vector products with SSE2 packets) in
// the same order, so the results are those of Eigen::LDLT to the last bit; Eigen runs them on
// blocks of run-time size, which cost several times the arithmetic at these sizes, while here
// every loop bound is a constant.
template <int K>
class FixedLDLT
{
public:
  using MatrixK = Eigen::Matrix<double, K, K>;
  using VectorK = Eigen::Matrix<double, K, 1>;

  /**
   * Factorise the symmetric matrix whose entry (i, j) is entry(i, j). False where Eigen reports
   * a NumericalIssue (a zero pivot followed by a non-zero one).
   *
   * Eigen picks each pivot, the largest in magnitude, among diagonal entries that no earlier
   * step has changed yet: the whole permutation follows from the diagonal alone. The permuted
   * matrix is then factorised without pivoting, with the same operations on the same values,
   * and with every index a constant.
   */
  template <typename Entry>
  POLYSMOOTH_INLINE bool Compute(Entry&& entry)
  {
    int perm[K];
    DiagonalPivots<K>([&](int i) { return entry(i, i); }, perm, this->Transpositions);
    MatrixK& m = this->LD;
    POLYSMOOTH_UNROLL
    for (int j = 0; j < K; ++j)
    {
      POLYSMOOTH_UNROLL
      for (int i = j; i < K; ++i)
      {
        m(i, j) = entry(perm[i], perm[j]);
      }
    }
    bool foundZeroPivot = false;
    bool ok = true;
    double temp[K];
    POLYSMOOTH_UNROLL
    for (int k = 0; k < K; ++k)
    {
      if (k > 0)
      {
        POLYSMOOTH_UNROLL
        for (int i = 0; i < k; ++i)
        {
          temp[i] = m(i, i) * m(k, i);
        }
        double dot = m(k, 0) * temp[0];
        POLYSMOOTH_UNROLL
        for (int i = 1; i < k; ++i)
        {
          dot += m(k, i) * temp[i];
        }
        m(k, k) -= dot;
        if (k + 1 == K - 1)
        {
          // A one-row block: Eigen's product turns into a dot product.
          double c = m(k + 1, 0) * temp[0];
          POLYSMOOTH_UNROLL
          for (int i = 1; i < k; ++i)
          {
            c += m(k + 1, i) * temp[i];
          }
          m(k + 1, k) += -1.0 * c;
        }
        else
        {
          // Four rows at a time (the columns are contiguous), each lane with the operations of
          // its row in their order.
          int r = k + 1;
          POLYSMOOTH_UNROLL
          for (; r + Lanes <= K; r += Lanes)
          {
            Pack c, column, factor, minusOne;
            Splat(c, 0.0);
            Splat(minusOne, -1.0);
            POLYSMOOTH_UNROLL
            for (int i = 0; i < k; ++i)
            {
              std::memcpy(&column, &m(r, i), sizeof(Pack));
              Splat(factor, temp[i]);
              c = column * factor + c;
            }
            std::memcpy(&column, &m(r, k), sizeof(Pack));
            column = c * minusOne + column;
            std::memcpy(&m(r, k), &column, sizeof(Pack));
          }
          POLYSMOOTH_UNROLL
          for (; r < K; ++r)
          {
            double c = 0.0;
            POLYSMOOTH_UNROLL
            for (int i = 0; i < k; ++i)
            {
              c = m(r, i) * temp[i] + c;
            }
            m(r, k) = c * -1.0 + m(r, k);
          }
        }
      }
      const double pivot = m(k, k);
      const bool valid = std::abs(pivot) > 0.0;
      if (k == 0 && !valid)
      {
        return false; // a zero diagonal: D is zero and the fit refused anyway
      }
      if (valid)
      {
        // Divisions are slow one by one: four rows at a time.
        int r = k + 1;
        Pack divisor, column;
        Splat(divisor, pivot);
        POLYSMOOTH_UNROLL
        for (; r + Lanes <= K; r += Lanes)
        {
          std::memcpy(&column, &m(r, k), sizeof(Pack));
          column = column / divisor;
          std::memcpy(&m(r, k), &column, sizeof(Pack));
        }
        POLYSMOOTH_UNROLL
        for (; r < K; ++r)
        {
          m(r, k) /= pivot;
        }
      }
      else
      {
        POLYSMOOTH_UNROLL
        for (int r = k + 1; r < K; ++r)
        {
          ok = ok && m(r, k) == 0.0;
        }
      }
      if (foundZeroPivot && valid)
      {
        ok = false;
      }
      else if (!valid)
      {
        foundZeroPivot = true;
      }
    }
    return ok;
  }

  VectorK D() const { return this->LD.diagonal(); }

  POLYSMOOTH_INLINE VectorK Solve(const VectorK& b) const
  {
    const MatrixK& m = this->LD;
    VectorK x = b;
    POLYSMOOTH_UNROLL
    for (int k = 0; k < K; ++k)
    {
      std::swap(x[k], x[this->Transpositions[k]]);
    }
    // Eigen unrolls the triangular solves of up to 8 unknowns itself (and fast); larger ones
    // run by panels of 8 with products of run-time size, replayed here.
    auto factors = [&m](int i, int j) -> const double& { return m(i, j); };
    if constexpr (K <= TriangularPanel)
    {
      m.template triangularView<Eigen::UnitLower>().solveInPlace(x);
    }
    else
    {
      SolveUnitLower<K>(factors, x.data());
    }
    POLYSMOOTH_UNROLL
    for (int i = 0; i < K; ++i)
    {
      ApplyPseudoInversePivot(m(i, i), x[i]);
    }
    if constexpr (K <= TriangularPanel)
    {
      m.transpose().template triangularView<Eigen::UnitUpper>().solveInPlace(x);
    }
    else
    {
      SolveUnitUpperOfTranspose<K>(factors, x.data());
    }
    POLYSMOOTH_UNROLL
    for (int k = K - 1; k >= 0; --k)
    {
      std::swap(x[k], x[this->Transpositions[k]]);
    }
    return x;
  }

private:
  MatrixK LD; // L below the diagonal, D on it
  int Transpositions[K];
};

// Four of FixedLDLT's factorisations and solves side by side, one vertex a SIMD lane, for the
// sizes whose triangular solves FixedLDLT writes out itself (K > 8: orders 3 to 6). Each lane
// takes its own pivots from its own diagonal, then runs on its values the operations of
// FixedLDLT::Compute and Solve in their order (a branch of the scalar code becomes a select per
// lane), so a lane's factors and solution are FixedLDLT's to the last bit. The dependent chains
// of one solve then overlap with those of three others instead of stalling the core.
// No lane's failure is reported here: SolveLanes checks the pivots as SolveFixed does.
template <int K>
class LaneLDLT
{
public:
  static_assert(K > 8, "the small sizes use Eigen's own unrolled triangular solves");

  /// Factorise, for every lane l < n, the matrix whose entry (i, j) is entry(l, i, j).
  template <typename Entry>
  POLYSMOOTH_INLINE void Compute(Entry&& entry, int n)
  {
    double lanes[K][K][Lanes];
    for (int l = 0; l < n; ++l)
    {
      int perm[K], transpositions[K];
      DiagonalPivots<K>([&](int i) { return entry(l, i, i); }, perm, transpositions);
      POLYSMOOTH_UNROLL
      for (int j = 0; j < K; ++j)
      {
        this->Permutation[l][j] = perm[j];
        POLYSMOOTH_UNROLL
        for (int i = j; i < K; ++i)
        {
          lanes[i][j][l] = entry(l, perm[i], perm[j]);
        }
      }
    }
    // Unused lanes factorise the identity.
    for (int l = n; l < Lanes; ++l)
    {
      for (int j = 0; j < K; ++j)
      {
        this->Permutation[l][j] = j;
        for (int i = j; i < K; ++i)
        {
          lanes[i][j][l] = i == j ? 1.0 : 0.0;
        }
      }
    }
    POLYSMOOTH_UNROLL
    for (int j = 0; j < K; ++j)
    {
      POLYSMOOTH_UNROLL
      for (int i = j; i < K; ++i)
      {
        Set(this->L(i, j), lanes[i][j][0], lanes[i][j][1], lanes[i][j][2], lanes[i][j][3]);
      }
    }
    Pack minusOne;
    Splat(minusOne, -1.0);
    Pack temp[K];
    POLYSMOOTH_UNROLL
    for (int k = 0; k < K; ++k)
    {
      if (k > 0)
      {
        POLYSMOOTH_UNROLL
        for (int i = 0; i < k; ++i)
        {
          temp[i] = this->L(i, i) * this->L(k, i);
        }
        Pack dot = this->L(k, 0) * temp[0];
        POLYSMOOTH_UNROLL
        for (int i = 1; i < k; ++i)
        {
          dot += this->L(k, i) * temp[i];
        }
        this->L(k, k) = this->L(k, k) - dot;
        if (k + 1 == K - 1)
        {
          Pack c = this->L(k + 1, 0) * temp[0];
          POLYSMOOTH_UNROLL
          for (int i = 1; i < k; ++i)
          {
            c += this->L(k + 1, i) * temp[i];
          }
          this->L(k + 1, k) += minusOne * c;
        }
        else
        {
          // FixedLDLT's four-row blocks and its rows left over run the same sums from zero.
          POLYSMOOTH_UNROLL
          for (int r = k + 1; r < K; ++r)
          {
            Pack c;
            Splat(c, 0.0);
            POLYSMOOTH_UNROLL
            for (int i = 0; i < k; ++i)
            {
              c = this->L(r, i) * temp[i] + c;
            }
            this->L(r, k) = c * minusOne + this->L(r, k);
          }
        }
      }
      // A zero pivot makes its lane's quotients infinite or NaN: SolveLanes refuses that lane
      // on its pivots alone, as SolveFixed refuses it.
      const Pack pivot = this->L(k, k);
      POLYSMOOTH_UNROLL
      for (int r = k + 1; r < K; ++r)
      {
        this->L(r, k) = this->L(r, k) / pivot;
      }
    }
  }

  double D(int l, int i) const { return this->L(i, i)[l]; }

  /**
   * x = A^-1 b lane by lane, as FixedLDLT::Solve. Its transpositions, applied one after the
   * other to b, leave b[perm[k]] at k (perm: the same transpositions applied to 0, 1, ...), and
   * applied in reverse they put entry k back at perm[k]: here both as one gather or scatter.
   */
  POLYSMOOTH_INLINE void Solve(const double b[Lanes][K], double x[Lanes][K]) const
  {
    Pack v[K];
    POLYSMOOTH_UNROLL
    for (int k = 0; k < K; ++k)
    {
      Set(v[k], b[0][this->Permutation[0][k]], b[1][this->Permutation[1][k]],
        b[2][this->Permutation[2][k]], b[3][this->Permutation[3][k]]);
    }
    auto factors = [this](int i, int j) -> const Pack& { return this->L(i, j); };
    SolveUnitLower<K>(factors, v);
    POLYSMOOTH_UNROLL
    for (int i = 0; i < K; ++i)
    {
      ApplyPseudoInversePivot(this->L(i, i), v[i]);
    }
    SolveUnitUpperOfTranspose<K>(factors, v);
    POLYSMOOTH_UNROLL
    for (int k = 0; k < K; ++k)
    {
      for (int l = 0; l < Lanes; ++l)
      {
        x[l][this->Permutation[l][k]] = v[k][l];
      }
    }
  }

private:
  Pack& L(int i, int j) { return this->Factors[i * K + j]; }
  const Pack& L(int i, int j) const { return this->Factors[i * K + j]; }

  Pack Factors[K * K]; // row-major, the lower triangle used: L below the diagonal, D on it
  int Permutation[Lanes][K]; // row k of lane l's permuted matrix is row Permutation[l][k]
};

// (A^T A)(a, b) = moment of exponents (pa + pb, qa + qb): which moment each entry of the
// column-major matrix is.
template <int M>
struct NormalMatrixLayout
{
  static constexpr int K = NumberOfCoefficients(M);
  unsigned char Moment[K * K] = {};

  constexpr NormalMatrixLayout()
  {
    for (int da = 0, a = 0; da <= M; ++da)
    {
      for (int qa = 0; qa <= da; ++qa, ++a)
      {
        for (int db = 0, b = 0; db <= M; ++db)
        {
          for (int qb = 0; qb <= db; ++qb, ++b)
          {
            this->Moment[a + K * b] =
              static_cast<unsigned char>(CoefficientIndex(da - qa + db - qb, qa + qb));
          }
        }
      }
    }
  }
};

// SolveFixed's test of the pivots: all finite and above 1e-12 of the largest.
template <int K, typename Pivot>
POLYSMOOTH_INLINE bool PivotsAccepted(Pivot&& pivot)
{
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  POLYSMOOTH_UNROLL
  for (int i = 0; i < K; ++i)
  {
    const double d = pivot(i);
    if (!std::isfinite(d))
    {
      return false;
    }
    largest = std::max(largest, std::abs(d));
    smallest = std::min(smallest, d);
  }
  return smallest > 1e-12 * largest;
}

// The fit from its coefficients a (K = NumberOfCoefficients(M)) solving the normal equations
// of @p moments, whose right-hand side is atb; false when a is not finite.
template <int M>
POLYSMOOTH_INLINE bool StoreFit(const typename FixedLDLT<NumberOfCoefficients(M)>::VectorK& a,
  const typename FixedLDLT<NumberOfCoefficients(M)>::VectorK& atb, const Moments& moments,
  PolynomialFit& fit)
{
  constexpr int K = NumberOfCoefficients(M);
  if (!a.allFinite())
  {
    return false;
  }
  const int n = moments.NumberOfPoints;
  fit.Order = M;
  fit.NumberOfPoints = n;
  fit.Radius = moments.Radius;
  fit.RMSResidual = std::sqrt(std::max(0.0, moments.HH - a.dot(atb)) / n);
  std::fill(fit.Coefficients, fit.Coefficients + MaximumCoefficients, 0.0);
  std::copy(a.data(), a.data() + K, fit.Coefficients);
  return true;
}

// The fit of order M <= moments.Order from the moments.
template <int M>
POLYSMOOTH_MULTIVERSION bool SolveFixed(const Moments& moments, PolynomialFit& fit)
{
  constexpr int K = NumberOfCoefficients(M);
  using VectorK = typename FixedLDLT<K>::VectorK;
  static constexpr NormalMatrixLayout<M> layout{};
  FixedLDLT<K> ldlt;
  const VectorK atb = Eigen::Map<const VectorK>(moments.HST);
  if (!ldlt.Compute([&](int i, int j) { return moments.ST[layout.Moment[i + K * j]]; }))
  {
    return false;
  }
  const VectorK d = ldlt.D();
  if (!PivotsAccepted<K>([&](int i) { return d[i]; }))
  {
    return false;
  }
  return StoreFit<M>(ldlt.Solve(atb), atb, moments, fit);
}

// SolveFixed for the n <= Lanes moments, side by side when K > 8: solved[l] tells whether fit
// l was made, and fit l is then SolveFixed's to the last bit.
template <int M>
POLYSMOOTH_MULTIVERSION void SolveLanes(
  const Moments* moments, int n, PolynomialFit* fits, bool* solved)
{
  constexpr int K = NumberOfCoefficients(M);
  if constexpr (K <= 8)
  {
    for (int l = 0; l < n; ++l)
    {
      solved[l] = SolveFixed<M>(moments[l], fits[l]);
    }
  }
  else
  {
    using VectorK = typename FixedLDLT<K>::VectorK;
    static constexpr NormalMatrixLayout<M> layout{};
    LaneLDLT<K> ldlt;
    ldlt.Compute(
      [&](int l, int i, int j) { return moments[l].ST[layout.Moment[i + K * j]]; }, n);
    double b[Lanes][K], x[Lanes][K];
    for (int l = 0; l < Lanes; ++l)
    {
      for (int k = 0; k < K; ++k)
      {
        b[l][k] = l < n ? moments[l].HST[k] : 0.0;
      }
    }
    ldlt.Solve(b, x);
    for (int l = 0; l < n; ++l)
    {
      solved[l] = PivotsAccepted<K>([&](int i) { return ldlt.D(l, i); }) &&
        StoreFit<M>(Eigen::Map<const VectorK>(x[l]), Eigen::Map<const VectorK>(b[l]),
          moments[l], fits[l]);
    }
  }
}

bool SolveMoments(int order, const Moments& moments, PolynomialFit& fit)
{
  switch (order)
  {
    case 1:
      return SolveFixed<1>(moments, fit);
    case 2:
      return SolveFixed<2>(moments, fit);
    case 3:
      return SolveFixed<3>(moments, fit);
    case 4:
      return SolveFixed<4>(moments, fit);
    case 5:
      return SolveFixed<5>(moments, fit);
    default:
      return SolveFixed<6>(moments, fit);
  }
}

void SolveMomentLanes(int order, const Moments* moments, int n, PolynomialFit* fits, bool* solved)
{
  switch (order)
  {
    case 1:
      return SolveLanes<1>(moments, n, fits, solved);
    case 2:
      return SolveLanes<2>(moments, n, fits, solved);
    case 3:
      return SolveLanes<3>(moments, n, fits, solved);
    case 4:
      return SolveLanes<4>(moments, n, fits, solved);
    case 5:
      return SolveLanes<5>(moments, n, fits, solved);
    default:
      return SolveLanes<6>(moments, n, fits, solved);
  }
}

// The order VertexFitter tries first: the setting, within 1 .. MaximumOrder.
int FittedOrder(const FitSettings& settings)
{
  return std::max(1, std::min(settings.Order, MaximumOrder));
}

// u = Q (x - origin), as LocalFrame::ToLocal, inlined into the neighbourhood loop.
inline void ToFrame(const LocalFrame& frame, const double* x, double& u, double& v, double& w)
{
  const double d[3] = { x[0] - frame.Origin[0], x[1] - frame.Origin[1], x[2] - frame.Origin[2] };
  u = Dot(frame.U, d);
  v = Dot(frame.V, d);
  w = Dot(frame.W, d);
}
} // namespace

bool LocalFrame::Set(const double origin[3], const double normal[3], const double edge[3])
{
  const double len = std::sqrt(Dot(normal, normal));
  if (!(len > 0.0))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    this->Origin[c] = origin[c];
    this->W[c] = normal[c] / len;
  }
  Cross(this->W, edge, this->U);
  const double ulen = std::sqrt(Dot(this->U, this->U));
  if (!(ulen > 0.0))
  {
    return false;
  }
  for (double& c : this->U)
  {
    c /= ulen;
  }
  Cross(this->W, this->U, this->V);
  return true;
}

void LocalFrame::ToLocal(const double x[3], double uvw[3]) const
{
  ToFrame(*this, x, uvw[0], uvw[1], uvw[2]);
}

void LocalFrame::DirectionToGlobal(const double d[3], double out[3]) const
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = d[0] * this->U[c] + d[1] * this->V[c] + d[2] * this->W[c];
  }
}

void LocalFrame::ToGlobal(const double uvw[3], double x[3]) const
{
  this->DirectionToGlobal(uvw, x);
  for (int c = 0; c < 3; ++c)
  {
    x[c] += this->Origin[c];
  }
}

double PolynomialFit::Evaluate(double u, double v) const
{
  const double s = u / this->Radius;
  const double t = v / this->Radius;
  double sum = 0.0;
  for (int d = 0; d <= this->Order; ++d)
  {
    for (int q = 0; q <= d; ++q)
    {
      sum += this->Coefficients[CoefficientIndex(d - q, q)] * std::pow(s, d - q) * std::pow(t, q);
    }
  }
  return sum;
}

void PolynomialFit::Derivatives(
  double& hu, double& hv, double& huu, double& huv, double& hvv) const
{
  const double r = this->Radius;
  hu = this->Coefficients[CoefficientIndex(1, 0)] / r;
  hv = this->Coefficients[CoefficientIndex(0, 1)] / r;
  if (this->Order >= 2)
  {
    huu = 2.0 * this->Coefficients[CoefficientIndex(2, 0)] / (r * r);
    huv = this->Coefficients[CoefficientIndex(1, 1)] / (r * r);
    hvv = 2.0 * this->Coefficients[CoefficientIndex(0, 2)] / (r * r);
  }
  else
  {
    huu = huv = hvv = 0.0;
  }
}

bool FitPolynomial(int order, const double* uvw, int n, PolynomialFit& fit)
{
  if (order < 1 || order > MaximumOrder || n < NumberOfCoefficients(order))
  {
    return false;
  }
  double radius = 0.0;
  for (int k = 0; k < n; ++k)
  {
    radius = std::max(radius, uvw[3 * k] * uvw[3 * k] + uvw[3 * k + 1] * uvw[3 * k + 1]);
  }
  radius = std::sqrt(radius);
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    return false;
  }
  Moments moments;
  ComputeMoments<3>(order, uvw, uvw + 1, uvw + 2, n, n, radius, moments);
  return SolveMoments(order, moments, fit);
}

void ComputeDifferentials(
  const PolynomialFit& fit, const LocalFrame& frame, SurfaceDifferentials& out)
{
  double hu, hv, huu, huv, hvv;
  fit.Derivatives(hu, hv, huu, huv, hvv);
  const double g = std::sqrt(1.0 + hu * hu + hv * hv);
  const double localNormal[3] = { -hu / g, -hv / g, 1.0 / g };
  frame.DirectionToGlobal(localNormal, out.Normal);

  // Fundamental forms of X(u, v) = (u, v, h(u, v)); the second taken against -N so that
  // surfaces bending away from the normal have positive curvature.
  const double E = 1.0 + hu * hu, F = hu * hv, G = 1.0 + hv * hv;
  const double L = -huu / g, M = -huv / g, N = -hvv / g;
  const double det = E * G - F * F;
  // Shape operator S = I^-1 II.
  const double s11 = (G * L - F * M) / det;
  const double s12 = (G * M - F * N) / det;
  const double s21 = (E * M - F * L) / det;
  const double s22 = (E * N - F * M) / det;
  out.Mean = 0.5 * (s11 + s22);
  out.Gauss = (L * N - M * M) / det;
  const double disc = std::sqrt(std::max(0.0, out.Mean * out.Mean - out.Gauss));
  out.Maximum = out.Mean + disc;
  out.Minimum = out.Mean - disc;

  // Eigenvector (a, b) of S for k, as a tangent vector a X_u + b X_v.
  auto direction = [&](double k, double dir[3]) {
    double a, b;
    if (std::abs(s12) + std::abs(s11 - k) >= std::abs(s21) + std::abs(s22 - k))
    {
      a = -s12;
      b = s11 - k;
    }
    else
    {
      a = s22 - k;
      b = -s21;
    }
    if (std::abs(a) + std::abs(b) < 1e-300)
    {
      // Umbilic: any tangent direction; take u and its perpendicular.
      a = (k == out.Maximum) ? 1.0 : 0.0;
      b = (k == out.Maximum) ? 0.0 : 1.0;
    }
    const double local[3] = { a, b, a * hu + b * hv };
    frame.DirectionToGlobal(local, dir);
    const double len = std::sqrt(Dot(dir, dir));
    for (int c = 0; c < 3; ++c)
    {
      dir[c] /= len;
    }
  };
  direction(out.Maximum, out.MaximumDirection);
  direction(out.Minimum, out.MinimumDirection);
}

POLYSMOOTH_MULTIVERSION bool SetFrameAtVertex(const MeshTopology& topology,
  const double* points, vtkIdType i, const double normal[3], LocalFrame& frame)
{
  const double* xi = points + 3 * i;
  const vtkIdType* ring = topology.NeighborsBegin(i);
  const vtkIdType nk = topology.NeighborCount(i);
  double bestEdge[3] = { 0.0, 0.0, 0.0 };
  double bestSine = -1.0;
  Pack origin[3], w[3];
  for (int c = 0; c < 3; ++c)
  {
    Splat(origin[c], xi[c]);
    Splat(w[c], normal[c]);
  }
  // sin^2 of the angle of each edge to the normal, four edges at a time (the divisions are
  // slow one by one), then the largest in ring order, as one edge after the other would.
  for (vtkIdType k = 0; k < nk; k += Lanes)
  {
    const double* x[Lanes];
    for (int l = 0; l < Lanes; ++l)
    {
      x[l] = points + 3 * ring[k + l < nk ? k + l : nk - 1];
    }
    Pack e[3];
    Gather(x, e);
    for (int c = 0; c < 3; ++c)
    {
      e[c] = e[c] - origin[c];
    }
    const Pack len2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    // Cross(normal, e), as Cross().
    const Pack cross[3] = { w[1] * e[2] - w[2] * e[1], w[2] * e[0] - w[0] * e[2],
      w[0] * e[1] - w[1] * e[0] };
    const Pack sine2 = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]) / len2;
    for (int l = 0; l < Lanes && k + l < nk; ++l)
    {
      if (len2[l] > 0.0 && sine2[l] > bestSine)
      {
        bestSine = sine2[l];
        bestEdge[0] = e[0][l];
        bestEdge[1] = e[1][l];
        bestEdge[2] = e[2][l];
      }
    }
  }
  return bestSine > 1e-12 && frame.Set(xi, normal, bestEdge);
}

void VertexFitter::Initialize(vtkIdType numberOfPoints)
{
  this->Collector.Initialize(numberOfPoints);
}

POLYSMOOTH_MULTIVERSION void VertexFitter::AppendKept(const double* points,
  const double* vertexNormals, const LocalFrame& frame, size_t from, double cosine, bool erode)
{
  const vtkIdType* ids = this->Collector.GetPoints();
  const size_t end = this->Collector.GetNumberOfPoints();
  const size_t needed =
    static_cast<size_t>(this->Count) + (end - from + Lanes - 1) / Lanes * Lanes;
  if (this->U.size() < needed)
  {
    const size_t size = std::max(needed, 2 * this->U.size());
    this->U.resize(size);
    this->V.resize(size);
    this->H.resize(size);
  }
  double* u = this->U.data();
  double* v = this->V.data();
  double* h = this->H.data();
  int count = this->Count;
  int kept = this->Kept;
  // The frame in locals: the stores below could alias it, and it would be reloaded.
  const LocalFrame f = frame;
  Pack origin[3], axes[3][3];
  for (int c = 0; c < 3; ++c)
  {
    Splat(origin[c], f.Origin[c]);
    Splat(axes[0][c], f.U[c]);
    Splat(axes[1][c], f.V[c]);
    Splat(axes[2][c], f.W[c]);
  }
  Pack radius2, keptLanes;
  Splat(radius2, this->Radius2);
  Splat(keptLanes, 0.0); // counts of whole numbers: exact
  // Four neighbours at a time, every one written: an eroded one (or a lane past the end) as
  // (0, 0, 0), which adds nothing to the moments, and not counted. No branch to mispredict.
  for (size_t k = from; k < end; k += Lanes, count += Lanes)
  {
    const double* x[Lanes];
    const double* nj[Lanes];
    static_assert(NeighborhoodCollector::Padding + 1 >= Lanes, "a group reads past the end");
    for (int l = 0; l < Lanes; ++l)
    {
      const vtkIdType j = ids[k + l];
      x[l] = points + 3 * j;
      nj[l] = vertexNormals + 3 * j;
    }
    Pack d[3], n[3];
    Gather(x, d);
    Gather(nj, n);
    for (int c = 0; c < 3; ++c)
    {
      d[c] = d[c] - origin[c];
    }
    // As Dot(n_j, W) and ToFrame, lane by lane.
    const Pack cosines = n[0] * axes[2][0] + n[1] * axes[2][1] + n[2] * axes[2][2];
    Pack keep;
    KeepFactors(n, cosines, cosine, erode, static_cast<int>(std::min<size_t>(Lanes, end - k)),
      keep);
    keptLanes += keep;
    Pack local[3];
    for (int a = 0; a < 3; ++a)
    {
      local[a] = (axes[a][0] * d[0] + axes[a][1] * d[1] + axes[a][2] * d[2]) * keep;
    }
    std::memcpy(u + count, &local[0], sizeof(Pack));
    std::memcpy(v + count, &local[1], sizeof(Pack));
    std::memcpy(h + count, &local[2], sizeof(Pack));
    MaxInto(radius2, local[0] * local[0] + local[1] * local[1]);
  }
  this->Radius2 = std::max(std::max(radius2[0], radius2[1]), std::max(radius2[2], radius2[3]));
  this->Count = count;
  this->Kept = kept + static_cast<int>(LaneSum(keptLanes));
}

POLYSMOOTH_MULTIVERSION int VertexFitter::Begin(const MeshTopology& topology,
  const double* points, const double* vertexNormals, const double* medianNormals, vtkIdType i,
  const FitSettings& settings, LocalFrame& frame, double& cosine, void* moments)
{
  this->Covered = false;
  const double* m = medianNormals + 3 * i;
  if (!IsDefined(m))
  {
    return Refused;
  }
  if (!SetFrameAtVertex(topology, points, i, m, frame))
  {
    return Refused;
  }

  const bool erode = settings.ErosionAngle < 180.0;
  if (settings.ErosionAngle != this->ErosionAngle)
  {
    this->ErosionAngle = settings.ErosionAngle;
    this->ErosionCosine = std::cos(settings.ErosionAngle * 3.14159265358979323846 / 180.0);
  }
  cosine = this->ErosionCosine;
  this->Collector.Collect(topology, i, settings.Width);
  this->Covered = this->Collector.GetNumberOfRings() < settings.Width;
  // Vertex i, at the origin, is counted but not stored.
  this->Count = 0;
  this->Kept = 1;
  this->Radius2 = 0.0;
  this->AppendKept(points, vertexNormals, frame, 0, cosine, erode);
  Moments& sums = *static_cast<Moments*>(moments);
  sums.Order = 0;
  return this->PrepareMoments(FittedOrder(settings), &sums) ? Ready : TooFew;
}

bool VertexFitter::PrepareMoments(int degree, void* moments) const
{
  Moments& sums = *static_cast<Moments*>(moments);
  if (this->Kept < NumberOfCoefficients(degree))
  {
    return false;
  }
  if (sums.Order < degree)
  {
    const double radius = std::sqrt(this->Radius2);
    if (!(radius > 0.0) || !std::isfinite(radius))
    {
      return false;
    }
    ComputeMoments<1>(degree, this->U.data(), this->V.data(), this->H.data(), this->Count,
      this->Kept, radius, sums);
  }
  return true;
}

POLYSMOOTH_MULTIVERSION bool VertexFitter::Fit(const MeshTopology& topology,
  const double* points, const double* vertexNormals, const double* medianNormals, vtkIdType i,
  const FitSettings& settings, LocalFrame& frame, PolynomialFit& fit)
{
  // The fit of one order from the moments of the kept points, computed once for the highest
  // order tried on them.
  Moments sums;
  double cosine = 1.0;
  const int start =
    this->Begin(topology, points, vertexNormals, medianNormals, i, settings, frame, cosine, &sums);
  if (start == Refused)
  {
    return false;
  }
  const bool erode = settings.ErosionAngle < 180.0;
  auto fitOrder = [&](int degree) {
    return this->PrepareMoments(degree, &sums) && SolveMoments(degree, sums, fit);
  };

  const int order = FittedOrder(settings);
  if (start == Ready && SolveMoments(order, sums, fit))
  {
    return true;
  }
  const size_t before = this->Collector.GetNumberOfPoints();
  const int kept = this->Kept;
  if (this->Collector.Grow(topology))
  {
    this->AppendKept(points, vertexNormals, frame, before, cosine, erode);
    // Nothing new kept: the same points would fail the same way.
    if (this->Kept != kept)
    {
      sums.Order = 0;
      if (fitOrder(order))
      {
        return true;
      }
    }
  }
  for (int lower = order - 1; lower >= 1; --lower)
  {
    if (fitOrder(lower))
    {
      return true;
    }
  }
  return false;
}

void VertexFitter::FitFour(const MeshTopology& topology, const double* points,
  const double* vertexNormals, const double* medianNormals, const vtkIdType* ids, int n,
  const FitSettings& settings, PolynomialFit* fits, bool* fitted, bool* covered)
{
  const int order = FittedOrder(settings);
  bool retry[Lanes];
  std::fill(retry, retry + n, true);
  // At orders 1 and 2 there is nothing to gain (the small solves are short): every vertex is
  // fitted alone below.
  if (NumberOfCoefficients(order) > 8)
  {
    Moments sums[Lanes];
    int lane[Lanes]; // the vertices whose first solve runs side by side, as indices into ids
    int ready = 0;
    for (int l = 0; l < n; ++l)
    {
      LocalFrame frame;
      double cosine = 1.0;
      const int start = this->Begin(topology, points, vertexNormals, medianNormals, ids[l],
        settings, frame, cosine, &sums[ready]);
      covered[l] = this->Covered;
      fitted[l] = false;
      if (start == Ready)
      {
        lane[ready++] = l;
      }
      retry[l] = start == TooFew;
    }
    PolynomialFit solvedFits[Lanes];
    bool solved[Lanes] = {};
    SolveMomentLanes(order, sums, ready, solvedFits, solved);
    for (int r = 0; r < ready; ++r)
    {
      const int l = lane[r];
      fitted[l] = solved[r];
      retry[l] = !solved[r];
      if (solved[r])
      {
        fits[l] = solvedFits[r];
      }
    }
  }
  // The rest as Fit() alone: after a failed first solve it makes the same attempt (and fails it
  // the same way), then grows the neighbourhood or lowers the order.
  for (int l = 0; l < n; ++l)
  {
    if (retry[l])
    {
      LocalFrame frame;
      fitted[l] = this->Fit(
        topology, points, vertexNormals, medianNormals, ids[l], settings, frame, fits[l]);
      covered[l] = this->Covered;
    }
  }
}

} // namespace polysmooth
