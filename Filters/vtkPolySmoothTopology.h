/**
 * @file   vtkPolySmoothTopology.h
 * @brief  Mesh topology shared by the PolySmooth filters (private, not installed).
 *
 * polysmooth::MeshTopology turns a vtkPolyData's polygons and triangle strips into flat
 * arrays the filters read in their hot loops:
 *  - faces (polygons as they are, strips split into triangles), each remembering its input cell;
 *  - point -> incident faces;
 *  - point -> 1-ring neighbours (points joined by a polygon edge; quads add no diagonals);
 *  - per-point flags: on a boundary edge, on a non-manifold edge, non-finite, used by no face.
 *
 * Faces that use a non-finite point and faces repeating another face's vertex set are left out,
 * so that a bad cell does not bias normals or neighbourhoods; the counts say how many.
 *
 * polysmooth::ValidCells, which every filter calls on its input first, ignores the point and cell
 * arrays whose length does not match the points or cells, drops the cells no VTK code can read
 * safely (a point id out of range or negative, a polygon or strip of fewer than 3 points) and
 * names them in one warning each.
 *
 * polysmooth::NeighborhoodCollector gathers l-ring neighbourhoods N_l(i) breadth first, one
 * ring at a time, with per-thread scratch (no allocation once warm).
 */
#ifndef vtkPolySmoothTopology_h
#define vtkPolySmoothTopology_h

#include "vtkDataArray.h"    // for vtkSmartPointer<vtkDataArray>
#include "vtkSmartPointer.h" // for the shared polygon arrays
#include "vtkType.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

class vtkObject;
class vtkPolyData;

/**
 * Function multiversioning for the hot loops: an AVX2 clone next to the baseline x86-64 code,
 * picked when the library loads, so binaries still run on any x86-64. AVX2 without FMA rounds
 * every operation as the baseline code does: the results are the same bits on every CPU.
 */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define POLYSMOOTH_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define POLYSMOOTH_MULTIVERSION
#endif

namespace polysmooth
{

/**
 * Memory for UninitializedArray: nullptr for 0 bytes; throws std::bad_alloc when there is none.
 * From 2 MiB on Linux, whole transparent huge pages mapped for the array alone: a fresh 4 KiB
 * page costs a fault of its own, about as much as filling it (more in a virtual machine), and
 * the mapping goes back to the system when the array is released, so that repeated executions
 * do not leave huge pages behind in the heap. Smaller arrays come from malloc.
 */
void* AllocateBytes(std::size_t bytes);
/// Releases what AllocateBytes(@p bytes) returned (nullptr: nothing).
void ReleaseBytes(void* memory, std::size_t bytes);

/**
 * A heap array of a trivial type whose elements are left uninitialised when it is allocated:
 * the parallel passes that fill it are the first to touch its pages (a std::vector would zero
 * them all first, on one thread). Allocate() keeps the contents when the size does not change.
 * Movable, not copyable.
 */
template <typename T>
class UninitializedArray
{
  static_assert(std::is_trivial<T>::value, "elements are not constructed");

public:
  UninitializedArray() = default;
  ~UninitializedArray() { this->Release(); }
  UninitializedArray(const UninitializedArray&) = delete;
  UninitializedArray& operator=(const UninitializedArray&) = delete;
  UninitializedArray(UninitializedArray&& other) noexcept
    : Data(other.Data)
    , Size(other.Size)
  {
    other.Data = nullptr;
    other.Size = 0;
  }
  UninitializedArray& operator=(UninitializedArray&& other) noexcept
  {
    if (this != &other)
    {
      this->Release();
      this->Data = other.Data;
      this->Size = other.Size;
      other.Data = nullptr;
      other.Size = 0;
    }
    return *this;
  }

  void Allocate(std::size_t size)
  {
    if (size != this->Size)
    {
      T* data = static_cast<T*>(AllocateBytes(size * sizeof(T)));
      this->Release();
      this->Data = data;
      this->Size = size;
    }
  }
  /// Grows to @p size, keeping the first size() elements.
  void Grow(std::size_t size)
  {
    if (size > this->Size)
    {
      T* data = static_cast<T*>(AllocateBytes(size * sizeof(T)));
      std::copy(this->Data, this->Data + this->Size, data);
      this->Release();
      this->Data = data;
      this->Size = size;
    }
  }
  T* data() { return this->Data; }
  const T* data() const { return this->Data; }
  std::size_t size() const { return this->Size; }
  T& operator[](std::size_t k) { return this->Data[k]; }
  const T& operator[](std::size_t k) const { return this->Data[k]; }

private:
  void Release()
  {
    ReleaseBytes(this->Data, this->Size * sizeof(T));
    this->Data = nullptr;
    this->Size = 0;
  }
  T* Data = nullptr;
  std::size_t Size = 0;
};

enum PointFlag : unsigned char
{
  OnBoundary = 1,    // on an edge used by exactly one face
  OnNonManifold = 2, // on an edge used by more than two faces
  NonFinite = 4,     // NaN or Inf coordinate
  Referenced = 8     // used by at least one face
};

/// Double-precision copy of a data set's points, 3 values a point (float and double inputs alike).
std::vector<double> CopyPoints(vtkPolyData* input);

/**
 * What InvalidCells() finds: the cells of a vtkPolyData that VTK code cannot read safely. Each
 * cell counts once, under its first bad point id, or, with every id in range, as a polygon or
 * triangle strip of fewer than 3 points. Verts and lines are checked for their ids only.
 */
struct CellCheck
{
  enum Kind : unsigned char
  {
    Valid = 0,
    OutOfRange = 1,  // a point id >= the number of points
    Negative = 2,    // a negative point id
    TooFewPoints = 3 // a polygon or strip of fewer than 3 points
  };
  struct Example
  {
    vtkIdType Cell;  // the cell id in the vtkPolyData (verts, lines, polygons, strips)
    vtkIdType Value; // the bad point id, or the cell's number of points
  };
  /// How many examples of each kind Describe() names.
  static constexpr std::size_t MaximumExamples = 3;

  vtkIdType NumberOfPoints = 0;
  vtkIdType NumberOfCells = 0; // all cells of the input
  vtkIdType Counts[4] = { 0, 0, 0, 0 }; // by Kind (Counts[Valid]: the cells kept)
  std::vector<Example> Examples[4];     // the first MaximumExamples of each kind, by cell id

  vtkIdType GetNumberOfInvalidCells() const
  {
    return this->Counts[OutOfRange] + this->Counts[Negative] + this->Counts[TooFewPoints];
  }
  /**
   * One sentence: "3 invalid cells were dropped (97 kept): 1 with a point id out of range
   * (cell 17: id 5000; there are 1200 points), 1 with a negative point id (cell 20: id -1), 1
   * polygon or strip of fewer than 3 points (cell 40: 2 points)."; empty without invalid cells.
   */
  std::string Describe() const;
};

/**
 * @p input without its invalid cells (see CellCheck), which @p check describes: @p input itself
 * when there is none (nothing copied), otherwise a new vtkPolyData with @p input's points,
 * point data and field data (shared), its valid cells in their order (cell arrays without an
 * invalid cell shared) and their cell data. @p input is never modified; nullptr gives nullptr.
 */
vtkSmartPointer<vtkPolyData> DropInvalidCells(vtkPolyData* input, CellCheck& check);

/**
 * @p input itself when each of its point arrays has one tuple a point and each of its cell
 * arrays one tuple a cell; otherwise a shallow copy without the arrays that do not, and one
 * warning of @p self that names them (after @p what when given). Ghost flags, normals and global
 * ids are arrays like the others: a wrong one is ignored, never read past its end.
 */
vtkSmartPointer<vtkPolyData> ConsistentArrays(
  vtkPolyData* input, vtkObject* self, const char* what = nullptr);

/**
 * ConsistentArrays(), then DropInvalidCells() and, when it dropped cells, one warning of @p self (any vtkObject: its
 * observers see a WarningEvent) that counts and names them, after @p what ("The reference
 * surface") when given. @p count receives the number of cells dropped.
 */
vtkSmartPointer<vtkPolyData> ValidCells(
  vtkPolyData* input, vtkObject* self, vtkIdType& count, const char* what = nullptr);

class MeshTopology
{
public:
  /**
   * Build from the polygons and strips of @p input with positions @p points (3 values a point).
   * Verts and lines are ignored. Returns false when there is no usable face at all.
   */
  bool Build(vtkPolyData* input, const double* points);

  vtkIdType GetNumberOfPoints() const { return this->NumberOfPoints; }
  vtkIdType GetNumberOfFaces() const { return this->NumberOfFaces; }

  /// Vertices of face f.
  const vtkIdType* FaceBegin(vtkIdType f) const
  {
    return this->Connectivity + this->Offsets[f];
  }
  vtkIdType FaceSize(vtkIdType f) const { return this->Offsets[f + 1] - this->Offsets[f]; }
  /// Input cell id face f came from (a strip gives several faces).
  vtkIdType FaceCell(vtkIdType f) const
  {
    return this->FaceSourceCell.empty() ? this->FirstFaceCell + f : this->FaceSourceCell[f];
  }

  /// Faces incident to point p, in increasing face id.
  const vtkIdType* PointFacesBegin(vtkIdType p) const
  {
    return this->PointFaces.data() + this->PointFaceOffsets[p];
  }
  vtkIdType PointFaceCount(vtkIdType p) const
  {
    return this->PointFaceOffsets[p + 1] - this->PointFaceOffsets[p];
  }

  /// 1-ring neighbours of point p, in increasing point id.
  const vtkIdType* NeighborsBegin(vtkIdType p) const
  {
    return this->PointNeighbors.data() + this->PointNeighborOffsets[p];
  }
  vtkIdType NeighborCount(vtkIdType p) const { return this->PointNeighborCounts[p]; }
  /// The centroid of point p's 1-ring in @p points (3 doubles a point): the positions summed in
  /// ring order, then divided by their count. False, @p c untouched, when p has no neighbour.
  bool NeighborCentroid(vtkIdType p, const double* points, double c[3]) const
  {
    const vtkIdType count = this->NeighborCount(p);
    if (count == 0)
    {
      return false;
    }
    double sum[3] = { 0.0, 0.0, 0.0 };
    const vtkIdType* ids = this->NeighborsBegin(p);
    for (vtkIdType k = 0; k < count; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        sum[a] += points[3 * ids[k] + a];
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      c[a] = sum[a] / count;
    }
    return true;
  }

  unsigned char Flags(vtkIdType p) const { return this->PointFlags[p]; }
  bool IsBoundary(vtkIdType p) const { return (this->PointFlags[p] & OnBoundary) != 0; }
  bool IsNonManifold(vtkIdType p) const { return (this->PointFlags[p] & OnNonManifold) != 0; }
  bool IsReferenced(vtkIdType p) const { return (this->PointFlags[p] & Referenced) != 0; }

  /// Every edge used by exactly two faces and no face left out for a non-finite point.
  bool IsClosed() const
  {
    return this->NumberOfBoundaryEdges == 0 && this->NumberOfNonManifoldEdges == 0 &&
      this->NumberOfNonFiniteFaces == 0;
  }

  /// Mean length of the distinct edges (0 when there is none).
  double GetMeanEdgeLength() const { return this->MeanEdgeLength; }

  // What Build() found, for the filters' warnings.
  vtkIdType NumberOfStripTriangles = 0;
  vtkIdType NumberOfNonPolygonalFaces = 0; // polygons with more than 3 vertices
  vtkIdType NumberOfSkippedCells = 0;      // polygons with fewer than 3 vertices
  vtkIdType NumberOfNonFinitePoints = 0;
  vtkIdType NumberOfNonFiniteFaces = 0; // faces left out: they use a non-finite point
  vtkIdType NumberOfDuplicateFaces = 0; // faces left out: same vertex set as an earlier face
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfUnreferencedPoints = 0;
  vtkIdType NumberOfEdges = 0;

private:
  void UseFaceCopies();
  void BuildPointFaces();
  void BuildNeighbors(const double* points);

  vtkIdType NumberOfPoints = 0;
  // Faces: Offsets and Connectivity point into the input's own polygon arrays when every
  // polygon is used as it is and the input stores 64-bit ids (no copy), into the copies
  // below otherwise. FaceSourceCell is empty when face f is input cell FirstFaceCell + f.
  vtkIdType NumberOfFaces = 0;
  const vtkIdType* Offsets = nullptr;
  const vtkIdType* Connectivity = nullptr;
  vtkSmartPointer<vtkDataArray> SharedOffsets;
  vtkSmartPointer<vtkDataArray> SharedConnectivity;
  std::vector<vtkIdType> FaceOffsets{ 0 };
  std::vector<vtkIdType> FaceConnectivity;
  std::vector<vtkIdType> FaceSourceCell;
  vtkIdType FirstFaceCell = 0;
  std::vector<vtkIdType> PointFaceOffsets;
  UninitializedArray<vtkIdType> PointFaces;
  // The neighbours of p start at PointNeighborOffsets[p], in a slot of one more than the faces
  // of p (enough for a manifold fan, open or closed); points with more neighbours have theirs
  // after every slot. Unused slot entries stay unwritten.
  UninitializedArray<vtkIdType> PointNeighborOffsets;
  UninitializedArray<int> PointNeighborCounts;
  UninitializedArray<vtkIdType> PointNeighbors;
  std::vector<unsigned char> PointFlags;
  double MeanEdgeLength = 0.0;
};

/**
 * Signed volume enclosed by the faces of @p topology at @p points (divergence theorem, polygons
 * fanned from their first vertex), relative to the first vertex of face 0 to limit
 * cancellation. Meaningful when the surface is closed; 0 without faces.
 */
double EnclosedVolume(const MeshTopology& topology, const double* points);

/**
 * Breadth-first l-ring neighbourhoods. One instance a thread; Initialize() once, then Collect()
 * and Grow() as often as needed. GetPoints() excludes the centre and lists ring 1 first, then
 * ring 2, and so on, each ring in the order it was reached.
 */
class NeighborhoodCollector
{
public:
  void Initialize(vtkIdType numberOfPoints);

  /// N_rings(center), replacing what was collected before.
  void Collect(const MeshTopology& topology, vtkIdType center, int rings);

  /// Adds the next ring; returns false when the component has no more points.
  bool Grow(const MeshTopology& topology);

  /// Entries readable past the last collected point (copies of the centre), so that a loop
  /// may read the points in groups of Padding + 1.
  static constexpr std::size_t Padding = 3;

  /// The collected points, GetNumberOfPoints() of them (valid until the next Collect or Grow).
  const vtkIdType* GetPoints() const { return this->Collected.data(); }
  std::size_t GetNumberOfPoints() const { return this->Count; }
  int GetNumberOfRings() const { return static_cast<int>(this->RingEnds.size()); }

private:
  void NextStamp();

  std::vector<unsigned int> Stamp;
  unsigned int CurrentStamp = 0;
  std::vector<vtkIdType> Collected; // scratch: the first Count entries are the points
  std::size_t Count = 0;
  std::vector<std::size_t> RingEnds; // Collected[RingEnds[k-1] .. RingEnds[k]) is ring k+1
  vtkIdType Center = -1;
};

} // namespace polysmooth

#endif
