/**
 * @file   vtkPolySmoothNormals.h
 * @brief  Face, vertex and median normals shared by the PolySmooth filters (private).
 *
 * All arrays hold 3 doubles an entry. An undefined normal (degenerate face, vertex with no
 * non-degenerate incident face) is stored as (0, 0, 0); test with IsDefined().
 *
 * - Face normals: Newell's method, which is the cross product for a triangle and stays sound
 *   for a non-planar polygon. Degenerate when its length is below 1e-12 of the sum of squared
 *   edge lengths (scale independent).
 * - Vertex normals: angle-weighted mean of the incident face normals (paper eq. 8), the weight
 *   of a face being its interior angle at the vertex.
 * - Median normals: the incident face normal making the median angle with the vertex normal.
 *   With k defined incident faces sorted by that angle (equal angles: lower face id first) the
 *   median is index (k-1)/2 counting from 0, the lower middle one when k is even.
 */
#ifndef vtkPolySmoothNormals_h
#define vtkPolySmoothNormals_h

#include "vtkPolySmoothTopology.h"

#include <cstddef>
#include <vector>

namespace polysmooth
{

inline bool IsDefined(const double* n)
{
  return n[0] != 0.0 || n[1] != 0.0 || n[2] != 0.0;
}

/// Unit face normals; returns the number of degenerate faces.
vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, std::vector<double>& faceNormals);

/// The same into an array of 3 x faces doubles the caller allocated (every entry written).
vtkIdType ComputeFaceNormals(
  const MeshTopology& topology, const double* points, double* faceNormals);

/// Angle-weighted unit vertex normals (paper eq. 8).
void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, std::vector<double>& vertexNormals);

/**
 * The same into an array of 3 x points doubles the caller allocated, and, when
 * @p medianNormals is not null, the median normals (as ComputeMedianNormals) in the same pass.
 */
void ComputeVertexNormals(const MeshTopology& topology, const double* points,
  const double* faceNormals, double* vertexNormals, double* medianNormals);

/// Median normals from face and vertex normals.
void ComputeMedianNormals(const MeshTopology& topology, const double* faceNormals,
  const double* vertexNormals, std::vector<double>& medianNormals);

/// Angle in radians between two unit vectors, accurate near 0 and pi.
double AngleBetween(const double* a, const double* b);

/**
 * atan2(sines[k], cosines[k]) for sines[k] >= 0, k < count: the corner angles of the vertex
 * normals' weights, four at a time without a branch, within 4 ulp of std::atan2.
 */
void ComputeCornerAngles(
  const double* sines, const double* cosines, std::size_t count, double* angles);

} // namespace polysmooth

#endif
