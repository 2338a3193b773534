/**
 * @class   vtkReflectionLinesFilter
 * @brief   simulated reflection lines (zebra stripes) of a surface mesh, to judge its smoothness
 *
 * vtkReflectionLinesFilter adds the point arrays from which a surface is drawn as a mirror in a
 * room of parallel light tubes: the reflection line test used on class-A surfaces such as
 * automobile body panels. Reflection lines are C^(k-1) where the surface is C^k, so a kink in
 * a line shows a surface that is only C^1, and waviness of the lines shows noise. This is the
 * measure the smoothing of
 *
 *   "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting
 *   and Neighborhood Erosion", ASME J. Computing and Information Science in Engineering
 *   (2004), DOI 10.1115/1.1737381
 *
 * is judged by (its figures 1, 5, 6, 8 and 10).
 *
 * The model, with every vector in world coordinates:
 *  - V: the unit ViewDirection, from the eye into the scene (vtkCamera's direction of
 *    projection). The view ray of point x is d = V (ViewMode VIEW_DIRECTION, parallel
 *    projection) or d = (x - C) / |x - C| with C the CameraPosition (ViewMode CAMERA_POSITION,
 *    perspective: d changes from point to point).
 *  - n: the unit normal at x (see NormalSource). The reflected ray is r = d - 2 (d . n) n, a
 *    unit vector. It does not change when n is flipped, so the orientation of the normals,
 *    consistent or not, does not matter.
 *  - The light lines are parallel lines of unit direction L (the LightDirection) placed around
 *    the scene at infinity, one every 360 / StripeCount degrees around L: seen from the surface,
 *    each is a half-plane bounded by the line through x along L. A ray r sees the light line
 *    of angle phi = atan2(r . B, r . A) in (-pi, pi] around L, where (A, B, L) is the
 *    right-handed orthonormal frame with A = the unit component of -V perpendicular to L and
 *    B = L x A. So phi = 0 is the light line behind the eye: a mirror facing the viewer
 *    squarely shows it, and the branch cut phi = +-pi lies on rays that graze the surface away
 *    from the viewer, at silhouettes.
 *  - "ReflectionPhase" = StripeCount phi / (2 pi), in stripes (one stripe = one black and one
 *    white band), in (-StripeCount / 2, StripeCount / 2]. It is computed at each point on its
 *    own and jumps by StripeCount across the branch cut; everywhere else it is a smooth
 *    function of n and d, so a C^k surface gives a C^(k-1) phase, and a plane seen along a
 *    constant view direction has one constant phase.
 *  - "ReflectionStripe" = 1 where fract(phase) = phase - floor(phase) < 1/2, else 0: sharp
 *    white (1) and black (0) bands. StripeCount being an integer, the bands are continuous
 *    across the branch cut.
 *  - where r is parallel to L (r . A and r . B both below 1e-12) the ray looks at the vanishing
 *    point of the light lines, where they all meet: phi is undefined there.
 * Nothing depends on where the surface is, only on its normals (and on its points when the view
 * ray comes from a camera position): translating or scaling the mesh changes nothing under a
 * parallel view.
 *
 * Normals (NormalSource):
 *  - MESH_NORMALS (default): the input's active point normals when it has a 3-component array
 *    (normalised; a point cloud with normals and no polygons works too), else the
 *    angle-weighted vertex normals of its polygons (paper eq. 8). This shows the mesh as it is,
 *    facets and noise included.
 *  - FITTED_NORMALS: the normal of the local polynomial fit at each vertex (the paper's
 *    section 5: FitWidth-ring neighbourhood, erosion by FitErosionAngle, fit of total order
 *    FitOrder, growing the neighbourhood and lowering the order when the fit is refused), as
 *    vtkPolynomialSmoothingFilter uses. It shows the smooth surface the vertices lie on:
 *    smoother lines on noisy data, and noise below the fit's scale no longer shows. A vertex
 *    whose fit is refused at every order keeps its angle-weighted vertex normal; those are
 *    counted in NumberOfUnfittedPoints.
 *
 * Output: the input (its valid cells), with the point arrays
 *  - "ReflectionStripe" (double, 0 or 1, the active scalars);
 *  - "ReflectionPhase" (double, in stripes);
 *  - "ReflectedDirection" (double, 3 components, r) when GenerateReflectedDirection is on.
 * A point has no value (phase NaN, stripe 0.5, direction (0, 0, 0)) when its coordinates are
 * NaN or Inf, when it has no normal (used by no polygon, only degenerate faces, a zero or
 * non-finite input normal), when it sits at the CameraPosition, or when its reflected ray
 * points at the vanishing point; NumberOfUndefinedPoints counts them and a warning says why.
 * Invalid cells (a point id out of range or negative; polygons and strips of fewer than 3
 * points) are dropped from the computation and the output, with their cell data, and one
 * warning counts and names them (GetNumberOfInvalidCells()). The input is never modified.
 * On invalid parameters (a zero or non-finite direction, light lines within 1 degree of the
 * view direction) the filter reports an error and every point has no value.
 *
 * Rendering: the stripe is a per-point value, so bands are as sharp as the mesh is fine. For
 * crisp bands at any resolution colour by "ReflectionPhase" with a periodic black-and-white
 * lookup table and InterpolateScalarsBeforeMapping on.
 *
 * The point loop runs with vtkSMPTools; every point is computed on its own, so the result does
 * not depend on the number of threads.
 *
 * Distributed (pvbatch, pvserver under MPI): the values at the points a rank owns are the serial
 * ones; the filter asks upstream for 1 ghost level and fetches the faces of the rings it reads
 * (FitWidth + 1 with FITTED_NORMALS) from the ranks that own them, and the piece is renumbered by global ids (see vtkPolynomialSmoothingFilter). The counts
 * NumberOfUndefinedPoints and NumberOfUnfittedPoints are global: the owned points of all ranks,
 * the same on every rank and equal to the serial counts.
 *
 * @sa vtkPolynomialSmoothingFilter vtkMeshCurvatures vtkPolyDataNormals vtkCamera
 */
#ifndef vtkReflectionLinesFilter_h
#define vtkReflectionLinesFilter_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolySmoothSetGet.h"       // for vtkPolySmoothSetClampMacro
#include "vtkPolyDataAlgorithm.h"

class POLYSMOOTHFILTERS_EXPORT vtkReflectionLinesFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkReflectionLinesFilter* New();
  vtkTypeMacro(vtkReflectionLinesFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ViewModes
  {
    VIEW_DIRECTION = 0, // every view ray is ViewDirection (parallel projection, default)
    CAMERA_POSITION = 1 // view rays from CameraPosition to each point (perspective)
  };

  ///@{
  /**
   * Where the view rays come from (default VIEW_DIRECTION). With CAMERA_POSITION the view ray
   * changes from point to point, so a plane no longer has a constant phase, as in a real
   * perspective view.
   */
  vtkSetClampMacro(ViewMode, int, VIEW_DIRECTION, CAMERA_POSITION);
  vtkGetMacro(ViewMode, int);
  void SetViewModeToViewDirection() { this->SetViewMode(VIEW_DIRECTION); }
  void SetViewModeToCameraPosition() { this->SetViewMode(CAMERA_POSITION); }
  ///@}

  ///@{
  /**
   * Direction of view, from the eye into the scene, any non-zero length (normalised; default
   * (0, 0, -1), VTK's default camera). Every view ray in VIEW_DIRECTION mode; with
   * CAMERA_POSITION it still orients the light frame (phase 0 is the light line behind the
   * eye), so set it to the camera's direction of projection.
   */
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  ///@}

  ///@{
  /**
   * Position of the eye in world coordinates, used with ViewMode CAMERA_POSITION (default
   * (0, 0, 1), VTK's default camera).
   */
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  ///@}

  ///@{
  /**
   * Direction of the light lines, any non-zero length (normalised; its sign only flips the
   * phase); default (1, 0, 0): lines across the screen of the default camera. It must make
   * at least 1 degree with the view direction: light lines seen end-on all meet where the
   * surface faces the viewer.
   */
  vtkSetVector3Macro(LightDirection, double);
  vtkGetVector3Macro(LightDirection, double);
  ///@}

  ///@{
  /**
   * Number of stripes (one black and one white band each) around the light direction, 1 to
   * 10000 (default 36: a stripe every 10 degrees of reflected angle). A surface turning by an
   * angle t turns the reflected ray by up to 2 t, so a nearly flat panel needs many stripes.
   */
  vtkSetClampMacro(StripeCount, int, 1, 10000);
  vtkGetMacro(StripeCount, int);
  ///@}

  enum NormalSources
  {
    MESH_NORMALS = 0,  // active point normals, else angle-weighted vertex normals (default)
    FITTED_NORMALS = 1 // normals of the local polynomial fit
  };

  ///@{
  /** Which normals the rays are reflected about (default MESH_NORMALS); see the class text. */
  vtkSetClampMacro(NormalSource, int, MESH_NORMALS, FITTED_NORMALS);
  vtkGetMacro(NormalSource, int);
  void SetNormalSourceToMeshNormals() { this->SetNormalSource(MESH_NORMALS); }
  void SetNormalSourceToFittedNormals() { this->SetNormalSource(FITTED_NORMALS); }
  ///@}

  ///@{
  /**
   * Total order of the fitted polynomial with FITTED_NORMALS, 1 to 6 (default 2). Only the
   * fit's slope at the vertex is used. The normal of an order M fit is exact on polynomials of
   * order M and accurate to O(h^M) on smooth surfaces (h the edge length). On a symmetric
   * neighbourhood the slope of order 2 is that of the plane fit, whose low noise it shares. Order 3
   * (vtkPolynomialSmoothingFilter's default) is more accurate on clean surfaces, but its cubic
   * terms trade off against the slope: on noisy data its normals are several times noisier at the
   * same FitWidth, so raise FitWidth with it.
   */
  vtkSetClampMacro(FitOrder, int, 1, 6);
  vtkGetMacro(FitOrder, int);
  ///@}

  ///@{
  /**
   * Neighbourhood width in rings with FITTED_NORMALS, 1 to 32 (default 2). Wider is smoother
   * on noisy data and blurs features over more vertices.
   */
  vtkSetClampMacro(FitWidth, int, 1, 32);
  vtkGetMacro(FitWidth, int);
  ///@}

  ///@{
  /**
   * Erosion threshold in degrees with FITTED_NORMALS, 0 to 180 (default 180: no erosion). A
   * neighbour whose vertex normal deviates from the median normal by more than this angle is
   * left out of the fit, so the fit does not reach across a character line; see
   * vtkPolynomialSmoothingFilter::SetErosionAngle. Noise makes vertex normals deviate too.
   */
  vtkPolySmoothSetClampMacro(FitErosionAngle, double, 0.0, 180.0);
  vtkGetMacro(FitErosionAngle, double);
  ///@}

  ///@{
  /** Add the "ReflectedDirection" point array (default off). */
  vtkSetMacro(GenerateReflectedDirection, vtkTypeBool);
  vtkGetMacro(GenerateReflectedDirection, vtkTypeBool);
  vtkBooleanMacro(GenerateReflectedDirection, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Figures of the last execution: points without a value, and vertices whose polynomial fit
   * was refused at every order (FITTED_NORMALS) and which used their vertex normal instead.
   */
  vtkGetMacro(NumberOfUndefinedPoints, vtkIdType);
  vtkGetMacro(NumberOfUnfittedPoints, vtkIdType);
  /// Input cells dropped as invalid (distributed: those of this rank's piece).
  vtkGetMacro(NumberOfInvalidCells, vtkIdType);
  ///@}

protected:
  vtkReflectionLinesFilter();
  ~vtkReflectionLinesFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ViewMode = VIEW_DIRECTION;
  double ViewDirection[3] = { 0.0, 0.0, -1.0 };
  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double LightDirection[3] = { 1.0, 0.0, 0.0 };
  int StripeCount = 36;
  int NormalSource = MESH_NORMALS;
  int FitOrder = 2;
  int FitWidth = 2;
  double FitErosionAngle = 180.0;
  vtkTypeBool GenerateReflectedDirection = false;

  vtkIdType NumberOfUndefinedPoints = 0;
  vtkIdType NumberOfUnfittedPoints = 0;
  vtkIdType NumberOfInvalidCells = 0;

private:
  vtkReflectionLinesFilter(const vtkReflectionLinesFilter&) = delete;
  void operator=(const vtkReflectionLinesFilter&) = delete;
};

#endif
