/**
 * @file   vtkPolySmoothLocalFit.h
 * @brief  Local polynomial fit at a mesh vertex, shared by the PolySmooth filters (private).
 *
 * The paper's section 5 in three pieces:
 *  - LocalFrame: w = the vertex's median normal, u = w x e / |w x e| for the incident edge e
 *    that is most nearly perpendicular to w (robust when an edge is near-parallel to w),
 *    v = w x u. Local coordinates are u_j = Q (x_j - x_i): translate, then rotate (eqs. 11-12).
 *  - FitPolynomial(): least squares fit of the complete bivariate polynomial of total order M,
 *    h(u, v) = sum_{p+q<=M} a_pq u^p v^q, through the normal equations, accumulated from the
 *    moments of order <= 2M (SIMD across the points, four at a time) and solved by an LDLT with
 *    diagonal pivoting on fixed-size matrices (one instantiation per order 1..6; the operations
 *    of Eigen's LDLT in Eigen's order, hence its results to the bit). The tangential
 *    coordinates are divided by the neighbourhood radius (the largest tangential distance) so
 *    that every order stays well conditioned; the heights are not scaled, so a00 is the height
 *    in world units. A fit is refused when there are fewer points than coefficients, when LDLT
 *    fails, or when its smallest pivot is below 1e-12 of its largest.
 *  - VertexFitter: the whole per-vertex recipe: l-ring neighbourhood, erosion of neighbours
 *    whose normal deviates from the median normal by more than the threshold angle (vertex i
 *    itself is never eroded and enters once), fit; when the fit is refused, grow by one ring and
 *    erode again; still refused, lower the order step by step down to 1 (the lower orders
 *    reuse the moments of the higher one). Neighbours whose normal faces away from the median
 *    normal (more than 90 degrees) cannot lie on a height field over the tangent plane and are
 *    always left out, even with erosion disabled: this is what keeps a neighbourhood that wraps
 *    around a small closed part from folding the fit.
 *
 * Coefficients are stored by total degree, then by falling power of u:
 * a00, a10, a01, a20, a11, a02, a30, a21, a12, a03, ... (CoefficientIndex()).
 */
#ifndef vtkPolySmoothLocalFit_h
#define vtkPolySmoothLocalFit_h

#include "vtkPolySmoothTopology.h"

#include <cstddef>
#include <vector>

namespace polysmooth
{

constexpr int MaximumOrder = 6;
constexpr int MaximumCoefficients = (MaximumOrder + 1) * (MaximumOrder + 2) / 2;

constexpr int NumberOfCoefficients(int order)
{
  return (order + 1) * (order + 2) / 2;
}

/// Index of the coefficient of u^p v^q.
constexpr int CoefficientIndex(int p, int q)
{
  return (p + q) * (p + q + 1) / 2 + q;
}

struct LocalFrame
{
  double Origin[3];
  double U[3];
  double V[3];
  double W[3];

  /// W = unit @p normal, U from @p edge (any vector not parallel to it). False if degenerate.
  bool Set(const double origin[3], const double normal[3], const double edge[3]);
  void ToLocal(const double x[3], double uvw[3]) const;
  void ToGlobal(const double uvw[3], double x[3]) const;
  /// A direction given in local (u, v, w) components, in world components.
  void DirectionToGlobal(const double d[3], double out[3]) const;
};

/**
 * The frame of vertex @p i: W = @p normal, U from the incident edge most nearly perpendicular to
 * it (robust when an edge is near-parallel to the normal), origin at the vertex. False when no
 * incident edge will do.
 */
bool SetFrameAtVertex(const MeshTopology& topology, const double* points, vtkIdType i,
  const double normal[3], LocalFrame& frame);

struct PolynomialFit
{
  int Order = 0;
  int NumberOfPoints = 0;
  double Radius = 1.0;      // tangential scale: the coefficients are in (u, v) / Radius
  double RMSResidual = 0.0; // sqrt(sum of squared height residuals / NumberOfPoints)
  double Coefficients[MaximumCoefficients] = {};

  /// h(0, 0): the height of the polynomial above the origin.
  double Height() const { return this->Coefficients[0]; }
  /// h(u, v) in local world units.
  double Evaluate(double u, double v) const;
  /// First and second partial derivatives at the origin, in local world units.
  void Derivatives(double& hu, double& hv, double& huu, double& huv, double& hvv) const;
};

/**
 * Fit the polynomial of total order @p order (1..6) to @p n points given in local coordinates
 * (3 doubles each). Returns false, leaving @p fit unchanged, when the fit is refused.
 */
bool FitPolynomial(int order, const double* uvw, int n, PolynomialFit& fit);

/**
 * Differential geometry of the fitted surface at (0, 0, h(0, 0)).
 * Signs: curvatures are positive where the surface bends away from the frame's w axis, so a
 * sphere whose normals point outwards has H = 1/R, as with vtkCurvatures.
 */
struct SurfaceDifferentials
{
  double Normal[3];     // unit normal of the fitted surface, on the side of W
  double Mean;          // (k1 + k2) / 2
  double Gauss;         // k1 k2
  double Maximum;       // k1 >= k2
  double Minimum;       // k2
  double MaximumDirection[3];
  double MinimumDirection[3];
};
void ComputeDifferentials(
  const PolynomialFit& fit, const LocalFrame& frame, SurfaceDifferentials& out);

struct FitSettings
{
  int Order = 3;
  int Width = 2;               // rings
  double ErosionAngle = 5.0;   // degrees; >= 180 keeps every neighbour
};

/**
 * The per-vertex recipe. One instance a thread: it keeps its scratch between calls.
 */
class VertexFitter
{
public:
  void Initialize(vtkIdType numberOfPoints);

  /// True when the last Fit() collected every point of the vertex's connected component.
  bool CoveredComponent() const { return this->Covered; }

  /**
   * Fit at vertex @p i from positions @p points, vertex normals (used for erosion) and median
   * normals (the frame). Returns false when no fit could be made at any order.
   */
  bool Fit(const MeshTopology& topology, const double* points, const double* vertexNormals,
    const double* medianNormals, vtkIdType i, const FitSettings& settings, LocalFrame& frame,
    PolynomialFit& fit);

  /**
   * Fit() at the vertices @p ids[0 .. n-1] (n <= 4): fitted[l] and covered[l] are what Fit()
   * and CoveredComponent() give for vertex ids[l], and fits[l] is Fit()'s fit to the last bit
   * when fitted[l]. At orders 3 and above the first solves of the four run side by side (their
   * chains of dependent operations overlap); a vertex whose first solve fails is fitted again
   * by Fit().
   */
  void FitFour(const MeshTopology& topology, const double* points, const double* vertexNormals,
    const double* medianNormals, const vtkIdType* ids, int n, const FitSettings& settings,
    PolynomialFit* fits, bool* fitted, bool* covered);

private:
  enum Start
  {
    Refused, // no median normal or no frame: no fit at any order
    TooFew,  // the first order cannot be tried on the first neighbourhood
    Ready    // the moments for the first order are in place
  };
  // Fit() up to its first solve; @p moments is a Moments (private to the implementation).
  int Begin(const MeshTopology& topology, const double* points, const double* vertexNormals,
    const double* medianNormals, vtkIdType i, const FitSettings& settings, LocalFrame& frame,
    double& cosine, void* moments);
  // Whether the kept points can be fitted at @p degree (enough of them, a usable radius), with
  // the Moments @p moments then serving that degree (computed unless they already do).
  bool PrepareMoments(int degree, void* moments) const;
  void AppendKept(const double* points, const double* vertexNormals, const LocalFrame& frame,
    std::size_t from, double cosine, bool erode);

  NeighborhoodCollector Collector;
  // The neighbours in local coordinates, one array a coordinate, in groups of four; the first
  // Count entries are used, eroded neighbours stored as (0, 0, 0). Kept: the points kept,
  // vertex i (not stored) included. Radius2: their largest u^2 + v^2.
  std::vector<double> U, V, H;
  int Count = 0;
  int Kept = 0;
  double Radius2 = 0.0;
  double ErosionAngle = -1.0; // the angle ErosionCosine was computed for
  double ErosionCosine = 1.0;
  bool Covered = false;
};

} // namespace polysmooth

#endif
