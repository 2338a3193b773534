// Denoising quality benchmark: clean meshes with Gaussian noise along their normals, smoothed by
// both presets of vtkPolynomialSmoothingFilter and by VTK's two smoothing filters at their best
// of a few settings, measured against the clean mesh. Prints a table; asserts nothing.
//
//   polysmooth_quality_benchmark [--data DIR] [--mesh fandisk|block|panel]... [--noise L]...
//                                [--method noisy|paper|robust|robust-novol|sinc|laplace]...
//                                [--seeds N]
//
// robust-novol (the robust preset with PreserveVolume off) runs only when named. With --seeds N
// above 1 every mesh and level is noised with N fixed seeds (the first is the seed of the
// single-seed table), the table shows the means over the seeds, and a second table the spread of
// the volume change on the closed meshes: PreserveVolume restores the noisy input's volume, so
// the question is how far the noise alone moves it, seed to seed.
#include "vtkPolySmoothNoiseStream.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"

#include "vtkMeshCurvatures.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSmoothPolyDataFilter.h"
#include "vtkStaticCellLocator.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Triangles (and polygons) of an OBJ ("v" and "f" lines) or OFF file; nullptr on failure.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  const bool off = path.size() > 4 && path.compare(path.size() - 4, 4, ".off") == 0;
  std::string line;
  if (off)
  {
    std::string word;
    long nv = 0, nf = 0, ne = 0;
    in >> word >> nv >> nf >> ne;
    if (word != "OFF")
    {
      return nullptr;
    }
    for (long k = 0; k < nv; ++k)
    {
      double x[3];
      in >> x[0] >> x[1] >> x[2];
      points->InsertNextPoint(x);
    }
    for (long k = 0; k < nf; ++k)
    {
      int n = 0;
      in >> n;
      std::vector<vtkIdType> ids(static_cast<size_t>(n));
      for (auto& id : ids)
      {
        in >> id;
      }
      std::getline(in, line); // optional colour
      polys->InsertNextCell(n, ids.data());
    }
  }
  else
  {
    while (std::getline(in, line))
    {
      std::istringstream words(line);
      std::string tag;
      words >> tag;
      if (tag == "v")
      {
        double x[3];
        words >> x[0] >> x[1] >> x[2];
        points->InsertNextPoint(x);
      }
      else if (tag == "f")
      {
        std::vector<vtkIdType> ids;
        std::string corner;
        while (words >> corner)
        {
          ids.push_back(std::stol(corner.substr(0, corner.find('/'))) - 1);
        }
        polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      }
    }
  }
  if (!in.eof() && in.fail())
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return vtkSmartPointer<vtkPolyData>(mesh.GetPointer());
}

// What the metrics need of the clean mesh, computed once.
struct Reference
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  polysmooth::MeshTopology Topology;
  std::vector<double> Points;
  std::vector<double> FaceNormals;
  std::vector<double> VertexNormals;
  std::vector<unsigned char> FeatureFace;   // within 2 face rings of a feature edge
  std::vector<unsigned char> SmoothVertex;  // further than 2 rings from one, not on a boundary
  std::vector<double> MeanCurvature;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  double MeanEdge = 0.0;
  double Volume = 0.0;
  // sqrt(sum_i (g_i . n_i)^2) / |V|, g_i the gradient of the volume at vertex i: per unit sigma,
  // the first-order standard deviation of the relative volume change the normal noise causes.
  double VolumeSensitivity = 0.0;
  bool Closed = false;
};

double SignedVolume(const polysmooth::MeshTopology& topology, const double* x)
{
  double volume = 0.0;
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    const vtkIdType* ids = topology.FaceBegin(f);
    const double* a = x + 3 * ids[0];
    for (vtkIdType k = 1; k + 1 < topology.FaceSize(f); ++k)
    {
      const double* b = x + 3 * ids[k];
      const double* c = x + 3 * ids[k + 1];
      volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                  a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6.0;
    }
  }
  return volume;
}

// The volume is linear in each vertex (a face's term is a triple product of three distinct
// vertices), so noise of zero mean leaves its expectation at the clean volume, and to first order
// the change is sum_i sigma g_i (grad_i . n_i): its standard deviation is sigma times this sum's
// root of squares. grad_i = 1/6 sum over the faces of i of (next x previous) corner, which on a
// closed surface is one third of the area-weighted normal sum at i.
double VolumeSensitivity(const Reference& ref)
{
  if (!ref.Closed || ref.Volume == 0.0)
  {
    return std::nan("");
  }
  const vtkIdType numPoints = ref.Topology.GetNumberOfPoints();
  std::vector<double> gradient(static_cast<size_t>(3 * numPoints), 0.0);
  const double* x = ref.Points.data();
  for (vtkIdType f = 0; f < ref.Topology.GetNumberOfFaces(); ++f)
  {
    const vtkIdType* ids = ref.Topology.FaceBegin(f);
    for (vtkIdType k = 1; k + 1 < ref.Topology.FaceSize(f); ++k)
    {
      // The triangle (a, b, c) of the fan adds a . (b x c) / 6, cyclic in its corners.
      const vtkIdType corners[3] = { ids[0], ids[k], ids[k + 1] };
      for (int c = 0; c < 3; ++c)
      {
        const double* b = x + 3 * corners[(c + 1) % 3];
        const double* d = x + 3 * corners[(c + 2) % 3];
        double* g = gradient.data() + 3 * corners[c];
        g[0] += (b[1] * d[2] - b[2] * d[1]) / 6.0;
        g[1] += (b[2] * d[0] - b[0] * d[2]) / 6.0;
        g[2] += (b[0] * d[1] - b[1] * d[0]) / 6.0;
      }
    }
  }
  double sum2 = 0.0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    const double* g = gradient.data() + 3 * p;
    const double* n = ref.VertexNormals.data() + 3 * p;
    const double along = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    sum2 += along * along;
  }
  return std::sqrt(sum2) / std::abs(ref.Volume);
}

double VolumeChange(const Reference& ref, const double* x)
{
  return ref.Closed ? 100.0 * (SignedVolume(ref.Topology, x) - ref.Volume) / std::abs(ref.Volume)
                    : std::nan("");
}

std::vector<double> OneRingMeanCurvature(vtkPolyData* mesh)
{
  vtkNew<vtkMeshCurvatures> curvatures;
  curvatures->SetMethodToOneRing();
  curvatures->SetInputData(mesh);
  curvatures->Update();
  vtkDataArray* h = curvatures->GetOutput()->GetPointData()->GetArray("Mean_Curvature");
  std::vector<double> values(static_cast<size_t>(mesh->GetNumberOfPoints()), 0.0);
  for (vtkIdType p = 0; h && p < mesh->GetNumberOfPoints(); ++p)
  {
    values[p] = h->GetTuple1(p);
  }
  return values;
}

void BuildReference(Reference& ref)
{
  ref.Points = polysmooth::CopyPoints(ref.Mesh);
  ref.Topology.Build(ref.Mesh, ref.Points.data());
  ref.MeanEdge = ref.Topology.GetMeanEdgeLength();
  ref.Closed = ref.Topology.NumberOfBoundaryEdges == 0;
  polysmooth::ComputeFaceNormals(ref.Topology, ref.Points.data(), ref.FaceNormals);
  polysmooth::ComputeVertexNormals(
    ref.Topology, ref.Points.data(), ref.FaceNormals.data(), ref.VertexNormals);
  ref.Volume = SignedVolume(ref.Topology, ref.Points.data());
  ref.VolumeSensitivity = VolumeSensitivity(ref);

  // Feature edges: dihedral angle above 15 degrees. Ring distance of every vertex from them.
  const vtkIdType numPoints = ref.Topology.GetNumberOfPoints();
  std::vector<int> distance(static_cast<size_t>(numPoints), 1 << 20);
  std::vector<vtkIdType> front;
  const double limit = 15.0 * Pi / 180.0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    const vtkIdType* ring = ref.Topology.NeighborsBegin(p);
    for (vtkIdType k = 0; k < ref.Topology.NeighborCount(p); ++k)
    {
      const vtkIdType q = ring[k];
      // The faces sharing edge (p, q).
      std::vector<vtkIdType> shared;
      const vtkIdType* fp = ref.Topology.PointFacesBegin(p);
      const vtkIdType* fq = ref.Topology.PointFacesBegin(q);
      std::set_intersection(fp, fp + ref.Topology.PointFaceCount(p), fq,
        fq + ref.Topology.PointFaceCount(q), std::back_inserter(shared));
      if (shared.size() == 2 &&
        polysmooth::AngleBetween(ref.FaceNormals.data() + 3 * shared[0],
          ref.FaceNormals.data() + 3 * shared[1]) > limit)
      {
        if (distance[p] != 0)
        {
          distance[p] = 0;
          front.push_back(p);
        }
      }
    }
  }
  for (int ring = 1; ring <= 2 && !front.empty(); ++ring)
  {
    std::vector<vtkIdType> next;
    for (const vtkIdType p : front)
    {
      const vtkIdType* ids = ref.Topology.NeighborsBegin(p);
      for (vtkIdType k = 0; k < ref.Topology.NeighborCount(p); ++k)
      {
        if (distance[ids[k]] > ring)
        {
          distance[ids[k]] = ring;
          next.push_back(ids[k]);
        }
      }
    }
    front.swap(next);
  }
  ref.FeatureFace.assign(static_cast<size_t>(ref.Topology.GetNumberOfFaces()), 0);
  for (vtkIdType f = 0; f < ref.Topology.GetNumberOfFaces(); ++f)
  {
    const vtkIdType* ids = ref.Topology.FaceBegin(f);
    for (vtkIdType k = 0; k < ref.Topology.FaceSize(f); ++k)
    {
      ref.FeatureFace[f] |= distance[ids[k]] <= 1 ? 1 : 0;
    }
  }
  ref.SmoothVertex.assign(static_cast<size_t>(numPoints), 0);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    ref.SmoothVertex[p] = distance[p] > 2 && ref.Topology.IsReferenced(p) &&
      !ref.Topology.IsBoundary(p) && !ref.Topology.IsNonManifold(p);
  }
  // One ring more: the cotangent formula is undefined next to the boundary.
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    const vtkIdType* ids = ref.Topology.NeighborsBegin(p);
    for (vtkIdType k = 0; k < ref.Topology.NeighborCount(p); ++k)
    {
      if (ref.Topology.IsBoundary(ids[k]))
      {
        ref.SmoothVertex[p] = 0;
      }
    }
  }
  ref.MeanCurvature = OneRingMeanCurvature(ref.Mesh);
  ref.Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  ref.Locator->SetDataSet(ref.Mesh);
  ref.Locator->BuildLocator();
}

vtkSmartPointer<vtkPolyData> MakeNoisy(const Reference& ref, double level, std::uint64_t seed)
{
  vtkNew<vtkPolyData> noisy;
  noisy->DeepCopy(ref.Mesh);
  // The noise stream of vtkSyntheticPanelSource: the p-th normal number for point p.
  const polysmooth::NoiseStream noise(seed);
  const double sigma = level * ref.MeanEdge;
  vtkPoints* points = noisy->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    const double g = noise.Normal(static_cast<std::uint64_t>(p));
    const double* n = ref.VertexNormals.data() + 3 * p;
    const double* x = ref.Points.data() + 3 * p;
    points->SetPoint(p, x[0] + sigma * g * n[0], x[1] + sigma * g * n[1], x[2] + sigma * g * n[2]);
  }
  return vtkSmartPointer<vtkPolyData>(noisy.GetPointer());
}

struct Metrics
{
  double NormalError = 0.0;  // degrees, all faces
  double FeatureError = 0.0; // degrees, faces near feature edges
  double Distance = 0.0;     // mean vertex distance to the clean surface, in edge lengths
  double VolumeChange = 0.0; // percent (closed meshes)
  double CurvatureNoise = 0.0;
};

Metrics Measure(const Reference& ref, vtkPolyData* mesh)
{
  Metrics m;
  const std::vector<double> x = polysmooth::CopyPoints(mesh);
  std::vector<double> normals;
  polysmooth::ComputeFaceNormals(ref.Topology, x.data(), normals);
  double sumAll = 0.0, sumFeature = 0.0;
  vtkIdType feature = 0;
  const vtkIdType numFaces = ref.Topology.GetNumberOfFaces();
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    const double* n = normals.data() + 3 * f;
    const double angle = polysmooth::IsDefined(n)
      ? polysmooth::AngleBetween(n, ref.FaceNormals.data() + 3 * f) * 180.0 / Pi
      : 90.0;
    sumAll += angle;
    if (ref.FeatureFace[f])
    {
      sumFeature += angle;
      ++feature;
    }
  }
  m.NormalError = sumAll / numFaces;
  m.FeatureError = feature ? sumFeature / feature : 0.0;

  double sumDistance = 0.0;
  vtkIdType counted = 0;
  for (vtkIdType p = 0; p < ref.Topology.GetNumberOfPoints(); ++p)
  {
    if (!ref.Topology.IsReferenced(p))
    {
      continue;
    }
    double closest[3], d2;
    vtkIdType cell;
    int sub;
    ref.Locator->FindClosestPoint(x.data() + 3 * p, closest, cell, sub, d2);
    sumDistance += std::sqrt(d2);
    ++counted;
  }
  m.Distance = sumDistance / std::max<vtkIdType>(1, counted) / ref.MeanEdge;
  m.VolumeChange = VolumeChange(ref, x.data());

  const std::vector<double> h = OneRingMeanCurvature(mesh);
  double sum = 0.0, sum2 = 0.0;
  vtkIdType n = 0;
  for (size_t p = 0; p < h.size(); ++p)
  {
    if (ref.SmoothVertex[p])
    {
      const double d = (h[p] - ref.MeanCurvature[p]) * ref.MeanEdge;
      sum += d;
      sum2 += d * d;
      ++n;
    }
  }
  m.CurvatureNoise = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0;
  return m;
}

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* mesh)
{
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(mesh);
  return vtkSmartPointer<vtkPolyData>(copy.GetPointer());
}

struct Candidate
{
  std::string Setting;
  std::function<vtkSmartPointer<vtkPolyData>(vtkPolyData*)> Run;
};


std::vector<Candidate> PaperCandidates()
{
  return { { "defaults", [](vtkPolyData* in) {
              vtkNew<vtkPolynomialSmoothingFilter> filter;
              filter->SetInputData(in);
              filter->Update();
              return Copy(filter->GetOutput());
            } } };
}

// preserveVolume false: the robust preset without the final volume restoration, to see what the
// restoration adds on closed meshes.
std::vector<Candidate> RobustCandidates(bool preserveVolume)
{
  return { { "defaults", [=](vtkPolyData* in) {
              vtkNew<vtkPolynomialSmoothingFilter> filter;
              filter->SetPresetToRobust();
              filter->SetPreserveVolume(preserveVolume);
              filter->SetInputData(in);
              filter->Update();
              return Copy(filter->GetOutput());
            } } };
}

std::vector<Candidate> SincCandidates()
{
  std::vector<Candidate> out;
  for (int iterations : { 5, 10, 20, 50, 100 })
  {
    for (double passBand : { 0.5, 0.1, 0.01, 0.001 })
    {
      char name[64];
      std::snprintf(name, sizeof(name), "%d it, pass band %g", iterations, passBand);
      out.push_back({ name, [=](vtkPolyData* in) {
                       vtkNew<vtkWindowedSincPolyDataFilter> filter;
                       filter->SetInputData(in);
                       filter->SetNumberOfIterations(iterations);
                       filter->SetPassBand(passBand);
                       filter->NormalizeCoordinatesOn();
                       filter->BoundarySmoothingOff();
                       filter->FeatureEdgeSmoothingOff();
                       filter->NonManifoldSmoothingOn();
                       filter->Update();
                       return Copy(filter->GetOutput());
                     } });
    }
  }
  return out;
}

std::vector<Candidate> LaplaceCandidates()
{
  std::vector<Candidate> out;
  for (int iterations : { 2, 5, 10, 20, 50, 100, 200, 500 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "%d it, relaxation 0.1", iterations);
    out.push_back({ name, [=](vtkPolyData* in) {
                     vtkNew<vtkSmoothPolyDataFilter> filter;
                     filter->SetInputData(in);
                     filter->SetNumberOfIterations(iterations);
                     filter->SetRelaxationFactor(0.1);
                     filter->BoundarySmoothingOff();
                     filter->FeatureEdgeSmoothingOff();
                     filter->Update();
                     return Copy(filter->GetOutput());
                   } });
  }
  return out;
}

// The width of the method column: 7, or the longest method asked for when it is longer.
int MethodWidth = 7;

void PrintRow(const char* mesh, double level, const char* method, const std::string& setting,
  const Metrics& m, double seconds)
{
  char volume[32];
  if (std::isnan(m.VolumeChange))
  {
    std::snprintf(volume, sizeof(volume), "%8s", "-");
  }
  else
  {
    std::snprintf(volume, sizeof(volume), "%+8.3f", m.VolumeChange);
  }
  std::printf("| %-7s | %4.2f | %-*s | %6.2f | %6.2f | %6.3f | %s | %7.4f | %6.2f | %s\n", mesh,
    level, MethodWidth, method, m.NormalError, m.FeatureError, m.Distance, volume,
    m.CurvatureNoise, seconds, setting.c_str());
  std::fflush(stdout);
}

// Each metric's mean over the seeds; with one seed, that seed's metrics to the bit.
Metrics MeanMetrics(const std::vector<Metrics>& all)
{
  Metrics mean;
  for (const Metrics& m : all)
  {
    mean.NormalError += m.NormalError;
    mean.FeatureError += m.FeatureError;
    mean.Distance += m.Distance;
    mean.VolumeChange += m.VolumeChange;
    mean.CurvatureNoise += m.CurvatureNoise;
  }
  const double n = static_cast<double>(all.size());
  mean.NormalError /= n;
  mean.FeatureError /= n;
  mean.Distance /= n;
  mean.VolumeChange /= n;
  mean.CurvatureNoise /= n;
  return mean;
}

// The target for the volume change on closed meshes, in percent.
constexpr double VolumeTarget = 0.3;

// The volume change of one method over the seeds of one mesh and level, beside the noisy
// input's, which PreserveVolume restores.
struct VolumeSpread
{
  const char* Mesh;
  double Level;
  std::string Method;
  double Predicted; // first-order standard deviation of the input's change, percent
  std::vector<double> Input;
  std::vector<double> Output;
};

void PrintVolumeSpread(const VolumeSpread& v)
{
  const size_t n = v.Output.size();
  const double count = static_cast<double>(n);
  double meanIn = 0.0, meanOut = 0.0, meanAbs = 0.0;
  int within = 0;
  for (size_t k = 0; k < n; ++k)
  {
    meanIn += v.Input[k] / count;
    meanOut += v.Output[k] / count;
    meanAbs += std::abs(v.Output[k]) / count;
    within += std::abs(v.Output[k]) <= VolumeTarget ? 1 : 0;
  }
  double varIn = 0.0, varOut = 0.0, cov = 0.0;
  for (size_t k = 0; k < n; ++k)
  {
    varIn += (v.Input[k] - meanIn) * (v.Input[k] - meanIn);
    varOut += (v.Output[k] - meanOut) * (v.Output[k] - meanOut);
    cov += (v.Input[k] - meanIn) * (v.Output[k] - meanOut);
  }
  const double deviation = std::sqrt(varOut / (count - 1.0));
  char correlation[32];
  if (varIn > 0.0 && varOut > 0.0)
  {
    std::snprintf(correlation, sizeof(correlation), "%+10.4f", cov / std::sqrt(varIn * varOut));
  }
  else
  {
    std::snprintf(correlation, sizeof(correlation), "%10s", "-");
  }
  std::printf("| %-7s | %4.2f | %-*s | %+8.3f | %7.3f | %7.3f | %8.3f | %4d/%-4zu | %s |\n", v.Mesh,
    v.Level, MethodWidth, v.Method.c_str(), meanOut, deviation, v.Predicted, meanAbs, within, n,
    correlation);
}

bool Contains(const std::vector<std::string>& list, const std::string& item)
{
  return list.empty() || std::find(list.begin(), list.end(), item) != list.end();
}

// Seed k of a noise level: seed 0 is the single-seed table's; the others are a million apart,
// clear of every level's seed 0 (1000 + 1000 x level).
std::uint64_t NoiseSeed(double level, int k)
{
  return 1000 + static_cast<std::uint64_t>(level * 1000) + 1000000 * static_cast<std::uint64_t>(k);
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dataDir = POLYSMOOTH_SHARED_DATA_DIR;
  std::vector<std::string> meshes, methods;
  std::vector<double> levels;
  int seeds = 1;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--data" && a + 1 < argc)
    {
      dataDir = argv[++a];
    }
    else if (arg == "--mesh" && a + 1 < argc)
    {
      meshes.emplace_back(argv[++a]);
    }
    else if (arg == "--noise" && a + 1 < argc)
    {
      levels.push_back(std::atof(argv[++a]));
    }
    else if (arg == "--method" && a + 1 < argc)
    {
      methods.emplace_back(argv[++a]);
    }
    else if (arg == "--seeds" && a + 1 < argc && std::atoi(argv[a + 1]) >= 1)
    {
      seeds = std::atoi(argv[++a]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--data DIR] [--mesh fandisk|block|panel]... [--noise LEVEL]... "
        "[--method noisy|paper|robust|robust-novol|sinc|laplace]... [--seeds N]\n",
        argv[0]);
      return 2;
    }
  }
  if (levels.empty())
  {
    levels = { 0.1, 0.2, 0.3, 0.4, 0.5 };
  }
  for (const std::string& method : methods)
  {
    MethodWidth = std::max(MethodWidth, static_cast<int>(method.size()));
  }

  std::printf("Noise: Gaussian along the clean angle-weighted vertex normals, sigma = level x mean "
              "edge length.\nerr: mean face-normal error (degrees), all faces / faces within 2 "
              "rings of an edge with dihedral > 15 deg; dist: mean vertex distance to the clean "
              "surface (edge lengths); vol: signed volume change (%%); curv: std of (H - H_clean) "
              "x edge over smooth interior vertices; s: seconds. VTK filters at their best "
              "setting (lowest err all).\n");
  if (seeds > 1)
  {
    std::printf("Each row: the mean over %d seeds (the VTK filters at their best setting for "
                "each seed).\n",
      seeds);
  }
  const std::string methodRule(static_cast<size_t>(MethodWidth) + 2, '-');
  std::printf("\n| mesh    | noise| %-*s | err    | err ft | dist   | vol %%    | curv    | s      "
              "| setting\n",
    MethodWidth, "method");
  std::printf("|---------|------|%s|--------|--------|--------|----------|---------|--------"
              "|--------\n",
    methodRule.c_str());

  struct Input
  {
    const char* Name;
    std::function<vtkSmartPointer<vtkPolyData>()> Load;
  };
  const std::vector<Input> inputs = {
    { "fandisk", [&]() { return ReadMesh(dataDir + "/fandisk.obj"); } },
    { "block", [&]() { return ReadMesh(dataDir + "/block.off"); } },
    { "panel",
      [&]() {
        vtkNew<vtkSyntheticPanelSource> source;
        source->Update();
        return Copy(source->GetOutput());
      } },
  };
  struct Family
  {
    const char* Name;
    std::vector<Candidate> Candidates;
    bool OnlyWhenNamed; // a variant for a question, not a row of the full table
  };
  const std::vector<Family> families = { { "paper", PaperCandidates(), false },
    { "robust", RobustCandidates(true), false },
    { "robust-novol", RobustCandidates(false), true }, { "sinc", SincCandidates(), false },
    { "laplace", LaplaceCandidates(), false } };

  std::vector<VolumeSpread> spreads;
  for (const Input& input : inputs)
  {
    if (!Contains(meshes, input.Name))
    {
      continue;
    }
    Reference ref;
    ref.Name = input.Name;
    ref.Mesh = input.Load();
    if (!ref.Mesh || ref.Mesh->GetNumberOfPolys() == 0)
    {
      std::fprintf(stderr, "cannot read the %s mesh from %s\n", input.Name, dataDir.c_str());
      return 1;
    }
    BuildReference(ref);
    for (size_t l = 0; l < levels.size(); ++l)
    {
      const double level = levels[l];
      std::vector<vtkSmartPointer<vtkPolyData>> noisy;
      std::vector<double> noisyVolume;
      for (int k = 0; k < seeds; ++k)
      {
        noisy.push_back(MakeNoisy(ref, level, NoiseSeed(level, k)));
        noisyVolume.push_back(VolumeChange(ref, polysmooth::CopyPoints(noisy.back()).data()));
      }
      // The spread of the noisy input's own change is the reference of every method's.
      const bool spread = seeds > 1 && ref.Closed;
      const double predicted = 100.0 * level * ref.MeanEdge * ref.VolumeSensitivity;
      if (spread)
      {
        spreads.push_back({ input.Name, level, "noisy", predicted, noisyVolume, noisyVolume });
      }
      if (Contains(methods, "noisy"))
      {
        std::vector<Metrics> all;
        for (const auto& mesh : noisy)
        {
          all.push_back(Measure(ref, mesh));
        }
        PrintRow(input.Name, level, "noisy", "", MeanMetrics(all), 0.0);
      }
      for (const Family& family : families)
      {
        if (!Contains(methods, family.Name) || (family.OnlyWhenNamed && methods.empty()))
        {
          continue;
        }
        std::vector<Metrics> all;
        std::vector<std::string> settings;
        double seconds = 0.0;
        for (const auto& mesh : noisy)
        {
          Metrics best;
          std::string bestSetting;
          double bestSeconds = 0.0;
          bool first = true;
          for (const Candidate& candidate : family.Candidates)
          {
            const auto start = std::chrono::steady_clock::now();
            const auto out = candidate.Run(mesh);
            const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const Metrics m = Measure(ref, out);
            if (first || m.NormalError < best.NormalError)
            {
              best = m;
              bestSetting = candidate.Setting;
              bestSeconds = elapsed;
              first = false;
            }
          }
          all.push_back(best);
          settings.push_back(bestSetting);
          seconds += bestSeconds / seeds;
        }
        const bool sameSetting =
          std::count(settings.begin(), settings.end(), settings.front()) == seeds;
        PrintRow(input.Name, level, family.Name,
          sameSetting ? settings.front() : "varies; seed 0: " + settings.front(),
          MeanMetrics(all), seconds);
        if (spread)
        {
          VolumeSpread v{ input.Name, level, family.Name, predicted, noisyVolume, {} };
          for (const Metrics& m : all)
          {
            v.Output.push_back(m.VolumeChange);
          }
          spreads.push_back(v);
        }
      }
    }
  }

  if (!spreads.empty())
  {
    std::printf("\nVolume change over %d seeds, closed meshes: mean and standard deviation of the "
                "signed change (%%); pred: the first-order standard deviation of the noisy "
                "input's change, sigma x sqrt(sum_i (grad_i V . n_i)^2) / V from the clean mesh "
                "(noisy rows: check it against std); mean abs: mean |change| (%%); within: seeds "
                "within %.1f %%; corr: correlation with the noisy input's change over the seeds. "
                "PreserveVolume restores the noisy input's volume.\n\n",
      seeds, VolumeTarget);
    std::printf("| mesh    | noise| %-*s | mean %%   | std %%   | pred %%  | mean abs | within    "
                "| corr       |\n",
      MethodWidth, "method");
    std::printf("|---------|------|%s|----------|---------|---------|----------|-----------"
                "|------------|\n",
      methodRule.c_str());
    for (const VolumeSpread& v : spreads)
    {
      PrintVolumeSpread(v);
    }
  }
  return 0;
}
