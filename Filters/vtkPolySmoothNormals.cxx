#include "vtkPolySmoothNormals.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace polysmooth
{

double AngleBetween(const double* a, const double* b)
{
  const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  const double sine = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::atan2(sine, cosine);
}

namespace
{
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
} // namespace

vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, std::vector<double>& faceNormals)
{
  const vtkIdType numFaces = topology.GetNumberOfFaces();
  faceNormals.resize(3 * static_cast<size_t>(numFaces));
  std::vector<unsigned char> degenerate(static_cast<size_t>(numFaces), 0);
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType f = begin; f < end; ++f)
    {
      const vtkIdType* ids = topology.FaceBegin(f);
      const vtkIdType n = topology.FaceSize(f);
      double normal[3] = { 0.0, 0.0, 0.0 };
      double scale = 0.0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        const double* a = points + 3 * ids[k];
        const double* b = points + 3 * ids[(k + 1) % n];
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
        scale += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]);
      }
      const double len =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      double* out = faceNormals.data() + 3 * f;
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
  });
  return std::count(degenerate.begin(), degenerate.end(), 1);
}

void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, std::vector<double>& vertexNormals)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  vertexNormals.resize(3 * static_cast<size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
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
          const double* a = points + 3 * ids[(j + n - 1) % n];
          const double* b = points + 3 * ids[(j + 1) % n];
          double e1[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
          double e2[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
          Normalize(e1);
          Normalize(e2);
          if (!IsDefined(e1) || !IsDefined(e2))
          {
            continue;
          }
          const double theta = AngleBetween(e1, e2);
          sum[0] += theta * fn[0];
          sum[1] += theta * fn[1];
          sum[2] += theta * fn[2];
        }
      }
      Normalize(sum);
      std::copy(sum, sum + 3, vertexNormals.data() + 3 * p);
    }
  });
}

void ComputeMedianNormals(const MeshTopology& topology, const double* faceNormals,
  const double* vertexNormals, std::vector<double>& medianNormals)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  medianNormals.resize(3 * static_cast<size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<std::pair<double, vtkIdType>> angles;
    for (vtkIdType p = begin; p < end; ++p)
    {
      double* out = medianNormals.data() + 3 * p;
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
          angles.emplace_back(AngleBetween(fn, np), faces[k]);
        }
      }
      if (angles.empty())
      {
        continue;
      }
      // Pairs compare by angle, then by face id: the documented tie rule.
      const size_t median = (angles.size() - 1) / 2;
      std::nth_element(angles.begin(), angles.begin() + median, angles.end());
      const double* fn = faceNormals + 3 * angles[median].second;
      std::copy(fn, fn + 3, out);
    }
  });
}

} // namespace polysmooth
