/**
 * @class   vtkSyntheticPanelSource
 * @brief   generate a synthetic automobile body panel: two smooth polynomial patches meeting
 *          along a sharp character line, regularly triangulated, optionally noisy
 *
 * vtkSyntheticPanelSource makes a test surface with a known answer for the smoothing and
 * curvature filters of PolySmooth, in the spirit of the synthetic examples of
 *
 *   "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting
 *   and Neighborhood Erosion", ASME J. Computing and Information Science in Engineering
 *   (2004), DOI 10.1115/1.1737381:
 *
 * a gently curved panel made of polynomial surfaces joined along a character line, sampled
 * like a laser scan, with Gaussian noise along the normals.
 *
 * Grid. The panel is the graph z(x, y) over [0, W] x [0, H], (W, H) = Size (default 400 x 300,
 * think millimetres). With (nx, ny) = Resolution vertices along x and y, point i + nx j lies
 * above (x_i, y_j) = (i W / (nx - 1), j H / (ny - 1)). Each grid square is cut into two
 * triangles along alternating diagonals: with a = i + nx j, b = a + 1, c = a + nx + 1,
 * d = a + nx, square (i, j) gives (a, b, c), (a, c, d) when i + j is even and (a, b, d),
 * (b, c, d) when it is odd; faces are listed square by square, row by row, and are oriented
 * counter-clockwise seen from +z. There are nx ny points and 2 (nx - 1)(ny - 1) triangles.
 *
 * Character line. A straight line through c = (W/2, 0.55 H) slanted by phi = 6 degrees to the
 * x axis, so that it crosses the grid rows instead of running along mesh edges (the
 * triangulation itself stays regular). With tau = (cos phi, sin phi), nu = (-sin phi, cos phi)
 * and the length scale L = (W + H) / 2, the rotated, scaled coordinates are
 *
 *   s = (p - c) . tau / L     (along the line)
 *   t = (p - c) . nu  / L     (across it, t > 0 above the line)         for p = (x, y).
 *
 * Patches. z = L F(s, t) with the upper patch F+ where t >= 0 and the lower patch F- where
 * t < 0:
 *
 *   F+(s, t) = a s - k t + t^2 (p0 + p1 s + p2 s^2) + q+ t^3
 *   F-(s, t) = a s + k t + t^2 (p0 + p1 s + p2 s^2) + q- t^3
 *
 *   a = 0.04, p0 = -0.25, p1 = 0.06, p2 = 0.2, q+ = 0.2, q- = -0.12,
 *   k = sqrt(1 + a^2) tan(theta / 2),   theta = CharacterLineAngle.
 *
 * Both are quartic polynomials in (x, y) (the change of coordinates is affine). They agree on
 * the line t = 0, where z = L a s: a straight 3D line rising gently along the panel. Across it
 * the panel bulges outward (p0 < 0), more in the middle than at the ends (p2 > 0), and the two
 * sides differ in their third-order terms. On the line the slopes are dF/ds = a on both sides
 * and dF/dt = -k above, +k below, so the upward normals are proportional to (-a, k, 1) and
 * (-a, -k, 1) in the (tau, nu, z) frame: the angle between them is exactly theta all along the
 * line. theta is the dihedral (bend) angle of the character line: 0 would be a tangent-
 * continuous join (the curvature still jumps), 20 degrees (default) folds the panel along a
 * ridge whose interior angle is 180 - theta.
 *
 * Noise. When NoiseLevel > 0 every point moves along the unit upward normal of its own patch
 * (F+ for t >= 0) at its clean position by sigma g_p, with sigma = NoiseLevel times the mean
 * edge length of the clean mesh and g_p a standard normal number. g_p comes from the splitmix64
 * stream seeded with Seed: with z_m the m-th output (m = 1, 2, ...; state += 0x9E3779B97F4A7C15,
 * then the usual two xor-shift-multiply rounds), u_m = ((z_m >> 11) + 0.5) / 2^53, and
 * g_p = sqrt(-2 ln u_{2p+1}) cos(2 pi u_{2p+2}) (Box-Muller, cosine branch only). The stream is
 * read at random positions, so results do not depend on the number of threads, and the same
 * on every platform up to the last bits of the math library's log and cos. Clean and noisy
 * panels have the same connectivity; only the points differ.
 *
 * Output: triangles with points in the precision chosen by OutputPointsPrecision (default
 * double), and
 *  - point array "DistanceToCharacterLine": the signed distance L t, in the units of Size, from
 *    the vertex's grid position (x_i, y_j) to the character line, measured in the xy plane,
 *    positive on the upper patch; the same for clean and noisy panels (noise does not move it);
 *  - field data "MeanEdgeLength": mean length of the distinct edges of the clean panel (the
 *    unit of NoiseLevel), about 1.80 for the defaults.
 * The source is not piece-aware: the whole panel is generated for piece 0.
 *
 * @sa vtkPolynomialSmoothingFilter vtkPlaneSource
 */
#ifndef vtkSyntheticPanelSource_h
#define vtkSyntheticPanelSource_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolySmoothSetGet.h"       // for vtkPolySmoothSetClampMacro
#include "vtkPolyDataAlgorithm.h"

class POLYSMOOTHFILTERS_EXPORT vtkSyntheticPanelSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSyntheticPanelSource* New();
  vtkTypeMacro(vtkSyntheticPanelSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of vertices along x and along y, each clamped to 2 .. 65536 (default 258 x 194:
   * 50052 points, nearly square grid cells of about 1.56 x 1.56 for the default Size).
   */
  void SetResolution(int nx, int ny);
  void SetResolution(const int resolution[2]) { this->SetResolution(resolution[0], resolution[1]); }
  vtkGetVector2Macro(Resolution, int);
  ///@}

  ///@{
  /**
   * Extent W x H of the panel along x and y, in model units (think millimetres; default
   * 400 x 300). Both must be positive and finite, otherwise the output is empty. The whole
   * shape scales with the size: z, and so MeanEdgeLength, scale with L = (W + H) / 2.
   */
  vtkSetVector2Macro(Size, double);
  vtkGetVector2Macro(Size, double);
  ///@}

  ///@{
  /**
   * Dihedral angle of the character line in degrees, 0 to 90 (default 20): the angle between
   * the normals of the two patches across the line.
   */
  vtkPolySmoothSetClampMacro(CharacterLineAngle, double, 0.0, 90.0);
  vtkGetMacro(CharacterLineAngle, double);
  ///@}

  ///@{
  /**
   * Standard deviation of the Gaussian noise along the clean normals, in units of the clean
   * panel's mean edge length, 0 to 1 (default 0: a clean panel).
   */
  vtkPolySmoothSetClampMacro(NoiseLevel, double, 0.0, 1.0);
  vtkGetMacro(NoiseLevel, double);
  ///@}

  ///@{
  /**
   * Seed of the noise, 0 to VTK_INT_MAX (default 1). The same seed gives the same panel.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Precision of the output points and of "DistanceToCharacterLine":
   * vtkAlgorithm::SINGLE_PRECISION or DOUBLE_PRECISION (default). Computation is in double
   * precision always; MeanEdgeLength is that of the double-precision clean points.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

protected:
  vtkSyntheticPanelSource();
  ~vtkSyntheticPanelSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution[2] = { 258, 194 };
  double Size[2] = { 400.0, 300.0 };
  double CharacterLineAngle = 20.0;
  double NoiseLevel = 0.0;
  int Seed = 1;
  int OutputPointsPrecision = DOUBLE_PRECISION;

private:
  vtkSyntheticPanelSource(const vtkSyntheticPanelSource&) = delete;
  void operator=(const vtkSyntheticPanelSource&) = delete;
};

#endif
