/**
 * @file   vtkPolySmoothAuto.h
 * @brief  The Auto preset of vtkPolynomialSmoothingFilter (private): every setting chosen from
 *         the input.
 *
 * The recipe stays the paper's: each vertex moves along a normal onto a bivariate polynomial
 * least-squares fitted in a local frame to its eroded l-ring neighbourhood. What Auto changes:
 *  - the fit is to the input's positions, not to the previous iteration's. Iterating a fit to its
 *    own output repeats the smoothing: k iterations of width w act like one fit of a much wider
 *    neighbourhood, so a curved surface keeps flattening wherever it is not a polynomial of the
 *    fit's order (the drift of a wide fit on the bunny). With the input as data, the iteration only
 *    refines the frames (normals) and the erosion, and converges to the projection of each vertex
 *    onto its local polynomial of the input;
 *  - frames and erosion come from bilaterally filtered face normals (as in the robust mode);
 *  - weights: a Gaussian of the tangential distance, so the fit is local without a hard edge;
 *  - boundary vertices are fitted too, and moved along the boundary's own smoothed curve.
 */
#ifndef vtkPolySmoothAuto_h
#define vtkPolySmoothAuto_h

#include "vtkPolySmoothRobust.h"
#include "vtkPolySmoothTopology.h"

#include <functional>
#include <vector>

namespace polysmooth
{

struct AutoSettings
{
  int Order = 2;
  int Width = 5;              // rings gathered
  double ErosionAngle = 45.0; // degrees, face-based, on the filtered face normals
  double WeightSigma = 1.5;   // Gaussian weight of the tangential distance, mean edge lengths
                              // (the first iteration's; then AutoKernelSigma())
  bool FitToInput = true;
  double Tangential = 0.3;    // tangential relaxation towards the 1-ring centroid, 0 to 1
  double MeanEdgeLength = 1.0;
  double MaximumMove = 2.0;   // mean edge lengths: a larger height is a bad fit
};

struct AutoOutcome
{
  double Residual = 0.0;
  int NumberOfPoints = 0;
  bool Fitted = false; // last: 16 bytes, not 24
};

class AutoVertexUpdater
{
public:
  void Initialize(vtkIdType numberOfPoints);

  /**
   * New position @p x of vertex @p i at @p current, fitted to @p data (the input's positions
   * or @p current), with frame axis @p normal and erosion by the face normals @p faceNormals.
   */
  AutoOutcome Update(const MeshTopology& topology, const double* current, const double* data,
    const double* faceNormals, const double* normal, vtkIdType i, const AutoSettings& settings,
    double x[3]);

private:
  void Gather(const MeshTopology& topology, const double* faceNormals, vtkIdType i,
    const double w[3], int rings, double cosine);

  std::vector<unsigned int> Stamp;
  unsigned int CurrentStamp = 0;
  std::vector<vtkIdType> Front;
  std::vector<vtkIdType> NextFront;
  std::vector<vtkIdType> Kept;
  std::vector<double> Local;
  std::vector<double> Weights;
};

/**
 * The residual of the smoothing at every point along the output's vertex normal,
 * (input - output) . n (NaN at unreferenced and non-finite points and undefined normals).
 */
void NormalResiduals(const MeshTopology& topology, const double* input, const double* output,
  std::vector<double>& residuals);

/**
 * Sums for the lag-one covariance of the residuals less @p mean over the points @p owned says
 * are counted: sum r_i^2, their number, sum over their neighbours j of r_i r_j, its number.
 * A denoising that removed the noise and nothing else leaves white residuals (correlation 0
 * between neighbours); one that also removed a crease or left noise in as features leaves
 * residuals correlated along them.
 */
void ResidualCovarianceSums(const MeshTopology& topology, const std::vector<double>& residuals,
  double mean, const std::function<bool(vtkIdType)>& owned, double sums[4]);

/// One Jacobi iteration of the Auto path.
class AutoIteration
{
public:
  void Initialize(const MeshTopology& topology);

  /// Filtered normals of @p current (RobustIteration::FilteredNormals); the degenerate faces.
  vtkIdType FilterNormals(
    const MeshTopology& topology, const double* current, const NormalFilterSettings& filter);

  /// FilterNormals(), then Move().
  vtkIdType Run(const MeshTopology& topology, const double* input, const double* current,
    double* next, const unsigned char* movable, const NormalFilterSettings& filter,
    const AutoSettings& settings, std::vector<AutoOutcome>& outcomes);

  /**
   * The iteration's moves from @p current into @p next with the normals of the last Run() (of
   * the same @p current): another setting tried on the same iteration.
   */
  void Move(const MeshTopology& topology, const double* input, const double* current,
    double* next, const unsigned char* movable, const AutoSettings& settings,
    std::vector<AutoOutcome>& outcomes);

  /// The vertex normals of the last FilterNormals() or Run().
  const std::vector<double>& GetVertexNormals() const { return this->Normals.GetVertexNormals(); }

private:
  RobustIteration Normals; // the filtered normals, as in the robust mode
  std::vector<double> Scratch;
};

/**
 * The smooth branch's Gaussian sigma after the first iteration, in mean edge lengths, for the
 * estimated noise level @p noiseLevel (mean edge lengths): 5.5 noise levels, at least 1.3 (a
 * Gaussian of that width weighs about 12 vertices, twice the 6 coefficients of an order-2 fit)
 * and at most 2.5 (two sigmas within the 5 rings gathered).
 */
double AutoKernelSigma(double noiseLevel);

/// The largest AutoKernelSigma, mean edge lengths.
constexpr double AutoKernelSigmaMaximum = 2.5;

/**
 * Auto's choice from the two branches' residual figures (lag-one covariances and energies):
 * the smooth branch is kept when its residual is both the whiter (covariance nearer 0) and the
 * smaller.
 */
bool AutoKeepsSmoothBranch(
  double smoothCovariance, double sharpCovariance, double smoothEnergy, double sharpEnergy);

/**
 * The share of the other branch mixed into the kept one: 1/4 when the smooth branch's residual
 * is the whiter but not the smaller (only the energy kept the sharp branch), 1/16 otherwise.
 */
double AutoOtherBranchWeight(
  double smoothCovariance, double sharpCovariance, double smoothEnergy, double sharpEnergy);

} // namespace polysmooth

#endif
