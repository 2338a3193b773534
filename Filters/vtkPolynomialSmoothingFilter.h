/**
 * @class   vtkPolynomialSmoothingFilter
 * @brief   remove scanner noise from a surface mesh, keeping sharp character lines and the
 *          size of the part
 *
 * vtkPolynomialSmoothingFilter smooths polygonal surfaces such as laser scans of body panels,
 * castings and blades. Each vertex moves along its median normal onto a bivariate polynomial
 * least-squares fitted in a local frame to its l-ring neighbourhood, after eroding the
 * neighbours whose normals deviate from the median normal by more than an angle ("Smoothing of
 * Noisy Laser Scanner Generated Meshes Using Polynomial Fitting and Neighborhood Erosion", ASME
 * J. Computing and Information Science in Engineering, 2004, DOI 10.1115/1.1737381). A
 * polynomial surface of the fitted order is left in place, so the mesh neither shrinks nor
 * drifts, and erosion keeps the fits from smoothing over creases.
 *
 * The preset chooses the method:
 *  - SetPresetToAuto(): every setting chosen from the input (the default of the polysmooth
 *    command and of the ParaView filter; the best results on the project's benchmark). It runs a
 *    smooth branch (Gaussian-weighted fits to the input's positions) and a sharp branch (the
 *    Robust preset), keeps the one whose residual looks more like pure noise and mixes in some
 *    of the other. Adjust it with SetAutoStrength() (more or less smoothing, 1 by default) and
 *    SetAutoBoundarySmoothing(); GetAutoChoices() says what it chose. The fit, iteration and
 *    robust settings are not used under Auto: a run with one of them changed warns and names it.
 *  - SetPresetToPaper(): the paper's method and settings, the class's default: order 3, erosion
 *    angle 5 degrees, 10 iterations with the width stepping from 6 rings down to 2.
 *  - SetPresetToRobust(): for strong noise on sharp parts: filtered normals, face-based
 *    connected erosion, a multi-surface update at creases, a final alignment and the volume
 *    restored (order 2, 20 iterations, widths 6 to 3).
 * Under Paper and Robust every setting but the Auto ones is used; Auto's are ignored there, with
 * a warning. GetPresetsUsingSetting() tells which presets use a setting.
 *
 * Input: vtkPolyData with polygons and/or triangle strips; verts and lines pass through. Cells
 * with point ids out of range and polygons of fewer than 3 points are dropped with a warning,
 * and so are point and cell arrays whose length does not match the points or cells. Boundary
 * vertices stay fixed unless BoundarySmoothing (Auto: AutoBoundarySmoothing) is on; points used
 * by no face and points with NaN or Inf coordinates are never moved. The input is never
 * modified.
 *
 * Output port 0: the input with moved points, point and cell normals recomputed under the
 * input's names, and the point arrays "Displacement" (output minus input), "FitResidual" (RMS
 * residual of the last fit, a local noise estimate) and "NeighborhoodSize" (points of the last
 * fit). Field data: "NumberOfUnmovedVertices", "MeanEdgeLength", "NumberOfInvalidCells", and
 * under Auto "AutoChoices" (one line), "EstimatedNoiseLevel", "AutoBranch", "AutoKernelWidth",
 * "AutoWidths", "AutoStrength", "AutoOtherBranchWeight", "ResidualCovariance" and
 * "ResidualEnergy". Output port 1: a vtkTable with one row per iteration run ("Iteration",
 * "Width", "MeanDisplacement", "MaxDisplacement", "MeanMove", "MaxMove", "UnmovedVertices").
 *
 * Threads: the vertex loop runs with vtkSMPTools, and the result does not depend on the number of
 * threads. Distributed (pvbatch, pvserver under MPI), each rank smooths the points it owns and the
 * result equals the serial one; every rank must execute the filter.
 *
 * Example (Python):
 * @code{.py}
 * smooth = polysmooth.vtkPolynomialSmoothingFilter()
 * smooth.SetInputConnection(reader.GetOutputPort())
 * smooth.SetPresetToAuto()
 * smooth.Update()
 * print(smooth.GetAutoChoices())
 * @endcode
 *
 * @sa vtkWindowedSincPolyDataFilter vtkSmoothPolyDataFilter vtkMeshCurvatures
 */
#ifndef vtkPolynomialSmoothingFilter_h
#define vtkPolynomialSmoothingFilter_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolySmoothSetGet.h"       // for vtkPolySmoothSetClampMacro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the sharp branch

#include <string> // for GetIgnoredSettings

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
   * clamped. Paper and Robust differ in ten settings: order 3 / 2, 10 / 20 iterations, EndWidth
   * 2 / 3, AlignmentPasses 0 / 10, AlignAlongMedianNormal on / off, and NormalFiltering,
   * FaceBasedErosion, ConnectedErosion, MultiSurfaceUpdate and PreserveVolume off / on; under
   * Auto they keep the paper's values and are not used. Changing the preset moves each of the
   * ten that still holds the old preset's value to the new one's and leaves the others alone, so
   * the order in which the preset and the settings are set does not matter.
   */
  void SetPreset(int preset);
  vtkGetMacro(Preset, int);
  /// The paper's method and settings (the constructor's): every setting below is used.
  void SetPresetToPaper() { this->SetPreset(PAPER); }
  /// For strong noise on sharp parts: normal filtering, crease handling, alignment, volume.
  void SetPresetToRobust() { this->SetPreset(ROBUST); }
  /**
   * Every setting chosen from the input (the default of the polysmooth command and of the
   * ParaView filter). Adjust it with AutoStrength and AutoBoundarySmoothing; the fit, iteration
   * and robust settings are not used under it, and a run with one of them changed warns.
   */
  void SetPresetToAuto() { this->SetPreset(AUTO); }
  ///@}

  ///@{
  /**
   * Auto only: how much to smooth, relative to what Auto estimates from the noise, 0.25 to 2
   * (default 1). It scales the smooth branch's kernel width (with the rings gathered, above 1)
   * and the sharp branch's first normal filtering passes: 0.5 keeps more detail and more noise,
   * 2 smooths about twice as wide. 1 is Auto as it chooses.
   */
  vtkPolySmoothSetClampMacro(AutoStrength, double, 0.25, 2.0);
  vtkGetMacro(AutoStrength, double);
  ///@}

  ///@{
  /**
   * Auto only: smooth the border along itself (default on); off keeps the boundary vertices
   * (and those on non-manifold edges) where they are. Paper and Robust use BoundarySmoothing.
   */
  vtkSetMacro(AutoBoundarySmoothing, vtkTypeBool);
  vtkGetMacro(AutoBoundarySmoothing, vtkTypeBool);
  vtkBooleanMacro(AutoBoundarySmoothing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Auto only: after a run, write a one-line summary of its choices (GetAutoChoices()) to
   * vtkOutputWindow as text (default off; on in the ParaView filter, where it appears in the
   * Output Messages).
   */
  vtkSetMacro(ReportAutoChoices, vtkTypeBool);
  vtkGetMacro(ReportAutoChoices, vtkTypeBool);
  vtkBooleanMacro(ReportAutoChoices, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Warn when a run has settings the preset does not use (GetIgnoredSettings(); default on); off
   * for a caller that reports them itself or refuses them (as the polysmooth command does).
   */
  vtkSetMacro(WarnIgnoredSettings, vtkTypeBool);
  vtkGetMacro(WarnIgnoredSettings, vtkTypeBool);
  vtkBooleanMacro(WarnIgnoredSettings, vtkTypeBool);
  ///@}

  /**
   * The presets that use the setting named @p name (as its setter, without "Set": "ErosionAngle",
   * "AutoStrength"), as a mask of 1 << PAPER, 1 << ROBUST and 1 << AUTO; 0 for a name that is not
   * a setting. Paper and Robust use every setting but the Auto ones; Auto uses its own and the
   * output settings.
   */
  static int GetPresetsUsingSetting(const char* name);

  /**
   * The settings that the current preset does not use and that hold a value other than their
   * default (AutoStrength 1, AutoBoundarySmoothing on, and the paper's value of every other):
   * their names, separated by ", "; empty when there is none. A run with any warns once and
   * names them.
   */
  std::string GetIgnoredSettings() const;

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
   * Multi-surface update at creases and corners (default off): where the faces around a vertex
   * fall into two or three clusters of normals more than ClusterAngle apart (degrees, 1 to 90,
   * default 60; each further cluster of at least MinimumClusterFaces faces, 1 to 100, default
   * 2), one polynomial is fitted per cluster and the vertex moves to the intersection of their
   * tangent planes, unless that is more than MaximumSurfaceMove mean edge lengths away (0 to
   * 100, default 2).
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
   * erosion angle is doubled, up to MaximumErosionAngle degrees (0 to 180, default 20; at or
   * below ErosionAngle: no widening), before the neighbourhood grows or the order is lowered.
   */
  vtkPolySmoothSetClampMacro(MaximumErosionAngle, double, 0.0, 180.0);
  vtkGetMacro(MaximumErosionAngle, double);
  vtkSetClampMacro(MinimumPointsPerCoefficient, int, 1, 100);
  vtkGetMacro(MinimumPointsPerCoefficient, int);
  ///@}

  ///@{
  /**
   * Final alignment (robust path): after the last iteration, AlignmentPasses passes (0 to 1000,
   * default 0; 10 in the Robust preset) turn every face towards its filtered normal (filtered
   * with range sigma AlignmentRangeSigma, 0.01 to 2, default 0.3), which calms sliver triangles.
   * With AlignAlongMedianNormal (default on, off in the Robust preset) vertices move along their
   * median normal only. The passes are not rows of the convergence table.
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
   * Restore the enclosed volume of a closed input (default off; on in the Robust preset): at the
   * end the surface is offset along its vertex normals until it encloses the input's volume
   * (the vertices of sliver faces stay). Ignored when the surface is not closed.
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
   * figures of its residual (input - output along the output's normals, square mean edge
   * lengths): its lag-one covariance between neighbouring vertices (0 for pure noise) and its
   * energy. Auto keeps the smooth branch when its residual is both the whiter and the smaller.
   * GetResidualCovariance() and GetResidualEnergy() are those of the output, for every preset.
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
  /**
   * One line that says what Auto chose in the last execution: the noise level, the branch kept
   * and the share of the other mixed in, the kernel, the iterations and their widths, the
   * strength and the border (empty before a run and for the other presets). Also the output's
   * field data "AutoChoices".
   */
  std::string GetAutoChoices() const { return this->AutoChoices; }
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
  double AutoStrength = 1.0;
  vtkTypeBool AutoBoundarySmoothing = true;
  vtkTypeBool ReportAutoChoices = false;
  vtkTypeBool WarnIgnoredSettings = true;
  std::string AutoChoices;

private:
  vtkSmartPointer<vtkPolynomialSmoothingFilter> RunSharpBranch(vtkPolyData* input, bool wideScale);
  // Set on the nested filter that runs Auto's sharp branch: a vertex that cannot be fitted at
  // any order is fitted once more without erosion.
  bool SharpBranchOfAuto = false;
  // Set on that nested filter when the smooth branch kept the narrow kernel: its residual at
  // scales wider than the fits is carried in the output, for Auto to add after the choice.
  bool SharpBranchWideScale = false;
  // Set on that nested filter: the outer filter's AutoStrength, for its wide-scale residual.
  double SharpBranchStrength = 1.0;

  vtkPolynomialSmoothingFilter(const vtkPolynomialSmoothingFilter&) = delete;
  void operator=(const vtkPolynomialSmoothingFilter&) = delete;
};

#endif
