/**
 * @class   vtkMeshCurvatures
 * @brief   mean, Gaussian and principal curvatures of a surface mesh, from the 1-ring or
 *          from a local polynomial fit
 *
 * vtkMeshCurvatures estimates the curvature of a polygonal surface at every point, the measure
 * the smoothing paper judges its results by (mean curvature plots, Figs. 1, 5, 6, 8 and 10 of
 * "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting and Neighborhood
 * Erosion", ASME J. Computing and Information Science in Engineering (2004),
 * DOI 10.1115/1.1737381). Two methods are offered:
 *
 *  - FITTED (default): the local polynomial fit of the paper's section 5, the same recipe
 *    vtkPolynomialSmoothingFilter uses: the FitWidth-ring neighbourhood, erosion of neighbours
 *    whose vertex normal deviates from the median normal by more than ErosionAngle, a least
 *    squares fit of the complete bivariate polynomial h(u, v) of total order FitOrder in the
 *    frame of the median normal (growing the neighbourhood by a ring, then lowering the order,
 *    when the fit is refused). The curvatures and principal directions are those of the fitted
 *    surface at the point above the vertex, signed against the fitted surface normal. Averaging
 *    over several rings makes this the robust choice on scanned data, and it gives values at
 *    boundary vertices too (from the one-sided neighbourhood, less accurate than inside).
 *  - ONE_RING: the discrete operators of Meyer, Desbrun, Schroder and Barr, "Discrete
 *    Differential-Geometry Operators for Triangulated 2-Manifolds" (VisMath 2002, published
 *    2003). With the mixed Voronoi area A_i of vertex i (Voronoi region clipped at obtuse
 *    triangles) and the angles alpha_ij, beta_ij opposite edge ij,
 *      mean curvature normal  K(x_i) = 1/(2 A_i) sum_j (cot alpha_ij + cot beta_ij)(x_i - x_j),
 *      mean curvature         H = K(x_i) . n_i / 2,
 *      Gaussian curvature     K = (2 pi - sum of the angles at i) / A_i,
 *    where n_i is the angle-weighted vertex normal. Only the 1-ring is used, so the values
 *    follow every bump of the mesh: this is the noise-sensitive measure the paper's plots show
 *    ("fast, robust and sensitive to noise"). Polygons with more than three vertices are split
 *    into a fan from their first vertex; triangulate non-convex polygons first
 *    (vtkTriangleFilter). The operators need a closed fan of faces around the vertex, so
 *    boundary vertices get NaN.
 *
 * Both methods: principal curvatures k_max >= k_min, H = (k_max + k_min) / 2, K = k_max k_min
 * (the one-ring method derives them from H and K, k = H +- sqrt(max(0, H^2 - K))). Units are
 * 1/length for H and k, 1/length^2 for K. Signs follow the orientation of the polygons: with
 * normals pointing out of a sphere of radius R, H = k_max = k_min = 1/R > 0 (as vtkCurvatures);
 * reversing every polygon changes the sign of H, k_max and k_min (and swaps them), not of K.
 * The mesh must be consistently oriented (vtkPolyDataNormals with ConsistencyOn fixes it).
 *
 * Input: vtkPolyData with polygons and/or triangle strips; verts and lines are ignored.
 * Invalid cells (a point id out of range or negative; polygons and strips of fewer than 3
 * points) are dropped from the computation and the output, with their cell data, and one
 * warning counts and names them (GetNumberOfInvalidCells()). The input is never modified.
 *
 * Output: the input's points, valid cells, point, cell and field data, plus the point arrays
 * (vtkDoubleArray unless said otherwise):
 *  - "Mean_Curvature" H (the active scalars);
 *  - "Gauss_Curvature" K;
 *  - "Maximum_Curvature", "Minimum_Curvature" k_max, k_min (GeneratePrincipalCurvatures);
 *  - "Maximum_Direction", "Minimum_Direction" (3 components): unit tangent directions of
 *    k_max and k_min, FITTED method only (GeneratePrincipalDirections). At an umbilic (k_max =
 *    k_min, e.g. a sphere) any orthogonal pair is correct and the pair returned is arbitrary;
 *  - "BoundaryVertex" (vtkUnsignedCharArray): 1 where the faces around the point do not form a
 *    single closed fan: on a boundary edge (used by one face), on a non-manifold edge (used by
 *    more than two), or where several fans meet at one vertex; 0 elsewhere (points used by no
 *    face included).
 *
 * Undefined values are NaN, never a made-up number: points used by no face or with NaN/Inf
 * coordinates; with ONE_RING, boundary vertices (BoundaryVertex = 1) and the vertices of a
 * zero-area face; with FITTED, vertices where no fit of order 2 or more could be made. VTK
 * skips NaN when it computes an array's range, and ParaView paints NaN with the colour map's
 * NaN colour, so undefined points stay visible as such and do not stretch the colour scale.
 * Faces that use a point with NaN/Inf coordinates and faces repeating another face's vertices
 * are left out (their neighbours may become boundary vertices). Each of these cases is
 * reported with a warning.
 *
 * The point loop runs with vtkSMPTools; results do not depend on the number of threads.
 *
 * Distributed (pvbatch, pvserver under MPI): each rank computes the points it owns of its piece
 * and gives the serial values; the filter asks upstream for 1 ghost level and fetches the faces
 * of the rings it reads (FitWidth + 1 when FITTED) from the ranks that own them, and
 * NumberOfBoundaryVertices and NumberOfUndefinedVertices count the owned
 * points of all ranks. Ghost points keep whatever their partial neighbourhood gives; the piece
 * is renumbered by global ids (see vtkPolynomialSmoothingFilter).
 *
 * @sa vtkCurvatures vtkPolynomialSmoothingFilter vtkReflectionLinesFilter
 */
#ifndef vtkMeshCurvatures_h
#define vtkMeshCurvatures_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolySmoothSetGet.h"       // for vtkPolySmoothSetClampMacro
#include "vtkPolyDataAlgorithm.h"

class POLYSMOOTHFILTERS_EXPORT vtkMeshCurvatures : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshCurvatures* New();
  vtkTypeMacro(vtkMeshCurvatures, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    ONE_RING = 0, // cotangent Laplace-Beltrami and angle deficit over the 1-ring
    FITTED = 1    // local polynomial fit (default)
  };

  ///@{
  /**
   * How curvature is estimated (default FITTED, robust on scans; ONE_RING shows the noise of
   * the mesh, as the paper's curvature plots do).
   */
  vtkSetClampMacro(Method, int, ONE_RING, FITTED);
  vtkGetMacro(Method, int);
  void SetMethodToOneRing() { this->SetMethod(ONE_RING); }
  void SetMethodToFitted() { this->SetMethod(FITTED); }
  ///@}

  ///@{
  /**
   * FITTED only: total order of the fitted polynomial, 2 to 4 (default 2, the classic
   * quadric fit). Higher orders follow the surface more closely on fine meshes but need more
   * neighbours (10 for order 3, 15 for order 4) and are more sensitive to noise.
   */
  vtkSetClampMacro(FitOrder, int, 2, 4);
  vtkGetMacro(FitOrder, int);
  ///@}

  ///@{
  /**
   * FITTED only: neighbourhood width in rings, 1 to 8 (default 2). Wider averages noise out
   * and blurs detail; the values are those of the surface smoothed over about FitWidth edge
   * lengths.
   */
  vtkSetClampMacro(FitWidth, int, 1, 8);
  vtkGetMacro(FitWidth, int);
  ///@}

  ///@{
  /**
   * FITTED only: erosion threshold in degrees, 0 to 180 (default 180: no erosion). A neighbour
   * whose vertex normal deviates from the median normal by more than this angle is left out of
   * the fit. Erosion suits smoothing, which must not move a vertex across a character line;
   * a curvature plot, on the contrary, should show the high curvature of the line (the red
   * lines of the paper's plots), and on a smooth but strongly curved surface the normals of a
   * neighbourhood legitimately differ by several degrees, so a small threshold would throw
   * away the very points that carry the curvature. Set it (e.g. 30) to get one-sided
   * curvatures next to sharp edges.
   */
  vtkPolySmoothSetClampMacro(ErosionAngle, double, 0.0, 180.0);
  vtkGetMacro(ErosionAngle, double);
  ///@}

  ///@{
  /** Add the "Maximum_Curvature" and "Minimum_Curvature" arrays (default on). */
  vtkSetMacro(GeneratePrincipalCurvatures, vtkTypeBool);
  vtkGetMacro(GeneratePrincipalCurvatures, vtkTypeBool);
  vtkBooleanMacro(GeneratePrincipalCurvatures, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Add the "Maximum_Direction" and "Minimum_Direction" arrays (default on). FITTED only: the
   * 1-ring operators give no directions, and nothing is added with ONE_RING.
   */
  vtkSetMacro(GeneratePrincipalDirections, vtkTypeBool);
  vtkGetMacro(GeneratePrincipalDirections, vtkTypeBool);
  vtkBooleanMacro(GeneratePrincipalDirections, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Figures of the last execution: points flagged in "BoundaryVertex", and points whose
   * curvatures are NaN for any reason (boundary vertices included with ONE_RING).
   */
  vtkGetMacro(NumberOfBoundaryVertices, vtkIdType);
  vtkGetMacro(NumberOfUndefinedVertices, vtkIdType);
  /// Input cells dropped as invalid (distributed: those of this rank's piece).
  vtkGetMacro(NumberOfInvalidCells, vtkIdType);
  ///@}

protected:
  vtkMeshCurvatures() = default;
  ~vtkMeshCurvatures() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = FITTED;
  int FitOrder = 2;
  int FitWidth = 2;
  double ErosionAngle = 180.0;
  vtkTypeBool GeneratePrincipalCurvatures = true;
  vtkTypeBool GeneratePrincipalDirections = true;

  vtkIdType NumberOfBoundaryVertices = 0;
  vtkIdType NumberOfUndefinedVertices = 0;
  vtkIdType NumberOfInvalidCells = 0;

private:
  vtkMeshCurvatures(const vtkMeshCurvatures&) = delete;
  void operator=(const vtkMeshCurvatures&) = delete;
};

#endif
