/**
 * @class   vtkPolynomialSmoothingFilter
 * @brief   smooth a surface mesh by moving each vertex onto a locally fitted polynomial,
 *          keeping sharp character lines and the size of the part
 *
 * vtkPolynomialSmoothingFilter removes geometric noise from polygonal surfaces such as laser
 * scans of automobile body panels. It implements section 5 of
 *
 *   "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting
 *   and Neighborhood Erosion", ASME J. Computing and Information Science in Engineering
 *   (2004), DOI 10.1115/1.1737381.
 *
 * Each iteration, for every vertex i, from the positions of the previous iteration (Jacobi):
 *  1. the l-ring neighbourhood N_l(i): vertices joined to i by at most l polygon edges;
 *  2. the vertex normal n_i: the angle-weighted mean of the incident face normals (eq. 8);
 *  3. the median normal m_i: the incident face normal making the median angle with n_i;
 *  4. erosion: neighbours j whose n_j deviates from m_i by more than ErosionAngle are dropped;
 *  5. a local frame w = m_i, u from an incident edge, v = w x u, and a least-squares fit of the
 *     complete bivariate polynomial h(u, v) of total order PolynomialOrder to the heights of
 *     N_l(i) and i itself (normal equations, Eigen LDLT, tangential coordinates scaled by the
 *     neighbourhood radius);
 *  6. when there are too few points or the system is ill-conditioned, the neighbourhood grows
 *     by one ring and is eroded again; still failing, the order is lowered step by step; still
 *     failing, the vertex stays where it is and is counted;
 *  7. x_i' = x_i + a00 m_i: the vertex moves along its median normal onto the polynomial.
 * Polynomial surfaces up to the chosen order are equilibrium surfaces: a plane is a fixed point
 * of every order and a cubic patch of order 3, so the mesh does not shrink and the iteration
 * settles instead of drifting.
 *
 * Conventions where the paper is ambiguous:
 *  - local coordinates are u_j = Q (x_j - x_i): translate, then rotate (eqs. 11-12);
 *  - with k incident faces sorted by their angle to n_i (equal angles: lower face id first) the
 *    median normal is index (k-1)/2 counting from 0, the lower middle one when k is even;
 *  - vertex i itself is never eroded and enters the fit once; a neighbour is eroded when its
 *    angle to m_i is strictly greater than ErosionAngle; ErosionAngle = 180 disables erosion;
 *  - u comes from the incident edge that is most nearly perpendicular to m_i;
 *  - the mean and maximum displacement are measured from the input positions over all points
 *    with finite coordinates.
 *
 * Input: vtkPolyData with polygons (triangles, quads, any polygon) and/or triangle strips.
 * Strips are used as their triangles; verts and lines are passed through and ignored.
 * Invalid cells, those with a point id out of range (>= the number of points) or negative and
 * polygons or strips of fewer than 3 points (verts and lines: their ids only), are dropped: they
 * take no part in the computation and are not in the output, together with their cell data, so
 * that downstream code (vtkSTLWriter, bounds, rendering) never reads past the points. One
 * warning counts them by kind and names the first few (cell id and bad id); the count is in
 * GetNumberOfInvalidCells() and in the field data "NumberOfInvalidCells". The points they used
 * stay in the output, and are unmoved when no valid face uses them. The input is never modified.
 * Boundary vertices (on an edge used by one face) and vertices on non-manifold edges (used by
 * more than two faces) stay fixed unless BoundarySmoothing is on. Points used by no face, and
 * points with NaN or Inf coordinates, are never moved; faces that use a non-finite point and
 * faces that repeat another face's vertices are left out of every computation. Each of these
 * cases is reported with a warning.
 *
 * Output port 0: the input's cells, point data and cell data with moved points. Point and cell
 * normals of the input would be stale: they are recomputed for the new positions (angle-
 * weighted vertex normals, face normals) under the input's array names. Optional point arrays:
 *  - "Displacement" (3 components): output minus input position;
 *  - "FitResidual": RMS height residual of the vertex's last fit, a local noise estimate
 *    (0 where no fit was made);
 *  - "NeighborhoodSize": number of points used by the last fit after erosion, vertex included
 *    (0 where no fit was made).
 * Field data: "NumberOfUnmovedVertices" (vertices left where they were because no fit could be
 * made at any order in the last iteration run), "MeanEdgeLength" of the input and
 * "NumberOfInvalidCells" (input cells dropped, see above).
 *
 * Output port 1: a vtkTable with one row per iteration run (the paper's Fig. 7): "Iteration"
 * (1-based), "Width", "MeanDisplacement" and "MaxDisplacement" from the input, "MeanMove" and
 * "MaxMove" (the mean and largest move within that iteration) and "UnmovedVertices" (vertices
 * no fit could be made for in that iteration).
 *
 * Robust mode (beyond the paper; SetPresetToRobust() turns it on). At strong noise (vertex
 * normals tens of degrees off) the paper's erosion either empties the neighbourhoods or, with a
 * large angle, smooths over the creases. The robust knobs keep the recipe (every vertex moves
 * onto a local polynomial) and change what chooses the neighbourhood and where the vertex goes:
 *  - NormalFiltering: before each iteration the face normals are bilaterally filtered (weights:
 *    face area x spatial Gaussian on the centroid distance x range Gaussian on the normal
 *    difference); vertex normals, median normals and erosion use the filtered normals, the fit
 *    still uses the positions;
 *  - FaceBasedErosion: neighbour j is kept when one of its faces has a normal within
 *    ErosionAngle of m_i (instead of its vertex normal);
 *  - ConnectedErosion: only neighbours reachable from i through kept vertices are used;
 *  - MultiSurfaceUpdate: at creases and corners (the faces around i fall into two or three
 *    clusters of normals more than ClusterAngle apart, each further cluster of at least
 *    MinimumClusterFaces faces) one eroded polynomial is fitted per cluster and i moves to the
 *    least-squares intersection of their tangent planes; when that is more than
 *    MaximumSurfaceMove mean edge lengths away, the single-surface update is used;
 *  - erosion widening: where erosion leaves too few points the angle is doubled, up to
 *    MaximumErosionAngle;
 *  - AlignmentPasses: after the last iteration, the vertex update of bilateral normal
 *    filtering turns every face towards its filtered normal (sliver triangles need it);
 *  - PreserveVolume: at the end, a closed surface is offset along its vertex normals until it
 *    encloses the input's volume (also on the paper's code path when turned on);
 *  - AutomaticParameters: the erosion angle is chosen from the noise level that the fit
 *    residuals of a first, discarded iteration estimate (field data "EstimatedNoiseLevel");
 *  - ResidualTolerance: stop when the mean fit residual (over all ranks when distributed)
 *    changes by less than this fraction between two iterations.
 * Any of NormalFiltering, FaceBasedErosion, ConnectedErosion, MultiSurfaceUpdate and
 * AutomaticParameters on switches the iteration to the robust code path, which is Jacobi only
 * (a Gauss-Seidel request is reported and run as Jacobi) and also applies the erosion widening
 * (MaximumErosionAngle). With all five off the results are exactly the paper mode's, to the
 * bit. The quality benchmark (QualityBenchmark/) measures both presets. Distributed, the normal
 * filtering widens the rings the filter reads by its number of passes, and
 * AutomaticParameters takes the median fit residual over the owned points of all ranks, the
 * serial estimate.
 *
 * Auto preset (SetPresetToAuto(); the default of the polysmooth command and of the ParaView
 * proxy, while this class keeps the paper's defaults: a default-constructed filter runs the
 * paper's method). Every setting is chosen from the input; the order, widths, iterations,
 * erosion angle, BoundarySmoothing and the robust knobs are not used. Two branches run and one
 * is kept:
 *  - smooth: four iterations that each relax the vertices tangentially and move them along
 *    their filtered normals onto Gaussian-weighted order-2 polynomials fitted to the *input's*
 *    positions of their eroded (45 degrees, face-based, connected) neighbourhoods, then one
 *    narrow fit to the current positions. Fitting the input every iteration is what keeps a
 *    wide fit from drifting: iterating a fit to its own output repeats the smoothing. The
 *    kernel is 3 mean edge lengths over 9 rings when that wide kernel's median residual stays
 *    within 5 % of the 1.5-wide one's over 5 rings; otherwise it spans 5.5 noise levels, 1.3
 *    to 2.5 mean edge lengths over 5 rings (GetAutoKernelWidth()). Boundary
 *    vertices are fitted too; the noise level (GetEstimatedNoiseLevel(), the median fit
 *    residual) bounds the moves; closed surfaces get their volume back;
 *  - sharp: the Robust preset with boundary smoothing, its first iteration's normal filtering
 *    passes set by the noise level (GetAutoSharpFilteringPasses()), and a vertex in a fold fitted
 *    along its neighbours' normals instead of left where it was;
 *  - the smooth branch is kept when its residual (input - output along the output's normals)
 *    is both the whiter, with the lag-one covariance between neighbouring vertices nearer 0, and
 *    the smaller, and the sharp branch otherwise (GetAutoBranch(), GetSmoothBranchCovariance(),
 *    GetSharpBranchCovariance(), GetSmoothBranchEnergy(), GetSharpBranchEnergy(); field data
 *    "AutoBranch", "EstimatedNoiseLevel", "ResidualCovariance", "ResidualEnergy");
 *  - after the choice, a smooth branch run with the narrow kernel loses its curvature bias (an
 *    order-2 fit flattens tight blends): one more fit of the same kernel to its output, its
 *    move low-passed over the fit's width (and of no volume on a closed surface), is
 *    subtracted, whether the branch is kept or mixed in;
 *  - after the choice, with the narrow kernel, each branch gets back what it took from the
 *    input at scales its fits pass: its residual (input - branch, as vectors), low-passed with
 *    a Gaussian of the smooth branch's sigma (2.5 mean edge lengths for the sharp branch), 0 on
 *    the border and at non-manifold points and of no volume on a closed surface, is added
 *    (twicing, with a linear stand-in K for the fit): the drift of the iterations, not noise.
 *    The smooth branch's is taken after its bias correction b, so that the branch becomes
 *    y + K(x - y) + (1 - K) b: the part of the bias at the kernel's scale stays taken off;
 *  - the output is the kept branch with one sixteenth of the other mixed in, point by point,
 *    a quarter when the smooth branch's residual is the whiter but not the smaller (only the
 *    energy kept the sharp branch; GetAutoOtherBranchWeight(), field data
 *    "AutoOtherBranchWeight"), and a closed surface scaled back to the input's volume. A vertex
 *    the smooth branch could not fit takes the sharp branch's position.
 * docs/design.md ("The Auto preset") gives the measurements behind each choice.
 *
 * The vertex loop runs with vtkSMPTools; Jacobi results do not depend on the number of threads.
 * Gauss-Seidel updates, where each vertex sees the newest positions of the vertices before it,
 * run on one thread.
 *
 * Distributed (pvbatch, pvserver under MPI): on more than one process each rank smooths the
 * points it owns (not flagged DUPLICATEPOINT) of its piece and gives the serial result, to
 * rounding. The filter asks upstream for 1 ghost level (vtkGhostCellsGenerator provides it; it
 * says which rank owns the points pieces share), fetches from the ranks that own them all faces
 * of the points within GetNumberOfRingsRead() rings of its owned points (by global point id:
 * VTK 9.2's ghost cells generator leaves some out where three or more pieces meet, whatever the
 * number of levels), matches
 * ghost points to their owners by global point ids and, after every iteration, gives the ghost
 * points the positions their owners computed. The convergence table, NumberOfUnmovedVertices and
 * "MeanEdgeLength" are global figures, the same on every rank; ghost arrays pass through.
 * GAUSS_SEIDEL cannot be distributed: it runs JACOBI, with a warning. Every rank must execute
 * the filter (as ParaView does), also ranks with an empty piece.
 *
 * @sa vtkWindowedSincPolyDataFilter vtkSmoothPolyDataFilter vtkMeshCurvatures
 */
#ifndef vtkPolynomialSmoothingFilter_h
#define vtkPolynomialSmoothingFilter_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolySmoothSetGet.h"       // for vtkPolySmoothSetClampMacro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the sharp branch

class vtkPolyData;
class vtkTable;

class POLYSMOOTHFILTERS_EXPORT vtkPolynomialSmoothingFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPolynomialSmoothingFilter* New();
  vtkTypeMacro(vtkPolynomialSmoothingFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Total order M of the fitted bivariate polynomial, 1 to 6. Surfaces that are polynomials
   * of order M are left in place. 1 flattens like a Laplacian, 2 keeps quadrics, 3 (default,
   * the paper's choice) keeps cubic patches and makes the mesh C2 in the discrete sense.
   */
  vtkSetClampMacro(PolynomialOrder, int, 1, 6);
  vtkGetMacro(PolynomialOrder, int);
  ///@}

  ///@{
  /**
   * Erosion threshold in degrees, 0 to 180 (default 5, the paper's setting). A neighbour whose
   * vertex normal deviates from the median normal by more than this angle is left out of the
   * fit, so character lines are not smoothed over. 180 disables erosion. The paper's 5 degrees
   * suits mild scanner noise; at strong noise vertex normals deviate further and erosion
   * leaves too few neighbours, so little moves.
   */
  vtkPolySmoothSetClampMacro(ErosionAngle, double, 0.0, 180.0);
  vtkGetMacro(ErosionAngle, double);
  ///@}

  ///@{
  /**
   * Number of iterations, 0 to 1000 (default 10).
   */
  vtkSetClampMacro(NumberOfIterations, int, 0, 1000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Neighbourhood width in rings for the first and the last iteration, 1 to 32 (defaults 6 and
   * 2, as in the paper's results). The width steps linearly across the iterations, rounded to
   * the nearest ring: width(k) = round(Start + (End - Start) k / (NumberOfIterations - 1)).
   * SetWidth(w) sets a constant width.
   */
  vtkSetClampMacro(StartWidth, int, 1, 32);
  vtkGetMacro(StartWidth, int);
  vtkSetClampMacro(EndWidth, int, 1, 32);
  vtkGetMacro(EndWidth, int);
  void SetWidth(int width);
  /// Width used by iteration @p iteration (0-based).
  int GetWidthOfIteration(int iteration) const;
  ///@}

  ///@{
  /**
   * Move boundary vertices too (default off: they stay fixed, as in the paper's figures).
   * Vertices on non-manifold edges are treated as boundary vertices.
   */
  vtkSetMacro(BoundarySmoothing, vtkTypeBool);
  vtkGetMacro(BoundarySmoothing, vtkTypeBool);
  vtkBooleanMacro(BoundarySmoothing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Stop early when the largest move of an iteration falls below this tolerance, in units of
   * the input's mean edge length, 0 to 1 (default 0: run every iteration).
   */
  vtkPolySmoothSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  enum UpdateSchemes
  {
    JACOBI = 0,      // every vertex from the previous iteration's positions (default)
    GAUSS_SEIDEL = 1 // every vertex from the newest positions, in point order, one thread
  };

  ///@{
  /**
   * How positions are updated within an iteration (default JACOBI, multi-threaded). With
   * GAUSS_SEIDEL the fit of vertex i sees the new positions of vertices 0..i-1; the normals
   * are those of the iteration's start.
   */
  vtkSetClampMacro(UpdateScheme, int, JACOBI, GAUSS_SEIDEL);
  vtkGetMacro(UpdateScheme, int);
  void SetUpdateSchemeToJacobi() { this->SetUpdateScheme(JACOBI); }
  void SetUpdateSchemeToGaussSeidel() { this->SetUpdateScheme(GAUSS_SEIDEL); }
  ///@}

  ///@{
  /**
   * Precision of the output points: vtkAlgorithm::DEFAULT_PRECISION (default, that of the
   * input), SINGLE_PRECISION or DOUBLE_PRECISION. Computation is in double precision always.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /** Add the "Displacement" point array (default on). */
  vtkSetMacro(GenerateDisplacement, vtkTypeBool);
  vtkGetMacro(GenerateDisplacement, vtkTypeBool);
  vtkBooleanMacro(GenerateDisplacement, vtkTypeBool);
  ///@}

  ///@{
  /** Add the "FitResidual" point array (default on). */
  vtkSetMacro(GenerateFitResidual, vtkTypeBool);
  vtkGetMacro(GenerateFitResidual, vtkTypeBool);
  vtkBooleanMacro(GenerateFitResidual, vtkTypeBool);
  ///@}

  ///@{
  /** Add the "NeighborhoodSize" point array (default on). */
  vtkSetMacro(GenerateNeighborhoodSize, vtkTypeBool);
  vtkGetMacro(GenerateNeighborhoodSize, vtkTypeBool);
  vtkBooleanMacro(GenerateNeighborhoodSize, vtkTypeBool);
  ///@}

  enum Presets
  {
    PAPER = 0, // the paper's method and settings: the defaults
    ROBUST = 1, // filtered normals, face-based connected erosion, multi-surface update,
                // alignment, volume restoration
    AUTO = 2    // every setting chosen from the input
  };

  ///@{
  /**
   * The method's preset, PAPER (default), ROBUST or AUTO (see above); other values are
   * clamped. Under AUTO the ten knobs below keep the paper's values and are not used. The presets
   * differ in ten knobs: PAPER has order 3, 10 iterations, EndWidth 2, no AlignmentPasses,
   * AlignAlongMedianNormal on and NormalFiltering, FaceBasedErosion, ConnectedErosion,
   * MultiSurfaceUpdate and PreserveVolume off (the paper's method and settings, the
   * constructor's values); ROBUST has order 2, 20 iterations, EndWidth 3, 10 AlignmentPasses,
   * AlignAlongMedianNormal off and those five on. Every other knob has the same default in both
   * (ErosionAngle 5, StartWidth 6, 20 then 5 filtering passes, spatial sigma 1, range sigma 0.5,
   * ClusterAngle 60, MinimumClusterFaces 2, MaximumSurfaceMove 2, widening up to 20 degrees
   * below 2 points a coefficient, AlignmentRangeSigma 0.3, AutomaticParameters off,
   * ResidualTolerance 0).
   * Changing the preset moves each of the ten knobs that still holds the old preset's value to
   * the new preset's value and leaves the knobs set to something else alone, so the result does
   * not depend on whether a knob was set before or after the preset (ParaView pushes
   * properties in an order of its own).
   */
  void SetPreset(int preset);
  vtkGetMacro(Preset, int);
  void SetPresetToPaper() { this->SetPreset(PAPER); }
  void SetPresetToRobust() { this->SetPreset(ROBUST); }
  void SetPresetToAuto() { this->SetPreset(AUTO); }
  ///@}

  ///@{
  /**
   * Bilateral filtering of the face normals before each iteration (default off). The first
   * iteration runs NormalFilteringFirstPasses passes (0 to 1000, default 20), the others
   * NormalFilteringPasses (0 to 1000, default 5). NormalFilteringSpatialSigma is the width of
   * the spatial Gaussian on centroid distances, in mean edge lengths (0.01 to 100, default 1);
   * NormalFilteringRangeSigma that of the range Gaussian on |n_f - n_g| between unit normals
   * (0.01 to 2, default 0.5): smaller keeps sharper creases but also more noise.
   */
  vtkSetMacro(NormalFiltering, vtkTypeBool);
  vtkGetMacro(NormalFiltering, vtkTypeBool);
  vtkBooleanMacro(NormalFiltering, vtkTypeBool);
  vtkSetClampMacro(NormalFilteringFirstPasses, int, 0, 1000);
  vtkGetMacro(NormalFilteringFirstPasses, int);
  vtkSetClampMacro(NormalFilteringPasses, int, 0, 1000);
  vtkGetMacro(NormalFilteringPasses, int);
  vtkPolySmoothSetClampMacro(NormalFilteringSpatialSigma, double, 0.01, 100.0);
  vtkGetMacro(NormalFilteringSpatialSigma, double);
  vtkPolySmoothSetClampMacro(NormalFilteringRangeSigma, double, 0.01, 2.0);
  vtkGetMacro(NormalFilteringRangeSigma, double);
  ///@}

  ///@{
  /**
   * Erode by face normals: keep neighbour j when any face incident to j has a normal within
   * ErosionAngle of the median normal (default off: j's vertex normal decides, as in the paper).
   */
  vtkSetMacro(FaceBasedErosion, vtkTypeBool);
  vtkGetMacro(FaceBasedErosion, vtkTypeBool);
  vtkBooleanMacro(FaceBasedErosion, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Keep only the neighbours reachable from the vertex through kept vertices within the width
   * (default off).
   */
  vtkSetMacro(ConnectedErosion, vtkTypeBool);
  vtkGetMacro(ConnectedErosion, vtkTypeBool);
  vtkBooleanMacro(ConnectedErosion, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Multi-surface update at creases and corners (default off). ClusterAngle (degrees, 1 to 90,
   * default 60) separates the clusters of incident face normals (shallower creases do better
   * with the single-surface update). MinimumClusterFaces (1 to 100, default 2) is the fewest
   * incident faces a second or third cluster needs: one face whose filtered normal has gone to
   * the other side of a nearby crease (a thin face next to it, at strong noise) does not make
   * a crease of a vertex on a flat side, which would be pulled onto the crease line. On the
   * quality benchmark (4 seeds) 2 faces and 60 degrees lowered the Block's error at 0.4 noise
   * from 11.55 to 10.64 degrees against 1 face and 50 degrees. MaximumSurfaceMove (mean edge
   * lengths, 0 to 100, default 2) bounds the move to the planes' intersection, beyond which the
   * single-surface update is used.
   */
  vtkSetMacro(MultiSurfaceUpdate, vtkTypeBool);
  vtkGetMacro(MultiSurfaceUpdate, vtkTypeBool);
  vtkBooleanMacro(MultiSurfaceUpdate, vtkTypeBool);
  vtkPolySmoothSetClampMacro(ClusterAngle, double, 1.0, 90.0);
  vtkGetMacro(ClusterAngle, double);
  vtkSetClampMacro(MinimumClusterFaces, int, 1, 100);
  vtkGetMacro(MinimumClusterFaces, int);
  vtkPolySmoothSetClampMacro(MaximumSurfaceMove, double, 0.0, 100.0);
  vtkGetMacro(MaximumSurfaceMove, double);
  ///@}

  ///@{
  /**
   * Erosion widening (robust code path only): when erosion leaves fewer than
   * MinimumPointsPerCoefficient points per polynomial coefficient (1 to 100, default 2), the
   * erosion angle is doubled, up to MaximumErosionAngle degrees (0 to 180, default 20), before
   * the neighbourhood grows or the order is lowered. A lopsided handful of neighbours on a
   * coarse curved patch pulls the vertex off the surface. A MaximumErosionAngle at or below
   * ErosionAngle disables the widening.
   */
  vtkPolySmoothSetClampMacro(MaximumErosionAngle, double, 0.0, 180.0);
  vtkGetMacro(MaximumErosionAngle, double);
  vtkSetClampMacro(MinimumPointsPerCoefficient, int, 1, 100);
  vtkGetMacro(MinimumPointsPerCoefficient, int);
  ///@}

  ///@{
  /**
   * Final alignment (robust path): after the last iteration the face normals of the positions
   * are filtered again (NormalFilteringPasses passes, range sigma AlignmentRangeSigma, 0.01 to
   * 2, default 0.3: narrower than the iterations' so the creases stay sharp), then
   * AlignmentPasses passes (0 to 1000, default 0; 10 in the Robust preset) of the vertex update
   * of bilateral normal filtering (Sun et al. 2007) move every vertex by the mean over its
   * faces f of n_f (n_f . (c_f - x_i)), turning each face towards its filtered normal whatever
   * its size. The fits leave offsets of a tenth of the noise, and those turn sliver triangles
   * by degrees. With AlignAlongMedianNormal (default on, off in the Robust preset) only the
   * move along the median normal is kept. The passes are not rows of the convergence table. On
   * the quality benchmark, 10 passes lowered the Block's error at 0.4 noise from 11.9 to 11.2
   * degrees, fandisk's stayed; letting the vertices move freely (AlignAlongMedianNormal off)
   * lowered it to 11.1 and was as good or better on every mesh and level (fandisk 0.5: 4.84 to
   * 4.76, Block 0.3: 9.82 to 9.61).
   */
  vtkSetClampMacro(AlignmentPasses, int, 0, 1000);
  vtkGetMacro(AlignmentPasses, int);
  vtkPolySmoothSetClampMacro(AlignmentRangeSigma, double, 0.01, 2.0);
  vtkGetMacro(AlignmentRangeSigma, double);
  vtkSetMacro(AlignAlongMedianNormal, vtkTypeBool);
  vtkGetMacro(AlignAlongMedianNormal, vtkTypeBool);
  vtkBooleanMacro(AlignAlongMedianNormal, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Restore the enclosed volume of a closed input (default off; on in the Robust preset; either
   * code path). After the last iteration and the alignment, every vertex moves by t along its
   * area-weighted vertex normal, with the one t (found by secant steps) that gives the output the
   * input's signed volume. The vertices of sliver faces (altitude below a tenth of the longest
   * edge) stay: a sliver's normal turns by tens of degrees when its vertices move by a hundredth of
   * an edge relative to each other. This undoes the slow creep of the robust iterations towards the
   * centres of curvature (a noisy sphere shrank by 1.1 %, the curved patches of the benchmark's
   * Block moved outwards), but it restores the noisy input's volume, not the clean one: on the
   * benchmark's Block the noise alone changes it by up to 0.5 %. Ignored when the surface is not
   * closed (a boundary or non-manifold edge, a face left out). Distributed, the volume is summed
   * over the owned faces of all ranks and every rank takes the same t.
   */
  vtkSetMacro(PreserveVolume, vtkTypeBool);
  vtkGetMacro(PreserveVolume, vtkTypeBool);
  vtkBooleanMacro(PreserveVolume, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Choose ErosionAngle from the noise level estimated by the median fit residual of a first,
   * discarded robust iteration (default off; robust code path only): 5 degrees up to an
   * estimate of 0.25 mean edge lengths, 10 at 0.35 and above. The estimate is in the output's
   * field data "EstimatedNoiseLevel" and in GetEstimatedNoiseLevel().
   */
  vtkSetMacro(AutomaticParameters, vtkTypeBool);
  vtkGetMacro(AutomaticParameters, vtkTypeBool);
  vtkBooleanMacro(AutomaticParameters, vtkTypeBool);
  vtkGetMacro(EstimatedNoiseLevel, double);
  ///@}

  ///@{
  /**
   * Stop early when the mean fit residual of an iteration differs from the previous one's by
   * less than this fraction of it, 0 to 1 (default 0: no such test).
   */
  vtkPolySmoothSetClampMacro(ResidualTolerance, double, 0.0, 1.0);
  vtkGetMacro(ResidualTolerance, double);
  ///@}

  /// True when a robust knob is on, so that the robust code path runs.
  bool UsesRobustMode() const;

  /**
   * Rings of neighbours the update of a vertex reads: the widest width + 1, plus the passes of
   * the normal filtering on the robust path (Auto: its sharp branch's). Distributed, every face
   * of the points within these rings of an owned point is fetched to the piece.
   */
  int GetNumberOfRingsRead() const;

  /// The convergence table of the last execution (output port 1).
  vtkTable* GetConvergenceTable();

  ///@{
  /** Figures of the last execution. */
  vtkGetMacro(NumberOfIterationsRun, int);
  vtkGetMacro(NumberOfUnmovedVertices, vtkIdType);
  /// Input cells dropped as invalid (a point id out of range or negative, a polygon or strip of
  /// fewer than 3 points); distributed, those of this rank's piece.
  vtkGetMacro(NumberOfInvalidCells, vtkIdType);
  ///@}

  enum AutoBranches
  {
    NO_BRANCH = 0,     // the last execution did not run the Auto preset
    SMOOTH_BRANCH = 1, // Auto's smooth branch: fits to the input's positions
    SHARP_BRANCH = 2   // Auto's sharp branch: the Robust preset
  };
  ///@{
  /**
   * What the Auto preset chose in the last execution: the branch, and for each branch two
   * figures of its residual r = (input - output) . n along the output's vertex normals, in
   * square mean edge lengths: its lag-one covariance, the mean of r_i r_j over neighbouring
   * vertices, and its energy, the mean of r_i^2. Noise is white: a smoothing that removed the
   * noise and nothing else leaves a residual whose neighbours do not covary; one that also
   * removed shape (a crease rounded off) or kept noise as shape (spurious creases) leaves a
   * residual that covaries along them, and removing shape adds its energy. Auto keeps the smooth
   * branch when its residual is both the whiter (covariance nearer 0) and the smaller, and the
   * sharp branch otherwise. GetResidualCovariance() and GetResidualEnergy() are those of the
   * output, for every preset.
   */
  vtkGetMacro(AutoBranch, int);
  vtkGetMacro(ResidualCovariance, double);
  vtkGetMacro(ResidualEnergy, double);
  vtkGetMacro(SmoothBranchCovariance, double);
  vtkGetMacro(SharpBranchCovariance, double);
  vtkGetMacro(SmoothBranchEnergy, double);
  vtkGetMacro(SharpBranchEnergy, double);
  /// The sharp branch's normal filtering passes in its first iteration: 40 x the estimated
  /// noise level, 4 to 20 (then 5 an iteration, as the Robust preset).
  vtkGetMacro(AutoSharpFilteringPasses, int);
  /// The smooth branch's kernel width (Gaussian sigma) in mean edge lengths: 3 over 9 rings,
  /// or 5.5 x the estimated noise level, 1.3 to 2.5, over 5 rings.
  vtkGetMacro(AutoKernelWidth, double);
  /// The share of the other branch's positions mixed into the kept branch's: 1/16, or 1/4 when
  /// the smooth branch's residual is the whiter but not the smaller (0 before a run, and when
  /// the sharp branch did not run or did not finish: an aborted run, whose output is then the
  /// smooth branch alone, or no iteration).
  vtkGetMacro(AutoOtherBranchWeight, double);
  ///@}

protected:
  vtkPolynomialSmoothingFilter();
  ~vtkPolynomialSmoothingFilter() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int PolynomialOrder = 3;
  double ErosionAngle = 5.0;
  int NumberOfIterations = 10;
  int StartWidth = 6;
  int EndWidth = 2;
  vtkTypeBool BoundarySmoothing = false;
  double ConvergenceTolerance = 0.0;
  int UpdateScheme = JACOBI;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  vtkTypeBool GenerateDisplacement = true;
  vtkTypeBool GenerateFitResidual = true;
  vtkTypeBool GenerateNeighborhoodSize = true;

  int Preset = PAPER;
  vtkTypeBool NormalFiltering = false;
  int NormalFilteringFirstPasses = 20;
  int NormalFilteringPasses = 5;
  double NormalFilteringSpatialSigma = 1.0;
  double NormalFilteringRangeSigma = 0.5;
  vtkTypeBool FaceBasedErosion = false;
  vtkTypeBool ConnectedErosion = false;
  vtkTypeBool MultiSurfaceUpdate = false;
  double ClusterAngle = 60.0;
  int MinimumClusterFaces = 2;
  double MaximumSurfaceMove = 2.0;
  double MaximumErosionAngle = 20.0;
  int MinimumPointsPerCoefficient = 2;
  int AlignmentPasses = 0;
  double AlignmentRangeSigma = 0.3;
  vtkTypeBool AlignAlongMedianNormal = true;
  vtkTypeBool PreserveVolume = false;
  vtkTypeBool AutomaticParameters = false;
  double ResidualTolerance = 0.0;
  double EstimatedNoiseLevel = 0.0;

  int NumberOfIterationsRun = 0;
  vtkIdType NumberOfUnmovedVertices = 0;
  vtkIdType NumberOfInvalidCells = 0;
  double ResidualCovariance = 0.0;
  double ResidualEnergy = 0.0;
  double SmoothBranchCovariance = 0.0;
  double SharpBranchCovariance = 0.0;
  double SmoothBranchEnergy = 0.0;
  double SharpBranchEnergy = 0.0;
  int AutoSharpFilteringPasses = 0;
  double AutoOtherBranchWeight = 0.0;
  double AutoKernelWidth = 0.0;
  int AutoBranch = 0;

private:
  vtkSmartPointer<vtkPolynomialSmoothingFilter> RunSharpBranch(vtkPolyData* input, bool wideScale);
  // Set on the nested filter that runs Auto's sharp branch: a vertex that cannot be fitted at
  // any order is fitted once more without erosion.
  bool SharpBranchOfAuto = false;
  // Set on that nested filter when the smooth branch kept the narrow kernel: its residual at
  // scales wider than the fits is carried in the output, for Auto to add after the choice.
  bool SharpBranchWideScale = false;

  vtkPolynomialSmoothingFilter(const vtkPolynomialSmoothingFilter&) = delete;
  void operator=(const vtkPolynomialSmoothingFilter&) = delete;
};

#endif
