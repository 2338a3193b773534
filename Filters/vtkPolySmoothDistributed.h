/**
 * @file   vtkPolySmoothDistributed.h
 * @brief  Distributed (MPI) execution of the PolySmooth filters (private, not installed).
 *
 * Under pvbatch or pvserver every rank holds one piece of the surface. A PolySmooth filter that
 * reads neighbourhoods gives the serial answer on such a piece when
 *  1. the piece carries enough layers of ghost cells around the points the rank owns, so that
 *     every l-ring neighbourhood and every vertex normal the filter reads at an owned vertex is
 *     the serial one. The filters ask for them in RequestUpdateExtent (RequestGhostLevels()):
 *     a ghost-aware source or vtkGhostCellsGenerator upstream provides them;
 *  2. each point is owned by exactly one rank: points flagged vtkDataSetAttributes::DUPLICATEPOINT
 *     in the "vtkGhostType" point array are ghosts, every other point is owned (this is what
 *     vtkGhostCellsGenerator and vtkGenerateGlobalIds produce). Ghost points are read as
 *     neighbours but never moved or counted: only owned points enter the global figures;
 *  3. when the filter iterates, ghost points take, after every iteration, the positions their
 *     owning rank computed: UpdateGhosts() copies any per-point values from owner to ghosts.
 *
 * Design of the exchange (DistributedMesh::Initialize(), collective): points are matched across
 * ranks by their global point ids (the active GlobalIds point array). Every rank lists the
 * global ids of its ghost points; the lists are all-gathered once, and each rank picks out the
 * ghost ids of other ranks that it owns. An all-reduced P x P matrix of those counts tells every
 * rank what it will send and receive; the positions of the requested ids (indices into the
 * requester's ghost list) are sent once to the requesters. From then on an update is one message
 * each way between ranks sharing ghosts, values only, in a fixed order (pairs in increasing
 * rank order, the lower rank sending first) that cannot deadlock with blocking sends. The
 * set-up costs memory for the ghost ids of all ranks (a thin shell per piece); an update costs
 * only the ghost values. Every ghost id must be owned by exactly one rank: if not, or if a
 * rank with ghosts has no global point ids, every rank reports it and the filter works on each
 * piece alone (IsParallel() false, figures local).
 *
 * Canonical numbering: the result of the serial filter depends, at a few ill-conditioned fits
 * (a pivot or erosion decision at its threshold), on the order of points and faces, which
 * propagates over the iterations (a random renumbering of the bundled panel moves some 20 of its
 * 50k vertices by up to 0.06 edges after 3 iterations). So on several processes the piece is
 * renumbered before anything is computed: points by increasing global id, cells (within verts,
 * lines, polygons, strips) by increasing global cell id, or by their sorted point global ids when
 * there are no global cell ids. Every l-ring, every sum over incident faces and every tie-break
 * then runs in global-id order whatever the partition, and the output piece lists its points
 * and cells in that order (its arrays follow). Points sharing a global id are merged into one
 * (the owned copy is kept), and cells sharing a global cell id likewise: ghost layers reaching
 * a piece from two sides can bring the same point twice (vtkGhostCellsGenerator of VTK 9.2 does
 * so where three pieces meet), which would otherwise cut the surface open there. With global
 * ids numbered as the serial mesh (vtkGenerateGlobalIds on the whole mesh, or ids carried from
 * the reader) the distributed result is the serial one, to the last bit in practice; with other
 * ids it is the serial result of the mesh renumbered by those ids, independent of the number of
 * ranks and of the partition.
 *
 * Reductions (Sum(), Max(), Everywhere()) are collective; double sums are reduced to rank 0 and
 * broadcast, so every rank holds bitwise the same figures (convergence tables, statistics).
 * With one process, without a controller, or after a failed set-up, every call is local and
 * returns its argument unchanged: the serial results do not change at all.
 *
 * Pipelines (see README): D3 (vtkPDistributedDataFilter) or RedistributeDataSet, then
 * ExtractSurface (their output is a vtkUnstructuredGrid; the filters take vtkPolyData), then
 * Ghost Cells Generator (vtkGhostCellsGenerator, which builds the levels the filter asks for), with
 * global point ids from the source or from vtkGenerateGlobalIds (D3 and the ghost generator carry
 * them along). In Debian's ParaView 5.11 RedistributeDataSet cannot send pieces between ranks
 * (its XML serialisation fails to parse with the patched expat of Debian 12): use D3 there.
 *
 * Every rank of the controller must call the collective functions in the same order, including
 * ranks whose piece is empty: a filter using this class must not return early on one rank only
 * (Everywhere() decides such exits globally).
 */
#ifndef vtkPolySmoothDistributed_h
#define vtkPolySmoothDistributed_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"

#include <initializer_list>
#include <vector>

class vtkAlgorithm;
class vtkInformationVector;
class vtkMultiProcessController;
class vtkPolyData;

namespace polysmooth {
class MeshTopology;

/**
 * For RequestUpdateExtent: raise the ghost levels asked of input @p port to at least @p levels
 * (more if downstream asks for more) when the global controller has more than one process.
 * Nothing changes in a serial pipeline, even one streaming pieces.
 */
void RequestGhostLevels(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int levels, int port = 0);

/// The global controller when it has more than one process, nullptr otherwise.
vtkMultiProcessController* GetParallelController();

class DistributedMesh
{
public:
  /**
   * Collective over the global controller. Serial: returns @p input at once. Parallel: returns
   * the piece to work on, @p input renumbered canonically (see the file comment; it lives as long
   * as this object), finds its owned and ghost points and sets up the exchange. When the pieces
   * cannot be matched (no global point ids, a ghost id owned by no rank or by several) an error
   * is reported through @p self on every rank and the object works locally (IsParallel() false).
   * With @p rings > 0 the piece is first completed: every point within @p rings rings of an
   * owned point gets all its faces, fetched by global id from the ranks owning them where the
   * ghost layers of the input fall short (vtkGhostCellsGenerator of VTK 9.2 does where three or
   * more pieces meet, whatever the number of levels asked). The fetched points and cells are
   * ghosts; RemoveAddedCells() takes them out of a result again. One ghost level upstream is
   * then enough: it says which rank owns the points that pieces share.
   */
  vtkPolyData* Initialize(vtkPolyData* input, vtkAlgorithm* self, int rings = 0);

  /**
   * Removes from @p output, a result numbered as the piece Initialize() returned, the points and
   * cells that Initialize(..., rings) fetched from other ranks, so that it lists the points and
   * cells of the input piece (canonically numbered) and nothing else. Nothing to do otherwise.
   */
  void RemoveAddedCells(vtkPolyData* output) const;

  /// True when running on several processes with a working exchange.
  bool IsParallel() const { return this->Controller != nullptr; }
  int GetNumberOfProcesses() const { return this->NumberOfProcesses; }
  int GetLocalProcessId() const { return this->LocalProcessId; }

  /// Owned by this rank (always true in serial).
  bool IsOwned(vtkIdType p) const { return this->Ghost.empty() || !this->Ghost[p]; }
  /// Cell @p c of the piece is not a ghost cell (always true in serial).
  bool IsOwnedCell(vtkIdType c) const { return this->GhostCells.empty() || !this->GhostCells[c]; }
  /// Set mask[p] = 0 for every ghost point.
  void MaskGhosts(unsigned char* mask) const;
  vtkIdType GetNumberOfGhostPoints() const { return this->NumberOfGhostPoints; }

  ///@{
  /** Collective: ghost points take the owner's @p components values (3 for positions). */
  void UpdateGhosts(double* values, int components) const;
  void UpdateGhosts(int* values, int components) const;
  ///@}

  ///@{
  /** Collective reductions over ranks; serial: the argument. */
  bool Everywhere(bool local) const;
  bool Anywhere(bool local) const { return !this->Everywhere(!local); }
  double Sum(double local) const;
  double Max(double local) const;
  vtkIdType SumCount(vtkIdType local) const;
  vtkIdType MaxCount(vtkIdType local) const;
  void Sum(double* values, int n) const;
  void Max(double* values, int n) const;
  /// Sums and maxima in place, in two collective calls.
  void Reduce(std::initializer_list<double*> sums, std::initializer_list<double*> maxima) const;
  ///@}

  /**
   * Collective: mean length of the distinct edges of the whole surface (each edge counted once,
   * by the rank owning its endpoint of lower global id). Serial: topology.GetMeanEdgeLength().
   */
  double MeanEdgeLength(const MeshTopology& topology, const double* points) const;

  /**
   * Collective, parallel only (serial: returns at once and leaves the arguments alone): figures
   * of the finite, non-negative @p values at owned points over all ranks: their number, mean,
   * root mean square, maximum and the nearest-rank @p percent percentile (the k-th smallest,
   * k = ceil(percent n / 100), as the serial filters compute it). The percentile is exact: a
   * bisection on the bit patterns of the values with one all-reduced count a step.
   */
  void Statistics(const std::vector<double>& values, int percent, vtkIdType& count, double& mean,
    double& rms, double& maximum, double& percentile) const;

  /**
   * Collective: whether the whole surface is closed (it has faces, every edge of an owned face
   * is used by exactly two faces, no owned point is non-finite) and then its signed enclosed
   * volume (divergence theorem over the owned faces, fanned from their first vertex, about a
   * point common to all ranks) in @p volume. Needs one ghost level. Serial: the same test on
   * the whole mesh and EnclosedVolume(). Returns false and leaves @p volume alone when the
   * surface is open.
   */
  bool ClosedVolume(const MeshTopology& topology, const double* points, double& volume) const;

  /**
   * Collective: the number of owned points that read a point with incomplete faces (the outer
   * rim of the ghost layers) within @p rings rings, i.e. would differ from the serial answer
   * because the input carries too few ghost levels. 0 in serial.
   */
  vtkIdType CountShortGhostLayers(const MeshTopology& topology, int rings) const;

private:
  template <typename T>
  void Exchange(T* values, int components) const;

  vtkSmartPointer<vtkPolyData> Piece;
  vtkMultiProcessController* Controller = nullptr;
  int NumberOfProcesses = 1;
  int LocalProcessId = 0;
  vtkIdType NumberOfGhostPoints = 0;
  std::vector<unsigned char> Ghost;         // per point, parallel only
  std::vector<unsigned char> GhostCells;    // per cell, parallel only
  std::vector<vtkIdType> GlobalIds;         // per point, parallel only
  std::vector<int> Partners;                // ranks sharing ghosts with this one, increasing
  std::vector<std::vector<vtkIdType>> Send; // per partner: owned local ids, requester's order
  std::vector<std::vector<vtkIdType>> Recv; // per partner: local ghost ids, in that order
  std::vector<unsigned char> AddedPoints;   // per point of the piece: fetched by CompleteLayers
  std::vector<unsigned char> AddedCells;    // per cell of the piece, likewise
};

} // namespace polysmooth

#endif
