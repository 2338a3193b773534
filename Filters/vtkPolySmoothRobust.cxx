#include "vtkPolySmoothRobust.h"

#include "vtkPolySmoothNormals.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace polysmooth
{

namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double* a, const double* b, double* c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

bool Normalize(double* v)
{
  const double len = std::sqrt(Dot(v, v));
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return false;
  }
  v[0] /= len;
  v[1] /= len;
  v[2] /= len;
  return true;
}

} // namespace

void FaceNeighborhoods::Build(const MeshTopology& topology)
{
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  const bool narrow = numFaces <= static_cast<vtkIdType>(UINT32_MAX);
  this->Offsets.assign(static_cast<size_t>(numFaces) + 1, 0);
  this->Narrow.clear();
  this->Wide.clear();
  // Reserved at a bound (the sum of the vertices' face counts, 36 a face where 13 are kept on a
  // regular mesh) so that the arrays never grow by copying; pages beyond the end are never
  // touched and take no memory.
  size_t bound = 0;
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    const vtkIdType* ids = topology.FaceBegin(f);
    for (vtkIdType k = 0, n = topology.FaceSize(f); k < n; ++k)
    {
      bound += static_cast<size_t>(topology.PointFaceCount(ids[k]));
    }
  }
  if (narrow)
  {
    std::vector<std::uint32_t>().swap(this->Narrow);
    this->Narrow.reserve(bound);
  }
  else
  {
    std::vector<vtkIdType>().swap(this->Wide);
    this->Wide.reserve(bound);
  }
  std::vector<vtkIdType> scratch;
  size_t size = 0;
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    scratch.clear();
    const vtkIdType* ids = topology.FaceBegin(f);
    for (vtkIdType k = 0, n = topology.FaceSize(f); k < n; ++k)
    {
      const vtkIdType* faces = topology.PointFacesBegin(ids[k]);
      scratch.insert(scratch.end(), faces, faces + topology.PointFaceCount(ids[k]));
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    if (narrow)
    {
      for (const vtkIdType g : scratch)
      {
        this->Narrow.push_back(static_cast<std::uint32_t>(g));
      }
    }
    else
    {
      this->Wide.insert(this->Wide.end(), scratch.begin(), scratch.end());
    }
    size += scratch.size();
    this->Offsets[f + 1] = static_cast<vtkIdType>(size);
  }
}

void FilterFaceNormals(const MeshTopology& topology, const FaceNeighborhoods& neighborhoods,
  const double* points, const NormalFilterSettings& settings, std::vector<double>& faceNormals)
{
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  if (settings.Passes <= 0 || numFaces == 0)
  {
    return;
  }
  std::vector<double> areas, centroids;
  FaceAreasAndCentroids(topology, points, areas, &centroids);
  const double sigmaS = settings.SpatialSigma * settings.MeanEdgeLength;
  const double spatial = sigmaS > 0.0 ? 1.0 / (2.0 * sigmaS * sigmaS) : 0.0;
  const double range =
    settings.RangeSigma > 0.0 ? 1.0 / (2.0 * settings.RangeSigma * settings.RangeSigma) : 0.0;
  std::vector<double> next(faceNormals.size());
  for (int pass = 0; pass < settings.Passes; ++pass)
  {
    vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const double* nf = faceNormals.data() + 3 * f;
        double* out = next.data() + 3 * f;
        if (!IsDefined(nf))
        {
          out[0] = out[1] = out[2] = 0.0;
          continue;
        }
        const double* cf = centroids.data() + 3 * f;
        double sum[3] = { 0.0, 0.0, 0.0 };
        const auto add = [&](const auto* faces) {
          for (vtkIdType k = 0, nk = neighborhoods.Count(f); k < nk; ++k)
          {
            const vtkIdType g = static_cast<vtkIdType>(faces[k]);
            const double* ng = faceNormals.data() + 3 * g;
            if (!IsDefined(ng))
            {
              continue;
            }
            const double* cg = centroids.data() + 3 * g;
            const double dc[3] = { cf[0] - cg[0], cf[1] - cg[1], cf[2] - cg[2] };
            const double dn[3] = { nf[0] - ng[0], nf[1] - ng[1], nf[2] - ng[2] };
            const double weight =
              areas[g] * std::exp(-spatial * Dot(dc, dc) - range * Dot(dn, dn));
            sum[0] += weight * ng[0];
            sum[1] += weight * ng[1];
            sum[2] += weight * ng[2];
          }
        };
        if (neighborhoods.IsNarrow())
        {
          add(neighborhoods.NarrowBegin(f));
        }
        else
        {
          add(neighborhoods.WideBegin(f));
        }
        if (!Normalize(sum))
        {
          std::copy(nf, nf + 3, sum);
        }
        std::copy(sum, sum + 3, out);
      }
    });
    faceNormals.swap(next);
  }
}

void RobustVertexUpdater::Initialize(vtkIdType numberOfPoints)
{
  if (static_cast<vtkIdType>(this->Stamp.size()) != numberOfPoints)
  {
    this->Stamp.assign(static_cast<size_t>(numberOfPoints), 0);
    this->CurrentStamp = 0;
  }
}

bool RobustVertexUpdater::Keep(const MeshTopology& topology, const double* faceNormals,
  const double* vertexNormals, vtkIdType j, const double w[3], double cosine, bool erode,
  bool faceBased) const
{
  const double* nj = vertexNormals + 3 * j;
  if (!IsDefined(nj))
  {
    return false;
  }
  const double c = Dot(nj, w);
  // Back-facing neighbours never fit a height field over the tangent plane.
  if (c < 0.0)
  {
    return false;
  }
  if (!erode)
  {
    return true;
  }
  if (!faceBased)
  {
    return c >= cosine;
  }
  const vtkIdType* faces = topology.PointFacesBegin(j);
  for (vtkIdType k = 0, nk = topology.PointFaceCount(j); k < nk; ++k)
  {
    const double* fn = faceNormals + 3 * faces[k];
    if (IsDefined(fn) && Dot(fn, w) >= cosine)
    {
      return true;
    }
  }
  return false;
}

void RobustVertexUpdater::Gather(const MeshTopology& topology, const double* points,
  const double* faceNormals, const double* vertexNormals, vtkIdType i, const LocalFrame& frame,
  int rings, double angle, const RobustSettings& settings)
{
  if (++this->CurrentStamp == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->CurrentStamp = 1;
  }
  const bool erode = angle < 180.0;
  const double cosine = std::cos(angle * DegreesToRadians);
  this->Local.assign(3, 0.0); // vertex i first, at the origin
  this->Stamp[i] = this->CurrentStamp;
  this->Front.assign(1, i);
  this->Covered = false;
  for (int ring = 0; ring < rings; ++ring)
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
        const bool kept = Keep(topology, faceNormals, vertexNormals, j, frame.W, cosine, erode,
          settings.FaceBasedErosion);
        if (kept)
        {
          // frame.ToLocal(), inlined; push_back, as a range insert of 3 doubles costs a
          // memmove call.
          const double* xj = points + 3 * j;
          const double d[3] = { xj[0] - frame.Origin[0], xj[1] - frame.Origin[1],
            xj[2] - frame.Origin[2] };
          this->Local.push_back(Dot(frame.U, d));
          this->Local.push_back(Dot(frame.V, d));
          this->Local.push_back(Dot(frame.W, d));
        }
        if (kept || !settings.ConnectedErosion)
        {
          this->NextFront.push_back(j);
        }
      }
    }
    if (this->NextFront.empty())
    {
      this->Covered = !settings.ConnectedErosion && ring + 1 < rings;
      break;
    }
    this->Front.swap(this->NextFront);
  }
}

namespace
{
// The normalised sum of the defined vertex normals of the 1-ring of @p i.
bool NeighboursNormal(
  const MeshTopology& topology, const double* vertexNormals, vtkIdType i, double n[3])
{
  n[0] = n[1] = n[2] = 0.0;
  const vtkIdType* ids = topology.NeighborsBegin(i);
  for (vtkIdType k = 0, nk = topology.NeighborCount(i); k < nk; ++k)
  {
    const double* nj = vertexNormals + 3 * ids[k];
    if (IsDefined(nj))
    {
      n[0] += nj[0];
      n[1] += nj[1];
      n[2] += nj[2];
    }
  }
  return Normalize(n);
}
} // namespace

bool RobustVertexUpdater::FitAlong(const MeshTopology& topology, const double* points,
  const double* faceNormals, const double* vertexNormals, vtkIdType i, const double w[3],
  const RobustSettings& settings, LocalFrame& frame, PolynomialFit& fit)
{
  if (!SetFrameAtVertex(topology, points, i, w, frame))
  {
    return false;
  }
  const int order = std::max(1, std::min(settings.Fit.Order, MaximumOrder));
  const int width = std::max(1, settings.Fit.Width);
  // Too few points left: widen the angle (a lopsided neighbourhood biases the fit) up to
  // MaximumErosionAngle before growing the width or lowering the order.
  double angle = settings.Fit.ErosionAngle;
  const int minimum = settings.MinimumPointsFactor * NumberOfCoefficients(order);
  this->Gather(topology, points, faceNormals, vertexNormals, i, frame, width, angle, settings);
  while (static_cast<int>(this->Local.size() / 3) < minimum &&
    angle < settings.MaximumErosionAngle)
  {
    angle = std::min(2.0 * angle, settings.MaximumErosionAngle);
    this->Gather(topology, points, faceNormals, vertexNormals, i, frame, width, angle, settings);
  }
  const int n = static_cast<int>(this->Local.size() / 3);
  if (FitPolynomial(order, this->Local.data(), n, fit))
  {
    return true;
  }
  this->Gather(
    topology, points, faceNormals, vertexNormals, i, frame, width + 1, angle, settings);
  const int grown = static_cast<int>(this->Local.size() / 3);
  for (int lower = order; lower >= 1; --lower)
  {
    if (FitPolynomial(lower, this->Local.data(), grown, fit))
    {
      return true;
    }
  }
  return false;
}

RobustOutcome RobustVertexUpdater::Update(const MeshTopology& topology, const double* points,
  const double* faceNormals, const double* vertexNormals, const double* medianNormals,
  vtkIdType i, const RobustSettings& settings, double x[3])
{
  RobustOutcome outcome;
  const double* xi = points + 3 * i;
  std::copy(xi, xi + 3, x);
  const double* m = medianNormals + 3 * i;
  if (!IsDefined(m))
  {
    return outcome;
  }

  LocalFrame frame;
  PolynomialFit fit;
  double consensus[3];
  bool folded = false;
  if (!this->FitAlong(topology, points, faceNormals, vertexNormals, i, m, settings, frame, fit))
  {
    // No fit at any order: usually a vertex in a fold, whose median normal is turned away from
    // its neighbours' normals, so that erosion and the back-facing test leave it alone. Where
    // allowed, fit along the mean of the 1-ring's vertex normals instead, eroded as before and
    // then without erosion.
    if (!settings.FitWithoutErosionLast ||
      !NeighboursNormal(topology, vertexNormals, i, consensus))
    {
      outcome.CoveredComponent = this->Covered;
      return outcome;
    }
    RobustSettings uneroded = settings;
    uneroded.Fit.ErosionAngle = 180.0;
    uneroded.MaximumErosionAngle = 180.0;
    if (!this->FitAlong(
          topology, points, faceNormals, vertexNormals, i, consensus, settings, frame, fit) &&
      !this->FitAlong(
        topology, points, faceNormals, vertexNormals, i, consensus, uneroded, frame, fit))
    {
      outcome.CoveredComponent = this->Covered;
      return outcome;
    }
    folded = true;
  }
  outcome.CoveredComponent = this->Covered;
  outcome.Fitted = true;
  outcome.NumberOfSurfaces = 1;
  outcome.Residual = fit.RMSResidual;
  outcome.NumberOfPoints = fit.NumberOfPoints;
  if (folded)
  {
    // Onto the fit above its 1-ring's centroid: the fit alone would leave the fold folded (the
    // 1-ring is not empty: its normals gave the direction).
    double centroid[3], uvw[3];
    if (topology.NeighborCentroid(i, points, centroid))
    {
      frame.ToLocal(centroid, uvw);
      uvw[2] = fit.Evaluate(uvw[0], uvw[1]);
      frame.ToGlobal(uvw, x);
    }
    return outcome;
  }
  const double a00 = fit.Height();
  double single[3] = { xi[0] + a00 * m[0], xi[1] + a00 * m[1], xi[2] + a00 * m[2] };
  std::copy(single, single + 3, x);
  if (!settings.MultiSurfaceUpdate)
  {
    return outcome;
  }

  // Cluster the incident face normals around up to three centres.
  constexpr int MaximumClusters = 3;
  double centers[MaximumClusters][3];
  std::copy(m, m + 3, centers[0]);
  int clusters = 1;
  const double clusterCosine = std::cos(settings.ClusterAngle * DegreesToRadians);
  const vtkIdType* faces = topology.PointFacesBegin(i);
  const vtkIdType numFaces = topology.PointFaceCount(i);
  while (clusters < MaximumClusters)
  {
    double worst = clusterCosine;
    const double* far = nullptr;
    for (vtkIdType k = 0; k < numFaces; ++k)
    {
      const double* fn = faceNormals + 3 * faces[k];
      if (!IsDefined(fn))
      {
        continue;
      }
      double best = -2.0;
      for (int c = 0; c < clusters; ++c)
      {
        best = std::max(best, Dot(fn, centers[c]));
      }
      if (best < worst)
      {
        worst = best;
        far = fn;
      }
    }
    if (!far)
    {
      break;
    }
    std::copy(far, far + 3, centers[clusters++]);
  }
  if (clusters == 1)
  {
    return outcome;
  }
  // One assignment step: each centre becomes the mean of its faces' normals.
  double sums[MaximumClusters][3] = {};
  int counts[MaximumClusters] = {};
  for (vtkIdType k = 0; k < numFaces; ++k)
  {
    const double* fn = faceNormals + 3 * faces[k];
    if (!IsDefined(fn))
    {
      continue;
    }
    int nearest = 0;
    for (int c = 1; c < clusters; ++c)
    {
      if (Dot(fn, centers[c]) > Dot(fn, centers[nearest]))
      {
        nearest = c;
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      sums[nearest][d] += fn[d];
    }
    ++counts[nearest];
  }
  // A further cluster of too few faces is one face's normal gone astray (a thin face by a
  // crease, at strong noise), not a second surface through i: drop it.
  int kept = 1;
  for (int c = 1; c < clusters; ++c)
  {
    if (counts[c] >= settings.MinimumClusterFaces)
    {
      std::copy(sums[c], sums[c] + 3, sums[kept++]);
    }
  }
  clusters = kept;
  if (clusters == 1)
  {
    return outcome;
  }
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int c = 0; c < clusters; ++c)
  {
    if (!Normalize(sums[c]))
    {
      return outcome;
    }
    LocalFrame surfaceFrame;
    PolynomialFit surfaceFit;
    if (!this->FitAlong(topology, points, faceNormals, vertexNormals, i, sums[c], settings,
          surfaceFrame, surfaceFit))
    {
      return outcome;
    }
    SurfaceDifferentials differentials;
    ComputeDifferentials(surfaceFit, surfaceFrame, differentials);
    const Eigen::Vector3d n(
      differentials.Normal[0], differentials.Normal[1], differentials.Normal[2]);
    // Foot point relative to x_i: h(0, 0) along the frame axis.
    const double h = surfaceFit.Height();
    const Eigen::Vector3d p(h * surfaceFrame.W[0], h * surfaceFrame.W[1], h * surfaceFrame.W[2]);
    a += n * n.transpose();
    b += n * n.dot(p);
  }
  constexpr double Lambda = 0.01;
  a += Lambda * Eigen::Matrix3d::Identity();
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
  if (ldlt.info() != Eigen::Success)
  {
    return outcome;
  }
  const Eigen::Vector3d d = ldlt.solve(b);
  if (!d.allFinite() ||
    d.norm() > settings.MaximumSurfaceMove * settings.MeanEdgeLength)
  {
    return outcome;
  }
  for (int c = 0; c < 3; ++c)
  {
    x[c] = xi[c] + d[c];
  }
  outcome.NumberOfSurfaces = clusters;
  return outcome;
}

void NewellSums(const MeshTopology& topology, const double* points, vtkIdType f, double sums[3])
{
  const vtkIdType* ids = topology.FaceBegin(f);
  const vtkIdType n = topology.FaceSize(f);
  double x = 0.0, y = 0.0, z = 0.0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    const double* a = points + 3 * ids[k];
    const double* b = points + 3 * ids[(k + 1) % n];
    x += (a[1] - b[1]) * (a[2] + b[2]);
    y += (a[2] - b[2]) * (a[0] + b[0]);
    z += (a[0] - b[0]) * (a[1] + b[1]);
  }
  sums[0] = x;
  sums[1] = y;
  sums[2] = z;
}

void FaceAreasAndCentroids(const MeshTopology& topology, const double* points,
  std::vector<double>& areas, std::vector<double>* centroids)
{
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  areas.resize(static_cast<size_t>(numFaces));
  if (centroids)
  {
    centroids->resize(3 * static_cast<size_t>(numFaces));
  }
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType f = begin; f < end; ++f)
    {
      double normal[3];
      NewellSums(topology, points, f, normal);
      areas[f] = 0.5 * std::sqrt(Dot(normal, normal));
      if (centroids)
      {
        const vtkIdType* ids = topology.FaceBegin(f);
        const vtkIdType n = topology.FaceSize(f);
        double c[3] = { 0.0, 0.0, 0.0 };
        for (vtkIdType k = 0; k < n; ++k)
        {
          for (int d = 0; d < 3; ++d)
          {
            c[d] += points[3 * ids[k] + d];
          }
        }
        for (int d = 0; d < 3; ++d)
        {
          (*centroids)[3 * f + d] = c[d] / n;
        }
      }
    }
  });
}

void ComputeOffsetDirections(const MeshTopology& topology, const double* points,
  const double* faceNormals, const unsigned char* movable, std::vector<double>& directions)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  std::vector<double> areas;
  FaceAreasAndCentroids(topology, points, areas);
  // Slivers: an altitude below a tenth of the longest edge.
  std::vector<unsigned char> sliver(static_cast<size_t>(numFaces));
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType f = begin; f < end; ++f)
    {
      const vtkIdType* ids = topology.FaceBegin(f);
      const vtkIdType n = topology.FaceSize(f);
      double longest = 0.0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        const double* a = points + 3 * ids[k];
        const double* b = points + 3 * ids[(k + 1) % n];
        const double e[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
        longest = std::max(longest, Dot(e, e));
      }
      sliver[f] = 2.0 * areas[f] < 0.1 * longest;
    }
  });
  directions.assign(3 * static_cast<size_t>(numPoints), 0.0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (!movable[i])
      {
        continue;
      }
      const vtkIdType* faces = topology.PointFacesBegin(i);
      double d[3] = { 0.0, 0.0, 0.0 };
      bool keep = true;
      for (vtkIdType k = 0, nk = topology.PointFaceCount(i); k < nk && keep; ++k)
      {
        const double* n = faceNormals + 3 * faces[k];
        keep = IsDefined(n) && !sliver[faces[k]];
        for (int c = 0; c < 3; ++c)
        {
          d[c] += areas[faces[k]] * n[c];
        }
      }
      if (keep && Normalize(d))
      {
        std::copy(d, d + 3, directions.data() + 3 * i);
      }
    }
  });
}

double EstimateNoiseLevel(const std::vector<RobustOutcome>& outcomes, double meanEdgeLength)
{
  std::vector<double> residuals;
  residuals.reserve(outcomes.size());
  for (const RobustOutcome& outcome : outcomes)
  {
    if (outcome.Fitted)
    {
      residuals.push_back(outcome.Residual);
    }
  }
  if (residuals.empty() || !(meanEdgeLength > 0.0))
  {
    return 0.0;
  }
  const size_t median = (residuals.size() - 1) / 2;
  std::nth_element(residuals.begin(), residuals.begin() + median, residuals.end());
  return residuals[median] / meanEdgeLength;
}

double ErosionAngleForNoiseLevel(double level)
{
  const double t = std::max(0.0, std::min(1.0, (level - 0.25) / 0.1));
  return 5.0 + 5.0 * t;
}

void RobustIteration::Initialize(const MeshTopology& topology)
{
  this->Neighborhoods.Build(topology);
}

vtkIdType RobustIteration::Run(const MeshTopology& topology, const double* current, double* next,
  const unsigned char* movable, const NormalFilterSettings& filter,
  const RobustSettings& settings, std::vector<RobustOutcome>& outcomes)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  const vtkIdType degenerate = this->FilteredNormals(topology, current, filter);
  outcomes.assign(static_cast<size_t>(numPoints), RobustOutcome());
  vtkSMPThreadLocal<RobustVertexUpdater> updaters;
  vtkSMPTools::For(0, numPoints, 1024, [&](vtkIdType begin, vtkIdType end) {
    RobustVertexUpdater& updater = updaters.Local();
    updater.Initialize(numPoints);
    for (vtkIdType i = begin; i < end; ++i)
    {
      double* x = next + 3 * i;
      if (!movable[i])
      {
        std::copy(current + 3 * i, current + 3 * i + 3, x);
        continue;
      }
      outcomes[i] = updater.Update(topology, current, this->FaceNormals.data(),
        this->VertexNormals.data(), this->MedianNormals.data(), i, settings, x);
    }
  });
  return degenerate;
}

vtkIdType RobustIteration::FilteredNormals(
  const MeshTopology& topology, const double* current, const NormalFilterSettings& filter)
{
  const vtkIdType degenerate = ComputeFaceNormals(topology, current, this->FaceNormals);
  // The last call's vertex and median normals are recomputed below: freed while the filter's
  // own arrays are held (the peak memory of the robust and Auto modes is in this filter).
  std::vector<double>().swap(this->VertexNormals);
  std::vector<double>().swap(this->MedianNormals);
  FilterFaceNormals(topology, this->Neighborhoods, current, filter, this->FaceNormals);
  const size_t size = 3 * static_cast<size_t>(topology.GetNumberOfPoints());
  this->VertexNormals.resize(size);
  this->MedianNormals.resize(size);
  ComputeVertexNormals(topology, current, this->FaceNormals.data(), this->VertexNormals.data(),
    this->MedianNormals.data());
  return degenerate;
}

void RobustIteration::PrepareAlignment(
  const MeshTopology& topology, const double* current, const NormalFilterSettings& filter)
{
  this->FilteredNormals(topology, current, filter);
}

void RobustIteration::Align(const MeshTopology& topology, const double* current, double* next,
  const unsigned char* movable, bool alongMedianNormal) const
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double* xi = current + 3 * i;
      double* x = next + 3 * i;
      std::copy(xi, xi + 3, x);
      const double* m = this->MedianNormals.data() + 3 * i;
      if (!movable[i] || (alongMedianNormal && !IsDefined(m)))
      {
        continue;
      }
      double d[3] = { 0.0, 0.0, 0.0 };
      int count = 0;
      const vtkIdType* faces = topology.PointFacesBegin(i);
      for (vtkIdType k = 0, nk = topology.PointFaceCount(i); k < nk; ++k)
      {
        const double* n = this->FaceNormals.data() + 3 * faces[k];
        if (!IsDefined(n))
        {
          continue;
        }
        const vtkIdType* ids = topology.FaceBegin(faces[k]);
        const vtkIdType size = topology.FaceSize(faces[k]);
        double offset[3] = { -xi[0], -xi[1], -xi[2] }; // c_f - x_i
        for (vtkIdType v = 0; v < size; ++v)
        {
          for (int a = 0; a < 3; ++a)
          {
            offset[a] += current[3 * ids[v] + a] / size;
          }
        }
        const double h = Dot(n, offset);
        for (int a = 0; a < 3; ++a)
        {
          d[a] += h * n[a];
        }
        ++count;
      }
      if (count == 0)
      {
        continue;
      }
      const double along = Dot(d, m) / count;
      for (int a = 0; a < 3; ++a)
      {
        x[a] += alongMedianNormal ? along * m[a] : d[a] / count;
      }
    }
  });
}

} // namespace polysmooth
