#include "vtkPolySmoothNormals.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace polysmooth
{

namespace
{
inline double Angle(const double* a, const double* b)
{
  const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  const double sine = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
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
POLYSMOOTH_MULTIVERSION void FaceNormalsOf(const MeshTopology& topology, const double* points,
  vtkIdType begin, vtkIdType end, double* faceNormals, unsigned char* degenerate)
{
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
      degenerate[f] = 1;
      continue;
    }
    out[0] = normal[0] / len;
    out[1] = normal[1] / len;
    out[2] = normal[2] / len;
  }
}

POLYSMOOTH_MULTIVERSION void VertexNormalsOf(const MeshTopology& topology, const double* points,
  const double* faceNormals, vtkIdType begin, vtkIdType end, double* vertexNormals)
{
  for (vtkIdType p = begin; p < end; ++p)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    const vtkIdType* faces = topology.PointFacesBegin(p);
    for (vtkIdType k = 0, nk = topology.PointFaceCount(p); k < nk; ++k)
    {
      const double* fn = faceNormals + 3 * faces[k];
      if (!IsDefined(fn))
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
        const double* x = points + 3 * p;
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
        const double theta = Angle(e1, e2);
        sum[0] += theta * fn[0];
        sum[1] += theta * fn[1];
        sum[2] += theta * fn[2];
      }
    }
    Normalize(sum);
    std::copy(sum, sum + 3, vertexNormals + 3 * p);
  }
}

POLYSMOOTH_MULTIVERSION void MedianNormalsOf(const MeshTopology& topology,
  const double* faceNormals, const double* vertexNormals, vtkIdType begin, vtkIdType end,
  double* medianNormals, std::vector<std::pair<double, vtkIdType>>& angles)
{
  for (vtkIdType p = begin; p < end; ++p)
  {
    double* out = medianNormals + 3 * p;
    out[0] = out[1] = out[2] = 0.0;
    const double* np = vertexNormals + 3 * p;
    if (!IsDefined(np))
    {
      continue;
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
      continue;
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
}
} // namespace

double AngleBetween(const double* a, const double* b)
{
  return Angle(a, b);
}

vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, std::vector<double>& faceNormals)
{
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  faceNormals.resize(3 * static_cast<size_t>(numFaces));
  std::vector<unsigned char> degenerate(static_cast<size_t>(numFaces), 0);
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    FaceNormalsOf(topology, points, begin, end, faceNormals.data(), degenerate.data());
  });
  return std::count(degenerate.begin(), degenerate.end(), 1);
}

void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, std::vector<double>& vertexNormals)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  vertexNormals.resize(3 * static_cast<size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    VertexNormalsOf(topology, points, faceNormals, begin, end, vertexNormals.data());
  });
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
