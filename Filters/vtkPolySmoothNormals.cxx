#include "vtkPolySmoothNormals.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace polysmooth
{

namespace
{
// |a x b| and a . b: the sine and cosine of the angle of a and b, times |a| |b|.
inline void SineAndCosine(const double* a, const double* b, double& sine, double& cosine)
{
  const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  sine = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double Angle(const double* a, const double* b)
{
  double sine, cosine;
  SineAndCosine(a, b, sine, cosine);
  return std::atan2(sine, cosine);
}

void Normalize(double* v)
{
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0.0 && std::isfinite(len))
  {
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
  }
  else
  {
    v[0] = v[1] = v[2] = 0.0;
  }
}

// The loops over a range of faces or points, in functions of their own so that they can be
// multiversioned.
POLYSMOOTH_MULTIVERSION vtkIdType FaceNormalsOf(const MeshTopology& topology,
  const double* points, vtkIdType begin, vtkIdType end, double* faceNormals)
{
  vtkIdType degenerate = 0;
  for (vtkIdType f = begin; f < end; ++f)
  {
    const vtkIdType* ids = topology.FaceBegin(f);
    const vtkIdType n = topology.FaceSize(f);
    double normal[3] = { 0.0, 0.0, 0.0 };
    double scale = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const double* a = points + 3 * ids[k];
      const double* b = points + 3 * ids[k + 1 < n ? k + 1 : 0];
      normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
      normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
      normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
      scale += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]);
    }
    const double len =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    double* out = faceNormals + 3 * f;
    if (!(len > 1e-12 * scale) || !std::isfinite(len))
    {
      out[0] = out[1] = out[2] = 0.0;
      ++degenerate;
      continue;
    }
    out[0] = normal[0] / len;
    out[1] = normal[1] / len;
    out[2] = normal[2] / len;
  }
  return degenerate;
}

// atan2(sine, cosine) for sine >= 0, in [0, pi], without a branch, so that four corners run
// side by side (Real: double, or a GCC vector of four; the same operations in both, so the same
// bits). Reduced to |r| <= tan(15 deg): pi - a(-c) for a negative cosine, pi/2 - atan(1/t)
// above 1, pi/6 + atan((sqrt(3) t - 1) / (sqrt(3) + t)) above tan(15 deg); there the odd Taylor
// series to r^27 leaves less than 1e-17 of r. Within 4 ulp of libm's atan2 (TestNormals
// compares them over random, nearly flat and nearly folded corners).
template <typename Real>
inline void CornerAngle(const Real& sine, const Real& cosine, const Real& zero, Real& angle)
{
  constexpr double Pi = 3.14159265358979323846;
  constexpr double Sqrt3 = 1.73205080756887729353;
  constexpr double Tan15 = 0.26794919243112270647; // 2 - sqrt(3)
  const Real magnitude = cosine < zero ? -cosine : cosine;
  const auto steep = sine > magnitude;
  const Real big = steep ? sine : magnitude;
  const Real small = steep ? magnitude : sine;
  const Real t = small / (big > zero ? big : zero + 1.0); // 0 for (0, 0), as atan2
  const auto reduce = t > zero + Tan15;
  const Real q = (Sqrt3 * t - 1.0) / (Sqrt3 + t);
  const Real r = reduce ? q : t;
  const Real z = r * r;
  Real p = zero - 1.0 / 27.0;
  p = p * z + 1.0 / 25.0;
  p = p * z - 1.0 / 23.0;
  p = p * z + 1.0 / 21.0;
  p = p * z - 1.0 / 19.0;
  p = p * z + 1.0 / 17.0;
  p = p * z - 1.0 / 15.0;
  p = p * z + 1.0 / 13.0;
  p = p * z - 1.0 / 11.0;
  p = p * z + 1.0 / 9.0;
  p = p * z - 1.0 / 7.0;
  p = p * z + 1.0 / 5.0;
  p = p * z - 1.0 / 3.0;
  Real a = r + r * (z * p) + (reduce ? zero + Pi / 6.0 : zero);
  a = steep ? (zero + Pi / 2.0) - a : a;
  angle = cosine < zero ? (zero + Pi) - a : a;
}

#if defined(__GNUC__) && !defined(__clang__)
typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
#endif

// Multiversioned callers inline it: four corners a vector in the AVX2 clone.
inline void CornerAnglesOf(const double* sines, const double* cosines, size_t count, double* angles)
{
  size_t k = 0;
#if defined(__GNUC__) && !defined(__clang__)
  const Quad zero = { 0.0, 0.0, 0.0, 0.0 };
  for (; k + 4 <= count; k += 4)
  {
    Quad s, c, a;
    std::memcpy(&s, sines + k, sizeof(Quad));
    std::memcpy(&c, cosines + k, sizeof(Quad));
    CornerAngle(s, c, zero, a);
    std::memcpy(angles + k, &a, sizeof(Quad));
  }
#endif
  for (; k < count; ++k)
  {
    CornerAngle(sines[k], cosines[k], 0.0, angles[k]);
  }
}

POLYSMOOTH_MULTIVERSION void CornerAnglesClone(
  const double* sines, const double* cosines, size_t count, double* angles)
{
  CornerAnglesOf(sines, cosines, count, angles);
}

// The median of a vertex's incident face normals by their angle to @p np (see the header).
inline void MedianNormalOf(const MeshTopology& topology, const double* faceNormals, vtkIdType p,
  const double* np, double* out, std::vector<std::pair<double, vtkIdType>>& angles)
{
  out[0] = out[1] = out[2] = 0.0;
  if (!IsDefined(np))
  {
    return;
  }
  angles.clear();
  const vtkIdType* faces = topology.PointFacesBegin(p);
  for (vtkIdType k = 0, nk = topology.PointFaceCount(p); k < nk; ++k)
  {
    const double* fn = faceNormals + 3 * faces[k];
    if (IsDefined(fn))
    {
      // |fn - np|^2 = 4 sin^2(angle / 2) grows with the angle on [0, pi] and is as accurate
      // as the angle near 0: it orders like the angle, without atan2.
      const double d[3] = { fn[0] - np[0], fn[1] - np[1], fn[2] - np[2] };
      angles.emplace_back(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], faces[k]);
    }
  }
  if (angles.empty())
  {
    return;
  }
  // Pairs compare by the angle's key, then by face id: the documented tie rule. The few
  // pairs of a vertex sort fastest by insertion.
  const size_t median = (angles.size() - 1) / 2;
  if (angles.size() <= 16)
  {
    for (size_t k = 1; k < angles.size(); ++k)
    {
      const std::pair<double, vtkIdType> a = angles[k];
      size_t m = k;
      for (; m > 0 && a < angles[m - 1]; --m)
      {
        angles[m] = angles[m - 1];
      }
      angles[m] = a;
    }
  }
  else
  {
    std::nth_element(angles.begin(), angles.begin() + median, angles.end());
  }
  const double* fn = faceNormals + 3 * angles[median].second;
  std::copy(fn, fn + 3, out);
}

// Per-thread scratch of the vertex normals: the corners of a block of vertices.
struct CornerScratch
{
  std::vector<double> Sines, Cosines, Angles;
  std::vector<vtkIdType> Faces;
  std::vector<size_t> Starts;
  std::vector<std::pair<double, vtkIdType>> MedianKeys;
};

// A block of vertices at a time: the sines and cosines of all their corners, then the angles
// four at a time, then each vertex's sum in the order of its faces and corners, then (when
// asked) its median normal while its faces are still in cache.
POLYSMOOTH_MULTIVERSION void VertexNormalsOf(const MeshTopology& topology, const double* points,
  const double* faceNormals, vtkIdType begin, vtkIdType end, double* vertexNormals,
  double* medianNormals, CornerScratch& scratch)
{
  constexpr vtkIdType Block = 64;
  scratch.Starts.resize(Block + 1);
  for (vtkIdType first = begin; first < end; first += Block)
  {
    const vtkIdType last = std::min(end, first + Block);
    size_t corners = 0;
    for (vtkIdType p = first; p < last; ++p)
    {
      scratch.Starts[p - first] = corners;
      const vtkIdType* faces = topology.PointFacesBegin(p);
      const vtkIdType nk = topology.PointFaceCount(p);
      // Room for every corner a face can have at p (a polygon may repeat p).
      size_t room = corners;
      for (vtkIdType k = 0; k < nk; ++k)
      {
        room += static_cast<size_t>(topology.FaceSize(faces[k]));
      }
      if (scratch.Sines.size() < room)
      {
        const size_t size = std::max(room, 2 * scratch.Sines.size());
        scratch.Sines.resize(size);
        scratch.Cosines.resize(size);
        scratch.Angles.resize(size);
        scratch.Faces.resize(size);
      }
      const double* x = points + 3 * p;
      for (vtkIdType k = 0; k < nk; ++k)
      {
        if (!IsDefined(faceNormals + 3 * faces[k]))
        {
          continue;
        }
        const vtkIdType* ids = topology.FaceBegin(faces[k]);
        const vtkIdType n = topology.FaceSize(faces[k]);
        for (vtkIdType j = 0; j < n; ++j)
        {
          if (ids[j] != p)
          {
            continue;
          }
          const double* a = points + 3 * ids[j > 0 ? j - 1 : n - 1];
          const double* b = points + 3 * ids[j + 1 < n ? j + 1 : 0];
          const double e1[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
          const double e2[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
          // The angle of two edges of any non-zero length: atan2 needs no unit vectors.
          if (!(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2] > 0.0) ||
            !(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2] > 0.0))
          {
            continue;
          }
          SineAndCosine(e1, e2, scratch.Sines[corners], scratch.Cosines[corners]);
          scratch.Faces[corners] = faces[k];
          ++corners;
        }
      }
    }
    scratch.Starts[last - first] = corners;
    CornerAnglesOf(scratch.Sines.data(), scratch.Cosines.data(), corners, scratch.Angles.data());
    for (vtkIdType p = first; p < last; ++p)
    {
      double sum[3] = { 0.0, 0.0, 0.0 };
      for (size_t k = scratch.Starts[p - first]; k < scratch.Starts[p - first + 1]; ++k)
      {
        const double theta = scratch.Angles[k];
        const double* fn = faceNormals + 3 * scratch.Faces[k];
        sum[0] += theta * fn[0];
        sum[1] += theta * fn[1];
        sum[2] += theta * fn[2];
      }
      Normalize(sum);
      std::copy(sum, sum + 3, vertexNormals + 3 * p);
      if (medianNormals)
      {
        MedianNormalOf(topology, faceNormals, p, sum, medianNormals + 3 * p, scratch.MedianKeys);
      }
    }
  }
}

POLYSMOOTH_MULTIVERSION void MedianNormalsOf(const MeshTopology& topology,
  const double* faceNormals, const double* vertexNormals, vtkIdType begin, vtkIdType end,
  double* medianNormals, std::vector<std::pair<double, vtkIdType>>& angles)
{
  for (vtkIdType p = begin; p < end; ++p)
  {
    MedianNormalOf(topology, faceNormals, p, vertexNormals + 3 * p, medianNormals + 3 * p, angles);
  }
}
} // namespace

double AngleBetween(const double* a, const double* b)
{
  return Angle(a, b);
}

void ComputeCornerAngles(
  const double* sines, const double* cosines, std::size_t count, double* angles)
{
  CornerAnglesClone(sines, cosines, count, angles);
}

vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, double* faceNormals)
{
  vtkSMPThreadLocal<vtkIdType> degenerate(0);
  vtkSMPTools::For(0, topology.GetNumberOfFaces(), [&](vtkIdType begin, vtkIdType end) {
    degenerate.Local() += FaceNormalsOf(topology, points, begin, end, faceNormals);
  });
  vtkIdType count = 0;
  for (vtkIdType n : degenerate)
  {
    count += n;
  }
  return count;
}

vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, std::vector<double>& faceNormals)
{
  faceNormals.resize(3 * static_cast<size_t>(topology.GetNumberOfFaces()));
  return ComputeFaceNormals(topology, points, faceNormals.data());
}

void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, double* vertexNormals, double* medianNormals)
{
  vtkSMPTools::For(0, topology.GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
    CornerScratch scratch;
    VertexNormalsOf(
      topology, points, faceNormals, begin, end, vertexNormals, medianNormals, scratch);
  });
}

void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, std::vector<double>& vertexNormals)
{
  vertexNormals.resize(3 * static_cast<size_t>(topology.GetNumberOfPoints()));
  ComputeVertexNormals(topology, points, faceNormals, vertexNormals.data(), nullptr);
}

void ComputeMedianNormals(const MeshTopology& topology, const double* faceNormals,
  const double* vertexNormals, std::vector<double>& medianNormals)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  medianNormals.resize(3 * static_cast<size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<std::pair<double, vtkIdType>> angles;
    MedianNormalsOf(
      topology, faceNormals, vertexNormals, begin, end, medianNormals.data(), angles);
  });
}

} // namespace polysmooth
