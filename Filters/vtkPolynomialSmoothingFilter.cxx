// Implementation notes (the user's documentation is the header's).
//
// vtkPolynomialSmoothingFilter removes geometric noise from polygonal surfaces such as laser
// scans of automobile body panels. It implements section 5 of
//
//   "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting
//   and Neighborhood Erosion", ASME J. Computing and Information Science in Engineering
//   (2004), DOI 10.1115/1.1737381.
//
// Each iteration, for every vertex i, from the positions of the previous iteration (Jacobi):
//  1. the l-ring neighbourhood N_l(i): vertices joined to i by at most l polygon edges;
//  2. the vertex normal n_i: the angle-weighted mean of the incident face normals (eq. 8);
//  3. the median normal m_i: the incident face normal making the median angle with n_i;
//  4. erosion: neighbours j whose n_j deviates from m_i by more than ErosionAngle are dropped;
//  5. a local frame w = m_i, u from an incident edge, v = w x u, and a least-squares fit of the
//     complete bivariate polynomial h(u, v) of total order PolynomialOrder to the heights of
//     N_l(i) and i itself (normal equations, Eigen LDLT, tangential coordinates scaled by the
//     neighbourhood radius);
//  6. when there are too few points or the system is ill-conditioned, the neighbourhood grows
//     by one ring and is eroded again; still failing, the order is lowered step by step; still
//     failing, the vertex stays where it is and is counted;
//  7. x_i' = x_i + a00 m_i: the vertex moves along its median normal onto the polynomial.
// Polynomial surfaces up to the chosen order are equilibrium surfaces: a plane is a fixed point
// of every order and a cubic patch of order 3, so the mesh does not shrink and the iteration
// settles instead of drifting.
//
// Conventions where the paper is ambiguous:
//  - local coordinates are u_j = Q (x_j - x_i): translate, then rotate (eqs. 11-12);
//  - with k incident faces sorted by their angle to n_i (equal angles: lower face id first) the
//    median normal is index (k-1)/2 counting from 0, the lower middle one when k is even;
//  - vertex i itself is never eroded and enters the fit once; a neighbour is eroded when its
//    angle to m_i is strictly greater than ErosionAngle; ErosionAngle = 180 disables erosion;
//  - u comes from the incident edge that is most nearly perpendicular to m_i;
//  - the mean and maximum displacement are measured from the input positions over all points
//    with finite coordinates.
//
// Input: vtkPolyData with polygons (triangles, quads, any polygon) and/or triangle strips.
// Strips are used as their triangles; verts and lines are passed through and ignored.
// Invalid cells, those with a point id out of range (>= the number of points) or negative and
// polygons or strips of fewer than 3 points (verts and lines: their ids only), are dropped: they
// take no part in the computation and are not in the output, together with their cell data, so
// that downstream code (vtkSTLWriter, bounds, rendering) never reads past the points. One
// warning counts them by kind and names the first few (cell id and bad id); the count is in
// GetNumberOfInvalidCells() and in the field data "NumberOfInvalidCells". The points they used
// stay in the output, and are unmoved when no valid face uses them. The input is never modified.
// Boundary vertices (on an edge used by one face) and vertices on non-manifold edges (used by
// more than two faces) stay fixed unless BoundarySmoothing is on. Points used by no face, and
// points with NaN or Inf coordinates, are never moved; faces that use a non-finite point and
// faces that repeat another face's vertices are left out of every computation. Each of these
// cases is reported with a warning.
//
// Output port 0: the input's cells, point data and cell data with moved points. Point and cell
// normals of the input would be stale: they are recomputed for the new positions (angle-
// weighted vertex normals, face normals) under the input's array names. Optional point arrays:
//  - "Displacement" (3 components): output minus input position;
//  - "FitResidual": RMS height residual of the vertex's last fit, a local noise estimate
//    (0 where no fit was made);
//  - "NeighborhoodSize": number of points used by the last fit after erosion, vertex included
//    (0 where no fit was made).
// Field data: "NumberOfUnmovedVertices" (vertices left where they were because no fit could be
// made at any order in the last iteration run), "MeanEdgeLength" of the input and
// "NumberOfInvalidCells" (input cells dropped, see above).
//
// Output port 1: a vtkTable with one row per iteration run (the paper's Fig. 7): "Iteration"
// (1-based), "Width", "MeanDisplacement" and "MaxDisplacement" from the input, "MeanMove" and
// "MaxMove" (the mean and largest move within that iteration) and "UnmovedVertices" (vertices
// no fit could be made for in that iteration).
//
// Robust mode (beyond the paper; SetPresetToRobust() turns it on). At strong noise (vertex
// normals tens of degrees off) the paper's erosion either empties the neighbourhoods or, with a
// large angle, smooths over the creases. The robust knobs keep the recipe (every vertex moves
// onto a local polynomial) and change what chooses the neighbourhood and where the vertex goes:
//  - NormalFiltering: before each iteration the face normals are bilaterally filtered (weights:
//    face area x spatial Gaussian on the centroid distance x range Gaussian on the normal
//    difference); vertex normals, median normals and erosion use the filtered normals, the fit
//    still uses the positions;
//  - FaceBasedErosion: neighbour j is kept when one of its faces has a normal within
//    ErosionAngle of m_i (instead of its vertex normal);
//  - ConnectedErosion: only neighbours reachable from i through kept vertices are used;
//  - MultiSurfaceUpdate: at creases and corners (the faces around i fall into two or three
//    clusters of normals more than ClusterAngle apart, each further cluster of at least
//    MinimumClusterFaces faces) one eroded polynomial is fitted per cluster and i moves to the
//    least-squares intersection of their tangent planes; when that is more than
//    MaximumSurfaceMove mean edge lengths away, the single-surface update is used;
//  - erosion widening: where erosion leaves too few points the angle is doubled, up to
//    MaximumErosionAngle;
//  - AlignmentPasses: after the last iteration, the vertex update of bilateral normal
//    filtering turns every face towards its filtered normal (sliver triangles need it);
//  - PreserveVolume: at the end, a closed surface is offset along its vertex normals until it
//    encloses the input's volume (also on the paper's code path when turned on);
//  - AutomaticParameters: the erosion angle is chosen from the noise level that the fit
//    residuals of a first, discarded iteration estimate (field data "EstimatedNoiseLevel");
//  - ResidualTolerance: stop when the mean fit residual (over all ranks when distributed)
//    changes by less than this fraction between two iterations.
// Any of NormalFiltering, FaceBasedErosion, ConnectedErosion, MultiSurfaceUpdate and
// AutomaticParameters on switches the iteration to the robust code path, which is Jacobi only
// (a Gauss-Seidel request is reported and run as Jacobi) and also applies the erosion widening
// (MaximumErosionAngle). With all five off the results are exactly the paper mode's, to the
// bit. The quality benchmark (QualityBenchmark/) measures both presets. Distributed, the normal
// filtering widens the rings the filter reads by its number of passes, and
// AutomaticParameters takes the median fit residual over the owned points of all ranks, the
// serial estimate.
//
// Auto preset (SetPresetToAuto(); the default of the polysmooth command and of the ParaView
// proxy, while this class keeps the paper's defaults: a default-constructed filter runs the
// paper's method). Every setting is chosen from the input; the order, widths, iterations,
// erosion angle, BoundarySmoothing and the robust knobs are not used (a run warns of any that
// was changed); AutoStrength scales every kernel and the sharp branch's first filtering passes,
// AutoBoundarySmoothing frees or fixes the border. Two branches run and one is kept:
//  - smooth: four iterations that each relax the vertices tangentially and move them along
//    their filtered normals onto Gaussian-weighted order-2 polynomials fitted to the *input's*
//    positions of their eroded (45 degrees, face-based, connected) neighbourhoods, then one
//    narrow fit to the current positions. Fitting the input every iteration is what keeps a
//    wide fit from drifting: iterating a fit to its own output repeats the smoothing. The
//    kernel is 3 mean edge lengths over 9 rings when that wide kernel's median residual stays
//    within 5 % of the 1.5-wide one's over 5 rings; otherwise it spans 5.5 noise levels, 1.3
//    to 2.5 mean edge lengths over 5 rings (GetAutoKernelWidth()). Boundary
//    vertices are fitted too; the noise level (GetEstimatedNoiseLevel(), the median fit
//    residual) bounds the moves; closed surfaces get their volume back;
//  - sharp: the Robust preset with boundary smoothing, its first iteration's normal filtering
//    passes set by the noise level (GetAutoSharpFilteringPasses()), and a vertex in a fold fitted
//    along its neighbours' normals instead of left where it was;
//  - the smooth branch is kept when its residual (input - output along the output's normals)
//    is both the whiter, with the lag-one covariance between neighbouring vertices nearer 0, and
//    the smaller, and the sharp branch otherwise (GetAutoBranch(), GetSmoothBranchCovariance(),
//    GetSharpBranchCovariance(), GetSmoothBranchEnergy(), GetSharpBranchEnergy(); field data
//    "AutoBranch", "EstimatedNoiseLevel", "ResidualCovariance", "ResidualEnergy");
//  - after the choice, a smooth branch run with the narrow kernel loses its curvature bias (an
//    order-2 fit flattens tight blends): one more fit of the same kernel to its output, its
//    move low-passed over the fit's width (and of no volume on a closed surface), is
//    subtracted, whether the branch is kept or mixed in;
//  - after the choice, with the narrow kernel, each branch gets back what it took from the
//    input at scales its fits pass: its residual (input - branch, as vectors), low-passed with
//    a Gaussian of the smooth branch's sigma (2.5 mean edge lengths for the sharp branch), 0 on
//    the border and at non-manifold points and of no volume on a closed surface, is added
//    (twicing, with a linear stand-in K for the fit): the drift of the iterations, not noise.
//    The smooth branch's is taken after its bias correction b, so that the branch becomes
//    y + K(x - y) + (1 - K) b: the part of the bias at the kernel's scale stays taken off;
//  - the output is the kept branch with one sixteenth of the other mixed in, point by point,
//    a quarter when the smooth branch's residual is the whiter but not the smaller (only the
//    energy kept the sharp branch; GetAutoOtherBranchWeight(), field data
//    "AutoOtherBranchWeight"), and a closed surface scaled back to the input's volume. A vertex
//    the smooth branch could not fit takes the sharp branch's position.
// docs/design.md ("The Auto preset") gives the measurements behind each choice.
//
// The vertex loop runs with vtkSMPTools; Jacobi results do not depend on the number of threads.
// Gauss-Seidel updates, where each vertex sees the newest positions of the vertices before it,
// run on one thread.
//
// Distributed (pvbatch, pvserver under MPI): on more than one process each rank smooths the
// points it owns (not flagged DUPLICATEPOINT) of its piece and gives the serial result, to
// rounding. The filter asks upstream for 1 ghost level (vtkGhostCellsGenerator provides it; it
// says which rank owns the points pieces share), fetches from the ranks that own them all faces
// of the points within GetNumberOfRingsRead() rings of its owned points (by global point id:
// VTK 9.2's ghost cells generator leaves some out where three or more pieces meet, whatever the
// number of levels), matches
// ghost points to their owners by global point ids and, after every iteration, gives the ghost
// points the positions their owners computed. The convergence table, NumberOfUnmovedVertices and
// "MeanEdgeLength" are global figures, the same on every rank; ghost arrays pass through.
// GAUSS_SEIDEL cannot be distributed: it runs JACOBI, with a warning. Every rank must execute
// the filter (as ParaView does), also ranks with an empty piece.
//
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkPolySmoothAuto.h"
#include "vtkPolySmoothDistributed.h"
#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothRobust.h"
#include "vtkPolySmoothTopology.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkPolynomialSmoothingFilter);

namespace
{
using polysmooth::MeshTopology;

// Collective: the nearest-rank median of the residuals of the fitted owned points (0 if none).
double MedianResidual(const polysmooth::DistributedMesh& distributed,
  const std::vector<polysmooth::AutoOutcome>& outcomes)
{
  std::vector<double> residuals(outcomes.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t p = 0; p < outcomes.size(); ++p)
  {
    if (outcomes[p].Fitted)
    {
      residuals[p] = outcomes[p].Residual;
    }
  }
  vtkIdType count = 0;
  double median = 0.0;
  if (distributed.IsParallel())
  {
    double mean, rms, largest;
    distributed.Statistics(residuals, 50, count, mean, rms, largest, median);
    return count > 0 ? median : 0.0;
  }
  std::vector<double> finite;
  for (const double r : residuals)
  {
    if (std::isfinite(r))
    {
      finite.push_back(r);
    }
  }
  if (finite.empty())
  {
    return 0.0;
  }
  const size_t k = (finite.size() + 1) / 2 - 1;
  std::nth_element(finite.begin(), finite.begin() + k, finite.end());
  return finite[k];
}

// Fits to the input's positions in the Auto preset's smooth branch.
constexpr int AutoIterations = 4;

// POLYSMOOTH_AUTO_TIMING set: the Auto preset's phases' wall times on stderr (profiling only).
class AutoPhaseTimer
{
public:
  AutoPhaseTimer()
    : Enabled(std::getenv("POLYSMOOTH_AUTO_TIMING") != nullptr)
    , Start(std::chrono::steady_clock::now())
  {
  }
  // The time since the last call (or the construction), printed as @p phase.
  void Lap(const char* phase)
  {
    if (!this->Enabled)
    {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "auto-timing %-28s %8.3f s  peak RSS so far %6.0f MB\n", phase,
      std::chrono::duration<double>(now - this->Start).count(), PeakMegabytes());
    this->Start = now;
  }

private:
  // VmHWM of /proc/self/status (Linux; 0 elsewhere).
  static double PeakMegabytes()
  {
    double kilobytes = 0.0;
    if (std::FILE* status = std::fopen("/proc/self/status", "r"))
    {
      char line[256];
      while (std::fgets(line, sizeof line, status))
      {
        if (std::sscanf(line, "VmHWM: %lf", &kilobytes) == 1)
        {
          break;
        }
      }
      std::fclose(status);
    }
    return kilobytes / 1024.0;
  }

  bool Enabled;
  std::chrono::steady_clock::time_point Start;
};

// Per-vertex outcome bits.
enum VertexOutcome : unsigned char
{
  NotFitted = 1,       // no fit at any order: the vertex stays
  CoveredComponent = 2 // the neighbourhood is the vertex's whole connected component
};

// Jacobi: every vertex from the previous positions, any number of threads, same result.
struct JacobiUpdate
{
  const MeshTopology& Topology;
  const double* Current;
  double* Next;
  const double* VertexNormals;
  const double* MedianNormals;
  const unsigned char* Movable;
  polysmooth::FitSettings Settings;
  double* Residual;
  int* NeighborhoodSize;
  unsigned char* Failed;
  // Kept from one iteration to the next: their scratch is warm.
  vtkSMPThreadLocal<polysmooth::VertexFitter>& Fitters;

  JacobiUpdate(const MeshTopology& topology, const double* current, double* next,
    const double* vertexNormals, const double* medianNormals, const unsigned char* movable,
    const polysmooth::FitSettings& settings, double* residual, int* size, unsigned char* failed,
    vtkSMPThreadLocal<polysmooth::VertexFitter>& fitters)
    : Topology(topology)
    , Current(current)
    , Next(next)
    , VertexNormals(vertexNormals)
    , MedianNormals(medianNormals)
    , Movable(movable)
    , Settings(settings)
    , Residual(residual)
    , NeighborhoodSize(size)
    , Failed(failed)
    , Fitters(fitters)
  {
  }

  void Initialize() { this->Fitters.Local().Initialize(this->Topology.GetNumberOfPoints()); }

  // The movable vertices four at a time (VertexFitter::FitFour), each as UpdateVertex moves it.
  void operator()(vtkIdType begin, vtkIdType end)
  {
    polysmooth::VertexFitter& fitter = this->Fitters.Local();
    vtkIdType group[4];
    int n = 0;
    auto fitGroup = [&]() {
      polysmooth::PolynomialFit fits[4];
      bool fitted[4], covered[4];
      fitter.FitFour(this->Topology, this->Current, this->VertexNormals, this->MedianNormals,
        group, n, this->Settings, fits, fitted, covered);
      for (int l = 0; l < n; ++l)
      {
        const vtkIdType i = group[l];
        Place(this->Current, this->MedianNormals, i, fits[l], fitted[l], covered[l],
          this->Next + 3 * i, this->Residual[i], this->NeighborhoodSize[i], this->Failed[i]);
      }
      n = 0;
    };
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (!this->Movable[i])
      {
        Stay(this->Current, i, this->Next + 3 * i, this->Residual[i], this->NeighborhoodSize[i],
          this->Failed[i]);
        continue;
      }
      group[n++] = i;
      if (n == 4)
      {
        fitGroup();
      }
    }
    if (n > 0)
    {
      fitGroup();
    }
  }

  void Reduce() {}

  // Vertex i where it is, with no fit: the outcome of a vertex that is not movable.
  static void Stay(const double* points, vtkIdType i, double x[3], double& residual, int& size,
    unsigned char& failed)
  {
    const double* xi = points + 3 * i;
    std::copy(xi, xi + 3, x);
    residual = 0.0;
    size = 0;
    failed = 0;
  }

  // Where vertex i goes with the outcome of its fit: the paper's step 7.
  static void Place(const double* points, const double* medianNormals, vtkIdType i,
    const polysmooth::PolynomialFit& fit, bool fitted, bool covered, double x[3],
    double& residual, int& size, unsigned char& failed)
  {
    Stay(points, i, x, residual, size, failed);
    failed = (fitted ? 0 : NotFitted) | (covered ? CoveredComponent : 0);
    if (!fitted)
    {
      return;
    }
    const double* m = medianNormals + 3 * i;
    const double a00 = fit.Height();
    x[0] += a00 * m[0];
    x[1] += a00 * m[1];
    x[2] += a00 * m[2];
    residual = fit.RMSResidual;
    size = fit.NumberOfPoints;
  }

  // The position vertex i moves to, one vertex alone (the Gauss-Seidel update).
  static void UpdateVertex(polysmooth::VertexFitter& fitter, const MeshTopology& topology,
    const double* points, const double* vertexNormals, const double* medianNormals,
    const unsigned char* movable, const polysmooth::FitSettings& settings, vtkIdType i,
    double x[3], double& residual, int& size, unsigned char& failed)
  {
    if (!movable[i])
    {
      Stay(points, i, x, residual, size, failed);
      return;
    }
    polysmooth::LocalFrame frame;
    polysmooth::PolynomialFit fit;
    const bool fitted =
      fitter.Fit(topology, points, vertexNormals, medianNormals, i, settings, frame, fit);
    Place(points, medianNormals, i, fit, fitted, fitter.CoveredComponent(), x, residual, size,
      failed);
  }
};

double Distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The convergence table's figures of one block of points (FigureBlock of them).
struct IterationFigures
{
  double MaxMove = 0.0;
  double SumMove = 0.0;
  double MaxDisplacement = 0.0;
  double SumDisplacement = 0.0;
  vtkIdType Counted = 0;
  vtkIdType Unmoved = 0;
  vtkIdType Covered = 0;
};
constexpr vtkIdType FigureBlock = 4096;

// Number of referenced points whose exact coordinates another referenced point has too, one
// point of each such group not counted: the referenced points minus their distinct positions.
// Equal positions hash alike: the points are bucketed by the top bits of their hash (a counting
// sort, chunk by chunk), then each bucket, small enough to stay in cache, is counted alone with
// a small hash set. The count is a sum of integers, the same whatever the threads.
vtkIdType CountCoincidentPoints(const MeshTopology& topology, const std::vector<double>& xyz)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  int bucketBits = 0;
  while (bucketBits < 16 && (vtkIdType(2048) << bucketBits) < numPoints)
  {
    ++bucketBits;
  }
  const vtkIdType numBuckets = vtkIdType(1) << bucketBits;
  auto hash = [&](vtkIdType p) {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (int c = 0; c < 3; ++c)
    {
      const double x = xyz[3 * p + c] + 0.0; // -0 and +0 compare equal: hash them alike
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof(bits));
      h = (h ^ bits) * 0xBF58476D1CE4E5B9ULL;
      h ^= h >> 31;
    }
    return h;
  };
  auto bucketOf = [&](std::uint64_t h) {
    return bucketBits ? static_cast<vtkIdType>(h >> (64 - bucketBits)) : 0;
  };

  const vtkIdType numChunks = 16;
  const vtkIdType chunkSize = (numPoints + numChunks - 1) / numChunks;
  std::vector<vtkIdType> next(static_cast<size_t>(numChunks * numBuckets), 0);
  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      vtkIdType* count = next.data() + c * numBuckets;
      for (vtkIdType p = c * chunkSize, last = std::min(numPoints, p + chunkSize); p < last; ++p)
      {
        count[bucketOf(hash(p))] += topology.IsReferenced(p) ? 1 : 0;
      }
    }
  });
  std::vector<vtkIdType> bucketStart(static_cast<size_t>(numBuckets) + 1, 0);
  for (vtkIdType b = 0, offset = 0; b < numBuckets; ++b)
  {
    for (vtkIdType c = 0; c < numChunks; ++c)
    {
      const vtkIdType count = next[c * numBuckets + b];
      next[c * numBuckets + b] = offset;
      offset += count;
    }
    bucketStart[b + 1] = offset;
  }
  // The points and their hashes bucket by bucket: the buckets compare hashes, and read the
  // coordinates (scattered over memory) only when two hashes are equal.
  std::vector<vtkIdType> order(static_cast<size_t>(bucketStart[numBuckets]));
  std::vector<std::uint64_t> hashes(order.size());
  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      vtkIdType* position = next.data() + c * numBuckets;
      for (vtkIdType p = c * chunkSize, last = std::min(numPoints, p + chunkSize); p < last; ++p)
      {
        if (topology.IsReferenced(p))
        {
          const std::uint64_t h = hash(p);
          const vtkIdType k = position[bucketOf(h)]++;
          order[k] = p;
          hashes[k] = h;
        }
      }
    }
  });

  vtkSMPThreadLocal<vtkIdType> counts(0);
  vtkSMPThreadLocal<std::vector<vtkIdType>> tables;
  vtkSMPTools::For(0, numBuckets, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType& count = counts.Local();
    std::vector<vtkIdType>& table = tables.Local();
    for (vtkIdType b = begin; b < end; ++b)
    {
      const vtkIdType size = bucketStart[b + 1] - bucketStart[b];
      size_t capacity = 4;
      while (capacity < 2 * static_cast<size_t>(size))
      {
        capacity *= 2;
      }
      table.assign(capacity, -1);
      for (vtkIdType k = bucketStart[b]; k < bucketStart[b + 1]; ++k)
      {
        const std::uint64_t h = hashes[k];
        for (size_t slot = h & (capacity - 1);; slot = (slot + 1) & (capacity - 1))
        {
          const vtkIdType there = table[slot]; // an index into order
          if (there < 0)
          {
            table[slot] = k;
            break;
          }
          const vtkIdType p = order[k], q = order[there];
          if (hashes[there] == h &&
            std::equal(xyz.begin() + 3 * q, xyz.begin() + 3 * q + 3, xyz.begin() + 3 * p))
          {
            ++count;
            break;
          }
        }
      }
    }
  });
  vtkIdType total = 0;
  for (vtkIdType count : counts)
  {
    total += count;
  }
  return total;
}

vtkSmartPointer<vtkDataArray> MakeNormalsLike(vtkDataArray* like, vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> normals = vtk::TakeSmartPointer(like->NewInstance());
  normals->SetName(like->GetName());
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(tuples);
  return normals;
}
void ReportTopology(vtkPolynomialSmoothingFilter* self, const polysmooth::MeshTopology& topology,
  const std::vector<double>& points)
{
  if (topology.NumberOfStripTriangles > 0)
  {
    vtkDebugWithObjectMacro(self, << "Triangle strips are smoothed as their " << topology.NumberOfStripTriangles
                  << " triangles; the output keeps the strips.");
  }
  if (topology.NumberOfSkippedCells > 0)
  {
    vtkWarningWithObjectMacro(self, << topology.NumberOfSkippedCells
                    << " polygons or strips have fewer than 3 points and were ignored.");
  }
  if (topology.NumberOfNonFinitePoints > 0)
  {
    vtkWarningWithObjectMacro(self, << topology.NumberOfNonFinitePoints << " points have NaN or Inf coordinates; "
                    << topology.NumberOfNonFiniteFaces
                    << " faces using them were left out, and those points are not moved.");
  }
  if (topology.NumberOfDuplicateFaces > 0)
  {
    vtkWarningWithObjectMacro(self, << topology.NumberOfDuplicateFaces
                    << " faces repeat the vertices of another face and were left out of the "
                       "computation (they stay in the output). vtkCleanPolyData removes them.");
  }
  if (topology.NumberOfNonManifoldEdges > 0)
  {
    vtkWarningWithObjectMacro(self, << topology.NumberOfNonManifoldEdges
                    << " edges are shared by more than two faces (non-manifold); their vertices "
                       "are treated as boundary vertices"
                    << (self->GetBoundarySmoothing() ? "." : " and stay fixed."));
  }
  if (topology.NumberOfUnreferencedPoints > 0)
  {
    vtkWarningWithObjectMacro(self, << topology.NumberOfUnreferencedPoints
                    << " points are used by no polygon; they are passed through unmoved.");
  }
  const vtkIdType coincident = CountCoincidentPoints(topology, points);
  if (coincident > 0)
  {
    vtkWarningWithObjectMacro(self, << coincident
                    << " points have exactly the coordinates of another point, so the mesh is cut "
                       "open along them and they act as boundary vertices. Merge them first "
                       "(vtkCleanPolyData) to smooth across.");
  }
}

// Normals of @p input describe its positions: @p output gets them recomputed for @p points
// (3 a point of @p topology, which was built from @p input's cells), the point normals angle-
// weighted, each cell's from its faces.
void WriteNormals(vtkPolyData* input, vtkPolyData* output,
  const polysmooth::MeshTopology& topology, const double* points)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkDataArray* inputPointNormals = input->GetPointData()->GetNormals();
  vtkDataArray* inputCellNormals = input->GetCellData()->GetNormals();
  std::vector<double> faceNormals, vertexNormals;
  if (inputPointNormals || inputCellNormals)
  {
    polysmooth::ComputeFaceNormals(topology, points, faceNormals);
  }
  if (vtkDataArray* inputNormals = inputPointNormals)
  {
    polysmooth::ComputeVertexNormals(topology, points, faceNormals.data(), vertexNormals);
    vtkSmartPointer<vtkDataArray> normals = MakeNormalsLike(inputNormals, numPoints);
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      if (topology.IsReferenced(p))
      {
        normals->SetTuple(p, vertexNormals.data() + 3 * p);
      }
      else
      {
        normals->SetTuple(p, inputNormals->GetTuple(p));
      }
    }
    output->GetPointData()->SetNormals(normals);
  }
  if (vtkDataArray* inputNormals = inputCellNormals)
  {
    const vtkIdType numCells = input->GetNumberOfCells();
    std::vector<double> sums(3 * static_cast<size_t>(numCells), 0.0);
    for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
    {
      const vtkIdType cell = topology.FaceCell(f);
      for (int c = 0; c < 3; ++c)
      {
        sums[3 * cell + c] += faceNormals[3 * f + c];
      }
    }
    vtkSmartPointer<vtkDataArray> normals = MakeNormalsLike(inputNormals, numCells);
    for (vtkIdType cell = 0; cell < numCells; ++cell)
    {
      double* n = sums.data() + 3 * cell;
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0.0)
      {
        const double unit[3] = { n[0] / len, n[1] / len, n[2] / len };
        normals->SetTuple(cell, unit);
      }
      else
      {
        normals->SetTuple(cell, inputNormals->GetTuple(cell));
      }
    }
    output->GetCellData()->SetNormals(normals);
  }
}

// @p output's normals (point, cell) recomputed for its own points, as WriteNormals() does.
void RefreshNormals(vtkPolyData* output)
{
  const vtkIdType n = output->GetNumberOfPoints();
  std::vector<double> points(3 * static_cast<size_t>(n));
  for (vtkIdType p = 0; p < n; ++p)
  {
    output->GetPoint(p, points.data() + 3 * p);
  }
  polysmooth::MeshTopology topology;
  if (topology.Build(output, points.data()))
  {
    vtkNew<vtkPolyData> before;
    before->ShallowCopy(output);
    WriteNormals(before, output, topology, points.data());
  }
}

void WriteOutput(vtkPolynomialSmoothingFilter* self, vtkPolyData* input, vtkPolyData* output,
  const polysmooth::MeshTopology& topology, const std::vector<double>& original,
  const std::vector<double>& current, const std::vector<double>& residual,
  const std::vector<int>& neighborhoodSize, bool displacement, bool normals)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  if (self->GetOutputPointsPrecision() == vtkAlgorithm::SINGLE_PRECISION)
  {
    points->SetDataType(VTK_FLOAT);
  }
  else if (self->GetOutputPointsPrecision() == vtkAlgorithm::DOUBLE_PRECISION)
  {
    points->SetDataType(VTK_DOUBLE);
  }
  else
  {
    points->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_FLOAT);
  }
  points->SetNumberOfPoints(numPoints);
  auto copy = [&](auto* array) {
    auto* out = array->GetPointer(0);
    using Value = typename std::remove_pointer<decltype(out)>::type;
    vtkSMPTools::For(0, 3 * numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType k = begin; k < end; ++k)
      {
        out[k] = static_cast<Value>(current[k]);
      }
    });
  };
  if (auto* doubles = vtkDoubleArray::FastDownCast(points->GetData()))
  {
    copy(doubles);
  }
  else if (auto* floats = vtkFloatArray::FastDownCast(points->GetData()))
  {
    copy(floats);
  }
  else
  {
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      points->SetPoint(p, current.data() + 3 * p);
    }
  }
  output->SetPoints(points);

  vtkPointData* pd = output->GetPointData();
  if (displacement)
  {
    vtkNew<vtkDoubleArray> moved;
    moved->SetName("Displacement");
    moved->SetNumberOfComponents(3);
    moved->SetNumberOfTuples(numPoints);
    double* d = moved->GetPointer(0);
    vtkSMPTools::For(0, 3 * numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType k = begin; k < end; ++k)
      {
        d[k] = current[k] - original[k];
      }
    });
    pd->AddArray(moved);
  }
  if (self->GetGenerateFitResidual())
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName("FitResidual");
    array->SetNumberOfTuples(numPoints);
    std::copy(residual.begin(), residual.end(), array->GetPointer(0));
    pd->AddArray(array);
  }
  if (self->GetGenerateNeighborhoodSize())
  {
    vtkNew<vtkIntArray> array;
    array->SetName("NeighborhoodSize");
    array->SetNumberOfTuples(numPoints);
    std::copy(neighborhoodSize.begin(), neighborhoodSize.end(), array->GetPointer(0));
    pd->AddArray(array);
  }

  if (normals)
  {
    WriteNormals(input, output, topology, current.data());
  }

  vtkNew<vtkIdTypeArray> unmoved;
  unmoved->SetName("NumberOfUnmovedVertices");
  unmoved->InsertNextValue(self->GetNumberOfUnmovedVertices());
  output->GetFieldData()->AddArray(unmoved);
  vtkNew<vtkDoubleArray> meanEdge;
  meanEdge->SetName("MeanEdgeLength");
  meanEdge->InsertNextValue(topology.GetMeanEdgeLength());
  output->GetFieldData()->AddArray(meanEdge);
}

// The robust mode's per-vertex outcomes in the arrays the paper mode fills.
void StoreOutcomes(const std::vector<polysmooth::RobustOutcome>& outcomes,
  const std::vector<unsigned char>& movable, std::vector<double>& residual,
  std::vector<int>& neighborhoodSize, std::vector<unsigned char>& failed)
{
  for (size_t p = 0; p < outcomes.size(); ++p)
  {
    const polysmooth::RobustOutcome& outcome = outcomes[p];
    residual[p] = outcome.Residual;
    neighborhoodSize[p] = outcome.NumberOfPoints;
    failed[p] = (movable[p] && !outcome.Fitted ? NotFitted : 0) |
      (outcome.CoveredComponent ? CoveredComponent : 0);
  }
}

// The robust path's settings from the filter's knobs (the fit's order, width and angle are set
// per iteration).
void ConfigureRobust(vtkPolynomialSmoothingFilter* self, double meanEdge,
  polysmooth::RobustSettings& settings, polysmooth::NormalFilterSettings& filter)
{
  settings.FaceBasedErosion = self->GetFaceBasedErosion();
  settings.ConnectedErosion = self->GetConnectedErosion();
  settings.MultiSurfaceUpdate = self->GetMultiSurfaceUpdate();
  settings.ClusterAngle = self->GetClusterAngle();
  settings.MinimumClusterFaces = self->GetMinimumClusterFaces();
  settings.MaximumSurfaceMove = self->GetMaximumSurfaceMove();
  settings.MaximumErosionAngle = self->GetMaximumErosionAngle();
  settings.MinimumPointsFactor = self->GetMinimumPointsPerCoefficient();
  settings.MeanEdgeLength = meanEdge;
  filter.SpatialSigma = self->GetNormalFilteringSpatialSigma();
  filter.RangeSigma = self->GetNormalFilteringRangeSigma();
  filter.MeanEdgeLength = meanEdge;
}

// Collective: the mean fit residual over the fitted owned points of all ranks, so that every
// rank takes the same ResidualTolerance decision (a rank leaving the loop alone would leave the
// others waiting in the ghost exchange).
double MeanResidual(const polysmooth::DistributedMesh& distributed,
  const std::vector<double>& residual, const std::vector<int>& size)
{
  double sums[2] = { 0.0, 0.0 }; // residuals, points
  for (size_t p = 0; p < residual.size(); ++p)
  {
    if (size[p] > 0 && distributed.IsOwned(static_cast<vtkIdType>(p)))
    {
      sums[0] += residual[p];
      sums[1] += 1.0;
    }
  }
  distributed.Sum(sums, 2);
  return sums[1] > 0.0 ? sums[0] / sums[1] : 0.0;
}

// Auto: point data that carry a branch's corrections (the smooth branch's bias, either branch's
// wide-scale residual) and the smooth branch's unfitted vertices through RemoveAddedCells() to
// the choice, and are removed there.
constexpr const char* BranchCorrectionName = "PolySmoothAutoBranchCorrection";
constexpr const char* UnfittedName = "PolySmoothAutoUnfitted";

// Replaces @p mesh's points by a new array of the same type holding value(p, c, x) for
// coordinate c of point p, x its old value. A new array: the old one, which a nested filter may
// share, stays as it is.
template <class Value>
void ReplacePoints(vtkPolyData* mesh, const Value& value)
{
  vtkDataArray* a = mesh->GetPoints()->GetData();
  vtkSmartPointer<vtkDataArray> replaced = vtk::TakeSmartPointer(a->NewInstance());
  replaced->SetNumberOfComponents(3);
  const vtkIdType n = a->GetNumberOfTuples();
  replaced->SetNumberOfTuples(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        replaced->SetComponent(p, c, value(p, c, a->GetComponent(p, c)));
      }
    }
  });
  vtkNew<vtkPoints> points;
  points->SetData(replaced);
  mesh->SetPoints(points);
}

// Auto: @p passes passes of 1-ring averaging (each vertex with its 1-ring, equal weights) of the
// field @p values, @p components values a point, the ghosts' values exchanged before each pass.
// On a regular mesh a pass has a variance of 3/7 square edge lengths along each axis. The ghost
// points' values are those of the last pass's start: stale, until the caller exchanges them.
void AverageOverRings(const polysmooth::DistributedMesh& distributed,
  const polysmooth::MeshTopology& topology, int components, int passes,
  std::vector<double>& values)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  std::vector<double> averaged(values.size(), 0.0);
  for (int pass = 0; pass < passes; ++pass)
  {
    distributed.UpdateGhosts(values.data(), components);
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const vtkIdType* ids = topology.NeighborsBegin(i);
        const vtkIdType nk = topology.NeighborCount(i);
        for (int c = 0; c < components; ++c)
        {
          double sum = values[components * i + c];
          for (vtkIdType k = 0; k < nk; ++k)
          {
            sum += values[components * ids[k] + c];
          }
          averaged[components * i + c] = sum / static_cast<double>(nk + 1);
        }
      }
    });
    values.swap(averaged);
  }
}

// Auto: a branch's residual @p original - (@p current + @p offset) (3 doubles a point; @p offset,
// floats, may be null) low-passed by 7 sigma^2 / 3 passes of 1-ring averaging, a Gaussian of
// @p sigma mean edge lengths; 0 where @p movable is not set, and on the border, which is
// smoothed along itself and stays where that puts it (the interior's residual would move it off
// the border's line, and the border's own would bring its noise back), and at non-manifold
// points, whose 1-rings mix sheets (the relaxation leaves both out too). On a @p closed surface
// it is made of no volume to first order (less its projection on the volume's gradient): the
// branch's volume is restored already. Ghost points get their owner's values.
std::vector<double> WideScaleResidual(const polysmooth::DistributedMesh& distributed,
  const polysmooth::MeshTopology& topology, const double* original, const double* current,
  const float* offset, const unsigned char* movable, bool closed, double sigma)
{
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  std::vector<double> r(3 * static_cast<size_t>(numPoints), 0.0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double d[3];
      for (int c = 0; c < 3; ++c)
      {
        d[c] = original[3 * i + c] - current[3 * i + c] - (offset ? offset[3 * i + c] : 0.0);
      }
      if (movable[i] && std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2]))
      {
        std::copy(d, d + 3, r.data() + 3 * i);
      }
    }
  });
  AverageOverRings(
    distributed, topology, 3, static_cast<int>(std::lround(7.0 * sigma * sigma / 3.0)), r);
  const auto corrected = [&](vtkIdType i) {
    return movable[i] && !topology.IsBoundary(i) && !topology.IsNonManifold(i);
  };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (!corrected(i))
    {
      std::fill(r.data() + 3 * i, r.data() + 3 * i + 3, 0.0);
    }
  }
  if (closed)
  {
    // The volume's gradient at a vertex: an equal share of its faces' area vectors (Newell's
    // sums, twice the area vector of a planar polygon); exact for triangles.
    std::vector<double> gradient(r.size(), 0.0);
    for (vtkIdType f = 0, nf = topology.GetNumberOfFaces(); f < nf; ++f)
    {
      const vtkIdType* ids = topology.FaceBegin(f);
      const vtkIdType size = topology.FaceSize(f);
      double area[3];
      polysmooth::NewellSums(topology, current, f, area);
      if (!std::isfinite(area[0] + area[1] + area[2]))
      {
        continue;
      }
      for (vtkIdType k = 0; k < size; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          gradient[3 * ids[k] + c] += area[c] / (2.0 * static_cast<double>(size));
        }
      }
    }
    double sums[2] = { 0.0, 0.0 }; // gradient . r, gradient . gradient, over corrected points
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      if (corrected(i) && distributed.IsOwned(i))
      {
        for (int c = 0; c < 3; ++c)
        {
          sums[0] += gradient[3 * i + c] * r[3 * i + c];
          sums[1] += gradient[3 * i + c] * gradient[3 * i + c];
        }
      }
    }
    distributed.Sum(sums, 2);
    double t = sums[1] > 0.0 ? sums[0] / sums[1] : 0.0;
    if (!std::isfinite(t))
    {
      t = 0.0; // sums that overflowed: the volume is left to the scaling after the mixture
    }
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      if (corrected(i))
      {
        for (int c = 0; c < 3; ++c)
        {
          r[3 * i + c] -= t * gradient[3 * i + c];
        }
      }
    }
  }
  distributed.UpdateGhosts(r.data(), 3);
  return r;
}

// Adds a branch's corrections (point data BranchCorrectionName, if any) to the points of
// @p output, and removes the array.
void ApplyBranchCorrection(vtkPolyData* output)
{
  vtkDataArray* correction = output->GetPointData()->GetArray(BranchCorrectionName);
  if (correction && output->GetPoints() &&
    correction->GetNumberOfTuples() == output->GetNumberOfPoints())
  {
    ReplacePoints(output, [&](vtkIdType p, int c, double x) {
      return x + correction->GetComponent(p, c);
    });
  }
  output->GetPointData()->RemoveArray(BranchCorrectionName);
}

// Auto: @p kept's points become (1 - weight) x its own plus weight x @p other's, point by point
// (the two branches' outputs list the same points in the same order); where @p smoothUnfitted
// (the smooth branch's points it could not fit, may be null) is set, the sharp branch's point
// alone: @p other's if @p smoothKept, else @p kept's.
void BlendBranches(vtkPolyData* kept, vtkPolyData* other, double weight,
  vtkDataArray* smoothUnfitted = nullptr, bool smoothKept = false)
{
  if (!kept->GetPoints() || !other->GetPoints() ||
    kept->GetNumberOfPoints() != other->GetNumberOfPoints())
  {
    return;
  }
  vtkDataArray* b = other->GetPoints()->GetData();
  ReplacePoints(kept, [&](vtkIdType p, int c, double x) {
    const double w = smoothUnfitted && smoothUnfitted->GetComponent(p, 0) != 0.0
      ? (smoothKept ? 1.0 : 0.0)
      : weight;
    return (1.0 - w) * x + w * b->GetComponent(p, c);
  });
}

// Auto: @p output's Displacement, its points less @p reference's (the same points in the same
// order; an empty array for a piece without points), made once at the end rather than carried
// through both branches (1M points: 24 MB a branch less at the peak).
void WriteDisplacement(vtkPolyData* output, vtkPolyData* reference)
{
  const vtkIdType n = output->GetNumberOfPoints();
  if (reference->GetNumberOfPoints() != n)
  {
    return;
  }
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  output->GetPointData()->AddArray(displacement); // replaces the array of that name
  if (n == 0)
  {
    return;
  }
  vtkDataArray* moved = output->GetPoints()->GetData();
  vtkDataArray* original = reference->GetPoints()->GetData();
  double* d = displacement->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        d[3 * p + c] = moved->GetComponent(p, c) - original->GetComponent(p, c);
      }
    }
  });
}

// Collective: the mean and largest distance from @p output's points to @p reference's (the
// same points in the same order), over the finite points that are no ghosts and over all
// ranks, as the MeanDisplacement and MaxDisplacement of @p table's last row.
void SetLastDisplacement(vtkTable* table, vtkPolyData* output, vtkPolyData* reference,
  const polysmooth::DistributedMesh& distributed)
{
  const vtkIdType rows = table->GetNumberOfRows();
  auto* mean = vtkDoubleArray::SafeDownCast(table->GetColumnByName("MeanDisplacement"));
  auto* largest = vtkDoubleArray::SafeDownCast(table->GetColumnByName("MaxDisplacement"));
  // Every rank takes part in the reductions, whatever it holds.
  const bool usable = rows > 0 && mean && largest && output->GetPoints() &&
    reference->GetPoints() && reference->GetNumberOfPoints() == output->GetNumberOfPoints();
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  double sums[2] = { 0.0, 0.0 }; // distances, points
  double maximum = 0.0;
  for (vtkIdType p = 0; usable && p < output->GetNumberOfPoints(); ++p)
  {
    if (ghosts && (ghosts->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT))
    {
      continue;
    }
    double moved[3], original[3];
    output->GetPoint(p, moved);
    reference->GetPoint(p, original);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(moved, original));
    if (std::isfinite(d))
    {
      sums[0] += d;
      sums[1] += 1.0;
      maximum = std::max(maximum, d);
    }
  }
  distributed.Reduce({ sums, sums + 1 }, { &maximum });
  if (usable && sums[1] > 0.0)
  {
    mean->SetValue(rows - 1, sums[0] / sums[1]);
    largest->SetValue(rows - 1, maximum);
  }
}

// Collective: the volume enclosed by @p mesh's polygons and strips (fans of triangles, tetrahedra
// from @p origin), over the cells that are no ghosts and over all ranks.
double EnclosedVolumeOf(
  vtkPolyData* mesh, const double origin[3], const polysmooth::DistributedMesh& distributed)
{
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    mesh->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  const auto tetrahedron = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
    double x[3][3];
    mesh->GetPoint(a, x[0]);
    mesh->GetPoint(b, x[1]);
    mesh->GetPoint(c, x[2]);
    for (auto& p : x)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[k] -= origin[k];
      }
    }
    return (x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
             x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
             x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0])) /
      6.0;
  };
  double volume = 0.0;
  vtkIdType cellId = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  const auto sum = [&](vtkCellArray* cells, bool strips) {
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
    {
      if (ghosts && (ghosts->GetValue(cellId) & vtkDataSetAttributes::DUPLICATECELL))
      {
        continue;
      }
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        volume += strips ? (k % 2 == 0 ? tetrahedron(ids[k], ids[k + 1], ids[k + 2])
                                       : tetrahedron(ids[k + 1], ids[k], ids[k + 2]))
                         : tetrahedron(ids[0], ids[k + 1], ids[k + 2]);
      }
    }
  };
  sum(mesh->GetPolys(), false);
  sum(mesh->GetStrips(), true);
  distributed.Sum(&volume, 1);
  return volume;
}

// Collective: scale @p mesh about the centre of its bounding box (over all ranks) so that it
// encloses @p target again; false, leaving it alone, when the
// volume has not the target's sign.
bool ScaleToVolume(
  vtkPolyData* mesh, double target, const polysmooth::DistributedMesh& distributed)
{
  // A rank without points adds nothing (its GetBounds would be the uninitialised 1, -1).
  double maxima[6];
  std::fill(maxima, maxima + 6, -std::numeric_limits<double>::max());
  if (mesh->GetNumberOfPoints() > 0)
  {
    double bounds[6];
    mesh->GetPoints()->GetBounds(bounds);
    const double local[6] = { bounds[1], -bounds[0], bounds[3], -bounds[2], bounds[5],
      -bounds[4] };
    std::copy(local, local + 6, maxima);
  }
  distributed.Reduce({}, { maxima, maxima + 1, maxima + 2, maxima + 3, maxima + 4, maxima + 5 });
  const double center[3] = { 0.5 * (maxima[0] - maxima[1]), 0.5 * (maxima[2] - maxima[3]),
    0.5 * (maxima[4] - maxima[5]) };
  const double volume = EnclosedVolumeOf(mesh, center, distributed);
  if (!(volume * target > 0.0) || !std::isfinite(volume))
  {
    return false;
  }
  const double s = std::cbrt(target / volume);
  vtkDataArray* points = mesh->GetPoints()->GetData();
  vtkSMPTools::For(0, points->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        points->SetComponent(p, c, center[c] + s * (points->GetComponent(p, c) - center[c]));
      }
    }
  });
  mesh->GetPoints()->Modified();
  return true;
}

// PreserveVolume, collective: move the points of @p current by t d_i along their offset
// directions (polysmooth::ComputeOffsetDirections) with the t that makes the enclosed volume
// @p target, by secant steps (the volume is a cubic in t, nearly linear over the offsets
// needed: three or four steps). Every rank takes the same decisions: the volumes are global
// figures, bitwise the same everywhere. Returns false, and leaves @p current alone, when the
// volume does not respond.
bool RestoreVolume(const polysmooth::DistributedMesh& distributed,
  const polysmooth::MeshTopology& topology, const unsigned char* movable, double meanEdge,
  double target, std::vector<double>& current, std::vector<double>& scratch)
{
  std::vector<double> faceNormals, directions;
  polysmooth::ComputeFaceNormals(topology, current.data(), faceNormals);
  polysmooth::ComputeOffsetDirections(
    topology, current.data(), faceNormals.data(), movable, directions);
  auto volumeAt = [&](double t) {
    for (size_t k = 0; k < current.size(); ++k)
    {
      scratch[k] = current[k] + t * directions[k];
    }
    distributed.UpdateGhosts(scratch.data(), 3);
    double volume = 0.0;
    distributed.ClosedVolume(topology, scratch.data(), volume);
    return volume;
  };
  // Secant steps from t = 0 and a small offset, until the volume is the target to rounding.
  double t0 = 0.0, v0 = volumeAt(t0);
  double t1 = 1e-3 * meanEdge, v1 = volumeAt(t1);
  for (int step = 0; step < 6 && std::abs(v1 - target) > 1e-13 * std::abs(target); ++step)
  {
    if (!(v1 != v0) || !std::isfinite(v1))
    {
      break;
    }
    const double t2 = t1 + (target - v1) * (t1 - t0) / (v1 - v0);
    t0 = t1;
    v0 = v1;
    t1 = t2;
    v1 = volumeAt(t1);
  }
  if (!(std::abs(v1 - target) <= 1e-6 * std::abs(target)))
  {
    return false;
  }
  current.swap(scratch);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkPolynomialSmoothingFilter::vtkPolynomialSmoothingFilter()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkPolynomialSmoothingFilter::SetPreset(int preset)
{
  const int from = this->Preset;
  const int to = std::min(std::max(preset, static_cast<int>(PAPER)), static_cast<int>(AUTO));
  if (to == from)
  {
    return;
  }
  // Only the knobs still at the old preset's value follow: the result does not depend on the
  // order in which the preset and the other knobs are set (ParaView pushes properties in its
  // own order, and a state file holds only the changed ones).
  // Auto chooses its settings itself: the knobs keep the paper's values under it.
  auto follow = [&](auto& knob, int paper, int robust) {
    if (knob == (from == ROBUST ? robust : paper))
    {
      knob = to == ROBUST ? robust : paper;
    }
  };
  follow(this->PolynomialOrder, 3, 2);
  follow(this->NumberOfIterations, 10, 20);
  follow(this->EndWidth, 2, 3);
  follow(this->NormalFiltering, 0, 1);
  follow(this->FaceBasedErosion, 0, 1);
  follow(this->ConnectedErosion, 0, 1);
  follow(this->MultiSurfaceUpdate, 0, 1);
  follow(this->AlignmentPasses, 0, 10);
  follow(this->AlignAlongMedianNormal, 1, 0);
  follow(this->PreserveVolume, 0, 1);
  this->Preset = to;
  this->Modified();
}

//------------------------------------------------------------------------------
namespace
{
constexpr int PaperMask = 1 << vtkPolynomialSmoothingFilter::PAPER;
constexpr int RobustMask = 1 << vtkPolynomialSmoothingFilter::ROBUST;
constexpr int AutoMask = 1 << vtkPolynomialSmoothingFilter::AUTO;
constexpr int AllPresets = PaperMask | RobustMask | AutoMask;

// Every setting of the filter and the presets that use it; a setting holds its default when it
// equals a new filter's (the paper's values, which the Paper and Robust settings keep under Auto,
// and Auto's own defaults).
struct SettingUse
{
  const char* Name;
  int Presets;
  bool (*Same)(vtkPolynomialSmoothingFilter*, vtkPolynomialSmoothingFilter*);
};

using F = vtkPolynomialSmoothingFilter;
#define POLYSMOOTH_SETTING(name, presets)                                                        \
  {                                                                                              \
    #name, presets, [](F* a, F* b) { return a->Get##name() == b->Get##name(); }                  \
  }
const SettingUse SettingUses[] = {
  POLYSMOOTH_SETTING(Preset, AllPresets),
  POLYSMOOTH_SETTING(PolynomialOrder, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(ErosionAngle, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(NumberOfIterations, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(StartWidth, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(EndWidth, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(BoundarySmoothing, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(ConvergenceTolerance, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(UpdateScheme, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(OutputPointsPrecision, AllPresets),
  POLYSMOOTH_SETTING(GenerateDisplacement, AllPresets),
  POLYSMOOTH_SETTING(GenerateFitResidual, AllPresets),
  POLYSMOOTH_SETTING(GenerateNeighborhoodSize, AllPresets),
  POLYSMOOTH_SETTING(AutoStrength, AutoMask),
  POLYSMOOTH_SETTING(AutoBoundarySmoothing, AutoMask),
  POLYSMOOTH_SETTING(ReportAutoChoices, AllPresets),
  POLYSMOOTH_SETTING(WarnIgnoredSettings, AllPresets),
  POLYSMOOTH_SETTING(NormalFiltering, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(NormalFilteringFirstPasses, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(NormalFilteringPasses, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(NormalFilteringSpatialSigma, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(NormalFilteringRangeSigma, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(FaceBasedErosion, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(ConnectedErosion, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(MultiSurfaceUpdate, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(ClusterAngle, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(MinimumClusterFaces, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(MaximumSurfaceMove, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(MaximumErosionAngle, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(MinimumPointsPerCoefficient, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(AlignmentPasses, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(AlignmentRangeSigma, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(AlignAlongMedianNormal, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(PreserveVolume, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(AutomaticParameters, PaperMask | RobustMask),
  POLYSMOOTH_SETTING(ResidualTolerance, PaperMask | RobustMask),
};
#undef POLYSMOOTH_SETTING

const char* PresetName(int preset)
{
  return preset == F::AUTO ? "Auto" : preset == F::ROBUST ? "Robust" : "Paper";
}

// Rings gathered by a kernel of @p rings at strength @p strength: more when it widens.
int ScaledRings(int rings, double strength)
{
  return strength > 1.0 ? static_cast<int>(std::ceil(rings * strength)) : rings;
}

// The sharp branch's normal filtering passes in its first iteration, at most.
int MostSharpFirstPasses(double strength)
{
  return std::max(20, static_cast<int>(std::lround(20.0 * strength)));
}
} // namespace

//------------------------------------------------------------------------------
namespace
{
// One line: what Auto chose in @p filter's last execution, with the widths of the iterations run.
std::string DescribeAutoChoices(vtkPolynomialSmoothingFilter* filter, vtkIntArray* widths)
{
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "Auto: noise " << filter->GetEstimatedNoiseLevel() << " mean edge lengths; ";
  const bool sharp = filter->GetAutoBranch() == vtkPolynomialSmoothingFilter::SHARP_BRANCH;
  text << (sharp ? "sharp branch (Robust)" : "smooth branch") << " kept";
  const double weight = filter->GetAutoOtherBranchWeight();
  if (weight > 0.0)
  {
    text << ", " << (weight == 0.25 ? "1/4" : weight == 0.0625 ? "1/16" : std::to_string(weight))
         << " of the " << (sharp ? "smooth" : "sharp") << " one mixed in";
  }
  text.precision(2);
  text << "; smooth kernel " << filter->GetAutoKernelWidth() << " mean edge lengths";
  if (filter->GetAutoSharpFilteringPasses() > 0)
  {
    text << ", sharp branch's first normal filtering " << filter->GetAutoSharpFilteringPasses()
         << " passes";
  }
  text << "; " << filter->GetNumberOfIterationsRun() << " iterations";
  const vtkIdType n = widths->GetNumberOfTuples();
  if (n > 0)
  {
    text << " at widths ";
    for (vtkIdType r = 0; r < n; ++r)
    {
      text << (r ? ", " : "") << widths->GetValue(r);
    }
  }
  text.unsetf(std::ios::fixed);
  text.precision(6);
  text << "; strength " << filter->GetAutoStrength() << "; border "
       << (filter->GetAutoBoundarySmoothing() ? "smoothed" : "fixed") << '.';
  return text.str();
}
} // namespace

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::GetPresetsUsingSetting(const char* name)
{
  if (!name)
  {
    return 0;
  }
  for (const SettingUse& setting : SettingUses)
  {
    if (std::strcmp(setting.Name, name) == 0)
    {
      return setting.Presets;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
std::string vtkPolynomialSmoothingFilter::GetIgnoredSettings() const
{
  static const vtkNew<vtkPolynomialSmoothingFilter> defaults;
  std::string names;
  for (const SettingUse& setting : SettingUses)
  {
    if (!(setting.Presets & (1 << this->Preset)) &&
      !setting.Same(const_cast<vtkPolynomialSmoothingFilter*>(this), defaults.GetPointer()))
    {
      names += (names.empty() ? "" : ", ") + std::string(setting.Name);
    }
  }
  return names;
}

//------------------------------------------------------------------------------
bool vtkPolynomialSmoothingFilter::UsesRobustMode() const
{
  return this->NormalFiltering || this->FaceBasedErosion || this->ConnectedErosion ||
    this->MultiSurfaceUpdate || this->AutomaticParameters;
}

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::GetNumberOfRingsRead() const
{
  if (this->Preset == AUTO)
  {
    // The sharp branch, the Robust preset: width 6 + 1 and 20 filtering passes (more above
    // strength 1); the smooth branch reads less (9 rings at most, + 2 of growth and 10 passes).
    return std::max(6 + 1 + MostSharpFirstPasses(this->AutoStrength),
      ScaledRings(9, this->AutoStrength) + 2 + 10);
  }
  // The widest width + 1 (growth fallback); each pass of the normal filtering reads one ring of
  // faces further.
  const int rings = std::max(this->StartWidth, this->EndWidth) + 1;
  return rings +
    (this->NormalFiltering ? std::max(this->NormalFilteringFirstPasses, this->NormalFilteringPasses)
                           : 0);
}

//------------------------------------------------------------------------------
void vtkPolynomialSmoothingFilter::SetWidth(int width)
{
  this->SetStartWidth(width);
  this->SetEndWidth(width);
}

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::GetWidthOfIteration(int iteration) const
{
  if (this->NumberOfIterations <= 1)
  {
    return this->StartWidth;
  }
  const double t = static_cast<double>(iteration) / (this->NumberOfIterations - 1);
  const double width = this->StartWidth + (this->EndWidth - this->StartWidth) * t;
  return std::max(1, static_cast<int>(std::lround(width)));
}

//------------------------------------------------------------------------------
vtkTable* vtkPolynomialSmoothingFilter::GetConvergenceTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !table)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }

  this->NumberOfIterationsRun = 0;
  this->NumberOfUnmovedVertices = 0;
  this->ResidualCovariance = 0.0;
  this->ResidualEnergy = 0.0;
  this->SmoothBranchCovariance = 0.0;
  this->SharpBranchCovariance = 0.0;
  this->SmoothBranchEnergy = 0.0;
  this->SharpBranchEnergy = 0.0;
  this->AutoSharpFilteringPasses = 0;
  this->AutoOtherBranchWeight = 0.0;
  this->AutoBranch = NO_BRANCH;
  this->EstimatedNoiseLevel = 0.0;
  this->AutoKernelWidth = 0.0;
  this->AutoChoices.clear();

  // The convergence table always has its columns, even when nothing runs.
  const char* columnNames[] = { "Iteration", "Width", "MeanDisplacement", "MaxDisplacement",
    "MeanMove", "MaxMove", "UnmovedVertices" };
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  for (const char* name : columnNames)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
    columns.emplace_back(column.GetPointer());
  }

  // Cells no code can read safely (ids out of range, polygons of fewer than 3 points) are
  // dropped from the computation and the output, with one warning; the input stays as it is.
  const vtkSmartPointer<vtkPolyData> validInput =
    polysmooth::ValidCells(input, this, this->NumberOfInvalidCells);
  input = validInput;
  const auto done = [this, output]() {
    vtkNew<vtkIdTypeArray> invalid;
    invalid->SetName("NumberOfInvalidCells");
    invalid->InsertNextValue(this->NumberOfInvalidCells);
    output->GetFieldData()->AddArray(invalid);
    return 1;
  };

  // Distributed: the canonically numbered piece, owned and ghost points, global figures.
  // The piece is completed to the rings the iteration reads, whatever the ghost levels upstream.
  polysmooth::DistributedMesh distributed;
  input = distributed.Initialize(input, this, this->GetNumberOfRingsRead());

  const std::string ignored = this->GetIgnoredSettings();
  if (this->WarnIgnoredSettings && !ignored.empty() && distributed.GetLocalProcessId() == 0)
  {
    if (this->Preset == AUTO)
    {
      vtkWarningMacro("The Auto preset chooses its settings from the input and does not use "
        << ignored
        << ". Adjust it with AutoStrength and AutoBoundarySmoothing, or set the preset to "
           "Paper or Robust to use those settings.");
    }
    else
    {
      vtkWarningMacro("The " << PresetName(this->Preset) << " preset does not use " << ignored
                             << ", which only the Auto preset uses.");
    }
  }

  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  // What an earlier run wrote of its own (the input may be an earlier output) describes that
  // run, not this one: this run writes its own where it has them.
  for (const char* name : { "AutoChoices", "AutoBranch", "AutoKernelWidth", "AutoWidths",
         "AutoStrength", "AutoOtherBranchWeight", "ResidualCovariance", "ResidualEnergy",
         "EstimatedNoiseLevel" })
  {
    output->GetFieldData()->RemoveArray(name);
  }

  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (distributed.Everywhere(numPoints == 0))
  {
    vtkWarningMacro("The input has no points: nothing to smooth.");
    return done();
  }

  // Topology once per execution; positions in double whatever the input precision.
  std::vector<double> original = polysmooth::CopyPoints(input); // Auto frees it early
  polysmooth::MeshTopology topology;
  const bool built = topology.Build(input, original.data());
  if (!distributed.Anywhere(built))
  {
    if (topology.NumberOfNonFiniteFaces > 0)
    {
      vtkWarningMacro("Every polygon uses a point with NaN or Inf coordinates: nothing to smooth; "
                      "the output is the input.");
    }
    else
    {
      vtkWarningMacro("The input has no polygons or triangle strips (only "
        << input->GetNumberOfVerts() << " verts and " << input->GetNumberOfLines()
        << " lines): nothing to smooth; the output is the input.");
    }
    distributed.RemoveAddedCells(output);
    return done();
  }
  ReportTopology(this, topology, original);
  // The piece has every face within the rings read (Initialize fetched them) unless the pieces
  // do not fit together (a face no rank owns). An owned point reading such a point can differ
  // from the serial result, and so can, in later iterations, the points that read it.
  const int rings = this->GetNumberOfRingsRead();
  const vtkIdType shortOf = distributed.CountShortGhostLayers(topology, rings);
  if (shortOf > 0 && distributed.GetLocalProcessId() == 0)
  {
    vtkWarningMacro(<< shortOf << " owned vertices read points whose faces are on no rank's "
                    "piece; their results, and over the iterations those of the points within "
                    << rings << " rings of them, can differ from a serial run.");
  }

  std::vector<unsigned char> movable(static_cast<size_t>(numPoints), 0);
  const bool autoPreset = this->Preset == AUTO;
  const bool boundarySmoothing = autoPreset ? this->AutoBoundarySmoothing != 0
                                            : this->BoundarySmoothing != 0;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const unsigned char flags = topology.Flags(p);
      const bool fixedEdge = (flags & (polysmooth::OnBoundary | polysmooth::OnNonManifold)) != 0;
      movable[p] = (flags & polysmooth::Referenced) && !(flags & polysmooth::NonFinite) &&
        (boundarySmoothing || !fixedEdge);
    }
  });
  distributed.MaskGhosts(movable.data()); // ghosts take their owners' positions

  std::vector<double> current = original;
  std::vector<double> next = original;
  // Allocated here, first touched by the parallel passes that fill them.
  polysmooth::UninitializedArray<double> faceNormals, vertexNormals, medianNormals;
  std::vector<double> residual(static_cast<size_t>(numPoints), 0.0);
  std::vector<int> neighborhoodSize(static_cast<size_t>(numPoints), 0);
  std::vector<unsigned char> failed(static_cast<size_t>(numPoints), 0);
  std::vector<IterationFigures> figures;
  const double meanEdge = distributed.MeanEdgeLength(topology, original.data());
  if (this->UpdateScheme == GAUSS_SEIDEL && distributed.IsParallel() &&
    distributed.GetLocalProcessId() == 0)
  {
    vtkWarningMacro("Gauss-Seidel updates depend on the point order across pieces and cannot be "
                    "distributed: running Jacobi updates on "
      << distributed.GetNumberOfProcesses() << " processes.");
  }
  vtkIdType covered = 0;
  vtkSMPThreadLocal<polysmooth::VertexFitter> fitters;
  double inputVolume = 0.0;
  const bool closed = (this->PreserveVolume || autoPreset) &&
    distributed.ClosedVolume(topology, original.data(), inputVolume);

  // The robust mode: its own iteration (filtered normals, face-based connected erosion,
  // multi-surface update), Jacobi only.
  const bool robust = !autoPreset && this->UsesRobustMode();
  polysmooth::RobustIteration robustIteration;
  polysmooth::RobustSettings robustSettings;
  polysmooth::NormalFilterSettings normalFilter;
  std::vector<polysmooth::RobustOutcome> outcomes;
  double erosionAngle = this->ErosionAngle;
  this->EstimatedNoiseLevel = 0.0;
  if (robust)
  {
    if (this->UpdateScheme == GAUSS_SEIDEL)
    {
      vtkWarningMacro("The robust knobs (NormalFiltering, FaceBasedErosion, ConnectedErosion, "
                      "MultiSurfaceUpdate, AutomaticParameters) update Jacobi only: UpdateScheme "
                      "Gauss-Seidel is ignored.");
    }
    robustIteration.Initialize(topology);
    ConfigureRobust(this, meanEdge, robustSettings, normalFilter);
    robustSettings.FitWithoutErosionLast = this->SharpBranchOfAuto;
    if (this->AutomaticParameters && this->NumberOfIterations > 0)
    {
      // A first iteration whose positions are discarded: its residuals measure the noise.
      robustSettings.Fit = { this->PolynomialOrder, this->GetWidthOfIteration(0),
        this->ErosionAngle };
      normalFilter.Passes = this->NormalFiltering ? this->NormalFilteringFirstPasses : 0;
      robustIteration.Run(topology, current.data(), next.data(), movable.data(), normalFilter,
        robustSettings, outcomes);
      if (!distributed.IsParallel())
      {
        this->EstimatedNoiseLevel = polysmooth::EstimateNoiseLevel(outcomes, meanEdge);
      }
      else
      {
        // The same median over the owned points of every rank: the serial estimate.
        std::vector<double> residuals(outcomes.size(), std::numeric_limits<double>::quiet_NaN());
        for (size_t p = 0; p < outcomes.size(); ++p)
        {
          if (outcomes[p].Fitted)
          {
            residuals[p] = outcomes[p].Residual;
          }
        }
        vtkIdType count = 0;
        double mean, rms, largest, median;
        distributed.Statistics(residuals, 50, count, mean, rms, largest, median);
        this->EstimatedNoiseLevel = count > 0 && meanEdge > 0.0 ? median / meanEdge : 0.0;
      }
      erosionAngle = polysmooth::ErosionAngleForNoiseLevel(this->EstimatedNoiseLevel);
    }
  }
  double previousResidual = -1.0;
  polysmooth::AutoIteration autoIteration;
  polysmooth::AutoSettings autoSettings, biasSettings;
  bool narrowKernel = false;
  polysmooth::NormalFilterSettings autoFilter;
  std::vector<polysmooth::AutoOutcome> autoOutcomes;
  std::vector<double> probe(autoPreset ? original.size() : 0);
  AutoPhaseTimer autoTimer;
  if (autoPreset)
  {
    autoTimer.Lap("start of the smooth branch");
  }
  // Auto: AutoIterations fits to the input's positions, then one to the current positions.
  const int iterations = autoPreset ? AutoIterations + 1 : this->NumberOfIterations;
  if (autoPreset)
  {
    autoIteration.Initialize(topology);
    autoSettings.MeanEdgeLength = meanEdge;
    // AutoStrength widens or narrows every kernel of the smooth branch (1: as Auto chooses).
    autoSettings.WeightSigma *= this->AutoStrength;
    autoSettings.Width = ScaledRings(autoSettings.Width, this->AutoStrength);
    autoFilter.SpatialSigma = 1.0;
    autoFilter.RangeSigma = 0.4;
    autoFilter.MeanEdgeLength = meanEdge;
  }

  for (int iteration = 0; iteration < iterations; ++iteration)
  {
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    const bool abort = this->CheckAbort();
#else
    const bool abort = this->GetAbortExecute() != 0;
#endif
    // Collective: an iteration exchanges ghosts and sums with the other ranks, so all of them
    // stop together when any is asked to.
    if (distributed.Anywhere(abort))
    {
      break;
    }
    const polysmooth::FitSettings settings{ this->PolynomialOrder,
      this->GetWidthOfIteration(iteration), erosionAngle };

    vtkIdType degenerate = 0;
    if (autoPreset)
    {
      autoFilter.Passes = iteration == 0 ? 10 : 3;
      if (iteration == AutoIterations)
      {
        biasSettings = autoSettings;
        // A last, narrow fit to the current positions: neighbouring fits of the input differ a
        // little, and thin faces turn by that difference.
        autoSettings.FitToInput = false;
        autoSettings.Width = 2;
        autoSettings.WeightSigma = 0.0;
        autoSettings.Tangential = 0.0;
      }
      const auto storeAutoOutcomes = [&]() {
        for (size_t p = 0; p < autoOutcomes.size(); ++p)
        {
          residual[p] = autoOutcomes[p].Residual;
          neighborhoodSize[p] = autoOutcomes[p].NumberOfPoints;
          failed[p] = movable[p] && !autoOutcomes[p].Fitted ? NotFitted : 0;
        }
      };
      degenerate = autoIteration.FilterNormals(topology, current.data(), autoFilter);
      autoTimer.Lap(iteration == 0 ? "normals (10 passes)" : "normals (3 passes)");
      autoIteration.Move(topology, original.data(), current.data(), next.data(), movable.data(),
        autoSettings, autoOutcomes);
      autoTimer.Lap(iteration == AutoIterations ? "polish fit (width 2)"
          : autoSettings.Width == 9              ? "fit (wide kernel, 9 rings)"
                                                 : "fit (5 rings)");
      storeAutoOutcomes();
      if (iteration == 0)
      {
        // The noise level: the median fit residual, which bounds the later moves.
        const double narrow = MedianResidual(distributed, autoOutcomes);
        // How far to smooth: the wider kernel (sigma 3 over 9 rings) when its median residual
        // exceeds the narrower one's by less than 5 %, what the fewer degrees of freedom per
        // point explain for pure noise (3.5 to 4.4 % on the synthetic panel); more means the
        // wider fit leaves shape in the residual (15 to 54 % on the smooth development files).
        polysmooth::AutoSettings wide = autoSettings;
        wide.WeightSigma = 3.0 * this->AutoStrength;
        wide.Width = ScaledRings(9, this->AutoStrength);
        std::vector<polysmooth::AutoOutcome> wideOutcomes;
        autoTimer.Lap("median residual");
        autoIteration.Move(topology, original.data(), current.data(), probe.data(),
          movable.data(), wide, wideOutcomes);
        autoTimer.Lap("probe (9 rings)");
        const double wider = MedianResidual(distributed, wideOutcomes);
        this->AutoKernelWidth = autoSettings.WeightSigma;
        if (wider <= 1.05 * narrow)
        {
          autoSettings = wide;
          next.swap(probe);
          autoOutcomes.swap(wideOutcomes);
          storeAutoOutcomes();
          this->AutoKernelWidth = wide.WeightSigma;
        }
        narrowKernel = this->AutoKernelWidth < wide.WeightSigma;
        std::vector<double>().swap(probe); // not needed after the first iteration
        this->EstimatedNoiseLevel = meanEdge > 0.0 ? narrow / meanEdge : 0.0;
        autoSettings.MaximumMove = std::max(2.0, 6.0 * this->EstimatedNoiseLevel);
        if (this->AutoKernelWidth < wide.WeightSigma)
        {
          // The narrow kernel follows the noise from the next iteration on (each fits the
          // input again): stronger noise needs the wider average, weaker noise keeps more of
          // the shape (polysmooth::AutoKernelSigma, docs/design.md).
          autoSettings.WeightSigma =
            polysmooth::AutoKernelSigma(this->EstimatedNoiseLevel) * this->AutoStrength;
          this->AutoKernelWidth = autoSettings.WeightSigma;
        }
      }
    }
    else if (robust)
    {
      robustSettings.Fit = settings;
      normalFilter.Passes = !this->NormalFiltering ? 0
        : iteration == 0                           ? this->NormalFilteringFirstPasses
                                                   : this->NormalFilteringPasses;
      degenerate = robustIteration.Run(topology, current.data(), next.data(), movable.data(),
        normalFilter, robustSettings, outcomes);
      StoreOutcomes(outcomes, movable, residual, neighborhoodSize, failed);

    }
    else
    {
      faceNormals.Allocate(3 * static_cast<size_t>(topology.GetNumberOfFaces()));
      vertexNormals.Allocate(3 * static_cast<size_t>(numPoints));
      medianNormals.Allocate(3 * static_cast<size_t>(numPoints));
      degenerate = polysmooth::ComputeFaceNormals(topology, current.data(), faceNormals.data());
      polysmooth::ComputeVertexNormals(topology, current.data(), faceNormals.data(),
        vertexNormals.data(), medianNormals.data());
      if (this->UpdateScheme == JACOBI || distributed.IsParallel())
      {
        JacobiUpdate update(topology, current.data(), next.data(), vertexNormals.data(),
          medianNormals.data(), movable.data(), settings, residual.data(),
          neighborhoodSize.data(), failed.data(), fitters);
        // Small chunks: vertices whose fit falls back (near creases, with erosion) cost several
        // times the others and come in bands.
        vtkSMPTools::For(0, numPoints, 1024, update);
      }
      else
      {
        // In place, in point order: vertex i sees the new positions of 0..i-1.
        next = current;
        polysmooth::VertexFitter fitter;
        fitter.Initialize(numPoints);
        for (vtkIdType i = 0; i < numPoints; ++i)
        {
          JacobiUpdate::UpdateVertex(fitter, topology, next.data(), vertexNormals.data(),
            medianNormals.data(), movable.data(), settings, i, next.data() + 3 * i, residual[i],
            neighborhoodSize[i], failed[i]);
        }
      }
    }
    if (iteration == 0 && degenerate > 0)
    {
      vtkWarningMacro(<< degenerate
                      << " faces have zero area; they are left out of the normals (their "
                         "vertices still take part through their other faces).");
    }

    distributed.UpdateGhosts(next.data(), 3);

    // Figures over the owned points with finite coordinates, in blocks of points summed in
    // parallel and then added in block order: the same sums whatever the threads.
    const vtkIdType numBlocks = (numPoints + FigureBlock - 1) / FigureBlock;
    figures.assign(static_cast<size_t>(numBlocks), IterationFigures());
    vtkSMPTools::For(0, numBlocks, 1, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType b = first; b < last; ++b)
      {
        IterationFigures& f = figures[b];
        for (vtkIdType p = b * FigureBlock, end = std::min(numPoints, p + FigureBlock); p < end;
             ++p)
        {
          f.Unmoved += (failed[p] & NotFitted) ? 1 : 0;
          f.Covered += (failed[p] & CoveredComponent) ? 1 : 0;
          if ((topology.Flags(p) & polysmooth::NonFinite) || !distributed.IsOwned(p))
          {
            continue;
          }
          const double move = Distance(next.data() + 3 * p, current.data() + 3 * p);
          const double displacement = Distance(next.data() + 3 * p, original.data() + 3 * p);
          f.MaxMove = std::max(f.MaxMove, move);
          f.SumMove += move;
          f.MaxDisplacement = std::max(f.MaxDisplacement, displacement);
          f.SumDisplacement += displacement;
          ++f.Counted;
        }
      }
    });
    IterationFigures all;
    for (const IterationFigures& f : figures)
    {
      all.MaxMove = std::max(all.MaxMove, f.MaxMove);
      all.SumMove += f.SumMove;
      all.MaxDisplacement = std::max(all.MaxDisplacement, f.MaxDisplacement);
      all.SumDisplacement += f.SumDisplacement;
      all.Counted += f.Counted;
      all.Unmoved += f.Unmoved;
      all.Covered += f.Covered;
    }
    double maxMove = all.MaxMove, sumMove = all.SumMove;
    double maxDisplacement = all.MaxDisplacement, sumDisplacement = all.SumDisplacement;
    distributed.Reduce({ &sumMove, &sumDisplacement }, { &maxMove, &maxDisplacement });
    const vtkIdType counted = distributed.SumCount(all.Counted);
    current.swap(next);
    const vtkIdType unmoved = distributed.SumCount(all.Unmoved);
    covered = std::max<vtkIdType>(covered, distributed.SumCount(all.Covered));
    this->NumberOfUnmovedVertices = unmoved;
    ++this->NumberOfIterationsRun;

    const double row[] = { static_cast<double>(iteration + 1),
      static_cast<double>(autoPreset ? autoSettings.Width : settings.Width),
      counted ? sumDisplacement / counted : 0.0,
      maxDisplacement, counted ? sumMove / counted : 0.0, maxMove, static_cast<double>(unmoved) };
    for (size_t c = 0; c < columns.size(); ++c)
    {
      columns[c]->InsertNextValue(row[c]);
    }
    if (autoPreset)
    {
      autoTimer.Lap("probe choice, figures");
    }
    // Auto: the smooth branch is the first half of the run, the sharp branch the second.
    this->UpdateProgress(
      (autoPreset ? 0.5 : 1.0) * static_cast<double>(iteration + 1) / iterations);

    if (this->ConvergenceTolerance > 0.0 && maxMove < this->ConvergenceTolerance * meanEdge)
    {
      break;
    }
    if (this->ResidualTolerance > 0.0)
    {
      const double meanResidual = MeanResidual(distributed, residual, neighborhoodSize);
      if (previousResidual >= 0.0 &&
        std::abs(previousResidual - meanResidual) <= this->ResidualTolerance * previousResidual)
      {
        break;
      }
      previousResidual = meanResidual;
    }
  }
  if (robust && this->AlignmentPasses > 0 && this->NumberOfIterationsRun > 0)
  {
    // Targets with a narrower range Gaussian than the iterations': sharper at the creases.
    normalFilter.Passes = this->NormalFilteringPasses;
    normalFilter.RangeSigma = this->AlignmentRangeSigma;
    robustIteration.PrepareAlignment(topology, current.data(), normalFilter);
    for (int pass = 0; pass < this->AlignmentPasses; ++pass)
    {
      // An abort seen by the iteration loop's check has set AbortExecute; collective, as there.
      if (distributed.Anywhere(this->GetAbortExecute() != 0))
      {
        break;
      }
      robustIteration.Align(
        topology, current.data(), next.data(), movable.data(), this->AlignAlongMedianNormal);
      distributed.UpdateGhosts(next.data(), 3);
      current.swap(next);
    }
  }
  // Closed is a global figure: every rank restores, or none.
  if (closed && this->NumberOfIterationsRun > 0 &&
    !RestoreVolume(distributed, topology, movable.data(), meanEdge, inputVolume, current, next) &&
    distributed.GetLocalProcessId() == 0)
  {
    vtkWarningMacro("PreserveVolume: the enclosed volume does not respond to offsetting the "
                    "surface along its vertex normals (every vertex on a sliver or a degenerate "
                    "face?); it was not restored.");
  }
  // Auto, the narrow kernel: the smooth branch's bias, taken off its positions after the choice
  // (kept, or the share mixed into the sharp branch), which is made on the uncorrected branch.
  // A fit flattens whatever its order cannot follow (tight blends, ridges): the output lies
  // inside convex parts and outside concave ones, by a share of the curvature. One more fit of
  // the same kernel to the output moves it by about that bias again; its move along the normal,
  // low-passed over the mesh so that it carries no noise back, is subtracted
  // (docs/design.md).
  std::vector<float> biasCorrection;
  // Auto's smooth branch with the narrow kernel, run to its end; and the sharp branch of such a
  // run. Collective: every rank corrects, or none.
  const bool smoothNarrowDone =
    autoPreset && narrowKernel && this->NumberOfIterationsRun > AutoIterations;
  const bool correctBranch =
    (smoothNarrowDone || (this->SharpBranchWideScale && this->NumberOfIterationsRun > 0)) &&
    !distributed.Anywhere(this->GetAbortExecute() != 0);
  if (smoothNarrowDone && correctBranch)
  {
    biasSettings.FitToInput = false;
    biasSettings.Tangential = 0.0;
    autoFilter.Passes = 3;
    autoIteration.FilterNormals(topology, current.data(), autoFilter);
    autoIteration.Move(topology, original.data(), current.data(), next.data(), movable.data(),
      biasSettings, autoOutcomes);
    // Each pass averages a vertex with its 1-ring, a variance of 3/7 square edge lengths along
    // each axis on a regular mesh; 7 sigma^2 / 3 passes low-pass the correction with the fit's
    // own Gaussian.
    const double sigma = biasSettings.WeightSigma;
    const int passes = static_cast<int>(std::lround(7.0 * sigma * sigma / 3.0));
    const double* vn = autoIteration.GetVertexNormals().data();
    std::vector<double> delta(static_cast<size_t>(numPoints), 0.0);
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d += (next[3 * i + c] - current[3 * i + c]) * vn[3 * i + c];
        }
        delta[i] = movable[i] && autoOutcomes[i].Fitted && std::isfinite(d) ? d : 0.0;
      }
    });
    AverageOverRings(distributed, topology, 1, passes, delta);
    if (closed)
    {
      // Of no volume to first order: a closed surface's volume is restored already, and the
      // correction is to move its shape, not its size (the scaling back to the volume after
      // the mixture is exact for that size but would push a torus's inner side in).
      std::vector<double> areas;
      polysmooth::FaceAreasAndCentroids(topology, current.data(), areas);
      double sums[2] = { 0.0, 0.0 };
      for (vtkIdType f = 0, nf = topology.GetNumberOfFaces(); f < nf; ++f)
      {
        const vtkIdType* ids = topology.FaceBegin(f);
        const vtkIdType size = topology.FaceSize(f);
        const double share = areas[f] / static_cast<double>(size);
        for (vtkIdType k = 0; k < size; ++k)
        {
          if (distributed.IsOwned(ids[k]) && std::isfinite(share))
          {
            sums[0] += share * delta[ids[k]];
            sums[1] += share;
          }
        }
      }
      distributed.Sum(sums, 2);
      const double mean = sums[1] > 0.0 ? sums[0] / sums[1] : 0.0;
      for (vtkIdType i = 0; i < numPoints; ++i)
      {
        if (movable[i])
        {
          delta[i] -= mean;
        }
      }
    }
    distributed.UpdateGhosts(delta.data(), 1);
    // Ghost points take the owner's correction: the volume after the mixture counts them.
    std::vector<double> correction(3 * static_cast<size_t>(numPoints), 0.0);
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double* n = vn + 3 * i;
        if (movable[i] && std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]))
        {
          for (int c = 0; c < 3; ++c)
          {
            correction[3 * i + c] = -delta[i] * n[c];
          }
        }
      }
    });
    distributed.UpdateGhosts(correction.data(), 3);
    biasCorrection.assign(correction.begin(), correction.end());
    autoTimer.Lap("volume, bias correction");
  }
  // Auto, both branches with the narrow kernel: what the branch took from the input at the scales
  // its fits pass, put back. A fit follows the input at scales wider than its kernel, so the part
  // of the residual that varies slowly over the mesh is not the noise the fits removed but the
  // iterations' drift and bias (the smooth branch's relaxation and polish, the sharp branch's
  // fits to its own output). It is low-passed with a Gaussian of the smooth branch's own sigma
  // (the widest, 2.5 edges, for the sharp branch, whose unweighted fits have no sigma) and
  // added after the choice, which is made on the uncorrected branches: twicing, with a linear
  // stand-in for the fit (docs/design.md). The wide kernel is kept only when the input is a
  // quadric plus noise at its scale, and then there is nothing to put back.
  if (correctBranch)
  {
    const std::vector<double> back = WideScaleResidual(distributed, topology, original.data(),
      current.data(), biasCorrection.empty() ? nullptr : biasCorrection.data(), movable.data(),
      closed,
      autoPreset ? biasSettings.WeightSigma
                 : polysmooth::AutoKernelSigmaMaximum * this->SharpBranchStrength);
    biasCorrection.resize(back.size(), 0.0f);
    for (size_t k = 0; k < back.size(); ++k)
    {
      biasCorrection[k] += static_cast<float>(back[k]);
    }
    if (autoPreset)
    {
      autoTimer.Lap("wide-scale residual");
    }
  }
  if (covered > 0)
  {
    vtkWarningMacro(<< covered
                    << " vertices have neighbourhoods that cover their whole connected component: "
                       "the width is larger than the part. On a small closed part the fit then "
                       "sees it from one side only; lower the width.");
  }
  const auto warnUnmoved = [this]() {
    if (this->NumberOfUnmovedVertices > 0)
    {
      vtkWarningMacro(<< this->NumberOfUnmovedVertices
                      << " vertices could not be fitted at any order (too few neighbours left "
                         "after erosion, or a degenerate neighbourhood) and were left where "
                         "they were. A larger ErosionAngle or width, or a lower "
                         "PolynomialOrder, helps.");
    }
  };
  // Auto: the sharp branch places the vertices the smooth one could not fit; the warning
  // waits for the choice.
  const bool unmovedWait = autoPreset && this->NumberOfIterationsRun > 0 &&
    !distributed.Anywhere(this->GetAbortExecute() != 0);
  if (!unmovedWait)
  {
    warnUnmoved();
  }
  distributed.UpdateGhosts(residual.data(), 1);
  distributed.UpdateGhosts(neighborhoodSize.data(), 1);
  // Auto makes its Displacement and its normals at the end, from the output (WriteDisplacement,
  // RefreshNormals).
  WriteOutput(this, input, output, topology, original, current, residual, neighborhoodSize,
    this->GenerateDisplacement && !autoPreset, !autoPreset);
  if (!biasCorrection.empty())
  {
    // Carried as point data so that it follows the points through RemoveAddedCells().
    vtkNew<vtkFloatArray> correction;
    correction->SetName(BranchCorrectionName);
    correction->SetNumberOfComponents(3);
    correction->SetNumberOfTuples(numPoints);
    std::copy(biasCorrection.begin(), biasCorrection.end(), correction->GetPointer(0));
    output->GetPointData()->AddArray(correction);
    std::vector<float>().swap(biasCorrection);
  }
  if (unmovedWait && this->NumberOfUnmovedVertices > 0)
  {
    vtkNew<vtkUnsignedCharArray> unfitted;
    unfitted->SetName(UnfittedName);
    unfitted->SetNumberOfTuples(numPoints);
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      unfitted->SetValue(p, (failed[p] & NotFitted) ? 1 : 0);
    }
    output->GetPointData()->AddArray(unfitted);
  }
  {
    // The whiteness of the residual along the normals: its lag-one covariance.
    std::vector<double> residuals;
    polysmooth::NormalResiduals(topology, original.data(), current.data(), residuals);
    const auto owned = [&](vtkIdType p) { return distributed.IsOwned(p); };
    double sums[4];
    double first[2] = { 0.0, 0.0 }; // sum and count, for the mean
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      if (std::isfinite(residuals[p]) && owned(p))
      {
        first[0] += residuals[p];
        first[1] += 1.0;
      }
    }
    distributed.Sum(first, 2);
    polysmooth::ResidualCovarianceSums(
      topology, residuals, first[1] > 0.0 ? first[0] / first[1] : 0.0, owned, sums);
    distributed.Sum(sums, 4);
    // The residual's energy that neighbouring vertices share, and its whole energy, in square
    // mean edge lengths.
    this->ResidualCovariance = sums[3] > 0.0 && meanEdge > 0.0
      ? (sums[2] / sums[3]) / (meanEdge * meanEdge)
      : 0.0;
    this->ResidualEnergy =
      sums[1] > 0.0 && meanEdge > 0.0 ? (sums[0] / sums[1]) / (meanEdge * meanEdge) : 0.0;
  }
  distributed.RemoveAddedCells(output); // the input piece's points and cells only
  if (autoPreset)
  {
    autoTimer.Lap("output, covariance");
  }
  const bool aborted = distributed.Anywhere(this->GetAbortExecute() != 0);
  if (autoPreset && this->NumberOfIterationsRun > 0 && !aborted)
  {
    // The sharp branch, the Robust preset: kept unless the smooth branch's residual is both the
    // whiter (the smaller part of its energy shared between neighbours: removed shape, not
    // noise) and the smaller (less removed).
    this->AutoBranch = SMOOTH_BRANCH;
    this->SmoothBranchCovariance = this->ResidualCovariance;
    this->SmoothBranchEnergy = this->ResidualEnergy;
    // The smooth branch is in the output: its working arrays go before the sharp branch
    // allocates its own (the peak memory is the larger branch's, not their sum).
    const auto release = [](auto& array) { std::decay_t<decltype(array)>().swap(array); };
    release(original);
    release(current);
    release(next);
    release(probe);
    release(autoOutcomes);
    release(residual);
    release(neighborhoodSize);
    release(failed);
    release(movable);
    release(outcomes);
    autoIteration = polysmooth::AutoIteration();
    topology = polysmooth::MeshTopology();
    // The sharp branch's wide-scale residual goes with the smooth branch's: the narrow kernel,
    // and a smooth branch that ran to its end.
    vtkSmartPointer<vtkPolynomialSmoothingFilter> sharp =
      this->RunSharpBranch(validInput, smoothNarrowDone);
    autoTimer.Lap("sharp branch (Robust)");
    // An abort during the sharp branch leaves it part-done: the finished smooth branch is the
    // output then, alone (the choice and the mixture need the whole sharp branch), and the
    // sharp branch's figures stay 0.
    const bool sharpAborted = distributed.Anywhere(this->GetAbortExecute() != 0);
    if (!sharpAborted)
    {
      this->SharpBranchCovariance = sharp->GetResidualCovariance();
      this->SharpBranchEnergy = sharp->GetResidualEnergy();
    }
    this->AutoSharpFilteringPasses = sharp->GetNormalFilteringFirstPasses();
    const bool smoothDominates = polysmooth::AutoKeepsSmoothBranch(this->SmoothBranchCovariance,
      this->SharpBranchCovariance, this->SmoothBranchEnergy, this->SharpBranchEnergy);
    // Either way some of the other branch's positions is mixed in: the two branches' errors
    // are partly independent, so their combination is nearer the surface than the kept branch
    // alone. One sixteenth; a quarter when the smooth branch's residual is the whiter but not
    // the smaller, so that only the energy test kept the sharp branch: whiteness is the test
    // that tells removed shape from noise, and there it favours the other branch
    // (docs/design.md). Both branches enclose the input's volume; their mixture, to second
    // order, does not, and a closed surface is scaled back to it about its centre.
    const double otherBranchWeight = sharpAborted ? 0.0
      : polysmooth::AutoOtherBranchWeight(this->SmoothBranchCovariance,
          this->SharpBranchCovariance, this->SmoothBranchEnergy, this->SharpBranchEnergy);
    this->AutoOtherBranchWeight = otherBranchWeight;
    vtkSmartPointer<vtkDataArray> unfitted = output->GetPointData()->GetArray(UnfittedName);
    output->GetPointData()->RemoveArray(UnfittedName);
    if (unfitted && unfitted->GetNumberOfTuples() != output->GetNumberOfPoints())
    {
      unfitted = nullptr;
    }
    // Kept, mixed in or alone, the branches are the corrected ones.
    ApplyBranchCorrection(output);
    if (!sharpAborted)
    {
      ApplyBranchCorrection(sharp->GetOutput());
    }
    if (sharpAborted)
    {
      warnUnmoved();
    }
    else if (smoothDominates)
    {
      BlendBranches(output, sharp->GetOutput(), otherBranchWeight, unfitted, true);
      if (this->NumberOfUnmovedVertices > 0)
      {
        // At most the sharp branch's own unfitted vertices are left where they were.
        this->NumberOfUnmovedVertices =
          std::min(this->NumberOfUnmovedVertices, sharp->GetNumberOfUnmovedVertices());
        vtkNew<vtkIdTypeArray> unmoved;
        unmoved->SetName("NumberOfUnmovedVertices");
        unmoved->InsertNextValue(this->NumberOfUnmovedVertices);
        output->GetFieldData()->AddArray(unmoved);
        warnUnmoved();
      }
    }
    else
    {
      vtkNew<vtkPolyData> smooth;
      smooth->ShallowCopy(output);
      output->ShallowCopy(sharp->GetOutput());
      BlendBranches(output, smooth, otherBranchWeight, unfitted, false);
      table->ShallowCopy(sharp->GetConvergenceTable());
      this->NumberOfIterationsRun = sharp->GetNumberOfIterationsRun();
      this->NumberOfUnmovedVertices = sharp->GetNumberOfUnmovedVertices();
      this->ResidualCovariance = this->SharpBranchCovariance;
      this->ResidualEnergy = this->SharpBranchEnergy;
      this->AutoBranch = SHARP_BRANCH;
    }
    if (closed && !sharpAborted)
    {
      ScaleToVolume(output, inputVolume, distributed);
    }
    sharp = nullptr; // its output, and the other branch's points, are not needed any more
  }
  else if (unmovedWait)
  {
    warnUnmoved();
  }
  if (!this->SharpBranchWideScale) // Auto adds the sharp branch's after the choice
  {
    output->GetPointData()->RemoveArray(BranchCorrectionName);
  }
  output->GetPointData()->RemoveArray(UnfittedName);
  if (autoPreset &&
    (input->GetPointData()->GetNormals() || input->GetCellData()->GetNormals()))
  {
    // The normals describe the output's final positions (the mixture, the correction and the
    // volume), not a branch's; computed once, here.
    RefreshNormals(output);
  }
  if (autoPreset)
  {
    // The input's points in the output's order: on several processes the output lists the
    // piece renumbered canonically, less the points fetched from other ranks.
    vtkSmartPointer<vtkPolyData> reference = validInput;
    if (distributed.IsParallel())
    {
      reference = vtkSmartPointer<vtkPolyData>::New();
      reference->ShallowCopy(input);
      distributed.RemoveAddedCells(reference);
    }
    // The convergence table's last row describes the output (the mixture's displacement).
    SetLastDisplacement(table, output, reference, distributed);
    if (this->GenerateDisplacement)
    {
      WriteDisplacement(output, reference);
    }
    vtkNew<vtkDoubleArray> level;
    level->SetName("EstimatedNoiseLevel");
    level->InsertNextValue(this->EstimatedNoiseLevel);
    output->GetFieldData()->AddArray(level);
    vtkNew<vtkIntArray> branch;
    branch->SetName("AutoBranch");
    branch->InsertNextValue(this->AutoBranch);
    output->GetFieldData()->AddArray(branch);
    // One figure of each branch: components Smooth and Sharp.
    const auto addBranchFigures = [output](const char* name, double smooth, double sharp) {
      vtkNew<vtkDoubleArray> figures;
      figures->SetName(name);
      figures->SetNumberOfComponents(2);
      figures->InsertNextTuple2(smooth, sharp);
      figures->SetComponentName(0, "Smooth");
      figures->SetComponentName(1, "Sharp");
      output->GetFieldData()->AddArray(figures);
    };
    addBranchFigures(
      "ResidualCovariance", this->SmoothBranchCovariance, this->SharpBranchCovariance);
    addBranchFigures("ResidualEnergy", this->SmoothBranchEnergy, this->SharpBranchEnergy);
    vtkNew<vtkDoubleArray> weight;
    weight->SetName("AutoOtherBranchWeight");
    weight->InsertNextValue(this->AutoOtherBranchWeight);
    output->GetFieldData()->AddArray(weight);
    // What Auto chose, where a user looks (the Information tab, the report, the command).
    vtkNew<vtkDoubleArray> kernel;
    kernel->SetName("AutoKernelWidth");
    kernel->InsertNextValue(this->AutoKernelWidth);
    output->GetFieldData()->AddArray(kernel);
    vtkNew<vtkIntArray> widths;
    widths->SetName("AutoWidths"); // one value an iteration run
    if (vtkDataArray* column = vtkArrayDownCast<vtkDataArray>(table->GetColumnByName("Width")))
    {
      for (vtkIdType r = 0; r < column->GetNumberOfTuples(); ++r)
      {
        widths->InsertNextValue(static_cast<int>(column->GetTuple1(r)));
      }
    }
    output->GetFieldData()->AddArray(widths);
    vtkNew<vtkDoubleArray> strength;
    strength->SetName("AutoStrength");
    strength->InsertNextValue(this->AutoStrength);
    output->GetFieldData()->AddArray(strength);
    this->AutoChoices = DescribeAutoChoices(this, widths);
    vtkNew<vtkStringArray> choices;
    choices->SetName("AutoChoices");
    choices->InsertNextValue(this->AutoChoices);
    output->GetFieldData()->AddArray(choices);
    if (this->ReportAutoChoices && distributed.GetLocalProcessId() == 0)
    {
      vtkOutputWindowDisplayText((this->AutoChoices + "\n").c_str());
    }
    autoTimer.Lap("choice, field data");
  }
  if (robust && this->AutomaticParameters)
  {
    vtkNew<vtkDoubleArray> level;
    level->SetName("EstimatedNoiseLevel");
    level->InsertNextValue(this->EstimatedNoiseLevel);
    output->GetFieldData()->AddArray(level);
  }
  if (distributed.IsParallel())
  {
    output->GetFieldData()->GetArray("MeanEdgeLength")->SetTuple1(0, meanEdge);
  }
  return done();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolynomialSmoothingFilter> vtkPolynomialSmoothingFilter::RunSharpBranch(
  vtkPolyData* input, bool wideScale)
{
  // The Robust preset on the same (validated) input, boundary smoothed as in the smooth branch;
  // its progress is the second half of this filter's, and an abort of this filter reaches it.
  auto robust = vtkSmartPointer<vtkPolynomialSmoothingFilter>::New();
  robust->SetPresetToRobust();
  robust->SetBoundarySmoothing(this->AutoBoundarySmoothing);
  robust->SharpBranchOfAuto = true;
  robust->SharpBranchWideScale = wideScale;
  robust->SharpBranchStrength = this->AutoStrength;
  // The first iteration's filtering passes in proportion to the noise the smooth branch
  // estimated (mean edge lengths): 40 x the level, 4 to 20 (the Robust preset's 20). Fewer
  // passes keep small features and more are needed where the noise is stronger (docs/design.md).
  // AutoStrength scales them.
  robust->SetNormalFilteringFirstPasses(std::max(4,
    std::min(MostSharpFirstPasses(this->AutoStrength),
      static_cast<int>(std::lround(40.0 * this->AutoStrength * this->EstimatedNoiseLevel)))));
  robust->SetOutputPointsPrecision(this->OutputPointsPrecision);
  robust->SetGenerateDisplacement(false); // made from the mixture at the end (RequestData)
  robust->SetGenerateFitResidual(this->GenerateFitResidual);
  robust->SetGenerateNeighborhoodSize(this->GenerateNeighborhoodSize);
  robust->SetInputData(input);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    auto* outer = static_cast<vtkPolynomialSmoothingFilter*>(self);
    auto* inner = static_cast<vtkPolynomialSmoothingFilter*>(caller);
    outer->UpdateProgress(0.5 + 0.5 * inner->GetProgress());
    if (outer->GetAbortExecute())
    {
      inner->SetAbortExecute(1);
    }
  });
  robust->AddObserver(vtkCommand::ProgressEvent, progress);
  robust->Update();
  return robust;
}

//------------------------------------------------------------------------------
int vtkPolynomialSmoothingFilter::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Distributed: one ghost level says which rank owns the points pieces share; the filter
  // fetches the rest of the rings it reads itself (DistributedMesh::Initialize).
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  polysmooth::RequestGhostLevels(inputVector, outputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPolynomialSmoothingFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PolynomialOrder: " << this->PolynomialOrder << "\n";
  os << indent << "ErosionAngle: " << this->ErosionAngle << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "StartWidth: " << this->StartWidth << "\n";
  os << indent << "EndWidth: " << this->EndWidth << "\n";
  os << indent << "BoundarySmoothing: " << (this->BoundarySmoothing ? "On" : "Off") << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "UpdateScheme: "
     << (this->UpdateScheme == JACOBI ? "Jacobi" : "Gauss-Seidel") << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "GenerateDisplacement: " << (this->GenerateDisplacement ? "On" : "Off") << "\n";
  os << indent << "GenerateFitResidual: " << (this->GenerateFitResidual ? "On" : "Off") << "\n";
  os << indent << "GenerateNeighborhoodSize: " << (this->GenerateNeighborhoodSize ? "On" : "Off")
     << "\n";
  os << indent << "Preset: " << PresetName(this->Preset) << "\n";
  os << indent << "AutoStrength: " << this->AutoStrength << "\n";
  os << indent << "AutoBoundarySmoothing: " << (this->AutoBoundarySmoothing ? "On" : "Off")
     << "\n";
  os << indent << "ReportAutoChoices: " << (this->ReportAutoChoices ? "On" : "Off") << "\n";
  os << indent << "WarnIgnoredSettings: " << (this->WarnIgnoredSettings ? "On" : "Off") << "\n";
  os << indent << "NormalFiltering: " << (this->NormalFiltering ? "On" : "Off") << "\n";
  os << indent << "NormalFilteringFirstPasses: " << this->NormalFilteringFirstPasses << "\n";
  os << indent << "NormalFilteringPasses: " << this->NormalFilteringPasses << "\n";
  os << indent << "NormalFilteringSpatialSigma: " << this->NormalFilteringSpatialSigma << "\n";
  os << indent << "NormalFilteringRangeSigma: " << this->NormalFilteringRangeSigma << "\n";
  os << indent << "FaceBasedErosion: " << (this->FaceBasedErosion ? "On" : "Off") << "\n";
  os << indent << "ConnectedErosion: " << (this->ConnectedErosion ? "On" : "Off") << "\n";
  os << indent << "MultiSurfaceUpdate: " << (this->MultiSurfaceUpdate ? "On" : "Off") << "\n";
  os << indent << "ClusterAngle: " << this->ClusterAngle << "\n";
  os << indent << "MinimumClusterFaces: " << this->MinimumClusterFaces << "\n";
  os << indent << "MaximumSurfaceMove: " << this->MaximumSurfaceMove << "\n";
  os << indent << "MaximumErosionAngle: " << this->MaximumErosionAngle << "\n";
  os << indent << "MinimumPointsPerCoefficient: " << this->MinimumPointsPerCoefficient << "\n";
  os << indent << "AlignmentPasses: " << this->AlignmentPasses << "\n";
  os << indent << "AlignmentRangeSigma: " << this->AlignmentRangeSigma << "\n";
  os << indent << "AlignAlongMedianNormal: " << (this->AlignAlongMedianNormal ? "On" : "Off")
     << "\n";
  os << indent << "PreserveVolume: " << (this->PreserveVolume ? "On" : "Off") << "\n";
  os << indent << "AutomaticParameters: " << (this->AutomaticParameters ? "On" : "Off") << "\n";
  os << indent << "ResidualTolerance: " << this->ResidualTolerance << "\n";
  os << indent << "EstimatedNoiseLevel: " << this->EstimatedNoiseLevel << "\n";
  os << indent << "NumberOfIterationsRun: " << this->NumberOfIterationsRun << "\n";
  os << indent << "NumberOfUnmovedVertices: " << this->NumberOfUnmovedVertices << "\n";
  os << indent << "NumberOfInvalidCells: " << this->NumberOfInvalidCells << "\n";
}
