#include "vtkPolySmoothTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace polysmooth
{

std::vector<double> CopyPoints(vtkPolyData* input)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<size_t>(n));
  vtkPoints* points = input->GetPoints();
  if (points)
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
} // namespace

bool MeshTopology::Build(vtkPolyData* input, const double* points)
{
  this->NumberOfPoints = input->GetNumberOfPoints();
  const vtkIdType numPoints = this->NumberOfPoints;
  this->PointFlags.assign(static_cast<size_t>(numPoints), 0);
  this->NumberOfNonFinitePoints = 0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    if (!IsFinite(points + 3 * p))
    {
      this->PointFlags[p] |= NonFinite;
      ++this->NumberOfNonFinitePoints;
    }
  }

  this->FaceOffsets.assign(1, 0);
  this->FaceConnectivity.clear();
  this->FaceSourceCell.clear();
  this->NumberOfStripTriangles = 0;
  this->NumberOfNonPolygonalFaces = 0;
  this->NumberOfSkippedCells = 0;
  this->NumberOfNonFiniteFaces = 0;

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
  vtkIdType cellId = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkCellArray* polys = input->GetPolys();
  this->FaceConnectivity.reserve(static_cast<size_t>(polys->GetNumberOfConnectivityIds()));
  this->FaceOffsets.reserve(static_cast<size_t>(polys->GetNumberOfCells()) + 1);
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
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
      if (usable(ids, n))
      {
        if (n > 3)
        {
          ++this->NumberOfNonPolygonalFaces;
        }
        addFace(ids, n, cellId);
      }
    }
  }
  {
    vtkCellArray* strips = input->GetStrips();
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
  }

  // Drop faces that repeat an earlier face's vertex set: they would count twice in normals.
  this->BuildPointFaces();
  const vtkIdType numFaces = this->GetNumberOfFaces();
  std::vector<unsigned char> duplicate(static_cast<size_t>(numFaces), 0);
  vtkSMPTools::For(0, numFaces, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType f = begin; f < end; ++f)
    {
      const vtkIdType p = this->FaceBegin(f)[0];
      const vtkIdType* g = this->PointFacesBegin(p);
      for (vtkIdType k = 0, nk = this->PointFaceCount(p); k < nk && g[k] < f; ++k)
      {
        if (SameVertexSet(*this, f, g[k]))
        {
          duplicate[f] = 1;
          break;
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
        cells.push_back(this->FaceSourceCell[f]);
      }
    }
    this->FaceOffsets.swap(offsets);
    this->FaceConnectivity.swap(connectivity);
    this->FaceSourceCell.swap(cells);
    this->BuildPointFaces();
  }

  this->BuildNeighbors(points);
  return this->GetNumberOfFaces() > 0;
}

void MeshTopology::BuildPointFaces()
{
  const vtkIdType numPoints = this->NumberOfPoints;
  const vtkIdType numFaces = this->GetNumberOfFaces();
  this->PointFaceOffsets.assign(static_cast<size_t>(numPoints) + 1, 0);
  for (vtkIdType id : this->FaceConnectivity)
  {
    ++this->PointFaceOffsets[id + 1];
  }
  std::partial_sum(
    this->PointFaceOffsets.begin(), this->PointFaceOffsets.end(), this->PointFaceOffsets.begin());
  this->PointFaces.resize(this->FaceConnectivity.size());
  std::vector<vtkIdType> fill(this->PointFaceOffsets.begin(), this->PointFaceOffsets.end() - 1);
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    const vtkIdType* ids = this->FaceBegin(f);
    for (vtkIdType k = 0, n = this->FaceSize(f); k < n; ++k)
    {
      // A polygon listing one point twice is counted once for that point.
      const vtkIdType p = ids[k];
      if (fill[p] > this->PointFaceOffsets[p] && this->PointFaces[fill[p] - 1] == f)
      {
        continue;
      }
      this->PointFaces[fill[p]++] = f;
    }
  }
  // Compact away the slots left by repeated points.
  vtkIdType write = 0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    const vtkIdType begin = this->PointFaceOffsets[p];
    this->PointFaceOffsets[p] = write;
    for (vtkIdType k = begin; k < fill[p]; ++k)
    {
      this->PointFaces[write++] = this->PointFaces[k];
    }
  }
  this->PointFaceOffsets[numPoints] = write;
  this->PointFaces.resize(static_cast<size_t>(write));
}

void MeshTopology::BuildNeighbors(const double* points)
{
  const vtkIdType numPoints = this->NumberOfPoints;
  // Per point: the other end of each incident edge, once per face using that edge.
  std::vector<vtkIdType> counts(static_cast<size_t>(numPoints) + 1, 0);
  std::vector<unsigned char> flags(static_cast<size_t>(numPoints), 0);
  std::vector<vtkIdType> boundaryEdges(static_cast<size_t>(numPoints), 0);
  std::vector<vtkIdType> nonManifoldEdges(static_cast<size_t>(numPoints), 0);
  std::vector<double> edgeLengthSums(static_cast<size_t>(numPoints), 0.0);
  std::vector<vtkIdType> edgeCounts(static_cast<size_t>(numPoints), 0);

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
        const vtkIdType prev = ids[(j + n - 1) % n];
        const vtkIdType next = ids[(j + 1) % n];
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
    std::sort(ends.begin(), ends.end());
  };

  // Pass 1: count distinct neighbours and classify edges.
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<vtkIdType> ends;
    for (vtkIdType p = begin; p < end; ++p)
    {
      gather(p, ends);
      vtkIdType distinct = 0;
      for (size_t k = 0; k < ends.size();)
      {
        size_t m = k;
        while (m < ends.size() && ends[m] == ends[k])
        {
          ++m;
        }
        const size_t uses = m - k;
        ++distinct;
        if (uses == 1)
        {
          flags[p] |= OnBoundary;
          if (p < ends[k])
          {
            ++boundaryEdges[p];
          }
        }
        else if (uses > 2)
        {
          flags[p] |= OnNonManifold;
          if (p < ends[k])
          {
            ++nonManifoldEdges[p];
          }
        }
        if (p < ends[k])
        {
          const double* a = points + 3 * p;
          const double* b = points + 3 * ends[k];
          edgeLengthSums[p] += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
            (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
          ++edgeCounts[p];
        }
        k = m;
      }
      counts[p + 1] = distinct;
    }
  });

  std::partial_sum(counts.begin(), counts.end(), counts.begin());
  this->PointNeighborOffsets.swap(counts);
  this->PointNeighbors.resize(static_cast<size_t>(this->PointNeighborOffsets[numPoints]));

  // Pass 2: write the distinct neighbours.
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<vtkIdType> ends;
    for (vtkIdType p = begin; p < end; ++p)
    {
      gather(p, ends);
      auto last = std::unique(ends.begin(), ends.end());
      std::copy(ends.begin(), last, this->PointNeighbors.begin() + this->PointNeighborOffsets[p]);
    }
  });

  this->NumberOfBoundaryEdges = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfEdges = 0;
  this->NumberOfUnreferencedPoints = 0;
  double lengthSum = 0.0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    this->PointFlags[p] |= flags[p];
    if (this->PointFaceCount(p) > 0)
    {
      this->PointFlags[p] |= Referenced;
    }
    else
    {
      ++this->NumberOfUnreferencedPoints;
    }
    this->NumberOfBoundaryEdges += boundaryEdges[p];
    this->NumberOfNonManifoldEdges += nonManifoldEdges[p];
    this->NumberOfEdges += edgeCounts[p];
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
  this->Collected.clear();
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
  const size_t before = this->Collected.size();
  auto visit = [&](vtkIdType q) {
    const vtkIdType* nbr = topology.NeighborsBegin(q);
    for (vtkIdType k = 0, nk = topology.NeighborCount(q); k < nk; ++k)
    {
      if (this->Stamp[nbr[k]] != this->CurrentStamp)
      {
        this->Stamp[nbr[k]] = this->CurrentStamp;
        this->Collected.push_back(nbr[k]);
      }
    }
  };
  if (this->RingEnds.empty())
  {
    visit(this->Center);
  }
  else
  {
    for (size_t k = frontBegin; k < frontEnd; ++k)
    {
      visit(this->Collected[k]);
    }
  }
  if (this->Collected.size() == before)
  {
    return false;
  }
  this->RingEnds.push_back(this->Collected.size());
  return true;
}

} // namespace polysmooth
