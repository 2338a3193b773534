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
 * made at any order in the last iteration run) and "MeanEdgeLength" of the input.
 *
 * Output port 1: a vtkTable with one row per iteration run (the paper's Fig. 7): "Iteration"
 * (1-based), "Width", "MeanDisplacement" and "MaxDisplacement" from the input, "MeanMove" and
 * "MaxMove" (the mean and largest move within that iteration) and "UnmovedVertices" (vertices
 * no fit could be made for in that iteration).
 *
 * The vertex loop runs with vtkSMPTools; Jacobi results do not depend on the number of threads.
 * Gauss-Seidel updates, where each vertex sees the newest positions of the vertices before it,
 * run on one thread.
 *
 * Distributed (pvbatch, pvserver under MPI): on more than one process each rank smooths the
 * points it owns (not flagged DUPLICATEPOINT) of its piece and gives the serial result, to
 * rounding. The filter asks upstream for max(StartWidth, EndWidth) + 2 ghost levels (rings up to
 * width + 1, and every face of their points; vtkGhostCellsGenerator provides them), matches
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
#include "vtkPolyDataAlgorithm.h"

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
  vtkSetClampMacro(ErosionAngle, double, 0.0, 180.0);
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
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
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

  /// The convergence table of the last execution (output port 1).
  vtkTable* GetConvergenceTable();

  ///@{
  /** Figures of the last execution. */
  vtkGetMacro(NumberOfIterationsRun, int);
  vtkGetMacro(NumberOfUnmovedVertices, vtkIdType);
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

  int NumberOfIterationsRun = 0;
  vtkIdType NumberOfUnmovedVertices = 0;

private:
  vtkPolynomialSmoothingFilter(const vtkPolynomialSmoothingFilter&) = delete;
  void operator=(const vtkPolynomialSmoothingFilter&) = delete;
};

#endif
