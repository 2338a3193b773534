#include "vtkMeshCurvatures.h"

#include "vtkPolySmoothDistributed.h"
#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMeshCurvatures);

namespace
{
using polysmooth::MeshTopology;

constexpr double NotANumber = std::numeric_limits<double>::quiet_NaN();
constexpr double TwoPi = 6.283185307179586476925;

// Per point results, NaN until computed.
struct Curvatures
{
  std::vector<double> Mean, Gauss, Maximum, Minimum;
  std::vector<double> MaximumDirection, MinimumDirection; // 3 values a point

  explicit Curvatures(vtkIdType n)
    : Mean(static_cast<size_t>(n), NotANumber)
    , Gauss(Mean)
    , Maximum(Mean)
    , Minimum(Mean)
    , MaximumDirection(3 * static_cast<size_t>(n), NotANumber)
    , MinimumDirection(MaximumDirection)
  {
  }

  // Principal curvatures from H and K when the method gives no better.
  void Set(vtkIdType i, double mean, double gauss)
  {
    const double disc = std::sqrt(std::max(0.0, mean * mean - gauss));
    this->Set(i, mean, gauss, mean + disc, mean - disc, nullptr, nullptr);
  }

  void Set(vtkIdType i, double mean, double gauss, double kmax, double kmin, const double* dmax,
    const double* dmin)
  {
    if (!std::isfinite(mean) || !std::isfinite(gauss) || !std::isfinite(kmax) ||
      !std::isfinite(kmin))
    {
      return;
    }
    this->Mean[i] = mean;
    this->Gauss[i] = gauss;
    this->Maximum[i] = kmax;
    this->Minimum[i] = kmin;
    if (dmax && dmin)
    {
      std::copy(dmax, dmax + 3, this->MaximumDirection.begin() + 3 * i);
      std::copy(dmin, dmin + 3, this->MinimumDirection.begin() + 3 * i);
    }
  }
};

// 1 where the faces around a point do not form a single closed fan: boundary or non-manifold
// edges, or several fans meeting at the point (their edges all look manifold).
std::vector<unsigned char> FindBoundaryVertices(const MeshTopology& topology)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  std::vector<unsigned char> boundary(static_cast<size_t>(numPoints), 0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<std::pair<vtkIdType, int>> spokes; // (other end of an edge at p, local face)
    std::vector<int> parent;
    for (vtkIdType p = begin; p < end; ++p)
    {
      if (topology.IsBoundary(p) || topology.IsNonManifold(p))
      {
        boundary[p] = 1;
        continue;
      }
      const vtkIdType numFaces = topology.PointFaceCount(p);
      if (numFaces == 0)
      {
        continue;
      }
      spokes.clear();
      const vtkIdType* faces = topology.PointFacesBegin(p);
      for (vtkIdType k = 0; k < numFaces; ++k)
      {
        const vtkIdType* ids = topology.FaceBegin(faces[k]);
        const vtkIdType n = topology.FaceSize(faces[k]);
        for (vtkIdType j = 0; j < n; ++j)
        {
          if (ids[j] == p)
          {
            spokes.emplace_back(ids[(j + 1) % n], static_cast<int>(k));
            spokes.emplace_back(ids[(j + n - 1) % n], static_cast<int>(k));
          }
        }
      }
      std::sort(spokes.begin(), spokes.end());
      // Faces sharing a spoke belong to one fan: union them, then count the fans.
      parent.resize(static_cast<size_t>(numFaces));
      std::iota(parent.begin(), parent.end(), 0);
      auto root = [&parent](int a) {
        while (parent[a] != a)
        {
          a = parent[a] = parent[parent[a]];
        }
        return a;
      };
      for (size_t k = 1; k < spokes.size(); ++k)
      {
        if (spokes[k].first == spokes[k - 1].first)
        {
          parent[root(spokes[k].second)] = root(spokes[k - 1].second);
        }
      }
      int fans = 0;
      for (int k = 0; k < static_cast<int>(numFaces); ++k)
      {
        fans += root(k) == k ? 1 : 0;
      }
      boundary[p] = fans > 1 ? 1 : 0;
    }
  });
  return boundary;
}

// Sums of Meyer et al.'s operators over the triangles around a vertex.
struct OneRingSums
{
  double Laplacian[3] = { 0.0, 0.0, 0.0 }; // sum (cot alpha + cot beta)(x_i - x_j)
  double Angle = 0.0;                      // sum of the angles at x_i
  double Area = 0.0;                       // mixed Voronoi area

  // Triangle (x_i, x_b, x_c); false when it has no area (its cotangents are undefined).
  bool AddTriangle(const double* xi, const double* xb, const double* xc)
  {
    const double eb[3] = { xb[0] - xi[0], xb[1] - xi[1], xb[2] - xi[2] };
    const double ec[3] = { xc[0] - xi[0], xc[1] - xi[1], xc[2] - xi[2] };
    const double ebc[3] = { xc[0] - xb[0], xc[1] - xb[1], xc[2] - xb[2] };
    double normal[3];
    vtkMath::Cross(eb, ec, normal);
    const double twiceArea = std::sqrt(vtkMath::Dot(normal, normal));
    const double lb2 = vtkMath::Dot(eb, eb), lc2 = vtkMath::Dot(ec, ec);
    const double lbc2 = vtkMath::Dot(ebc, ebc);
    // The criterion of ComputeFaceNormals, so "degenerate" means the same everywhere.
    if (!(twiceArea > 1e-12 * (lb2 + lc2 + lbc2)) || !std::isfinite(twiceArea))
    {
      return false;
    }
    const double dotI = vtkMath::Dot(eb, ec);   // |eb||ec| cos(angle at i)
    const double dotB = -vtkMath::Dot(eb, ebc); // at x_b, between x_i - x_b and x_c - x_b
    const double dotC = vtkMath::Dot(ec, ebc);  // at x_c, between x_i - x_c and x_b - x_c
    const double cotB = dotB / twiceArea; // opposite edge (i, c)
    const double cotC = dotC / twiceArea; // opposite edge (i, b)
    for (int k = 0; k < 3; ++k)
    {
      this->Laplacian[k] -= cotB * ec[k] + cotC * eb[k];
    }
    this->Angle += std::atan2(twiceArea, dotI);
    if (dotI >= 0.0 && dotB >= 0.0 && dotC >= 0.0)
    {
      this->Area += (lc2 * cotB + lb2 * cotC) / 8.0; // Voronoi region inside the triangle
    }
    else
    {
      this->Area += twiceArea / (dotI < 0.0 ? 4.0 : 8.0); // half or a quarter of the triangle
    }
    return true;
  }
};

// Meyer, Desbrun, Schroder, Barr at every interior vertex.
struct OneRingOperator
{
  const MeshTopology& Topology;
  const double* Points;
  const double* VertexNormals;
  const unsigned char* Boundary;
  Curvatures& Out;
  unsigned char* Degenerate; // 1 where a face around the vertex has no area

  void operator()(vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->Degenerate[i] = 0;
      const double* n = this->VertexNormals + 3 * i;
      if (this->Boundary[i] || !this->Topology.IsReferenced(i) || !polysmooth::IsDefined(n))
      {
        continue;
      }
      OneRingSums sums;
      if (!this->Accumulate(i, sums) || !(sums.Area > 0.0))
      {
        this->Degenerate[i] = 1;
        continue;
      }
      const double mean = vtkMath::Dot(sums.Laplacian, n) / (4.0 * sums.Area);
      const double gauss = (TwoPi - sums.Angle) / sums.Area;
      this->Out.Set(i, mean, gauss);
    }
  }

  // Polygons as fans from their first vertex; only the triangles that hold vertex i count.
  bool Accumulate(vtkIdType i, OneRingSums& sums) const
  {
    const double* xi = this->Points + 3 * i;
    const vtkIdType* faces = this->Topology.PointFacesBegin(i);
    for (vtkIdType k = 0, nk = this->Topology.PointFaceCount(i); k < nk; ++k)
    {
      const vtkIdType* ids = this->Topology.FaceBegin(faces[k]);
      const vtkIdType size = this->Topology.FaceSize(faces[k]);
      for (vtkIdType t = 1; t + 1 < size; ++t)
      {
        const vtkIdType tri[3] = { ids[0], ids[t], ids[t + 1] };
        for (int c = 0; c < 3; ++c)
        {
          if (tri[c] == i &&
            !sums.AddTriangle(
              xi, this->Points + 3 * tri[(c + 1) % 3], this->Points + 3 * tri[(c + 2) % 3]))
          {
            return false;
          }
        }
      }
    }
    return true;
  }
};

// The shared per-vertex fit, then the differential geometry of the fitted surface.
struct FittedOperator
{
  const MeshTopology& Topology;
  const double* Points;
  const double* VertexNormals;
  const double* MedianNormals;
  polysmooth::FitSettings Settings;
  Curvatures& Out;
  unsigned char* Failed; // 1 where no fit of order 2 or more could be made
  vtkSMPThreadLocal<polysmooth::VertexFitter> Fitters;

  FittedOperator(const MeshTopology& topology, const double* points, const double* vertexNormals,
    const double* medianNormals, const polysmooth::FitSettings& settings, Curvatures& out,
    unsigned char* failed)
    : Topology(topology)
    , Points(points)
    , VertexNormals(vertexNormals)
    , MedianNormals(medianNormals)
    , Settings(settings)
    , Out(out)
    , Failed(failed)
  {
  }

  void Initialize() { this->Fitters.Local().Initialize(this->Topology.GetNumberOfPoints()); }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    polysmooth::VertexFitter& fitter = this->Fitters.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->Failed[i] = 0;
      if (!this->Topology.IsReferenced(i))
      {
        continue;
      }
      polysmooth::LocalFrame frame;
      polysmooth::PolynomialFit fit;
      // A plane (order 1) has no curvature to report: it is a failure here, not a zero.
      if (!fitter.Fit(this->Topology, this->Points, this->VertexNormals, this->MedianNormals, i,
            this->Settings, frame, fit) ||
        fit.Order < 2)
      {
        this->Failed[i] = 1;
        continue;
      }
      polysmooth::SurfaceDifferentials d;
      polysmooth::ComputeDifferentials(fit, frame, d);
      this->Out.Set(
        i, d.Mean, d.Gauss, d.Maximum, d.Minimum, d.MaximumDirection, d.MinimumDirection);
      this->Failed[i] = std::isfinite(this->Out.Mean[i]) ? 0 : 1;
    }
  }

  void Reduce() {}
};

void ReportTopology(vtkMeshCurvatures* self, const MeshTopology& topology)
{
  if (topology.NumberOfSkippedCells > 0)
  {
    vtkWarningWithObjectMacro(self,
      << topology.NumberOfSkippedCells
      << " polygons or strips have fewer than 3 points and were ignored.");
  }
  if (topology.NumberOfNonFinitePoints > 0)
  {
    vtkWarningWithObjectMacro(self,
      << topology.NumberOfNonFinitePoints
      << " points have NaN or Inf coordinates: their curvatures are NaN, and the "
      << topology.NumberOfNonFiniteFaces
      << " faces using them were left out, so their neighbours act as boundary vertices.");
  }
  if (topology.NumberOfDuplicateFaces > 0)
  {
    vtkWarningWithObjectMacro(self,
      << topology.NumberOfDuplicateFaces
      << " faces repeat the vertices of another face and were left out of the computation. "
         "vtkCleanPolyData removes them.");
  }
  if (topology.NumberOfNonManifoldEdges > 0)
  {
    vtkWarningWithObjectMacro(self,
      << topology.NumberOfNonManifoldEdges
      << " edges are shared by more than two faces (non-manifold); their vertices are "
         "flagged in BoundaryVertex.");
  }
  if (topology.NumberOfUnreferencedPoints > 0)
  {
    vtkWarningWithObjectMacro(self,
      << topology.NumberOfUnreferencedPoints
      << " points are used by no polygon; their curvatures are NaN.");
  }
}

vtkSmartPointer<vtkDoubleArray> MakeArray(
  const char* name, int components, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return vtkSmartPointer<vtkDoubleArray>(array.GetPointer());
}

void WriteArrays(vtkMeshCurvatures* self, vtkPolyData* output, const Curvatures& curvatures,
  const std::vector<unsigned char>& boundary)
{
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(MakeArray("Gauss_Curvature", 1, curvatures.Gauss));
  if (self->GetGeneratePrincipalCurvatures())
  {
    pd->AddArray(MakeArray("Maximum_Curvature", 1, curvatures.Maximum));
    pd->AddArray(MakeArray("Minimum_Curvature", 1, curvatures.Minimum));
  }
  if (self->GetGeneratePrincipalDirections() && self->GetMethod() == vtkMeshCurvatures::FITTED)
  {
    pd->AddArray(MakeArray("Maximum_Direction", 3, curvatures.MaximumDirection));
    pd->AddArray(MakeArray("Minimum_Direction", 3, curvatures.MinimumDirection));
  }
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("BoundaryVertex");
  flags->SetNumberOfTuples(static_cast<vtkIdType>(boundary.size()));
  std::copy(boundary.begin(), boundary.end(), flags->GetPointer(0));
  pd->AddArray(flags);
  pd->AddArray(MakeArray("Mean_Curvature", 1, curvatures.Mean));
  pd->SetActiveScalars("Mean_Curvature");
}

} // namespace

//------------------------------------------------------------------------------
int vtkMeshCurvatures::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  // Invalid cells dropped first, with one warning; the input stays as it is.
  const vtkSmartPointer<vtkPolyData> validInput =
    polysmooth::ValidCells(input, this, this->NumberOfInvalidCells);
  input = validInput;
  // Distributed: the canonically numbered piece, owned points, global counts.
  polysmooth::DistributedMesh distributed;
  input = distributed.Initialize(input, this, this->Method == FITTED ? this->FitWidth + 1 : 1);
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());

  const vtkIdType numPoints = input->GetNumberOfPoints();
  Curvatures curvatures(numPoints);
  std::vector<unsigned char> boundary(static_cast<size_t>(numPoints), 0);
  this->NumberOfBoundaryVertices = 0;
  this->NumberOfUndefinedVertices = numPoints;
  // Whatever happens below, the output has every array, NaN where nothing could be computed.
  auto finish = [&]() {
    WriteArrays(this, output, curvatures, boundary);
    vtkIdType counts[2] = { 0, 0 }; // boundary, undefined: owned points of all ranks
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      counts[0] += distributed.IsOwned(p) && boundary[p] == 1;
      counts[1] += distributed.IsOwned(p) && std::isnan(curvatures.Mean[p]);
    }
    this->NumberOfBoundaryVertices = distributed.SumCount(counts[0]);
    this->NumberOfUndefinedVertices = distributed.SumCount(counts[1]);
    distributed.RemoveAddedCells(output); // the input piece's points and cells only
    return 1;
  };

  if (numPoints == 0)
  {
    vtkWarningMacro("The input has no points: no curvature to compute.");
    return finish();
  }
  const std::vector<double> points = polysmooth::CopyPoints(input);
  MeshTopology topology;
  if (!topology.Build(input, points.data()))
  {
    if (topology.NumberOfNonFiniteFaces > 0)
    {
      vtkWarningMacro("Every polygon uses a point with NaN or Inf coordinates: the curvatures "
                      "are NaN everywhere.");
    }
    else
    {
      vtkWarningMacro("The input has no polygons or triangle strips (only "
        << input->GetNumberOfVerts() << " verts and " << input->GetNumberOfLines()
        << " lines): curvature needs a surface mesh, the curvatures are NaN everywhere.");
    }
    return finish();
  }
  ReportTopology(this, topology);
  boundary = FindBoundaryVertices(topology);

  std::vector<double> faceNormals, vertexNormals;
  const vtkIdType degenerateFaces =
    polysmooth::ComputeFaceNormals(topology, points.data(), faceNormals);
  polysmooth::ComputeVertexNormals(topology, points.data(), faceNormals.data(), vertexNormals);
  this->UpdateProgress(0.1);

  // Batches between which progress is reported and an abort is honoured.
  auto runInBatches = [&](auto& functor) {
    const vtkIdType batch = std::max<vtkIdType>(1, (numPoints + 9) / 10);
    for (vtkIdType begin = 0; begin < numPoints; begin += batch)
    {
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
      if (this->CheckAbort())
#else
      if (this->GetAbortExecute())
#endif
      {
        return false;
      }
      const vtkIdType end = std::min(numPoints, begin + batch);
      vtkSMPTools::For(begin, end, functor);
      this->UpdateProgress(0.1 + 0.85 * static_cast<double>(end) / static_cast<double>(numPoints));
    }
    return true;
  };

  std::vector<unsigned char> undefined(static_cast<size_t>(numPoints), 0);
  if (this->Method == ONE_RING)
  {
    OneRingOperator oneRing{ topology, points.data(), vertexNormals.data(), boundary.data(),
      curvatures, undefined.data() };
    if (!runInBatches(oneRing))
    {
      return finish();
    }
    const vtkIdType count = std::count(undefined.begin(), undefined.end(), 1);
    if (count > 0)
    {
      vtkWarningMacro(<< count
                      << " vertices touch a face of zero area (" << degenerateFaces
                      << " such faces, or triangles of a polygon's fan); their one-ring "
                         "curvatures are NaN. Remove degenerate faces first (vtkCleanPolyData) "
                         "or use the FITTED method.");
    }
    const vtkIdType referenced = numPoints - topology.NumberOfUnreferencedPoints;
    if (std::count(boundary.begin(), boundary.end(), 1) == referenced)
    {
      vtkWarningMacro("Every vertex is on a boundary, so the one-ring curvatures are NaN "
                      "everywhere. Points repeated along seams (as in STL files) cut the mesh "
                      "open: merge them with vtkCleanPolyData, or use the FITTED method.");
    }
  }
  else
  {
    if (degenerateFaces > 0)
    {
      vtkWarningMacro(<< degenerateFaces
                      << " faces have zero area; they are left out of the normals.");
    }
    std::vector<double> medianNormals;
    polysmooth::ComputeMedianNormals(
      topology, faceNormals.data(), vertexNormals.data(), medianNormals);
    const polysmooth::FitSettings settings{ this->FitOrder, this->FitWidth, this->ErosionAngle };
    FittedOperator fitted(topology, points.data(), vertexNormals.data(), medianNormals.data(),
      settings, curvatures, undefined.data());
    if (!runInBatches(fitted))
    {
      return finish();
    }
    const vtkIdType count = std::count(undefined.begin(), undefined.end(), 1);
    if (count > 0)
    {
      vtkWarningMacro(<< count
                      << " vertices could not be fitted with a polynomial of order 2 or more "
                         "(too few neighbours after erosion, or a degenerate neighbourhood); "
                         "their curvatures are NaN. A larger FitWidth or ErosionAngle helps.");
    }
  }
  return finish();
}

//------------------------------------------------------------------------------
int vtkMeshCurvatures::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Distributed: one ghost level says which rank owns the points pieces share; the filter
  // fetches the fitted rings (up to FitWidth + 1, the growth fallback) itself.
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  polysmooth::RequestGhostLevels(inputVector, outputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshCurvatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == ONE_RING ? "OneRing" : "Fitted") << "\n";
  os << indent << "FitOrder: " << this->FitOrder << "\n";
  os << indent << "FitWidth: " << this->FitWidth << "\n";
  os << indent << "ErosionAngle: " << this->ErosionAngle << "\n";
  os << indent << "GeneratePrincipalCurvatures: "
     << (this->GeneratePrincipalCurvatures ? "On" : "Off") << "\n";
  os << indent << "GeneratePrincipalDirections: "
     << (this->GeneratePrincipalDirections ? "On" : "Off") << "\n";
  os << indent << "NumberOfBoundaryVertices: " << this->NumberOfBoundaryVertices << "\n";
  os << indent << "NumberOfUndefinedVertices: " << this->NumberOfUndefinedVertices << "\n";
}
