/**
 * @file   vtkPolySmoothRobust.h
 * @brief  The robust mode of vtkPolynomialSmoothingFilter (private): filtered normals,
 *         face-based connected erosion and the multi-surface update at creases and corners.
 *
 * The paper's recipe takes the erosion test and the local frames from raw vertex normals. At
 * strong noise those deviate by tens of degrees, so a small erosion angle empties every
 * neighbourhood and a large one smooths over the creases. The robust mode keeps the recipe
 * (each vertex moves onto a local polynomial fitted to its eroded neighbourhood) and changes
 * what decides the neighbourhood and where the vertex goes:
 *
 *  - FilterFaceNormals(): bilateral filtering of the face normals. Each pass replaces n_f by
 *    the normalised sum over the faces g sharing a vertex with f (f included) of
 *    A_g exp(-|c_f - c_g|^2 / 2 s_s^2) exp(-|n_f - n_g|^2 / 2 s_r^2) n_g, with A the face area,
 *    c the centroid, s_s = SpatialSigma x MeanEdgeLength and s_r = RangeSigma (a chord length
 *    between unit normals). Jacobi passes: the result does not depend on the number of threads.
 *    Vertex normals, median normals and erosion then use the filtered normals; the fit still
 *    uses the vertex positions.
 *  - RobustVertexUpdater: the per-vertex recipe.
 *     * Face-based erosion: neighbour j is kept when one of its incident faces has a (filtered)
 *       normal within the erosion angle of the fit direction; otherwise the test is on j's
 *       vertex normal as in the paper.
 *     * Connected erosion: only neighbours reachable from i through kept vertices within the
 *       width are used, so a parallel sheet across a thin slot is not picked up.
 *     * Multi-surface update: the filtered normals of the faces around i are clustered (the
 *       median normal is the first centre, the face normal furthest from it starts a second
 *       cluster when more than ClusterAngle away, the one furthest from both a third; each face
 *       then joins its nearest centre, and a second or third cluster of fewer than
 *       MinimumClusterFaces faces is dropped with its faces). With one cluster the vertex
 *       moves along its median normal onto the polynomial, exactly as in the paper. With two
 *       or three, one eroded polynomial is fitted per cluster, each with its cluster's mean
 *       normal as frame axis, and the vertex moves to the least-squares
 *       intersection of their tangent planes at the foot points: the x minimising
 *       sum_c (n_c . (x - p_c))^2 + lambda |x - x_i|^2, lambda = 0.01, so it slides along no
 *       direction the planes do not fix. When that is further than MaximumSurfaceMove mean
 *       edge lengths (nearly parallel planes, a bad fit) the single-surface update is used.
 *  - Erosion widening: when erosion leaves fewer than MinimumPointsFactor points per
 *    coefficient, the angle is doubled (up to MaximumErosionAngle) and the neighbourhood eroded
 *    again. On coarse curved patches a small angle keeps a lopsided handful of neighbours whose
 *    fit pulls the vertex off the surface; on the quality benchmark this lowered the Block's
 *    error from 15.4 to 13.0 degrees at 0.4 noise.
 *  - When a fit is still refused the neighbourhood grows by one ring, then the order is
 *    lowered, as in polysmooth::VertexFitter.
 *  - RobustIteration::Align(): the final alignment, the vertex update of bilateral normal
 *    filtering towards filtered face normals.
 */
#ifndef vtkPolySmoothRobust_h
#define vtkPolySmoothRobust_h

#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothTopology.h"

#include <cstdint>
#include <vector>

namespace polysmooth
{

/**
 * Faces sharing at least one vertex with each face, the face itself included (CSR, sorted).
 * The ids take 32 bits when the face count allows (13 a face on a regular triangle mesh: the
 * largest array of the robust and Auto modes), 64 otherwise.
 */
class FaceNeighborhoods
{
public:
  void Build(const MeshTopology& topology);
  /// Whether the ids are NarrowBegin()'s (else WideBegin()'s).
  bool IsNarrow() const { return this->Wide.empty(); }
  const std::uint32_t* NarrowBegin(vtkIdType f) const
  {
    return this->Narrow.data() + this->Offsets[f];
  }
  const vtkIdType* WideBegin(vtkIdType f) const { return this->Wide.data() + this->Offsets[f]; }
  vtkIdType Count(vtkIdType f) const { return this->Offsets[f + 1] - this->Offsets[f]; }

private:
  std::vector<vtkIdType> Offsets;
  std::vector<std::uint32_t> Narrow;
  std::vector<vtkIdType> Wide;
};

struct NormalFilterSettings
{
  int Passes = 20;
  double SpatialSigma = 1.0; // mean edge lengths
  double RangeSigma = 0.5;   // chord |n_f - n_g| between unit normals
  double MeanEdgeLength = 1.0; // the unit of SpatialSigma (global when distributed)
};

/**
 * Bilateral filtering of the unit face normals @p faceNormals in place (undefined normals stay
 * undefined and are ignored). @p points are the positions the normals belong to.
 */
void FilterFaceNormals(const MeshTopology& topology, const FaceNeighborhoods& neighborhoods,
  const double* points, const NormalFilterSettings& settings, std::vector<double>& faceNormals);

struct RobustSettings
{
  FitSettings Fit;
  bool FaceBasedErosion = true;
  bool ConnectedErosion = true;
  bool MultiSurfaceUpdate = true;
  double ClusterAngle = 20.0;      // degrees
  int MinimumClusterFaces = 1;     // faces of a second or third cluster
  double MaximumSurfaceMove = 2.0; // mean edge lengths
  double MeanEdgeLength = 1.0;
  int MinimumPointsFactor = 2;       // widen erosion below this many points per coefficient
  double MaximumErosionAngle = 20.0; // degrees
  // A vertex that cannot be fitted at any order along its median normal is fitted along the
  // mean of its 1-ring's vertex normals, eroded as before, then without erosion (Auto's sharp
  // branch; the Robust preset leaves such a vertex where it was).
  bool FitWithoutErosionLast = false;
};

/// What happened at one vertex.
struct RobustOutcome
{
  bool Fitted = false;
  bool CoveredComponent = false;
  int NumberOfSurfaces = 0; // planes intersected (1: the single-surface update)
  double Residual = 0.0;    // RMS residual of the fit along the median normal
  int NumberOfPoints = 0;   // points of that fit, vertex included
};

/**
 * The robust per-vertex recipe; one instance a thread.
 */
class RobustVertexUpdater
{
public:
  void Initialize(vtkIdType numberOfPoints);

  /**
   * New position @p x of vertex @p i from the positions @p points, (filtered) face normals,
   * vertex normals and median normals. @p x is x_i when no fit could be made.
   */
  RobustOutcome Update(const MeshTopology& topology, const double* points,
    const double* faceNormals, const double* vertexNormals, const double* medianNormals,
    vtkIdType i, const RobustSettings& settings, double x[3]);

private:
  // Fit around i along direction w; false when refused at every order.
  bool FitAlong(const MeshTopology& topology, const double* points, const double* faceNormals,
    const double* vertexNormals, vtkIdType i, const double w[3], const RobustSettings& settings,
    LocalFrame& frame, PolynomialFit& fit);
  void Gather(const MeshTopology& topology, const double* points, const double* faceNormals,
    const double* vertexNormals, vtkIdType i, const LocalFrame& frame, int rings, double angle,
    const RobustSettings& settings);
  bool Keep(const MeshTopology& topology, const double* faceNormals, const double* vertexNormals,
    vtkIdType j, const double w[3], double cosine, bool erode, bool faceBased) const;

  std::vector<unsigned int> Stamp;
  unsigned int CurrentStamp = 0;
  std::vector<vtkIdType> Front;
  std::vector<vtkIdType> NextFront;
  std::vector<double> Local;
  bool Covered = false;
};

/// Newell's sums of face @p f: twice its area vector when it is planar (its normal, by the
/// right-hand rule of its point order, times twice its area).
void NewellSums(const MeshTopology& topology, const double* points, vtkIdType f, double sums[3]);

/// Area of every face (the length of Newell's normal) and, unless @p centroids is null, its centroid.
void FaceAreasAndCentroids(const MeshTopology& topology, const double* points,
  std::vector<double>& areas, std::vector<double>* centroids = nullptr);

/**
 * Directions of the volume restoration (PreserveVolume): the unit area-weighted vertex normal,
 * (0, 0, 0) where @p movable is 0, where an incident face normal is undefined and at the
 * vertices of slivers (faces whose altitude is below a tenth of their longest edge). A sliver's
 * normal turns by tens of degrees when its vertices move by a hundredth of an edge relative to
 * each other, as the vertex normals on both sides of the thin strips of slivers along a CAD
 * part's creases would make them. @p faceNormals are the unit face normals at @p points.
 */
void ComputeOffsetDirections(const MeshTopology& topology, const double* points,
  const double* faceNormals, const unsigned char* movable, std::vector<double>& directions);

/**
 * Noise level estimated from the fits of one iteration: the median RMS fit residual of the
 * fitted vertices divided by @p meanEdgeLength (0 when nothing was fitted).
 */
double EstimateNoiseLevel(const std::vector<RobustOutcome>& outcomes, double meanEdgeLength);

/**
 * Erosion angle in degrees for a noise level estimated by EstimateNoiseLevel(): 5 degrees up to
 * 0.25, rising linearly to 10 at 0.35 and above. The estimate reads about 0.6 to 0.8 of the
 * true level (erosion leaves the worst points out of the fits), so 5 degrees covers true levels
 * up to about 0.3 mean edge lengths.
 */
double ErosionAngleForNoiseLevel(double level);

/**
 * One Jacobi iteration of the robust mode: face normals of @p current, bilateral filtering,
 * vertex and median normals of the filtered normals, then every movable vertex from
 * @p current into @p next (vtkSMPTools; the result does not depend on the number of threads).
 * Unmovable vertices are copied. Keeps the face neighbourhoods and normals between calls.
 */
class RobustIteration
{
public:
  void Initialize(const MeshTopology& topology);

  /// Returns the number of degenerate faces.
  vtkIdType Run(const MeshTopology& topology, const double* current, double* next,
    const unsigned char* movable, const NormalFilterSettings& filter,
    const RobustSettings& settings, std::vector<RobustOutcome>& outcomes);

  /**
   * Targets of the final alignment: the face normals of @p current after @p filter's passes of
   * bilateral filtering, and the median normals they give.
   */
  void PrepareAlignment(
    const MeshTopology& topology, const double* current, const NormalFilterSettings& filter);

  /**
   * One pass of the vertex update of bilateral normal filtering (Sun et al. 2007, Zheng et al.
   * 2011) towards the targets of PrepareAlignment(): every movable vertex i moves from
   * @p current by the mean over its faces f of n_f (n_f . (c_f - x_i)), c_f the centroid in
   * @p current; with @p alongMedianNormal only the component along the median normal is kept.
   * Each face turns towards its target normal whatever its size or shape, which is what sliver
   * triangles need. Jacobi: the result does not depend on the number of threads.
   */
  void Align(const MeshTopology& topology, const double* current, double* next,
    const unsigned char* movable, bool alongMedianNormal) const;

  const std::vector<double>& GetFaceNormals() const { return this->FaceNormals; }
  const std::vector<double>& GetVertexNormals() const { return this->VertexNormals; }

  /**
   * Face normals of @p current after @p filter's passes, and the vertex and median normals they
   * give (one pass); returns the number of degenerate faces. (The Auto preset's frames too.)
   */
  vtkIdType FilteredNormals(
    const MeshTopology& topology, const double* current, const NormalFilterSettings& filter);

private:

  FaceNeighborhoods Neighborhoods;
  std::vector<double> FaceNormals;
  std::vector<double> VertexNormals;
  std::vector<double> MedianNormals;
};

} // namespace polysmooth

#endif
