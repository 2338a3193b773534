#include "vtkVertexDisplacementFilter.h"

#include "vtkPolySmoothDistributed.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkVertexDisplacementFilter);

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

bool IsFinite(const double* x)
{
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Distance(const double* a, const double* b)
{
  const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  return std::sqrt(Dot(d, d));
}

// Distance from c to the segment [a, b].
double DistanceToSegment(const double* c, const double* a, const double* b)
{
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double length2 = Dot(ab, ab);
  const double t = length2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(ac, ab) / length2)) : 0.0;
  const double foot[3] = { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] };
  return Distance(c, foot);
}

// Positions, topology and normals of one input surface.
struct Surface
{
  std::vector<double> Points;
  polysmooth::MeshTopology Topology;
  bool HasFaces = false;
  std::vector<double> FaceNormals;
  std::vector<double> VertexNormals;

  void Build(vtkPolyData* mesh)
  {
    this->Points = polysmooth::CopyPoints(mesh);
    this->HasFaces = this->Topology.Build(mesh, this->Points.data());
  }

  void BuildNormals()
  {
    polysmooth::ComputeFaceNormals(this->Topology, this->Points.data(), this->FaceNormals);
    polysmooth::ComputeVertexNormals(
      this->Topology, this->Points.data(), this->FaceNormals.data(), this->VertexNormals);
  }
};

// Per-point output: the displacement vector, its magnitude and the signed measure
// (NormalDisplacement or SignedDistance). NaN where the point is not measured.
struct PointResults
{
  std::vector<double> Displacement;
  std::vector<double> Magnitude;
  std::vector<double> Signed;

  explicit PointResults(vtkIdType numberOfPoints)
    : Displacement(3 * static_cast<size_t>(numberOfPoints), NaN)
    , Magnitude(static_cast<size_t>(numberOfPoints), NaN)
    , Signed(static_cast<size_t>(numberOfPoints), NaN)
  {
  }
};

// d = x' - x per point id, and d . n with n the reference vertex normal.
struct SameTopologyWorker
{
  const Surface& Reference;
  const double* Deformed;
  PointResults& Results;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const double* x = this->Reference.Points.data() + 3 * p;
      const double* y = this->Deformed + 3 * p;
      if (!IsFinite(x) || !IsFinite(y))
      {
        continue;
      }
      double* d = this->Results.Displacement.data() + 3 * p;
      d[0] = y[0] - x[0];
      d[1] = y[1] - x[1];
      d[2] = y[2] - x[2];
      this->Results.Magnitude[p] = std::sqrt(Dot(d, d));
      const double* n = this->Reference.VertexNormals.data() + 3 * p;
      if (polysmooth::IsDefined(n))
      {
        this->Results.Signed[p] = Dot(d, n);
      }
    }
  }
};

/**
 * Angle-weighted pseudonormal of the reference surface at c, a point of face f (not normalized):
 * the vertex normal at a vertex, the sum of the face normals along an edge, the face normal
 * inside. Falls back to the face normal where the vertex or edge normal is undefined.
 */
void PseudoNormal(const Surface& surface, vtkIdType f, const double* c, double normal[3])
{
  const polysmooth::MeshTopology& topology = surface.Topology;
  const double* points = surface.Points.data();
  const vtkIdType* ids = topology.FaceBegin(f);
  const vtkIdType n = topology.FaceSize(f);
  double longest = 0.0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    longest = std::max(longest, Distance(points + 3 * ids[k], points + 3 * ids[(k + 1) % n]));
  }
  const double tolerance = 1e-9 * longest;
  const double* faceNormal = surface.FaceNormals.data() + 3 * f;
  std::copy(faceNormal, faceNormal + 3, normal);

  for (vtkIdType k = 0; k < n; ++k)
  {
    if (Distance(c, points + 3 * ids[k]) <= tolerance)
    {
      const double* vertexNormal = surface.VertexNormals.data() + 3 * ids[k];
      if (polysmooth::IsDefined(vertexNormal))
      {
        std::copy(vertexNormal, vertexNormal + 3, normal);
      }
      return;
    }
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType a = ids[k], b = ids[(k + 1) % n];
    if (DistanceToSegment(c, points + 3 * a, points + 3 * b) > tolerance)
    {
      continue;
    }
    // Faces holding both ends: the intersection of two sorted lists.
    double sum[3] = { 0.0, 0.0, 0.0 };
    const vtkIdType* fa = topology.PointFacesBegin(a);
    const vtkIdType* fb = topology.PointFacesBegin(b);
    const vtkIdType* faEnd = fa + topology.PointFaceCount(a);
    const vtkIdType* fbEnd = fb + topology.PointFaceCount(b);
    while (fa != faEnd && fb != fbEnd)
    {
      if (*fa < *fb)
      {
        ++fa;
      }
      else if (*fb < *fa)
      {
        ++fb;
      }
      else
      {
        const double* m = surface.FaceNormals.data() + 3 * (*fa);
        sum[0] += m[0];
        sum[1] += m[1];
        sum[2] += m[2];
        ++fa;
        ++fb;
      }
    }
    if (polysmooth::IsDefined(sum))
    {
      std::copy(sum, sum + 3, normal);
    }
    return;
  }
}

// Closest point of the reference surface to each deformed vertex, signed by the pseudonormal.
class ClosestPointWorker
{
public:
  ClosestPointWorker(vtkStaticCellLocator* locator, const Surface& reference,
    const double* deformed, PointResults& results)
    : Locator(locator)
    , Reference(reference)
    , Deformed(deformed)
    , Results(results)
  {
  }

  void Initialize() {}

  void operator()(vtkIdType begin, vtkIdType end)
  {
    vtkGenericCell* cell = this->Cell.Local();
    for (vtkIdType p = begin; p < end; ++p)
    {
      const double* x = this->Deformed + 3 * p;
      if (!IsFinite(x))
      {
        continue;
      }
      double c[3];
      vtkIdType face = -1;
      int subId = 0;
      double dist2 = 0.0;
      this->Locator->FindClosestPoint(x, c, cell, face, subId, dist2);
      if (face < 0 || !IsFinite(c))
      {
        continue;
      }
      double* d = this->Results.Displacement.data() + 3 * p;
      d[0] = x[0] - c[0];
      d[1] = x[1] - c[1];
      d[2] = x[2] - c[2];
      const double distance = std::sqrt(Dot(d, d));
      double normal[3];
      PseudoNormal(this->Reference, face, c, normal);
      this->Results.Magnitude[p] = distance;
      this->Results.Signed[p] = Dot(d, normal) < 0.0 ? -distance : distance;
    }
  }

  void Reduce() {}

private:
  vtkStaticCellLocator* Locator;
  const Surface& Reference;
  const double* Deformed;
  PointResults& Results;
  vtkSMPThreadLocalObject<vtkGenericCell> Cell;
};

// The reference faces as a data set for the locator, cell id = face id. Points used by no face
// get a finite stand-in so that non-finite coordinates do not spoil the locator's bounds.
vtkSmartPointer<vtkPolyData> MakeLocatorSurface(const Surface& surface)
{
  const polysmooth::MeshTopology& topology = surface.Topology;
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  const double* standIn = surface.Points.data() + 3 * topology.FaceBegin(0)[0];
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    points->SetPoint(p, topology.IsReferenced(p) ? surface.Points.data() + 3 * p : standIn);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(topology.GetNumberOfFaces(),
    topology.FaceBegin(topology.GetNumberOfFaces()) - topology.FaceBegin(0));
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    polys->InsertNextCell(topology.FaceSize(f), topology.FaceBegin(f));
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

struct Statistics
{
  double Mean = NaN;
  double RMS = NaN;
  double Max = NaN;
  double P95 = NaN;
  vtkIdType Count = 0;
};

// Over the finite magnitudes, summed in point order.
Statistics ComputeStatistics(const std::vector<double>& magnitudes)
{
  std::vector<double> measured;
  measured.reserve(magnitudes.size());
  std::copy_if(magnitudes.begin(), magnitudes.end(), std::back_inserter(measured),
    [](double m) { return std::isfinite(m); });
  Statistics s;
  s.Count = static_cast<vtkIdType>(measured.size());
  if (measured.empty())
  {
    return s;
  }
  double sum = 0.0, sum2 = 0.0, largest = 0.0;
  for (double m : measured)
  {
    sum += m;
    sum2 += m * m;
    largest = std::max(largest, m);
  }
  const double n = static_cast<double>(measured.size());
  s.Mean = sum / n;
  s.RMS = std::sqrt(sum2 / n);
  s.Max = largest;
  // Nearest rank: the k-th smallest, k = ceil(0.95 n), 1-based.
  const size_t rank = (95 * measured.size() + 99) / 100;
  std::nth_element(measured.begin(), measured.begin() + (rank - 1), measured.end());
  s.P95 = measured[rank - 1];
  return s;
}

void AddPointArray(
  vtkPolyData* output, const char* name, int components, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  output->GetPointData()->AddArray(array);
}

void AddFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  output->GetFieldData()->AddArray(array);
}

vtkIdType CountNonFinite(const std::vector<double>& values)
{
  return static_cast<vtkIdType>(
    std::count_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }));
}
} // namespace

vtkVertexDisplacementFilter::vtkVertexDisplacementFilter()
{
  this->SetNumberOfInputPorts(2);
  this->ResetFigures();
}

void vtkVertexDisplacementFilter::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkVertexDisplacementFilter::SetReferenceData(vtkDataObject* data)
{
  this->SetInputData(0, data);
}

void vtkVertexDisplacementFilter::SetDeformedConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkVertexDisplacementFilter::SetDeformedData(vtkDataObject* data)
{
  this->SetInputData(1, data);
}

const char* vtkVertexDisplacementFilter::GetModeAsString() const
{
  return this->Mode == CLOSEST_POINT ? "ClosestPoint" : "SameTopology";
}

int vtkVertexDisplacementFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  // Optional so that a missing input gets this filter's message rather than the executive's.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkVertexDisplacementFilter::ResetFigures()
{
  this->MeanDisplacement = NaN;
  this->RMSDisplacement = NaN;
  this->MaxDisplacement = NaN;
  this->P95Displacement = NaN;
  this->VolumeChangePercent = NaN;
  this->ReferenceVolume = NaN;
  this->DeformedVolume = NaN;
  this->NumberOfMeasuredPoints = 0;
}

bool vtkVertexDisplacementFilter::CheckInputs(vtkPolyData* reference, vtkPolyData* deformed)
{
  if (!reference)
  {
    vtkErrorMacro("No reference surface: connect it to input port 0 with "
                  "SetReferenceConnection() or SetInputConnection(0, ...).");
    return false;
  }
  if (!deformed)
  {
    vtkErrorMacro("No deformed surface: connect it to input port 1 with "
                  "SetDeformedConnection() or SetInputConnection(1, ...).");
    return false;
  }
  const vtkIdType numReference = reference->GetNumberOfPoints();
  const vtkIdType numDeformed = deformed->GetNumberOfPoints();
  if (numDeformed == 0)
  {
    vtkWarningMacro("The deformed surface has no points: nothing to measure, the output is empty.");
    return false;
  }
  if (this->Mode == SAME_TOPOLOGY && numReference != numDeformed)
  {
    vtkErrorMacro("SameTopology mode pairs the points by id, but the reference has "
      << numReference << " points and the deformed surface " << numDeformed
      << ". Use SetModeToClosestPoint() to compare meshes with different points.");
    return false;
  }
  if (this->Mode == SAME_TOPOLOGY && reference->GetNumberOfCells() != deformed->GetNumberOfCells())
  {
    vtkWarningMacro("The reference has "
      << reference->GetNumberOfCells() << " cells and the deformed surface "
      << deformed->GetNumberOfCells() << "; the points are still paired by id.");
  }
  return true;
}

int vtkVertexDisplacementFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* deformed = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ResetFigures();
  output->Initialize();
  // Invalid cells dropped first, with one warning per input; the inputs stay as they are.
  vtkIdType invalid[2] = { 0, 0 };
  const vtkSmartPointer<vtkPolyData> validReference =
    polysmooth::ValidCells(reference, this, invalid[0], "The reference surface");
  const vtkSmartPointer<vtkPolyData> validDeformed =
    polysmooth::ValidCells(deformed, this, invalid[1], "The deformed surface");
  this->NumberOfInvalidCells = invalid[0] + invalid[1];
  reference = validReference;
  deformed = validDeformed;
  // Distributed: canonically numbered pieces, global figures; an empty piece takes part.
  polysmooth::DistributedMesh distributedReference, distributed;
  reference = distributedReference.Initialize(reference, this);
  deformed = distributed.Initialize(deformed, this);
  const bool emptyPiece = distributed.IsParallel() && reference && deformed &&
    reference->GetNumberOfPoints() == 0 && deformed->GetNumberOfPoints() == 0;
  if (!distributed.Everywhere(emptyPiece || this->CheckInputs(reference, deformed)))
  {
    return 1;
  }

  Surface referenceSurface, deformedSurface;
  referenceSurface.Build(reference);
  deformedSurface.Build(deformed);
  if (this->Mode == CLOSEST_POINT && !distributed.Anywhere(referenceSurface.HasFaces))
  {
    vtkErrorMacro("ClosestPoint mode needs a reference surface, but the reference has no usable "
                  "polygon or triangle strip (none, or all with non-finite points).");
    return 1;
  }
  if (referenceSurface.HasFaces)
  {
    referenceSurface.BuildNormals();
  }
  else
  {
    referenceSurface.VertexNormals.assign(referenceSurface.Points.size(), 0.0);
  }
  this->UpdateProgress(0.2);

  const vtkIdType numPoints = deformed->GetNumberOfPoints();
  PointResults results(numPoints);
  const char* signedName = nullptr;
  if (this->Mode == SAME_TOPOLOGY)
  {
    SameTopologyWorker worker{ referenceSurface, deformedSurface.Points.data(), results };
    vtkSMPTools::For(0, numPoints, worker);
    signedName = "NormalDisplacement";
  }
  else if (!referenceSurface.HasFaces) // distributed: a piece without faces measures nothing
  {
    signedName = "SignedDistance";
  }
  else
  {
    vtkSmartPointer<vtkPolyData> locatorSurface = MakeLocatorSurface(referenceSurface);
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(locatorSurface);
    locator->BuildLocator();
    ClosestPointWorker worker(locator, referenceSurface, deformedSurface.Points.data(), results);
    vtkSMPTools::For(0, numPoints, worker);
    signedName = "SignedDistance";
  }
  this->UpdateProgress(0.8);

  const vtkIdType unmeasured = CountNonFinite(results.Magnitude);
  if (unmeasured > 0)
  {
    vtkWarningMacro(<< unmeasured << " of " << numPoints << " points could not be measured ("
                    << (this->Mode == SAME_TOPOLOGY
                           ? "non-finite coordinates in the reference or the deformed surface"
                           : "non-finite coordinates in the deformed surface")
                    << "); their arrays hold NaN and the statistics leave them out.");
  }
  if (this->Mode == CLOSEST_POINT && referenceSurface.Topology.NumberOfNonFiniteFaces > 0)
  {
    vtkWarningMacro(<< referenceSurface.Topology.NumberOfNonFiniteFaces
                    << " reference faces use points with non-finite coordinates and are left "
                       "out of the closest-point search.");
  }
  if (this->Mode == SAME_TOPOLOGY)
  {
    const vtkIdType noNormal = CountNonFinite(results.Signed) - unmeasured;
    if (noNormal > 0)
    {
      vtkWarningMacro(<< noNormal
                      << " reference vertices have no normal (used by no "
                         "non-degenerate polygon); NormalDisplacement is NaN there.");
    }
  }

  Statistics statistics = ComputeStatistics(results.Magnitude);
  distributed.Statistics(results.Magnitude, 95, statistics.Count, statistics.Mean,
    statistics.RMS, statistics.Max, statistics.P95);
  this->NumberOfMeasuredPoints = statistics.Count;
  this->MeanDisplacement = statistics.Mean;
  this->RMSDisplacement = statistics.RMS;
  this->MaxDisplacement = statistics.Max;
  this->P95Displacement = statistics.P95;
  distributedReference.ClosedVolume(
    referenceSurface.Topology, referenceSurface.Points.data(), this->ReferenceVolume);
  distributed.ClosedVolume(
    deformedSurface.Topology, deformedSurface.Points.data(), this->DeformedVolume);
  if (std::isfinite(this->ReferenceVolume) && std::isfinite(this->DeformedVolume) &&
    this->ReferenceVolume != 0.0)
  {
    // Magnitudes: an inward-facing pair that grows still gains volume.
    this->VolumeChangePercent = 100.0 *
      (std::abs(this->DeformedVolume) - std::abs(this->ReferenceVolume)) /
      std::abs(this->ReferenceVolume);
  }

  output->ShallowCopy(deformed);
  AddPointArray(output, "Displacement", 3, results.Displacement);
  AddPointArray(output, "DisplacementMagnitude", 1, results.Magnitude);
  AddPointArray(output, signedName, 1, results.Signed);
  // The other mode's array would be stale if the deformed input carried one.
  output->GetPointData()->RemoveArray(
    this->Mode == SAME_TOPOLOGY ? "SignedDistance" : "NormalDisplacement");
  // The signed figure is what a displacement map shows (paper Figs. 7, 9, 11).
  output->GetPointData()->SetActiveScalars(signedName);
  AddFieldValue(output, "MeanDisplacement", this->MeanDisplacement);
  AddFieldValue(output, "RMSDisplacement", this->RMSDisplacement);
  AddFieldValue(output, "MaxDisplacement", this->MaxDisplacement);
  AddFieldValue(output, "P95Displacement", this->P95Displacement);
  if (std::isfinite(this->VolumeChangePercent))
  {
    AddFieldValue(output, "VolumeChangePercent", this->VolumeChangePercent);
  }
  else
  {
    output->GetFieldData()->RemoveArray("VolumeChangePercent");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVertexDisplacementFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "MeanDisplacement: " << this->MeanDisplacement << "\n";
  os << indent << "RMSDisplacement: " << this->RMSDisplacement << "\n";
  os << indent << "MaxDisplacement: " << this->MaxDisplacement << "\n";
  os << indent << "P95Displacement: " << this->P95Displacement << "\n";
  os << indent << "VolumeChangePercent: " << this->VolumeChangePercent << "\n";
  os << indent << "ReferenceVolume: " << this->ReferenceVolume << "\n";
  os << indent << "DeformedVolume: " << this->DeformedVolume << "\n";
  os << indent << "NumberOfMeasuredPoints: " << this->NumberOfMeasuredPoints << "\n";
}//------------------------------------------------------------------------------
int vtkVertexDisplacementFilter::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Distributed: all faces of the owned points (normals, closedness), a margin for the search.
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  const int levels = this->Mode == CLOSEST_POINT ? 2 : 1;
  polysmooth::RequestGhostLevels(inputVector, outputVector, levels, 0);
  polysmooth::RequestGhostLevels(inputVector, outputVector, levels, 1);
  return 1;
}


