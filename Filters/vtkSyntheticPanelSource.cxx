#include "vtkSyntheticPanelSource.h"

#include "vtkPolySmoothNoiseStream.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkSyntheticPanelSource);

namespace
{

// Shape coefficients, documented in the header.
constexpr double SlantDegrees = 6.0;
constexpr double LineHeightFraction = 0.55;
constexpr double A = 0.04;
constexpr double P0 = -0.25;
constexpr double P1 = 0.06;
constexpr double P2 = 0.2;
constexpr double QUpper = 0.2;
constexpr double QLower = -0.12;

/// The two patches z = L F+-(s, t) over the panel's xy rectangle.
class PanelShape
{
public:
  PanelShape(const double size[2], double angleDegrees)
    : Scale(0.5 * (size[0] + size[1]))
    , CenterX(0.5 * size[0])
    , CenterY(LineHeightFraction * size[1])
    , Cos(std::cos(vtkMath::RadiansFromDegrees(SlantDegrees)))
    , Sin(std::sin(vtkMath::RadiansFromDegrees(SlantDegrees)))
    , K(std::sqrt(1.0 + A * A) * std::tan(0.5 * vtkMath::RadiansFromDegrees(angleDegrees)))
  {
  }

  /// Signed distance L t from (x, y) to the line, in the xy plane.
  double Distance(double x, double y) const
  {
    return -(x - this->CenterX) * this->Sin + (y - this->CenterY) * this->Cos;
  }

  /// Height z(x, y); with @p normal, also the unit upward normal of the point's patch.
  double Height(double x, double y, double* normal = nullptr) const
  {
    const double dx = x - this->CenterX, dy = y - this->CenterY;
    const double s = (dx * this->Cos + dy * this->Sin) / this->Scale;
    const double t = (-dx * this->Sin + dy * this->Cos) / this->Scale;
    const bool upper = t >= 0.0;
    const double k = upper ? -this->K : this->K;
    const double q = upper ? QUpper : QLower;
    const double p = P0 + s * (P1 + s * P2);
    if (normal)
    {
      // dz/ds and dz/dt in the rotated frame (z = L F, s and t scaled by L: slopes are F's).
      const double ds = A + t * t * (P1 + 2.0 * P2 * s);
      const double dt = k + t * (2.0 * p + 3.0 * q * t);
      const double gx = ds * this->Cos - dt * this->Sin;
      const double gy = ds * this->Sin + dt * this->Cos;
      const double norm = std::sqrt(gx * gx + gy * gy + 1.0);
      normal[0] = -gx / norm;
      normal[1] = -gy / norm;
      normal[2] = 1.0 / norm;
    }
    return this->Scale * (A * s + t * (k + t * (p + q * t)));
  }

private:
  double Scale, CenterX, CenterY, Cos, Sin, K;
};

/// Grid coordinates of the panel: x_i = i W / (nx - 1), y_j = j H / (ny - 1).
struct Grid
{
  vtkIdType Nx, Ny;
  double W, H;
  double X(vtkIdType i) const { return (this->W * i) / (this->Nx - 1); }
  double Y(vtkIdType j) const { return (this->H * j) / (this->Ny - 1); }
};

/// Clean points, 3 doubles a point, one grid row at a time.
struct CleanPointsFunctor
{
  const Grid& G;
  const PanelShape& Shape;
  double* Points;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      const double y = this->G.Y(j);
      for (vtkIdType i = 0; i < this->G.Nx; ++i)
      {
        const double x = this->G.X(i);
        const vtkIdType p = i + this->G.Nx * j;
        this->Points[3 * p] = x;
        this->Points[3 * p + 1] = y;
        this->Points[3 * p + 2] = this->Shape.Height(x, y);
      }
    }
  }
};

double Length(const double* a, const double* b)
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
}

/// Sum of the lengths of the edges that start in each row (the row's horizontal edges, the
/// vertical edges to the next row and the diagonals of the row's squares), one sum a row.
struct RowEdgeLengthFunctor
{
  const Grid& G;
  const double* Points;
  double* RowSums;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->G.Nx;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      double sum = 0.0;
      for (vtkIdType i = 0; i < nx; ++i)
      {
        const vtkIdType a = i + nx * j;
        if (i + 1 < nx)
        {
          sum += Length(this->Points + 3 * a, this->Points + 3 * (a + 1));
        }
        if (j + 1 < this->G.Ny)
        {
          sum += Length(this->Points + 3 * a, this->Points + 3 * (a + nx));
          if (i + 1 < nx)
          {
            const bool even = (i + j) % 2 == 0;
            const vtkIdType from = even ? a : a + 1, to = even ? a + nx + 1 : a + nx;
            sum += Length(this->Points + 3 * from, this->Points + 3 * to);
          }
        }
      }
      this->RowSums[j] = sum;
    }
  }
};

/// Output points (clean points moved by sigma g_p along their patch normal) and distances to
/// the line (from the clean points).
template <typename Real>
struct OutputPointsFunctor
{
  const PanelShape& Shape;
  const polysmooth::NoiseStream& Noise;
  double Sigma;
  const double* Clean;
  Real* Output;
  Real* Distances;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const double* x = this->Clean + 3 * p;
      this->Distances[p] = static_cast<Real>(this->Shape.Distance(x[0], x[1]));
      double offset[3] = { 0.0, 0.0, 0.0 };
      if (this->Sigma > 0.0)
      {
        double normal[3];
        this->Shape.Height(x[0], x[1], normal);
        const double d = this->Sigma * this->Noise.Normal(static_cast<std::uint64_t>(p));
        offset[0] = d * normal[0];
        offset[1] = d * normal[1];
        offset[2] = d * normal[2];
      }
      for (int c = 0; c < 3; ++c)
      {
        this->Output[3 * p + c] = static_cast<Real>(x[c] + offset[c]);
      }
    }
  }
};

/// Two triangles a grid square, along alternating diagonals, one grid row of squares at a time.
struct TrianglesFunctor
{
  const Grid& G;
  vtkIdType* Connectivity;
  vtkIdType* Offsets;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->G.Nx;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      for (vtkIdType i = 0; i + 1 < nx; ++i)
      {
        const vtkIdType face = 2 * (i + (nx - 1) * j);
        const vtkIdType a = i + nx * j, b = a + 1, c = a + nx + 1, d = a + nx;
        const vtkIdType even[6] = { a, b, c, a, c, d }, odd[6] = { a, b, d, b, c, d };
        std::copy_n((i + j) % 2 == 0 ? even : odd, 6, this->Connectivity + 3 * face);
        this->Offsets[face] = 3 * face;
        this->Offsets[face + 1] = 3 * face + 3;
      }
    }
  }
};

std::vector<double> MakeCleanPoints(const Grid& grid, const PanelShape& shape)
{
  std::vector<double> clean(3 * grid.Nx * grid.Ny);
  vtkSMPTools::For(0, grid.Ny, CleanPointsFunctor{ grid, shape, clean.data() });
  return clean;
}

/// Mean length of the distinct edges; row sums are added in row order, so the result does not
/// depend on the number of threads.
double ComputeMeanEdgeLength(const Grid& grid, const std::vector<double>& clean)
{
  std::vector<double> rowSums(grid.Ny);
  vtkSMPTools::For(0, grid.Ny, RowEdgeLengthFunctor{ grid, clean.data(), rowSums.data() });
  double total = 0.0;
  for (double rowSum : rowSums)
  {
    total += rowSum;
  }
  const vtkIdType edges =
    (grid.Nx - 1) * grid.Ny + grid.Nx * (grid.Ny - 1) + (grid.Nx - 1) * (grid.Ny - 1);
  return total / static_cast<double>(edges);
}

/// Output points and "DistanceToCharacterLine" as ArrayT (vtkFloatArray or vtkDoubleArray).
template <typename ArrayT>
vtkSmartPointer<vtkDataArray> MakeOutputPoints(const PanelShape& shape, const polysmooth::NoiseStream& noise,
  double sigma, const std::vector<double>& clean, vtkPoints* points)
{
  using Real = typename ArrayT::ValueType;
  const vtkIdType n = static_cast<vtkIdType>(clean.size() / 3);
  auto coordinates = vtkSmartPointer<ArrayT>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  auto distances = vtkSmartPointer<ArrayT>::New();
  distances->SetName("DistanceToCharacterLine");
  distances->SetNumberOfValues(n);
  if (coordinates->GetNumberOfTuples() != n || distances->GetNumberOfTuples() != n)
  {
    throw std::bad_alloc();
  }
  vtkSMPTools::For(0, n,
    OutputPointsFunctor<Real>{ shape, noise, sigma, clean.data(), coordinates->GetPointer(0),
      distances->GetPointer(0) });
  points->SetData(coordinates);
  return distances;
}

vtkSmartPointer<vtkCellArray> MakeTriangles(const Grid& grid)
{
  const vtkIdType faces = 2 * (grid.Nx - 1) * (grid.Ny - 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * faces);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(faces + 1);
  if (connectivity->GetNumberOfValues() != 3 * faces || offsets->GetNumberOfValues() != faces + 1)
  {
    throw std::bad_alloc();
  }
  vtkSMPTools::For(0, grid.Ny - 1,
    TrianglesFunctor{ grid, connectivity->GetPointer(0), offsets->GetPointer(0) });
  offsets->SetValue(faces, 3 * faces);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}

} // namespace

//------------------------------------------------------------------------------
vtkSyntheticPanelSource::vtkSyntheticPanelSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkSyntheticPanelSource::SetResolution(int nx, int ny)
{
  nx = std::min(std::max(nx, 2), 65536);
  ny = std::min(std::max(ny, 2), 65536);
  if (nx != this->Resolution[0] || ny != this->Resolution[1])
  {
    this->Resolution[0] = nx;
    this->Resolution[1] = ny;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkSyntheticPanelSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  output->Initialize();
  if (!(this->Size[0] > 0.0 && this->Size[1] > 0.0 && std::isfinite(this->Size[0]) &&
        std::isfinite(this->Size[1])))
  {
    vtkErrorMacro("Size must be two positive finite lengths, got " << this->Size[0] << " x "
                                                                  << this->Size[1]
                                                                  << "; the output is empty.");
    return 1;
  }

  const Grid grid{ this->Resolution[0], this->Resolution[1], this->Size[0], this->Size[1] };
  const PanelShape shape(this->Size, this->CharacterLineAngle);
  vtkNew<vtkPoints> points;
  vtkSmartPointer<vtkDataArray> distances;
  vtkSmartPointer<vtkCellArray> polys;
  double meanEdgeLength = 0.0;
  try
  {
    const std::vector<double> clean = MakeCleanPoints(grid, shape);
    this->UpdateProgress(0.3);
    meanEdgeLength = ComputeMeanEdgeLength(grid, clean);
    this->UpdateProgress(0.5);

    const polysmooth::NoiseStream noise(static_cast<std::uint64_t>(this->Seed));
    const double sigma = this->NoiseLevel * meanEdgeLength;
    distances = this->OutputPointsPrecision == SINGLE_PRECISION
      ? MakeOutputPoints<vtkFloatArray>(shape, noise, sigma, clean, points)
      : MakeOutputPoints<vtkDoubleArray>(shape, noise, sigma, clean, points);
    this->UpdateProgress(0.7);
    polys = MakeTriangles(grid);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Not enough memory for a " << grid.Nx << " x " << grid.Ny
                                             << " panel; lower Resolution. The output is empty.");
    return 1;
  }

  vtkNew<vtkDoubleArray> meanEdgeLengthArray;
  meanEdgeLengthArray->SetName("MeanEdgeLength");
  meanEdgeLengthArray->InsertNextValue(meanEdgeLength);

  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(distances);
  output->GetFieldData()->AddArray(meanEdgeLengthArray);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSyntheticPanelSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "CharacterLineAngle: " << this->CharacterLineAngle << "\n";
  os << indent << "NoiseLevel: " << this->NoiseLevel << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
