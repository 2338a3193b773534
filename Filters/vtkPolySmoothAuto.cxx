#include "vtkPolySmoothAuto.h"

#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothNormals.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <vtk_eigen.h>
#include VTK_EIGEN(Dense)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>

namespace polysmooth
{

namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Normal equations of at most order 3, on the stack: the same (dynamic-size) LDLT as a
// MatrixXd's, without its heap allocations.
constexpr int AutoMaximumCoefficients = 10;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
  AutoMaximumCoefficients, AutoMaximumCoefficients>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, AutoMaximumCoefficients, 1>;

// std::pow(x, 2.0), bitwise, mostly without calling it: x * x is the correctly rounded square,
// and std::pow (glibc: within 0.52 units in the last place) rounds the same way unless the exact
// square lies within 0.02 of them of a midpoint between two doubles, 0.08 % of the squares. The
// rounding error of x * x (Dekker's exact product) says how near it is; within 0.0625 (or
// outside the range where that test holds) std::pow decides.
double LibraryPowerOfTwo(double x)
{
  // Not std::pow(x, 2.0): the compiler folds that into x * x.
  static volatile double two = 2.0;
  return std::pow(x, two);
}

inline double Square(double x)
{
  const double hi = x * x;
  const double ax = std::abs(x);
  if (!(ax < 0x1p400) || !(ax > 0x1p-400))
  {
    return x == 0.0 ? hi : LibraryPowerOfTwo(x);
  }
  const double c = 134217729.0 * x; // 2^27 + 1: Veltkamp's split
  const double xh = c - (c - x);
  const double xl = x - xh;
  const double lo = ((xh * xh - hi) + 2.0 * xh * xl) + xl * xl; // x^2 = hi + lo exactly
  std::uint64_t bits;
  std::memcpy(&bits, &hi, sizeof bits);
  if ((bits & 0x000fffffffffffffULL) == 0)
  {
    return LibraryPowerOfTwo(x); // a power of two: the midpoint below it is nearer
  }
  bits &= 0x7ff0000000000000ULL;
  double scale; // 2^exponent(hi)
  std::memcpy(&scale, &bits, sizeof scale);
  const double ulp = scale * 0x1p-52;
  if (std::abs(std::abs(lo) - 0.5 * ulp) < 0.0625 * ulp)
  {
    return LibraryPowerOfTwo(x);
  }
  return hi;
}

// The monomials u^(d-q) v^q of total order d <= Order in the order d, q, as std::pow(u, d - q) *
// std::pow(v, q) (order 3 keeps std::pow: u * u * u rounds twice, std::pow once).
template <int Order>
inline void Basis(double u, double v, double* basis)
{
  basis[0] = 1.0;
  if (Order >= 1)
  {
    basis[1] = u;
    basis[2] = v;
  }
  if (Order >= 2)
  {
    basis[3] = Square(u);
    basis[4] = u * v;
    basis[5] = Square(v);
  }
  if (Order >= 3)
  {
    int c = 6;
    for (int q = 0; q <= 3; ++q)
    {
      basis[c++] = std::pow(u, 3 - q) * std::pow(v, q);
    }
  }
}

// The polynomial at (u, v), its terms added in the order d, q as
// coefficient * std::pow(u, d - q) * std::pow(v, q) (left to right).
template <int Order>
inline double Evaluate(const double* coefficients, double u, double v)
{
  double value = coefficients[0];
  if (Order >= 1)
  {
    value += coefficients[1] * u;
    value += coefficients[2] * v;
  }
  if (Order >= 2)
  {
    value += coefficients[3] * Square(u);
    value += coefficients[4] * u * v;
    value += coefficients[5] * Square(v);
  }
  if (Order >= 3)
  {
    int c = 6;
    for (int q = 0; q <= 3; ++q)
    {
      value += coefficients[c++] * std::pow(u, 3 - q) * std::pow(v, q);
    }
  }
  return value;
}

// Weighted least-squares fit of the complete polynomial of total order Order to the @p n points
// (u, v, h) of @p local (tangential coordinates already divided by the radius). Returns false
// when the normal equations are singular; @p height is h(0, 0), @p rms the weighted RMS
// residual. The sums run point after point into every entry, as a plain loop over the points.
template <int Order>
bool WeightedFitOfOrder(
  const double* local, const double* weights, int n, double& height, double& rms)
{
  constexpr int m = (Order + 1) * (Order + 2) / 2;
  if (n < m)
  {
    return false;
  }
  double lower[m * (m + 1) / 2] = {}; // row r, column s <= r at r (r + 1) / 2 + s
  double rhs[m] = {};
  double basis[m];
  for (int k = 0; k < n; ++k)
  {
    const double* p = local + 3 * k;
    Basis<Order>(p[0], p[1], basis);
    const double h = p[2];
    const double w = weights[k];
    int e = 0;
    for (int r = 0; r < m; ++r)
    {
      const double wr = w * basis[r];
      rhs[r] += wr * h;
      for (int s = 0; s <= r; ++s)
      {
        lower[e++] += wr * basis[s];
      }
    }
  }
  SmallMatrix ata(m, m);
  SmallVector atb(m);
  double largest = 0.0;
  for (int r = 0, e = 0; r < m; ++r)
  {
    atb[r] = rhs[r];
    for (int s = 0; s <= r; ++s, ++e)
    {
      ata(r, s) = lower[e];
      ata(s, r) = lower[e];
    }
    largest = std::max(largest, ata(r, r));
  }
  const Eigen::LDLT<SmallMatrix> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !(largest > 0.0))
  {
    return false;
  }
  const SmallVector d = ldlt.vectorD();
  if (d.minCoeff() <= 1e-10 * largest)
  {
    return false;
  }
  const SmallVector coefficients = ldlt.solve(atb);
  if (!coefficients.allFinite())
  {
    return false;
  }
  height = coefficients[0];
  double sum = 0.0, sumWeights = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const double* p = local + 3 * k;
    const double value = Evaluate<Order>(coefficients.data(), p[0], p[1]);
    const double residual = p[2] - value;
    sum += weights[k] * residual * residual;
    sumWeights += weights[k];
  }
  rms = sumWeights > 0.0 ? std::sqrt(sum / sumWeights) : 0.0;
  return true;
}

bool WeightedFit(int order, const std::vector<double>& local, const std::vector<double>& weights,
  double& height, double& rms)
{
  const int n = static_cast<int>(weights.size());
  switch (order)
  {
    case 1:
      return WeightedFitOfOrder<1>(local.data(), weights.data(), n, height, rms);
    case 2:
      return WeightedFitOfOrder<2>(local.data(), weights.data(), n, height, rms);
    case 3:
      return WeightedFitOfOrder<3>(local.data(), weights.data(), n, height, rms);
    default:
      return false;
  }
}

} // namespace

void AutoVertexUpdater::Initialize(vtkIdType numberOfPoints)
{
  if (static_cast<vtkIdType>(this->Stamp.size()) != numberOfPoints)
  {
    this->Stamp.assign(static_cast<size_t>(numberOfPoints), 0);
    this->CurrentStamp = 0;
  }
}

void AutoVertexUpdater::Gather(const MeshTopology& topology, const double* faceNormals,
  vtkIdType i, const double w[3], int rings, double cosine)
{
  if (++this->CurrentStamp == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->CurrentStamp = 1;
  }
  this->Kept.assign(1, i);
  this->Stamp[i] = this->CurrentStamp;
  this->Front.assign(1, i);
  for (int ring = 0; ring < rings && !this->Front.empty(); ++ring)
  {
    this->NextFront.clear();
    for (const vtkIdType p : this->Front)
    {
      const vtkIdType* ids = topology.NeighborsBegin(p);
      for (vtkIdType k = 0, nk = topology.NeighborCount(p); k < nk; ++k)
      {
        const vtkIdType j = ids[k];
        if (this->Stamp[j] == this->CurrentStamp)
        {
          continue;
        }
        this->Stamp[j] = this->CurrentStamp;
        // Face-based: j is kept when one of its faces is within the angle of w.
        bool keep = false;
        const vtkIdType* faces = topology.PointFacesBegin(j);
        for (vtkIdType f = 0, nf = topology.PointFaceCount(j); f < nf && !keep; ++f)
        {
          const double* fn = faceNormals + 3 * faces[f];
          keep = IsDefined(fn) && Dot(fn, w) >= cosine;
        }
        if (keep)
        {
          this->Kept.push_back(j);
          this->NextFront.push_back(j); // connected erosion
        }
      }
    }
    this->Front.swap(this->NextFront);
  }
}

AutoOutcome AutoVertexUpdater::Update(const MeshTopology& topology, const double* current,
  const double* data, const double* faceNormals, const double* normal, vtkIdType i,
  const AutoSettings& settings, double x[3])
{
  AutoOutcome outcome;
  const double* xi = current + 3 * i;
  std::copy(xi, xi + 3, x);
  if (!IsDefined(normal))
  {
    return outcome;
  }
  LocalFrame frame;
  if (!SetFrameAtVertex(topology, current, i, normal, frame))
  {
    return outcome;
  }
  // Faces facing away by more than 90 degrees are never kept.
  const double cosine =
    std::max(0.0, std::cos(std::min(settings.ErosionAngle, 90.0) * DegreesToRadians));
  // Refused: one ring more, twice; then the full width without erosion (only the faces turned
  // away by more than 90 degrees are left out), so that no vertex stays unfitted on a mesh
  // whose normals are noisier than the erosion angle.
  int width = std::max(1, settings.Width);
  for (int attempt = 0; attempt < 4; ++attempt, ++width)
  {
    if (attempt == 3)
    {
      width = std::max(1, settings.Width);
    }
    this->Gather(topology, faceNormals, i, frame.W, width, attempt == 3 ? 0.0 : cosine);
    const int n = static_cast<int>(this->Kept.size());
    this->Local.resize(3 * static_cast<size_t>(n));
    this->Weights.resize(static_cast<size_t>(n));
    double radius2 = 0.0;
    for (int k = 0; k < n; ++k)
    {
      // frame.ToLocal(), inlined.
      const double* xk = data + 3 * this->Kept[k];
      const double d[3] = { xk[0] - frame.Origin[0], xk[1] - frame.Origin[1],
        xk[2] - frame.Origin[2] };
      double* uvw = this->Local.data() + 3 * k;
      uvw[0] = Dot(frame.U, d);
      uvw[1] = Dot(frame.V, d);
      uvw[2] = Dot(frame.W, d);
      radius2 = std::max(radius2, uvw[0] * uvw[0] + uvw[1] * uvw[1]);
    }
    if (!(radius2 > 0.0))
    {
      continue;
    }
    const double radius = std::sqrt(radius2);
    const double s = settings.WeightSigma * settings.MeanEdgeLength / radius;
    for (int k = 0; k < n; ++k)
    {
      double* p = this->Local.data() + 3 * k;
      p[0] /= radius;
      p[1] /= radius;
      const double r2 = p[0] * p[0] + p[1] * p[1];
      this->Weights[k] = s > 0.0 ? std::exp(-r2 / (2.0 * s * s)) : 1.0;
    }
    for (int order = std::max(1, std::min(settings.Order, 3)); order >= 1; --order)
    {
      double height = 0.0, rms = 0.0;
      if (WeightedFit(order, this->Local, this->Weights, height, rms) &&
        std::abs(height) <= settings.MaximumMove * settings.MeanEdgeLength)
      {
        for (int a = 0; a < 3; ++a)
        {
          x[a] = xi[a] + height * frame.W[a];
        }
        outcome.Fitted = true;
        outcome.Residual = rms;
        outcome.NumberOfPoints = n;
        return outcome;
      }
    }
  }
  return outcome;
}

void NormalResiduals(const MeshTopology& topology, const double* input, const double* output,
  std::vector<double>& residuals)
{
  std::vector<double> faceNormals, vertexNormals;
  ComputeFaceNormals(topology, output, faceNormals);
  ComputeVertexNormals(topology, output, faceNormals.data(), vertexNormals);
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  residuals.assign(static_cast<size_t>(numPoints), std::numeric_limits<double>::quiet_NaN());
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    const double* n = vertexNormals.data() + 3 * i;
    if (!topology.IsReferenced(i) || (topology.Flags(i) & NonFinite) || !IsDefined(n))
    {
      continue;
    }
    const double d[3] = { input[3 * i] - output[3 * i], input[3 * i + 1] - output[3 * i + 1],
      input[3 * i + 2] - output[3 * i + 2] };
    residuals[i] = Dot(d, n);
  }
}

void ResidualCovarianceSums(const MeshTopology& topology, const std::vector<double>& residuals,
  double mean, const std::function<bool(vtkIdType)>& owned, double sums[4])
{
  std::fill(sums, sums + 4, 0.0);
  for (vtkIdType i = 0, numPoints = topology.GetNumberOfPoints(); i < numPoints; ++i)
  {
    const double ri = residuals[i] - mean;
    if (!std::isfinite(ri) || !owned(i))
    {
      continue;
    }
    sums[0] += ri * ri;
    sums[1] += 1.0;
    const vtkIdType* ids = topology.NeighborsBegin(i);
    for (vtkIdType k = 0, nk = topology.NeighborCount(i); k < nk; ++k)
    {
      const double rj = residuals[ids[k]] - mean;
      if (std::isfinite(rj))
      {
        sums[2] += ri * rj;
        sums[3] += 1.0;
      }
    }
  }
}

void AutoIteration::Initialize(const MeshTopology& topology)
{
  this->Normals.Initialize(topology);
}

vtkIdType AutoIteration::FilterNormals(
  const MeshTopology& topology, const double* current, const NormalFilterSettings& filter)
{
  return this->Normals.FilteredNormals(topology, current, filter);
}

vtkIdType AutoIteration::Run(const MeshTopology& topology, const double* input,
  const double* current, double* next, const unsigned char* movable,
  const NormalFilterSettings& filter, const AutoSettings& settings,
  std::vector<AutoOutcome>& outcomes)
{
  const vtkIdType degenerate = this->Normals.FilteredNormals(topology, current, filter);
  this->Move(topology, input, current, next, movable, settings, outcomes);
  return degenerate;
}

void AutoIteration::Move(const MeshTopology& topology, const double* input,
  const double* current, double* next, const unsigned char* movable,
  const AutoSettings& settings, std::vector<AutoOutcome>& outcomes)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  const double* faceNormals = this->Normals.GetFaceNormals().data();
  const double* normals = this->Normals.GetVertexNormals().data();
  outcomes.assign(static_cast<size_t>(numPoints), AutoOutcome());
  const double* data = settings.FitToInput ? input : current;
  if (settings.Tangential > 0.0)
  {
    // Tangential relaxation first: each interior vertex towards the centroid of its 1-ring,
    // within the tangent plane of its filtered normal. Undoes the tangential part of noise along
    // a viewing direction, which folds faces that the moves along the normals cannot unfold.
    // The fit then places the relaxed vertex on the surface, so polynomial surfaces of the fit's
    // order stay fixed points.
    this->Scratch.assign(current, current + 3 * numPoints);
    const double* fitted = current;
    double* relaxed = this->Scratch.data();
    const double* vn = normals;
    vtkSMPTools::For(0, numPoints, 1024, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double* n = vn + 3 * i;
        double d[3];
        if (!movable[i] || topology.IsBoundary(i) || topology.IsNonManifold(i) ||
          !IsDefined(n) || !topology.NeighborCentroid(i, fitted, d))
        {
          continue;
        }
        const double* xi = fitted + 3 * i;
        for (int a = 0; a < 3; ++a)
        {
          d[a] -= xi[a];
        }
        const double along = Dot(d, n);
        for (int a = 0; a < 3; ++a)
        {
          relaxed[3 * i + a] = xi[a] + settings.Tangential * (d[a] - along * n[a]);
        }
      }
    });
  }
  const double* start = settings.Tangential > 0.0 ? this->Scratch.data() : current;
  vtkSMPThreadLocal<AutoVertexUpdater> updaters;
  vtkSMPTools::For(0, numPoints, 1024, [&](vtkIdType begin, vtkIdType end) {
    AutoVertexUpdater& updater = updaters.Local();
    updater.Initialize(numPoints);
    for (vtkIdType i = begin; i < end; ++i)
    {
      double* x = next + 3 * i;
      if (!movable[i])
      {
        std::copy(current + 3 * i, current + 3 * i + 3, x);
        continue;
      }
      outcomes[i] = updater.Update(
        topology, start, data, faceNormals, normals + 3 * i, i, settings, x);
    }
  });
}

//------------------------------------------------------------------------------
double AutoKernelSigma(double noiseLevel)
{
  return std::max(1.3, std::min(AutoKernelSigmaMaximum, 5.5 * noiseLevel));
}

bool AutoKeepsSmoothBranch(
  double smoothCovariance, double sharpCovariance, double smoothEnergy, double sharpEnergy)
{
  return std::abs(smoothCovariance) <= std::abs(sharpCovariance) && smoothEnergy <= sharpEnergy;
}

double AutoOtherBranchWeight(
  double smoothCovariance, double sharpCovariance, double smoothEnergy, double sharpEnergy)
{
  const bool smoothWhiter = std::abs(smoothCovariance) <= std::abs(sharpCovariance);
  return smoothWhiter && !(smoothEnergy <= sharpEnergy) ? 1.0 / 4.0 : 1.0 / 16.0;
}

} // namespace polysmooth
