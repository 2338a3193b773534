#include "vtkPolySmoothLocalFit.h"

#include "vtkPolySmoothNormals.h"

// vtk_eigen.h is not in every VTK install; the project links Eigen3 directly.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>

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

template <int M>
bool FitFixed(const double* uvw, int n, double radius, PolynomialFit& fit)
{
  constexpr int K = NumberOfCoefficients(M);
  // (A^T A)(a, b) = sum s^(pa+pb) t^(qa+qb) depends only on the summed exponents, so the
  // normal equations need just the moments of order <= 2M: 28 sums for a cubic instead of 55.
  constexpr int Moments = NumberOfCoefficients(2 * M);
  using MatrixK = Eigen::Matrix<double, K, K>;
  using VectorK = Eigen::Matrix<double, K, 1>;
  double moments[Moments] = {};
  VectorK atb = VectorK::Zero();
  double btb = 0.0;
  const double inverseRadius = 1.0 / radius;
  for (int k = 0; k < n; ++k)
  {
    const double* x = uvw + 3 * k;
    double sp[2 * M + 1], tp[2 * M + 1];
    sp[0] = tp[0] = 1.0;
    sp[1] = x[0] * inverseRadius;
    tp[1] = x[1] * inverseRadius;
    for (int e = 2; e <= 2 * M; ++e)
    {
      sp[e] = sp[e - 1] * sp[1];
      tp[e] = tp[e - 1] * tp[1];
    }
    int index = 0;
    for (int d = 0; d <= 2 * M; ++d)
    {
      for (int q = 0; q <= d; ++q)
      {
        moments[index++] += sp[d - q] * tp[q];
      }
    }
    const double h = x[2];
    index = 0;
    for (int d = 0; d <= M; ++d)
    {
      for (int q = 0; q <= d; ++q)
      {
        atb[index++] += h * sp[d - q] * tp[q];
      }
    }
    btb += h * h;
  }
  // Lower triangle only: LDLT<..., Lower> reads no more.
  MatrixK ata;
  for (int da = 0, a = 0; da <= M; ++da)
  {
    for (int qa = 0; qa <= da; ++qa, ++a)
    {
      for (int db = 0, b = 0; db <= da && b <= a; ++db)
      {
        for (int qb = 0; qb <= db && b <= a; ++qb, ++b)
        {
          ata(a, b) = moments[CoefficientIndex(da - qa + db - qb, qa + qb)];
        }
      }
    }
  }
  Eigen::LDLT<MatrixK, Eigen::Lower> ldlt(ata);
  if (ldlt.info() != Eigen::Success)
  {
    return false;
  }
  const VectorK d = ldlt.vectorD();
  const double largest = d.cwiseAbs().maxCoeff();
  if (!(d.minCoeff() > 1e-12 * largest))
  {
    return false;
  }
  const VectorK a = ldlt.solve(atb);
  if (!a.allFinite())
  {
    return false;
  }
  fit.Order = M;
  fit.NumberOfPoints = n;
  fit.Radius = radius;
  fit.RMSResidual = std::sqrt(std::max(0.0, btb - a.dot(atb)) / n);
  std::fill(fit.Coefficients, fit.Coefficients + MaximumCoefficients, 0.0);
  std::copy(a.data(), a.data() + K, fit.Coefficients);
  return true;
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
  const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
  uvw[0] = Dot(this->U, d);
  uvw[1] = Dot(this->V, d);
  uvw[2] = Dot(this->W, d);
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
  switch (order)
  {
    case 1:
      return FitFixed<1>(uvw, n, radius, fit);
    case 2:
      return FitFixed<2>(uvw, n, radius, fit);
    case 3:
      return FitFixed<3>(uvw, n, radius, fit);
    case 4:
      return FitFixed<4>(uvw, n, radius, fit);
    case 5:
      return FitFixed<5>(uvw, n, radius, fit);
    default:
      return FitFixed<6>(uvw, n, radius, fit);
  }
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

void VertexFitter::Initialize(vtkIdType numberOfPoints)
{
  this->Collector.Initialize(numberOfPoints);
}

void VertexFitter::AppendKept(const double* points, const double* vertexNormals,
  const LocalFrame& frame, size_t from, double cosine, bool erode)
{
  const std::vector<vtkIdType>& ids = this->Collector.Points();
  for (size_t k = from; k < ids.size(); ++k)
  {
    const vtkIdType j = ids[k];
    const double* nj = vertexNormals + 3 * j;
    // Eroded when the angle to m_i is strictly greater than the threshold; back-facing
    // neighbours never fit a height field over the tangent plane.
    const double c = Dot(nj, frame.W);
    if ((erode && (!IsDefined(nj) || c < cosine)) || c < 0.0)
    {
      continue;
    }
    double uvw[3];
    frame.ToLocal(points + 3 * j, uvw);
    this->Local.push_back(uvw[0]);
    this->Local.push_back(uvw[1]);
    this->Local.push_back(uvw[2]);
  }
}

bool VertexFitter::Fit(const MeshTopology& topology, const double* points,
  const double* vertexNormals, const double* medianNormals, vtkIdType i,
  const FitSettings& settings, LocalFrame& frame, PolynomialFit& fit)
{
  this->Covered = false;
  const double* m = medianNormals + 3 * i;
  if (!IsDefined(m))
  {
    return false;
  }
  // u from the incident edge most nearly perpendicular to m.
  const double* xi = points + 3 * i;
  const vtkIdType* ring = topology.NeighborsBegin(i);
  double bestEdge[3] = { 0.0, 0.0, 0.0 };
  double bestSine = -1.0;
  for (vtkIdType k = 0, nk = topology.NeighborCount(i); k < nk; ++k)
  {
    const double* xj = points + 3 * ring[k];
    const double e[3] = { xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2] };
    const double len2 = Dot(e, e);
    if (!(len2 > 0.0))
    {
      continue;
    }
    double c[3];
    Cross(m, e, c);
    const double sine2 = Dot(c, c) / len2;
    if (sine2 > bestSine)
    {
      bestSine = sine2;
      std::copy(e, e + 3, bestEdge);
    }
  }
  if (!(bestSine > 1e-12) || !frame.Set(xi, m, bestEdge))
  {
    return false;
  }

  const bool erode = settings.ErosionAngle < 180.0;
  const double cosine = std::cos(settings.ErosionAngle * 3.14159265358979323846 / 180.0);
  this->Collector.Collect(topology, i, settings.Width);
  this->Covered = this->Collector.GetNumberOfRings() < settings.Width;
  this->Local.clear();
  this->Local.resize(3, 0.0);
  this->AppendKept(points, vertexNormals, frame, 0, cosine, erode);
  auto count = [this]() { return static_cast<int>(this->Local.size() / 3); };

  const int order = std::max(1, std::min(settings.Order, MaximumOrder));
  if (FitPolynomial(order, this->Local.data(), count(), fit))
  {
    return true;
  }
  const size_t before = this->Collector.Points().size();
  if (this->Collector.Grow(topology))
  {
    this->AppendKept(points, vertexNormals, frame, before, cosine, erode);
    if (FitPolynomial(order, this->Local.data(), count(), fit))
    {
      return true;
    }
  }
  for (int lower = order - 1; lower >= 1; --lower)
  {
    if (FitPolynomial(lower, this->Local.data(), count(), fit))
    {
      return true;
    }
  }
  return false;
}

} // namespace polysmooth
