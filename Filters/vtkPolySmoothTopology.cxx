#include "vtkPolySmoothTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace polysmooth
{

namespace
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
constexpr std::size_t HugePage = std::size_t(2) << 20;

// A size or an address rounded up to a whole number of huge pages.
std::size_t HugeRounded(std::size_t value)
{
  return (value + HugePage - 1) / HugePage * HugePage;
}
#endif
}

void* AllocateBytes(std::size_t bytes)
{
  if (bytes == 0)
  {
    return nullptr;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= HugePage)
  {
    if (bytes > std::numeric_limits<std::size_t>::max() - 2 * HugePage)
    {
      throw std::bad_alloc(); // the rounding below would wrap around
    }
    // A huge page more than needed, then the unaligned ends given back: the array starts on a
    // huge-page boundary, so that every 2 MiB of it can be one page.
    const std::size_t rounded = HugeRounded(bytes);
    void* mapped =
      mmap(nullptr, rounded + HugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    char* raw = static_cast<char*>(mapped);
    char* start = reinterpret_cast<char*>(HugeRounded(reinterpret_cast<std::uintptr_t>(raw)));
    if (start > raw)
    {
      munmap(raw, static_cast<std::size_t>(start - raw));
    }
    char* end = start + rounded;
    char* mappedEnd = raw + rounded + HugePage;
    if (mappedEnd > end)
    {
      munmap(end, static_cast<std::size_t>(mappedEnd - end));
    }
    madvise(start, rounded, MADV_HUGEPAGE); // a hint: without it, ordinary pages
    return start;
  }
#endif
  void* memory = std::malloc(bytes);
  if (!memory)
  {
    throw std::bad_alloc();
  }
  return memory;
}

void ReleaseBytes(void* memory, std::size_t bytes)
{
  if (!memory)
  {
    return;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= HugePage)
  {
    munmap(memory, HugeRounded(bytes));
    return;
  }
#endif
  std::free(memory);
}

double EnclosedVolume(const MeshTopology& topology, const double* points)
{
  if (topology.GetNumberOfFaces() == 0)
  {
    return 0.0;
  }
  const double* origin = points + 3 * topology.FaceBegin(0)[0];
  double sum = 0.0;
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    const vtkIdType* ids = topology.FaceBegin(f);
    const double* p0 = points + 3 * ids[0];
    const double a[3] = { p0[0] - origin[0], p0[1] - origin[1], p0[2] - origin[2] };
    for (vtkIdType k = 1; k + 1 < topology.FaceSize(f); ++k)
    {
      const double* p1 = points + 3 * ids[k];
      const double* p2 = points + 3 * ids[k + 1];
      const double b[3] = { p1[0] - origin[0], p1[1] - origin[1], p1[2] - origin[2] };
      const double c[3] = { p2[0] - origin[0], p2[1] - origin[1], p2[2] - origin[2] };
      const double bxc[3] = { b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0] };
      sum += a[0] * bxc[0] + a[1] * bxc[1] + a[2] * bxc[2];
    }
  }
  return sum / 6.0;
}

std::vector<double> CopyPoints(vtkPolyData* input)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<size_t>(n));
  vtkPoints* points = input->GetPoints();
  if (!points)
  {
    return xyz;
  }
  auto copy = [&](auto* array) {
    const auto* source = array->GetPointer(0);
    vtkSMPTools::For(0, 3 * n, [&](vtkIdType begin, vtkIdType end) {
      std::copy(source + begin, source + end, xyz.data() + begin);
    });
  };
  vtkDataArray* data = points->GetData();
  if (auto* doubles = vtkDoubleArray::FastDownCast(data))
  {
    copy(doubles);
  }
  else if (auto* floats = vtkFloatArray::FastDownCast(data))
  {
    copy(floats);
  }
  else
  {
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType p = begin; p < end; ++p)
      {
        points->GetPoint(p, xyz.data() + 3 * p);
      }
    });
  }
  return xyz;
}

namespace
{
// vtkCellArray::Visit functor: the Kind of every cell of one cell array.
struct ClassifyCells
{
  template <typename State>
  void operator()(State& state, vtkIdType numPoints, vtkIdType fewest, unsigned char* kinds) const
  {
    const auto* offsets = state.GetOffsets()->GetPointer(0);
    const auto* ids = state.GetConnectivity()->GetPointer(0);
    vtkSMPTools::For(0, state.GetNumberOfCells(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType first = static_cast<vtkIdType>(offsets[c]);
        const vtkIdType last = static_cast<vtkIdType>(offsets[c + 1]);
        unsigned char kind = last - first < fewest ? CellCheck::TooFewPoints : CellCheck::Valid;
        for (vtkIdType k = first; k < last; ++k)
        {
          const vtkIdType id = static_cast<vtkIdType>(ids[k]);
          if (id < 0 || id >= numPoints)
          {
            kind = id < 0 ? CellCheck::Negative : CellCheck::OutOfRange;
            break;
          }
        }
        kinds[c] = kind;
      }
    });
  }
};

// The first bad point id of a cell, or its size: what an example of @p kind shows.
vtkIdType ExampleValue(vtkCellArray* cells, vtkIdType c, unsigned char kind, vtkIdType numPoints)
{
  vtkIdType n;
  const vtkIdType* ids;
  vtkNew<vtkIdList> scratch;
  cells->GetCellAtId(c, n, ids, scratch);
  if (kind == CellCheck::TooFewPoints)
  {
    return n;
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (ids[k] < 0 || ids[k] >= numPoints)
    {
      return ids[k];
    }
  }
  return -1;
}
} // namespace

std::string CellCheck::Describe() const
{
  const vtkIdType invalid = this->GetNumberOfInvalidCells();
  if (invalid == 0)
  {
    return std::string();
  }
  std::ostringstream text;
  text << invalid << (invalid == 1 ? " invalid cell was" : " invalid cells were")
       << " dropped (" << this->Counts[Valid] << " kept): ";
  const char* what[4] = { "", " with a point id out of range", " with a negative point id",
    " polygon or strip of fewer than 3 points" };
  const char* whats[4] = { "", " with a point id out of range", " with a negative point id",
    " polygons or strips of fewer than 3 points" };
  bool first = true;
  for (int kind : { OutOfRange, Negative, TooFewPoints })
  {
    const vtkIdType count = this->Counts[kind];
    if (count == 0)
    {
      continue;
    }
    text << (first ? "" : ", ") << count << (count == 1 ? what[kind] : whats[kind]) << " (";
    first = false;
    const std::vector<Example>& examples = this->Examples[kind];
    for (size_t k = 0; k < examples.size(); ++k)
    {
      text << (k > 0 ? ", " : "") << "cell " << examples[k].Cell << ": ";
      if (kind == TooFewPoints)
      {
        text << examples[k].Value << (examples[k].Value == 1 ? " point" : " points");
      }
      else
      {
        text << "id " << examples[k].Value;
      }
    }
    if (count > static_cast<vtkIdType>(examples.size()))
    {
      text << ", " << count - static_cast<vtkIdType>(examples.size()) << " more";
    }
    if (kind == OutOfRange)
    {
      text << "; there " << (this->NumberOfPoints == 1 ? "is " : "are ") << this->NumberOfPoints
           << (this->NumberOfPoints == 1 ? " point" : " points");
    }
    text << ")";
  }
  text << ".";
  return text.str();
}

vtkSmartPointer<vtkPolyData> DropInvalidCells(vtkPolyData* input, CellCheck& check)
{
  check = CellCheck();
  if (!input)
  {
    return nullptr;
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  check.NumberOfPoints = numPoints;
  // Cell ids run verts, lines, polygons, strips; polygons and strips need 3 points.
  vtkCellArray* arrays[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
    input->GetStrips() };
  const vtkIdType fewest[4] = { 0, 0, 3, 3 };
  std::vector<unsigned char> kinds[4];
  vtkIdType firstCell[4];
  vtkIdType cellId = 0;
  for (int a = 0; a < 4; ++a)
  {
    firstCell[a] = cellId;
    const vtkIdType n = arrays[a] ? arrays[a]->GetNumberOfCells() : 0;
    cellId += n;
    kinds[a].resize(static_cast<size_t>(n));
    if (n > 0)
    {
      arrays[a]->Visit(ClassifyCells{}, numPoints, fewest[a], kinds[a].data());
    }
    for (vtkIdType c = 0; c < n; ++c)
    {
      const unsigned char kind = kinds[a][c];
      ++check.Counts[kind];
      if (kind != CellCheck::Valid && check.Examples[kind].size() < CellCheck::MaximumExamples)
      {
        check.Examples[kind].push_back(
          { firstCell[a] + c, ExampleValue(arrays[a], c, kind, numPoints) });
      }
    }
  }
  check.NumberOfCells = cellId;
  if (check.GetNumberOfInvalidCells() == 0)
  {
    return input;
  }

  auto valid = vtkSmartPointer<vtkPolyData>::New();
  valid->SetPoints(input->GetPoints());
  valid->GetPointData()->ShallowCopy(input->GetPointData());
  valid->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = valid->GetCellData();
  outCD->CopyAllocate(inCD, check.Counts[CellCheck::Valid]);
  vtkIdType kept = 0;
  vtkSmartPointer<vtkCellArray> outArrays[4];
  for (int a = 0; a < 4; ++a)
  {
    const vtkIdType n = static_cast<vtkIdType>(kinds[a].size());
    if (std::count(kinds[a].begin(), kinds[a].end(), CellCheck::Valid) == n)
    {
      outArrays[a] = arrays[a]; // as it is
    }
    else
    {
      outArrays[a] = vtkSmartPointer<vtkCellArray>::New();
      auto it = vtk::TakeSmartPointer(arrays[a]->NewIterator());
      vtkIdType c = 0;
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
      {
        if (kinds[a][c] == CellCheck::Valid)
        {
          vtkIdType size;
          const vtkIdType* ids;
          it->GetCurrentCell(size, ids);
          outArrays[a]->InsertNextCell(size, ids);
        }
      }
    }
    // The cell data of the kept cells, run by run.
    for (vtkIdType c = 0; c < n;)
    {
      if (kinds[a][c] != CellCheck::Valid)
      {
        ++c;
        continue;
      }
      vtkIdType end = c;
      while (end < n && kinds[a][end] == CellCheck::Valid)
      {
        ++end;
      }
      if (inCD->GetNumberOfArrays() > 0)
      {
        outCD->CopyData(inCD, kept, end - c, firstCell[a] + c);
      }
      kept += end - c;
      c = end;
    }
  }
  valid->SetVerts(outArrays[0]);
  valid->SetLines(outArrays[1]);
  valid->SetPolys(outArrays[2]);
  valid->SetStrips(outArrays[3]);
  outCD->Squeeze();
  return valid;
}

vtkSmartPointer<vtkPolyData> ConsistentArrays(
  vtkPolyData* input, vtkObject* self, const char* what)
{
  if (!input)
  {
    return nullptr;
  }
  // Every array of the point data must describe every point, every array of the cell data every
  // cell: a shorter one would be read past its end (ghost flags, normals, global ids, any array
  // copied to the output), a longer one is as suspect.
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = input->GetNumberOfCells();
  std::vector<std::string> bad[2];
  vtkDataSetAttributes* attributes[2] = { input->GetPointData(), input->GetCellData() };
  const vtkIdType expected[2] = { numPoints, numCells };
  for (int k = 0; k < 2; ++k)
  {
    for (int a = 0; a < attributes[k]->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = attributes[k]->GetAbstractArray(a);
      if (array && array->GetNumberOfTuples() != expected[k])
      {
        std::ostringstream name;
        name << '"' << (array->GetName() ? array->GetName() : "(unnamed)") << "\" ("
             << array->GetNumberOfTuples() << " tuples)";
        bad[k].push_back(name.str());
      }
    }
  }
  if (bad[0].empty() && bad[1].empty())
  {
    return input;
  }
  auto consistent = vtkSmartPointer<vtkPolyData>::New();
  consistent->ShallowCopy(input);
  std::ostringstream text;
  if (what)
  {
    text << what << ": ";
  }
  const char* kinds[2] = { "point", "cell" };
  for (int k = 0; k < 2; ++k)
  {
    if (bad[k].empty())
    {
      continue;
    }
    vtkDataSetAttributes* out = k == 0
      ? static_cast<vtkDataSetAttributes*>(consistent->GetPointData())
      : static_cast<vtkDataSetAttributes*>(consistent->GetCellData());
    for (int a = out->GetNumberOfArrays() - 1; a >= 0; --a)
    {
      if (out->GetAbstractArray(a)->GetNumberOfTuples() != expected[k])
      {
        out->RemoveArray(a);
      }
    }
    text << (k == 1 && !bad[0].empty() ? "; " : "") << bad[k].size() << ' ' << kinds[k]
         << (bad[k].size() == 1 ? " array does" : " arrays do") << " not have one tuple a "
         << kinds[k] << " (" << expected[k] << "), ignored and left out of the output: ";
    for (size_t i = 0; i < bad[k].size(); ++i)
    {
      text << (i ? ", " : "") << bad[k][i];
    }
  }
  text << '.';
  if (self)
  {
    vtkWarningWithObjectMacro(self, << text.str());
  }
  return consistent;
}

vtkSmartPointer<vtkPolyData> ValidCells(
  vtkPolyData* input, vtkObject* self, vtkIdType& count, const char* what)
{
  // Arrays first: dropping cells copies the cell data.
  const vtkSmartPointer<vtkPolyData> consistent = ConsistentArrays(input, self, what);
  CellCheck check;
  vtkSmartPointer<vtkPolyData> valid = DropInvalidCells(consistent, check);
  count = check.GetNumberOfInvalidCells();
  if (count > 0 && self)
  {
    const std::string text = check.Describe();
    if (what)
    {
      vtkWarningWithObjectMacro(self, << what << ": " << text);
    }
    else
    {
      vtkWarningWithObjectMacro(self, << text);
    }
  }
  return valid;
}

namespace
{
bool IsFinite(const double* x)
{
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

// Faces f and g hold the same set of vertices (any order, any start).
bool SameVertexSet(const MeshTopology& topology, vtkIdType f, vtkIdType g)
{
  const vtkIdType n = topology.FaceSize(f);
  if (topology.FaceSize(g) != n)
  {
    return false;
  }
  const vtkIdType* a = topology.FaceBegin(f);
  const vtkIdType* b = topology.FaceBegin(g);
  if (n == 3)
  {
    auto in = [](vtkIdType x, const vtkIdType* c) { return x == c[0] || x == c[1] || x == c[2]; };
    return in(a[0], b) && in(a[1], b) && in(a[2], b) && in(b[0], a) && in(b[1], a) &&
      in(b[2], a);
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (std::find(b, b + n, a[k]) == b + n)
    {
      return false;
    }
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (std::find(a, a + n, b[k]) == a + n)
    {
      return false;
    }
  }
  return true;
}
// What a polygon of the input becomes.
enum PolygonFate : unsigned char
{
  Kept = 0,
  TooSmall = 1,     // fewer than 3 vertices: skipped and counted
  BadIds = 2,       // a point id out of range: left out
  UsesNonFinite = 3 // a point with NaN or Inf coordinates: left out and counted
};

// vtkCellArray::Visit functors over the polygons' offsets and connectivity.
struct ScanPolygons
{
  template <typename State>
  void operator()(State& state, const unsigned char* pointFlags, vtkIdType numPoints,
    bool anyNonFinite, unsigned char* fates) const
  {
    const auto* offsets = state.GetOffsets()->GetPointer(0);
    const auto* ids = state.GetConnectivity()->GetPointer(0);
    vtkSMPTools::For(0, state.GetNumberOfCells(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType first = offsets[c], last = offsets[c + 1];
        if (last - first < 3)
        {
          fates[c] = TooSmall;
          continue;
        }
        bool outside = false;
        for (vtkIdType k = first; k < last; ++k)
        {
          outside |= (ids[k] < 0) | (ids[k] >= numPoints);
        }
        bool nonFinite = false;
        for (vtkIdType k = first; k < last && anyNonFinite && !outside; ++k)
        {
          nonFinite |= (pointFlags[ids[k]] & NonFinite) != 0;
        }
        fates[c] = outside ? BadIds : (nonFinite ? UsesNonFinite : Kept);
      }
    });
  }
};

struct SizePolygons
{
  template <typename State>
  void operator()(State& state, const unsigned char* fates, const vtkIdType* firstFace,
    vtkIdType firstCell, vtkIdType* sizes, vtkIdType* sourceCells) const
  {
    const auto* offsets = state.GetOffsets()->GetPointer(0);
    vtkSMPTools::For(0, state.GetNumberOfCells(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (fates[c] == Kept)
        {
          sizes[firstFace[c]] = offsets[c + 1] - offsets[c];
          sourceCells[firstFace[c]] = firstCell + c;
        }
      }
    });
  }
};

struct CopyPolygons
{
  template <typename State>
  void operator()(State& state, const unsigned char* fates, const vtkIdType* firstFace,
    const vtkIdType* faceOffsets, vtkIdType* connectivity) const
  {
    const auto* offsets = state.GetOffsets()->GetPointer(0);
    const auto* ids = state.GetConnectivity()->GetPointer(0);
    vtkSMPTools::For(0, state.GetNumberOfCells(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (fates[c] == Kept)
        {
          std::copy(ids + offsets[c], ids + offsets[c + 1],
            connectivity + faceOffsets[firstFace[c]]);
        }
      }
    });
  }
};
} // namespace

bool MeshTopology::Build(vtkPolyData* input, const double* points)
{
  this->NumberOfPoints = input->GetNumberOfPoints();
  const vtkIdType numPoints = this->NumberOfPoints;
  this->PointFlags.resize(static_cast<size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      this->PointFlags[p] = IsFinite(points + 3 * p) ? 0 : NonFinite;
    }
  });
  this->NumberOfNonFinitePoints =
    std::count(this->PointFlags.begin(), this->PointFlags.end(), NonFinite);

  this->FaceOffsets.assign(1, 0);
  this->FaceConnectivity.clear();
  this->FaceSourceCell.clear();
  this->UseFaceCopies();
  this->NumberOfStripTriangles = 0;
  this->NumberOfNonPolygonalFaces = 0;
  this->NumberOfSkippedCells = 0;
  this->NumberOfNonFiniteFaces = 0;

  // Strips are rare: one by one.
  auto usable = [&](const vtkIdType* ids, vtkIdType n) {
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= numPoints)
      {
        return false;
      }
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (this->PointFlags[ids[k]] & NonFinite)
      {
        ++this->NumberOfNonFiniteFaces;
        return false;
      }
    }
    return true;
  };
  auto addFace = [&](const vtkIdType* ids, vtkIdType n, vtkIdType cell) {
    this->FaceConnectivity.insert(this->FaceConnectivity.end(), ids, ids + n);
    this->FaceOffsets.push_back(static_cast<vtkIdType>(this->FaceConnectivity.size()));
    this->FaceSourceCell.push_back(cell);
  };

  // Cell ids in a vtkPolyData run verts, lines, polys, strips.
  const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  const vtkIdType numPolys = polys->GetNumberOfCells();
  this->SharedOffsets = nullptr;
  this->SharedConnectivity = nullptr;
  this->FirstFaceCell = firstPolygon;
  // What each polygon becomes, in parallel.
  std::vector<unsigned char> fates(static_cast<size_t>(numPolys));
  polys->Visit(ScanPolygons{}, this->PointFlags.data(), numPoints,
    this->NumberOfNonFinitePoints > 0, fates.data());
  vtkIdType kept = 0;
  for (unsigned char fate : fates)
  {
    kept += fate == Kept ? 1 : 0;
    this->NumberOfSkippedCells += fate == TooSmall ? 1 : 0;
    this->NumberOfNonFiniteFaces += fate == UsesNonFinite ? 1 : 0;
  }
  if (kept == numPolys && strips->GetNumberOfCells() == 0 && polys->IsStorage64Bit() &&
    sizeof(vtkIdType) == sizeof(vtkTypeInt64))
  {
    // Every polygon as it is: read the input's arrays in place.
    this->SharedOffsets = polys->GetOffsetsArray64();
    this->SharedConnectivity = polys->GetConnectivityArray64();
    this->NumberOfFaces = numPolys;
    this->Offsets = reinterpret_cast<const vtkIdType*>(polys->GetOffsetsArray64()->GetPointer(0));
    this->Connectivity =
      reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
    vtkSMPThreadLocal<vtkIdType> nonPolygonal(0);
    vtkSMPTools::For(0, numPolys, [&](vtkIdType begin, vtkIdType end) {
      vtkIdType& count = nonPolygonal.Local();
      for (vtkIdType f = begin; f < end; ++f)
      {
        count += this->FaceSize(f) > 3 ? 1 : 0;
      }
    });
    for (vtkIdType count : nonPolygonal)
    {
      this->NumberOfNonPolygonalFaces += count;
    }
  }
  else
  {
    // The kept polygons copied, in parallel, then the strips' triangles one by one.
    std::vector<vtkIdType> firstFace(static_cast<size_t>(numPolys) + 1, 0);
    for (vtkIdType c = 0; c < numPolys; ++c)
    {
      firstFace[c + 1] = firstFace[c] + (fates[c] == Kept ? 1 : 0);
    }
    this->FaceOffsets.assign(static_cast<size_t>(kept) + 1, 0);
    this->FaceSourceCell.resize(static_cast<size_t>(kept));
    polys->Visit(SizePolygons{}, fates.data(), firstFace.data(), firstPolygon,
      this->FaceOffsets.data() + 1, this->FaceSourceCell.data());
    for (vtkIdType f = 0; f < kept; ++f)
    {
      const vtkIdType size = this->FaceOffsets[f + 1];
      this->NumberOfNonPolygonalFaces += size > 3 ? 1 : 0;
      this->FaceOffsets[f + 1] = this->FaceOffsets[f] + size;
    }
    this->FaceConnectivity.resize(static_cast<size_t>(this->FaceOffsets[kept]));
    polys->Visit(CopyPolygons{}, fates.data(), firstFace.data(), this->FaceOffsets.data(),
      this->FaceConnectivity.data());

    vtkIdType cellId = firstPolygon + numPolys;
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n < 3)
      {
        ++this->NumberOfSkippedCells;
        continue;
      }
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        // Alternate the winding so every triangle of the strip keeps one orientation.
        vtkIdType tri[3] = { ids[k], ids[k + 1], ids[k + 2] };
        if (k % 2)
        {
          std::swap(tri[0], tri[1]);
        }
        if (usable(tri, 3))
        {
          addFace(tri, 3, cellId);
          ++this->NumberOfStripTriangles;
        }
      }
    }
    this->UseFaceCopies();
  }

  // Drop faces that repeat an earlier face's vertex set: they would count twice in normals.
  this->BuildPointFaces();
  const vtkIdType numFaces = this->GetNumberOfFaces();
  std::vector<unsigned char> duplicate(static_cast<size_t>(numFaces), 0);
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType f = begin; f < end; ++f)
    {
      // The candidates: the earlier faces using both the first and the second vertex of f,
      // from the two sorted lists of faces.
      const vtkIdType* ids = this->FaceBegin(f);
      const vtkIdType* g = this->PointFacesBegin(ids[0]);
      const vtkIdType* gEnd = g + this->PointFaceCount(ids[0]);
      const vtkIdType* h = this->PointFacesBegin(ids[1]);
      const vtkIdType* hEnd = h + this->PointFaceCount(ids[1]);
      while (g < gEnd && h < hEnd && *g < f && *h < f)
      {
        if (*g != *h)
        {
          (*g < *h ? g : h) += 1;
        }
        else if (SameVertexSet(*this, f, *g))
        {
          duplicate[f] = 1;
          break;
        }
        else
        {
          ++g;
          ++h;
        }
      }
    }
  });
  this->NumberOfDuplicateFaces = std::count(duplicate.begin(), duplicate.end(), 1);
  if (this->NumberOfDuplicateFaces > 0)
  {
    std::vector<vtkIdType> offsets{ 0 }, connectivity, cells;
    for (vtkIdType f = 0; f < numFaces; ++f)
    {
      if (!duplicate[f])
      {
        connectivity.insert(connectivity.end(), this->FaceBegin(f),
          this->FaceBegin(f) + this->FaceSize(f));
        offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
        cells.push_back(this->FaceCell(f));
      }
    }
    this->FaceOffsets.swap(offsets);
    this->FaceConnectivity.swap(connectivity);
    this->FaceSourceCell.swap(cells);
    this->UseFaceCopies();
    this->BuildPointFaces();
  }

  this->BuildNeighbors(points);
  return this->GetNumberOfFaces() > 0;
}

void MeshTopology::UseFaceCopies()
{
  this->SharedOffsets = nullptr;
  this->SharedConnectivity = nullptr;
  this->NumberOfFaces = static_cast<vtkIdType>(this->FaceOffsets.size()) - 1;
  this->Offsets = this->FaceOffsets.data();
  this->Connectivity = this->FaceConnectivity.data();
}

void MeshTopology::BuildPointFaces()
{
  const vtkIdType numPoints = this->NumberOfPoints;
  const vtkIdType numFaces = this->GetNumberOfFaces();
  // The faces in chunks; each chunk counts how many of its faces use each point, the lists are
  // then laid out point by point and, within a point, chunk by chunk: every point lists its
  // faces in increasing id, as one pass over the faces would, whatever the threads. A polygon
  // listing a point twice counts once for it.
  const vtkIdType numChunks =
    std::max<vtkIdType>(1, std::min<vtkIdType>(16, 2 * vtkSMPTools::GetEstimatedNumberOfThreads()));
  const vtkIdType chunkSize = (numFaces + numChunks - 1) / numChunks;
  UninitializedArray<vtkIdType> slots;
  slots.Allocate(static_cast<size_t>(numChunks) * numPoints);
  auto forEachUse = [this](vtkIdType f, auto&& use) {
    const vtkIdType* ids = this->FaceBegin(f);
    const vtkIdType n = this->FaceSize(f);
    if (n == 3)
    {
      use(ids[0]);
      if (ids[1] != ids[0])
      {
        use(ids[1]);
      }
      if (ids[2] != ids[0] && ids[2] != ids[1])
      {
        use(ids[2]);
      }
      return;
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (std::find(ids, ids + k, ids[k]) == ids + k)
      {
        use(ids[k]);
      }
    }
  };
  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      vtkIdType* count = slots.data() + c * numPoints;
      std::fill(count, count + numPoints, 0);
      for (vtkIdType f = c * chunkSize, last = std::min(numFaces, f + chunkSize); f < last; ++f)
      {
        forEachUse(f, [count](vtkIdType p) { ++count[p]; });
      }
    }
  });
  this->PointFaceOffsets.resize(static_cast<size_t>(numPoints) + 1);
  this->PointFaceOffsets[0] = 0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    vtkIdType offset = this->PointFaceOffsets[p];
    for (vtkIdType c = 0; c < numChunks; ++c)
    {
      const vtkIdType count = slots[c * numPoints + p];
      slots[c * numPoints + p] = offset; // where chunk c writes its faces of p
      offset += count;
    }
    this->PointFaceOffsets[p + 1] = offset;
  }
  this->PointFaces.Allocate(static_cast<size_t>(this->PointFaceOffsets[numPoints]));
  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      vtkIdType* next = slots.data() + c * numPoints;
      vtkIdType* out = this->PointFaces.data();
      for (vtkIdType f = c * chunkSize, last = std::min(numFaces, f + chunkSize); f < last; ++f)
      {
        forEachUse(f, [next, out, f](vtkIdType p) { out[next[p]++] = f; });
      }
    }
  });
}

void MeshTopology::BuildNeighbors(const double* points)
{
  const vtkIdType numPoints = this->NumberOfPoints;
  UninitializedArray<double> edgeLengthSums;
  edgeLengthSums.Allocate(static_cast<size_t>(numPoints));
  struct EdgeCounts
  {
    vtkIdType Boundary = 0;
    vtkIdType NonManifold = 0;
    vtkIdType Edges = 0;
    vtkIdType Unreferenced = 0;
    vtkIdType Overflowing = 0; // points with more neighbours than their slot holds
  };
  vtkSMPThreadLocal<EdgeCounts> edgeCounts;

  // Per point: the other end of each incident edge, once per face using that edge, sorted.
  auto gather = [this](vtkIdType p, std::vector<vtkIdType>& ends) {
    ends.clear();
    const vtkIdType* faces = this->PointFacesBegin(p);
    for (vtkIdType k = 0, nk = this->PointFaceCount(p); k < nk; ++k)
    {
      const vtkIdType* ids = this->FaceBegin(faces[k]);
      const vtkIdType n = this->FaceSize(faces[k]);
      for (vtkIdType j = 0; j < n; ++j)
      {
        if (ids[j] != p)
        {
          continue;
        }
        const vtkIdType prev = ids[j > 0 ? j - 1 : n - 1];
        const vtkIdType next = ids[j + 1 < n ? j + 1 : 0];
        if (prev != p)
        {
          ends.push_back(prev);
        }
        if (next != p)
        {
          ends.push_back(next);
        }
      }
    }
    // A few ends: insertion sort beats std::sort's set-up.
    for (size_t k = 1; k < ends.size(); ++k)
    {
      const vtkIdType e = ends[k];
      size_t m = k;
      for (; m > 0 && ends[m - 1] > e; --m)
      {
        ends[m] = ends[m - 1];
      }
      ends[m] = e;
    }
  };

  // The common case without the general gather: p inside a consistently oriented manifold fan
  // of triangles, where each neighbour follows p in one triangle and precedes it in another, so
  // that the sorted lists of followers and predecessors are equal and without repeats; they are
  // then the neighbours, each edge used twice. Returns the count, -1 when p is not such a point.
  auto fan = [this](vtkIdType p, vtkIdType* out) -> vtkIdType {
    constexpr vtkIdType Largest = 16;
    const vtkIdType nk = this->PointFaceCount(p);
    if (nk < 3 || nk > Largest)
    {
      return -1;
    }
    vtkIdType next[Largest], prev[Largest];
    const vtkIdType* faces = this->PointFacesBegin(p);
    for (vtkIdType k = 0; k < nk; ++k)
    {
      if (this->FaceSize(faces[k]) != 3)
      {
        return -1;
      }
      const vtkIdType* ids = this->FaceBegin(faces[k]);
      const int j = ids[0] == p ? 0 : (ids[1] == p ? 1 : 2);
      next[k] = ids[j == 2 ? 0 : j + 1];
      prev[k] = ids[j == 0 ? 2 : j - 1];
    }
    auto sort = [nk](vtkIdType* e) {
      for (vtkIdType k = 1; k < nk; ++k)
      {
        const vtkIdType x = e[k];
        vtkIdType m = k;
        for (; m > 0 && e[m - 1] > x; --m)
        {
          e[m] = e[m - 1];
        }
        e[m] = x;
      }
    };
    sort(next);
    sort(prev);
    for (vtkIdType k = 0; k < nk; ++k)
    {
      if (next[k] != prev[k] || next[k] == p || (k > 0 && next[k] == next[k - 1]))
      {
        return -1;
      }
    }
    std::copy(next, next + nk, out);
    return nk;
  };

  // One pass: count the distinct neighbours, classify points and edges, and write the
  // neighbours to their slot of one more than the point's faces.
  const size_t slotted = static_cast<size_t>(this->PointFaceOffsets[numPoints] + numPoints);
  this->PointNeighborOffsets.Allocate(static_cast<size_t>(numPoints));
  this->PointNeighborCounts.Allocate(static_cast<size_t>(numPoints));
  this->PointNeighbors.Allocate(slotted);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<vtkIdType> ends;
    EdgeCounts& local = edgeCounts.Local();
    double length = 0.0;
    auto edge = [&](vtkIdType p, vtkIdType e) {
      if (p < e)
      {
        const double* a = points + 3 * p;
        const double* b = points + 3 * e;
        length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
        ++local.Edges;
      }
    };
    for (vtkIdType p = begin; p < end; ++p)
    {
      const vtkIdType slot = this->PointFaceOffsets[p] + p;
      vtkIdType* out = this->PointNeighbors.data() + slot;
      const vtkIdType capacity = this->PointFaceCount(p) + 1;
      unsigned char flags = this->PointFaceCount(p) > 0 ? Referenced : 0;
      local.Unreferenced += flags ? 0 : 1;
      length = 0.0;
      vtkIdType distinct = fan(p, out);
      if (distinct >= 0)
      {
        for (vtkIdType k = 0; k < distinct; ++k)
        {
          edge(p, out[k]);
        }
      }
      else
      {
        gather(p, ends);
        distinct = 0;
        for (size_t k = 0; k < ends.size();)
        {
          size_t m = k;
          while (m < ends.size() && ends[m] == ends[k])
          {
            ++m;
          }
          const size_t uses = m - k;
          if (distinct < capacity)
          {
            out[distinct] = ends[k];
          }
          ++distinct;
          if (uses == 1)
          {
            flags |= OnBoundary;
            local.Boundary += p < ends[k] ? 1 : 0;
          }
          else if (uses > 2)
          {
            flags |= OnNonManifold;
            local.NonManifold += p < ends[k] ? 1 : 0;
          }
          edge(p, ends[k]);
          k = m;
        }
      }
      local.Overflowing += distinct > capacity ? 1 : 0;
      this->PointFlags[p] |= flags;
      edgeLengthSums[p] = length;
      this->PointNeighborOffsets[p] = slot;
      this->PointNeighborCounts[p] = static_cast<int>(distinct);
    }
  });

  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfEdges = 0;
  this->NumberOfUnreferencedPoints = 0;
  vtkIdType overflowing = 0;
  for (const EdgeCounts& local : edgeCounts)
  {
    this->NumberOfBoundaryEdges += local.Boundary;
    this->NumberOfNonManifoldEdges += local.NonManifold;
    this->NumberOfEdges += local.Edges;
    this->NumberOfUnreferencedPoints += local.Unreferenced;
    overflowing += local.Overflowing;
  }
  if (overflowing > 0)
  {
    // Non-manifold fans, rare: their neighbours after the slots, gathered again.
    size_t size = slotted;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      if (this->PointNeighborCounts[p] > this->PointFaceCount(p) + 1)
      {
        this->PointNeighborOffsets[p] = static_cast<vtkIdType>(size);
        size += static_cast<size_t>(this->PointNeighborCounts[p]);
      }
    }
    this->PointNeighbors.Grow(size);
    std::vector<vtkIdType> ends;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      if (this->PointNeighborCounts[p] > this->PointFaceCount(p) + 1)
      {
        gather(p, ends);
        std::unique_copy(
          ends.begin(), ends.end(), this->PointNeighbors.data() + this->PointNeighborOffsets[p]);
      }
    }
  }
  // Summed in point order: the same mean whatever the threads.
  double lengthSum = 0.0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    lengthSum += edgeLengthSums[p];
  }
  this->MeanEdgeLength = this->NumberOfEdges > 0 ? lengthSum / this->NumberOfEdges : 0.0;
}

void NeighborhoodCollector::Initialize(vtkIdType numberOfPoints)
{
  if (static_cast<vtkIdType>(this->Stamp.size()) != numberOfPoints)
  {
    this->Stamp.assign(static_cast<size_t>(numberOfPoints), 0);
    this->CurrentStamp = 0;
  }
}

void NeighborhoodCollector::NextStamp()
{
  if (++this->CurrentStamp == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->CurrentStamp = 1;
  }
}

void NeighborhoodCollector::Collect(const MeshTopology& topology, vtkIdType center, int rings)
{
  this->NextStamp();
  this->Center = center;
  this->Count = 0;
  this->RingEnds.clear();
  this->Stamp[center] = this->CurrentStamp;
  for (int r = 0; r < rings; ++r)
  {
    if (!this->Grow(topology))
    {
      break;
    }
  }
}

bool NeighborhoodCollector::Grow(const MeshTopology& topology)
{
  const size_t frontBegin = this->RingEnds.size() < 2 ? 0 : this->RingEnds[this->RingEnds.size() - 2];
  const size_t frontEnd = this->RingEnds.empty() ? 0 : this->RingEnds.back();
  const size_t before = this->Count;
  vtkIdType* out = this->Collected.data();
  size_t capacity = this->Collected.size();
  unsigned int* stamps = this->Stamp.data();
  const unsigned int stamp = this->CurrentStamp;
  size_t count = before;
  // Written always, counted when new: no branch to mispredict.
  auto visit = [&](vtkIdType q) {
    const vtkIdType* nbr = topology.NeighborsBegin(q);
    const vtkIdType nk = topology.NeighborCount(q);
    if (count + static_cast<size_t>(nk) > capacity)
    {
      this->Collected.resize(std::max(count + static_cast<size_t>(nk), 2 * capacity));
      out = this->Collected.data();
      capacity = this->Collected.size();
    }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC unroll 4
#endif
    for (vtkIdType k = 0; k < nk; ++k)
    {
      const vtkIdType j = nbr[k];
      const bool fresh = stamps[j] != stamp;
      stamps[j] = stamp;
      out[count] = j;
      count += fresh ? 1 : 0;
    }
  };
  if (this->RingEnds.empty())
  {
    visit(this->Center);
  }
  for (size_t k = frontBegin; k < frontEnd; ++k)
  {
    visit(out[k]);
  }
  this->Count = count;
  // The padding past the end: the centre, a valid id.
  if (count + Padding > this->Collected.size())
  {
    this->Collected.resize(count + Padding);
  }
  std::fill_n(this->Collected.data() + count, Padding, this->Center);
  if (count == before)
  {
    return false;
  }
  this->RingEnds.push_back(count);
  return true;
}

} // namespace polysmooth
