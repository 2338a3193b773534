/**
 * @class   vtkVertexDisplacementFilter
 * @brief   measure how far each vertex of a deformed surface lies from a reference surface,
 *          with summary statistics and the change of enclosed volume
 *
 * vtkVertexDisplacementFilter compares two surfaces, typically a raw scan (the reference) and
 * the same scan after smoothing (the deformed mesh), to judge what a smoothing filter such as
 * vtkPolynomialSmoothingFilter did: how much it moved the vertices, whether it moved them
 * inwards (shrinkage) or outwards, and how much volume the part gained or lost. These are the
 * measures by which the paper implemented in this module is judged:
 *
 *   "Smoothing of Noisy Laser Scanner Generated Meshes Using Polynomial Fitting
 *   and Neighborhood Erosion", ASME J. Computing and Information Science in Engineering
 *   (2004), DOI 10.1115/1.1737381.
 *
 * Inputs (both vtkPolyData):
 *  - port 0, the REFERENCE: SetInputConnection(0, ...) or SetReferenceConnection(),
 *    SetReferenceData();
 *  - port 1, the DEFORMED mesh: SetInputConnection(1, ...) or SetDeformedConnection(),
 *    SetDeformedData().
 * Neither input is modified. Invalid cells of either (a point id out of range or negative;
 * polygons and strips of fewer than 3 points) are dropped before anything else, with one
 * warning per input that counts and names them (GetNumberOfInvalidCells()): the output has the
 * deformed mesh's valid cells only, and the reference's take no part.
 *
 * Output: a copy of the DEFORMED mesh (its points, valid cells, point, cell and field data), with
 * the point arrays and field data below added; arrays of the same names already present in the
 * deformed mesh are replaced, and the signed array of the other mode is removed (it would be
 * stale). The signed array ("NormalDisplacement" or "SignedDistance") is the active scalars.
 *
 * Mode SAME_TOPOLOGY (default): point i of the deformed mesh is the displaced point i of the
 * reference, as with a smoothing filter's input and output. Both inputs need the same number
 * of points; otherwise the filter reports an error naming both counts and the output is empty.
 * Point arrays (double):
 *  - "Displacement" (3 components): deformed minus reference position, d_i = x'_i - x_i;
 *  - "DisplacementMagnitude": |d_i|;
 *  - "NormalDisplacement": d_i . n_i, the signed component along the reference vertex normal
 *    n_i, the angle-weighted mean of the incident reference face normals (paper eq. 8).
 *    Positive means moved along the normal: outwards on an outward-oriented closed surface.
 * The cells of the deformed mesh are not compared with those of the reference; differing cell
 * counts are reported with a warning.
 *
 * Mode CLOSEST_POINT: the meshes may have different points and cells (a remeshed or decimated
 * result). For each deformed vertex x the closest point c of the reference surface (its
 * polygons and triangle strips) is found with a vtkStaticCellLocator. Point arrays (double):
 *  - "SignedDistance": |x - c| with the sign of (x - c) . N, positive on the side the
 *    reference normals point to (outside of an outward-oriented closed surface);
 *  - "Displacement" (3 components): x - c, from the closest point to the deformed vertex;
 *  - "DisplacementMagnitude": |x - c|.
 * N is the angle-weighted pseudonormal at c (Baerentzen and Aanaes, IEEE TVCG 11(3), 2005):
 * the face normal when c lies inside a face, the sum of the normals of the faces sharing the
 * edge when c lies on an edge, the angle-weighted vertex normal when c is a vertex; c counts as
 * lying on an edge or at a vertex within 1e-9 times the face's longest edge. This sign is
 * exact for a closed, consistently oriented manifold, where an interpolated or a single face
 * normal can be wrong next to sharp edges and corners. Where N is undefined (degenerate
 * faces), the sign is positive. Reference faces using a non-finite point are left out of the
 * search, with a warning.
 *
 * Field data (one double each), in both modes; the statistics are over the
 * DisplacementMagnitude of the measured points, which is |d_i| in SAME_TOPOLOGY and
 * |SignedDistance| in CLOSEST_POINT:
 *  - "MeanDisplacement": mean of the magnitudes;
 *  - "RMSDisplacement": square root of the mean of their squares;
 *  - "MaxDisplacement": their maximum;
 *  - "P95Displacement": their 95th percentile by nearest rank, the k-th smallest of the n
 *    magnitudes with k = ceil(0.95 n);
 *  - "VolumeChangePercent": 100 (|V'| - |V|) / |V| with V and V' the signed volumes enclosed
 *    by the reference and the deformed surface (divergence theorem over their faces, polygons
 *    fanned from their first vertex; negative for an inward-facing surface, hence the
 *    magnitudes). Only when it is defined: both surfaces closed (at least one face, no
 *    boundary edge, no non-manifold edge, no face left out for a non-finite point) and V != 0.
 *    Otherwise the array is absent and GetVolumeChangePercent() returns NaN. Each surface must
 *    be consistently oriented; this is not checked.
 * The statistics are NaN when no point could be measured.
 *
 * Measured points: every deformed point with finite coordinates whose reference point (in
 * SAME_TOPOLOGY) is finite too, or (in CLOSEST_POINT) for which a closest point was found,
 * including points used by no cell. Elsewhere the arrays hold NaN, reported with a warning.
 * "NormalDisplacement" is NaN also where the reference vertex has no normal (used by no
 * non-degenerate face).
 *
 * Errors (vtkErrorMacro; the output is empty and every figure is NaN): a missing input, a
 * point-count mismatch in SAME_TOPOLOGY, a reference without any usable polygon in
 * CLOSEST_POINT. An empty deformed mesh gives an empty output and a warning.
 *
 * The per-point loops run with vtkSMPTools; the sums are taken in point order afterwards, so
 * every array and figure is the same whatever the number of threads.
 *
 * Distributed (pvbatch, pvserver under MPI): both inputs must be pieces of the same partition
 * with the same global point ids and ghost levels, such as a smoothing filter's input and
 * output. The filter asks upstream for 1 ghost level (2 in CLOSEST_POINT, whose search stays in
 * the local reference piece), renumbers both pieces by global ids (see
 * vtkPolynomialSmoothingFilter), and the statistics, NumberOfMeasuredPoints and the volumes are
 * global figures over the owned points and faces of all ranks, the same on every rank; a rank
 * with an empty piece takes part and gets them too. An input error on any rank leaves every
 * rank's output empty.
 *
 * @sa vtkPolynomialSmoothingFilter vtkDistancePolyDataFilter vtkMeshQuality
 */
#ifndef vtkVertexDisplacementFilter_h
#define vtkVertexDisplacementFilter_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPolyData;

class POLYSMOOTHFILTERS_EXPORT vtkVertexDisplacementFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkVertexDisplacementFilter* New();
  vtkTypeMacro(vtkVertexDisplacementFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The reference surface (input port 0), e.g. the raw scan. Same as SetInputConnection(0, ...)
   * and SetInputData(0, ...).
   */
  void SetReferenceConnection(vtkAlgorithmOutput* output);
  void SetReferenceData(vtkDataObject* data);
  ///@}

  ///@{
  /**
   * The deformed surface (input port 1), e.g. the smoothed mesh; the output is a copy of it.
   * Same as SetInputConnection(1, ...) and SetInputData(1, ...).
   */
  void SetDeformedConnection(vtkAlgorithmOutput* output);
  void SetDeformedData(vtkDataObject* data);
  ///@}

  enum Modes
  {
    SAME_TOPOLOGY = 0, // point i of the deformed mesh is point i of the reference, moved
    CLOSEST_POINT = 1  // deformed vertices against the closest point of the reference surface
  };

  ///@{
  /**
   * How deformed vertices are paired with the reference (default SAME_TOPOLOGY). Use
   * CLOSEST_POINT when the meshes do not share their points (remeshed, decimated, other scan).
   */
  vtkSetClampMacro(Mode, int, SAME_TOPOLOGY, CLOSEST_POINT);
  vtkGetMacro(Mode, int);
  void SetModeToSameTopology() { this->SetMode(SAME_TOPOLOGY); }
  void SetModeToClosestPoint() { this->SetMode(CLOSEST_POINT); }
  const char* GetModeAsString() const;
  ///@}

  ///@{
  /**
   * Figures of the last execution, in the units of the input coordinates (the volumes in
   * their cube, the change in percent). NaN when undefined or after an error; see the class
   * comment for the rules. ReferenceVolume and DeformedVolume are the signed volumes, each
   * defined when its surface is closed: negative for an inward-facing surface.
   */
  vtkGetMacro(MeanDisplacement, double);
  vtkGetMacro(RMSDisplacement, double);
  vtkGetMacro(MaxDisplacement, double);
  vtkGetMacro(P95Displacement, double);
  vtkGetMacro(VolumeChangePercent, double);
  vtkGetMacro(ReferenceVolume, double);
  vtkGetMacro(DeformedVolume, double);
  /// Number of points the statistics are over (0 after an error).
  vtkGetMacro(NumberOfMeasuredPoints, vtkIdType);
  /// Cells dropped as invalid, reference and deformed mesh together (distributed: this rank's).
  vtkGetMacro(NumberOfInvalidCells, vtkIdType);
  ///@}

protected:
  vtkVertexDisplacementFilter();
  ~vtkVertexDisplacementFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = SAME_TOPOLOGY;

  double MeanDisplacement;
  double RMSDisplacement;
  double MaxDisplacement;
  double P95Displacement;
  double VolumeChangePercent;
  double ReferenceVolume;
  double DeformedVolume;
  vtkIdType NumberOfMeasuredPoints = 0;
  vtkIdType NumberOfInvalidCells = 0;

private:
  vtkVertexDisplacementFilter(const vtkVertexDisplacementFilter&) = delete;
  void operator=(const vtkVertexDisplacementFilter&) = delete;

  void ResetFigures();
  bool CheckInputs(vtkPolyData* reference, vtkPolyData* deformed);
};

#endif
