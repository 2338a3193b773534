#include "vtkReflectionLinesFilter.h"

#include "vtkPolySmoothDistributed.h"
#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"

#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkReflectionLinesFilter);

namespace
{
constexpr double Pi = 3.14159265358979323846;
// |r . A| and |r . B| both below this: the ray looks at the vanishing point of the lines.
constexpr double VanishingTolerance = 1e-12;
// Smallest angle between light lines and view direction, in degrees (see SetLightDirection).
constexpr double MinimumLightViewAngle = 1.0;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

bool IsFinite(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// Unit copy of @p v; false (and (0, 0, 0)) when v is zero or not finite.
bool Normalize(const double v[3], double out[3])
{
  const double len = std::sqrt(Dot(v, v));
  if (!(len > 0.0) || !std::isfinite(len))
  {
    out[0] = out[1] = out[2] = 0.0;
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = v[c] / len;
  }
  return true;
}

// Why a point has no value; counted for the warning.
enum PointStatus : unsigned char
{
  Defined = 0,
  NonFinitePoint,
  NoNormal,
  AtCamera,
  AtVanishingPoint,
  NumberOfStatuses
};

/// The mapping of the class text, in one place: view ray, reflection, angle around L, phase.
struct ReflectionModel
{
  bool Perspective = false;
  double View[3];   // V, unit
  double Camera[3]; // C
  double A[3];      // unit component of -V perpendicular to L
  double B[3];      // L x A
  double StripeCount = 1.0;

  PointStatus Evaluate(const double x[3], const double n[3], double r[3], double& phase) const
  {
    if (!IsFinite(x))
    {
      return NonFinitePoint;
    }
    if (!polysmooth::IsDefined(n))
    {
      return NoNormal;
    }
    double d[3] = { this->View[0], this->View[1], this->View[2] };
    if (this->Perspective)
    {
      const double ray[3] = { x[0] - this->Camera[0], x[1] - this->Camera[1],
        x[2] - this->Camera[2] };
      if (!Normalize(ray, d))
      {
        return AtCamera;
      }
    }
    const double dn = 2.0 * Dot(d, n);
    for (int c = 0; c < 3; ++c)
    {
      r[c] = d[c] - dn * n[c];
    }
    const double ra = Dot(r, this->A);
    const double rb = Dot(r, this->B);
    if (std::abs(ra) < VanishingTolerance && std::abs(rb) < VanishingTolerance)
    {
      return AtVanishingPoint;
    }
    phase = this->StripeCount * std::atan2(rb, ra) / (2.0 * Pi);
    return Defined;
  }

  static double Stripe(double phase) { return phase - std::floor(phase) < 0.5 ? 1.0 : 0.0; }
};

/// Builds the model from the filter's parameters; on failure @p error says what to change.
bool BuildModel(vtkReflectionLinesFilter* self, ReflectionModel& model, std::string& error)
{
  double light[3];
  if (!Normalize(self->GetViewDirection(), model.View))
  {
    error = "ViewDirection is zero or not finite: set the direction of view, from the eye into "
            "the scene (vtkCamera::GetDirectionOfProjection()).";
    return false;
  }
  if (!Normalize(self->GetLightDirection(), light))
  {
    error = "LightDirection is zero or not finite: set the direction of the light lines.";
    return false;
  }
  model.Perspective = self->GetViewMode() == vtkReflectionLinesFilter::CAMERA_POSITION;
  std::copy(self->GetCameraPosition(), self->GetCameraPosition() + 3, model.Camera);
  if (model.Perspective && !IsFinite(model.Camera))
  {
    error = "CameraPosition is not finite: set the position of the eye.";
    return false;
  }
  double sine[3];
  Cross(model.View, light, sine);
  if (std::sqrt(Dot(sine, sine)) < std::sin(MinimumLightViewAngle * Pi / 180.0))
  {
    error = "LightDirection is parallel to ViewDirection (within 1 degree): light lines seen "
            "end-on all meet where the surface faces the viewer. Choose light lines across the "
            "view, e.g. perpendicular to the view direction.";
    return false;
  }
  const double toEye = -Dot(model.View, light);
  const double a[3] = { -model.View[0] - toEye * light[0], -model.View[1] - toEye * light[1],
    -model.View[2] - toEye * light[2] };
  Normalize(a, model.A);
  Cross(light, model.A, model.B);
  model.StripeCount = self->GetStripeCount();
  return true;
}

/// Unit normals from a point data array; undefined (0, 0, 0) where zero or not finite.
void NormalsFromArray(vtkDataArray* array, std::vector<double>& normals)
{
  const auto tuples = vtk::DataArrayTupleRange<3>(array);
  normals.resize(3 * static_cast<size_t>(tuples.size()));
  vtkSMPTools::For(0, tuples.size(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const auto t = tuples[p];
      const double n[3] = { static_cast<double>(t[0]), static_cast<double>(t[1]),
        static_cast<double>(t[2]) };
      Normalize(n, normals.data() + 3 * p);
    }
  });
}

/// Normals of the local polynomial fits, the vertex normal where no fit could be made.
struct FittedNormals
{
  const polysmooth::MeshTopology& Topology;
  const double* Points;
  const double* VertexNormals;
  const double* MedianNormals;
  polysmooth::FitSettings Settings;
  double* Normals;
  unsigned char* Unfitted;
  vtkSMPThreadLocal<polysmooth::VertexFitter> Fitters;

  FittedNormals(const polysmooth::MeshTopology& topology, const double* points,
    const double* vertexNormals, const double* medianNormals,
    const polysmooth::FitSettings& settings, double* normals, unsigned char* unfitted)
    : Topology(topology)
    , Points(points)
    , VertexNormals(vertexNormals)
    , MedianNormals(medianNormals)
    , Settings(settings)
    , Normals(normals)
    , Unfitted(unfitted)
  {
  }

  void Initialize() { this->Fitters.Local().Initialize(this->Topology.GetNumberOfPoints()); }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    polysmooth::VertexFitter& fitter = this->Fitters.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      double* n = this->Normals + 3 * i;
      this->Unfitted[i] = 0;
      const double* vertexNormal = this->VertexNormals + 3 * i;
      if (!polysmooth::IsDefined(vertexNormal))
      {
        std::fill(n, n + 3, 0.0);
        continue;
      }
      polysmooth::LocalFrame frame;
      polysmooth::PolynomialFit fit;
      if (fitter.Fit(this->Topology, this->Points, this->VertexNormals, this->MedianNormals, i,
            this->Settings, frame, fit))
      {
        polysmooth::SurfaceDifferentials differentials;
        polysmooth::ComputeDifferentials(fit, frame, differentials);
        if (Normalize(differentials.Normal, n))
        {
          continue;
        }
      }
      std::copy(vertexNormal, vertexNormal + 3, n);
      this->Unfitted[i] = 1;
    }
  }

  void Reduce() {}
};

struct OutputArrays
{
  vtkDoubleArray* Stripe;
  vtkDoubleArray* Phase;
  vtkDoubleArray* Direction; // null when not generated
};

/// Adds the output arrays to @p pd, every point without a value.
OutputArrays AddUndefinedArrays(vtkPointData* pd, vtkIdType numPoints, bool direction)
{
  vtkNew<vtkDoubleArray> stripe;
  stripe->SetName("ReflectionStripe");
  stripe->SetNumberOfTuples(numPoints);
  stripe->Fill(0.5);
  vtkNew<vtkDoubleArray> phase;
  phase->SetName("ReflectionPhase");
  phase->SetNumberOfTuples(numPoints);
  phase->Fill(std::numeric_limits<double>::quiet_NaN());
  OutputArrays arrays{ stripe, phase, nullptr };
  pd->AddArray(phase);
  pd->SetScalars(stripe);
  if (direction)
  {
    vtkNew<vtkDoubleArray> reflected;
    reflected->SetName("ReflectedDirection");
    reflected->SetNumberOfComponents(3);
    reflected->SetNumberOfTuples(numPoints);
    reflected->Fill(0.0);
    pd->AddArray(reflected);
    arrays.Direction = reflected;
  }
  return arrays;
}

/// Evaluates the model at every point into the output arrays.
void Reflect(const ReflectionModel& model, const std::vector<double>& points,
  const std::vector<double>& normals, const OutputArrays& out, std::vector<unsigned char>& status)
{
  const vtkIdType numPoints = static_cast<vtkIdType>(status.size());
  double* stripe = out.Stripe->GetPointer(0);
  double* phase = out.Phase->GetPointer(0);
  double* direction = out.Direction ? out.Direction->GetPointer(0) : nullptr;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      double r[3], value;
      status[p] = model.Evaluate(points.data() + 3 * p, normals.data() + 3 * p, r, value);
      if (status[p] != Defined)
      {
        continue;
      }
      phase[p] = value;
      stripe[p] = ReflectionModel::Stripe(value);
      if (direction)
      {
        std::copy(r, r + 3, direction + 3 * p);
      }
    }
  });
}
} // namespace

//------------------------------------------------------------------------------
vtkReflectionLinesFilter::vtkReflectionLinesFilter() = default;

//------------------------------------------------------------------------------
int vtkReflectionLinesFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  this->NumberOfUndefinedPoints = 0;
  this->NumberOfUnfittedPoints = 0;

  // Invalid cells dropped first, with one warning; the input stays as it is.
  const vtkSmartPointer<vtkPolyData> validInput =
    polysmooth::ValidCells(input, this, this->NumberOfInvalidCells);
  input = validInput;
  // Distributed: the canonically numbered piece (vtkPolySmoothDistributed.h).
  polysmooth::DistributedMesh distributed;
  input = distributed.Initialize(
    input, this, this->NormalSource == FITTED_NORMALS ? this->FitWidth + 1 : 1);

  // Per point, for the global counts: the reflection status (empty: no point has a value) and
  // whether the fitted normal fell back to the vertex normal.
  std::vector<unsigned char> status, unfitted;
  const auto compute = [&]() {
    // Every exit below leaves the arrays in place, without values where none could be computed.
    output->CopyStructure(input);
    output->GetPointData()->PassData(input->GetPointData());
    output->GetCellData()->PassData(input->GetCellData());
    output->GetFieldData()->PassData(input->GetFieldData());
    const vtkIdType numPoints = input->GetNumberOfPoints();
    const OutputArrays arrays = AddUndefinedArrays(
      output->GetPointData(), numPoints, this->GenerateReflectedDirection != 0);
    this->NumberOfUndefinedPoints = numPoints;

    ReflectionModel model;
    std::string error;
    if (!BuildModel(this, model, error))
    {
      vtkErrorMacro(<< error << " Every point is left without a value.");
      return;
    }
    if (numPoints == 0)
    {
      vtkWarningMacro("The input has no points: no reflection lines to compute.");
      return;
    }

    // Normals, 3 doubles a point, (0, 0, 0) where there is none.
    const std::vector<double> points = polysmooth::CopyPoints(input);
    std::vector<double> normals;
    vtkDataArray* inputNormals = input->GetPointData()->GetNormals();
    if (inputNormals && inputNormals->GetNumberOfComponents() != 3)
    {
      vtkWarningMacro("The active point normals \""
        << (inputNormals->GetName() ? inputNormals->GetName() : "") << "\" have "
        << inputNormals->GetNumberOfComponents() << " components instead of 3; they are ignored.");
      inputNormals = nullptr;
    }
    if (this->NormalSource == MESH_NORMALS && inputNormals)
    {
      NormalsFromArray(inputNormals, normals);
    }
    else
    {
      polysmooth::MeshTopology topology;
      if (!topology.Build(input, points.data()))
      {
        if (topology.NumberOfNonFiniteFaces > 0)
        {
          vtkWarningMacro("Every polygon uses a point with NaN or Inf coordinates, so there are no "
                          "normals to reflect about. Every point is left without a value.");
        }
        else
        {
          const char* why = this->NormalSource == FITTED_NORMALS
            ? "FITTED_NORMALS needs polygons"
            : "there are no active point normals either";
          vtkWarningMacro("The input has no polygons or triangle strips (only "
            << input->GetNumberOfVerts() << " verts and " << input->GetNumberOfLines()
            << " lines), so there are no normals to reflect about (" << why
            << "). Every point is left without a value.");
        }
        return;
      }
      std::vector<double> faceNormals, vertexNormals;
      polysmooth::ComputeFaceNormals(topology, points.data(), faceNormals);
      polysmooth::ComputeVertexNormals(topology, points.data(), faceNormals.data(), vertexNormals);
      if (this->NormalSource == MESH_NORMALS)
      {
        normals.swap(vertexNormals);
      }
      else
      {
        std::vector<double> medianNormals;
        polysmooth::ComputeMedianNormals(
          topology, faceNormals.data(), vertexNormals.data(), medianNormals);
        const polysmooth::FitSettings settings{ this->FitOrder, this->FitWidth,
          this->FitErosionAngle };
        normals.resize(3 * static_cast<size_t>(numPoints));
        unfitted.assign(static_cast<size_t>(numPoints), 0);
        FittedNormals fitter(topology, points.data(), vertexNormals.data(), medianNormals.data(),
          settings, normals.data(), unfitted.data());
        vtkSMPTools::For(0, numPoints, fitter);
        this->NumberOfUnfittedPoints = std::count(unfitted.begin(), unfitted.end(), 1);
      }
    }
    this->UpdateProgress(0.5);
  #if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    if (this->CheckAbort())
  #else
    if (this->GetAbortExecute())
  #endif
    {
      return;
    }

    status.assign(static_cast<size_t>(numPoints), Defined);
    Reflect(model, points, normals, arrays, status);
    this->UpdateProgress(1.0);

    std::array<vtkIdType, NumberOfStatuses> counts{};
    for (const unsigned char s : status)
    {
      ++counts[s];
    }
    this->NumberOfUndefinedPoints = numPoints - counts[Defined];
    if (this->NumberOfUnfittedPoints > 0)
    {
      vtkWarningMacro(<< this->NumberOfUnfittedPoints
                      << " vertices could not be fitted at any order (too few neighbours or a "
                         "degenerate neighbourhood) and use their angle-weighted vertex normal. A "
                         "larger FitWidth or FitErosionAngle, or a lower FitOrder, helps.");
    }
    if (this->NumberOfUndefinedPoints > 0)
    {
      const char* reasons[NumberOfStatuses] = { nullptr, " with NaN or Inf coordinates",
        " without a normal (used by no polygon, only by zero-area faces, or with a zero or "
        "non-finite input normal)",
        " at the camera position", " reflecting straight along the light lines" };
      std::string why;
      for (int s = NonFinitePoint; s < NumberOfStatuses; ++s)
      {
        if (counts[s] > 0)
        {
          why += (why.empty() ? "" : ", ") + std::to_string(counts[s]) + reasons[s];
        }
      }
      vtkWarningMacro(<< this->NumberOfUndefinedPoints
                      << " points have no value (ReflectionPhase NaN, ReflectionStripe 0.5): "
                      << why << ".");
    }
  };
  compute();

  // Distributed: every rank gets here, also those that returned early from compute().
  if (distributed.IsParallel())
  {
    vtkIdType undefinedOwned = 0, unfittedOwned = 0;
    for (vtkIdType p = 0, n = input->GetNumberOfPoints(); p < n; ++p)
    {
      if (distributed.IsOwned(p))
      {
        undefinedOwned += status.empty() || status[p] != Defined;
        unfittedOwned += !unfitted.empty() && unfitted[p] == 1;
      }
    }
    this->NumberOfUndefinedPoints = distributed.SumCount(undefinedOwned);
    this->NumberOfUnfittedPoints = distributed.SumCount(unfittedOwned);
  }
  distributed.RemoveAddedCells(output); // the input piece's points and cells only
  return 1;
}

//------------------------------------------------------------------------------
int vtkReflectionLinesFilter::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Distributed: one ghost level says which rank owns the points pieces share; the filter
  // fetches the fitted rings (up to FitWidth + 1, the growth fallback) itself.
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  polysmooth::RequestGhostLevels(inputVector, outputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkReflectionLinesFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewMode: "
     << (this->ViewMode == VIEW_DIRECTION ? "ViewDirection" : "CameraPosition") << "\n";
  os << indent << "ViewDirection: (" << this->ViewDirection[0] << ", " << this->ViewDirection[1]
     << ", " << this->ViewDirection[2] << ")\n";
  os << indent << "CameraPosition: (" << this->CameraPosition[0] << ", "
     << this->CameraPosition[1] << ", " << this->CameraPosition[2] << ")\n";
  os << indent << "LightDirection: (" << this->LightDirection[0] << ", "
     << this->LightDirection[1] << ", " << this->LightDirection[2] << ")\n";
  os << indent << "StripeCount: " << this->StripeCount << "\n";
  os << indent << "NormalSource: "
     << (this->NormalSource == MESH_NORMALS ? "MeshNormals" : "FittedNormals") << "\n";
  os << indent << "FitOrder: " << this->FitOrder << "\n";
  os << indent << "FitWidth: " << this->FitWidth << "\n";
  os << indent << "FitErosionAngle: " << this->FitErosionAngle << "\n";
  os << indent << "GenerateReflectedDirection: "
     << (this->GenerateReflectedDirection ? "On" : "Off") << "\n";
  os << indent << "NumberOfUndefinedPoints: " << this->NumberOfUndefinedPoints << "\n";
  os << indent << "NumberOfUnfittedPoints: " << this->NumberOfUnfittedPoints << "\n";
}
