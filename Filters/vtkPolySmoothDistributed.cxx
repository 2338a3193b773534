#include "vtkPolySmoothDistributed.h"

#include "vtkPolySmoothTopology.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace polysmooth {
namespace {
// Tags of the point-to-point messages (any value unlikely to clash with the pipeline's own).
constexpr int SetupTag = 9187301;
constexpr int ValuesTag = 9187302;
constexpr int LayersTag = 9187303; // and the next

// Blocking pairwise exchange with every partner, in increasing partner rank; of each pair the
// lower rank sends first. Every rank visits its pairs in the same global (min, max) order, so the
// smallest unfinished pair can always complete: no deadlock.
template <typename T, typename SendFn, typename RecvFn>
void PairwiseExchange(vtkMultiProcessController* controller, const std::vector<int>& partners,
  const std::vector<vtkIdType>& sendLengths, const std::vector<vtkIdType>& recvLengths, int tag,
  SendFn&& packed, RecvFn&& unpack)
{
  const int me = controller->GetLocalProcessId();
  std::vector<T> in;
  for (size_t k = 0; k < partners.size(); ++k)
  {
    const int other = partners[k];
    const std::vector<T>& out = packed(k);
    in.resize(static_cast<size_t>(recvLengths[k]));
    auto doSend = [&]() {
      if (sendLengths[k] > 0)
      {
        controller->Send(out.data(), sendLengths[k], other, tag);
      }
    };
    auto doRecv = [&]() {
      if (recvLengths[k] > 0)
      {
        controller->Receive(in.data(), recvLengths[k], other, tag);
      }
    };
    if (me < other)
    {
      doSend();
      doRecv();
    }
    else
    {
      doRecv();
      doSend();
    }
    unpack(k, in);
  }
}

// Copy of @p src whose tuple k is tuple order[k] of the source (zeros where order[k] < 0), every
// array, same active attributes.
void PermuteAttributes(
  vtkDataSetAttributes* src, vtkDataSetAttributes* dst, const std::vector<vtkIdType>& order)
{
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(static_cast<vtkIdType>(order.size()));
  std::copy(order.begin(), order.end(), ids->GetPointer(0));
  for (int a = 0; a < src->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = src->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> out = vtk::TakeSmartPointer(in->NewInstance());
    out->SetName(in->GetName());
    out->SetNumberOfComponents(in->GetNumberOfComponents());
    out->SetNumberOfTuples(static_cast<vtkIdType>(order.size()));
    if (std::any_of(order.begin(), order.end(), [](vtkIdType k) { return k < 0; }))
    {
      // Tuples of points and cells the piece did not have (CompleteLayers): zeros.
      if (vtkDataArray* values = vtkDataArray::SafeDownCast(out))
      {
        values->Fill(0.0);
      }
      for (size_t k = 0; k < order.size(); ++k)
      {
        if (order[k] >= 0)
        {
          out->SetTuple(static_cast<vtkIdType>(k), order[k], in);
        }
      }
    }
    else if (!order.empty())
    {
      in->GetTuples(ids, out);
    }
    dst->AddArray(out);
  }
  for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
  {
    vtkAbstractArray* active = src->GetAbstractAttribute(t);
    if (active && active->GetName())
    {
      dst->SetActiveAttribute(active->GetName(), t);
    }
  }
}

// Cell @p c of @p from, its point ids mapped by @p newId, appended to @p to.
void AppendMapped(vtkCellArray* from, vtkIdType c, const std::vector<vtkIdType>& newId,
  vtkCellArray* to, std::vector<vtkIdType>& mapped)
{
  vtkIdType npts;
  const vtkIdType* pts;
  from->GetCellAtId(c, npts, pts);
  mapped.resize(static_cast<size_t>(npts));
  for (vtkIdType k = 0; k < npts; ++k)
  {
    mapped[k] = newId[pts[k]];
  }
  to->InsertNextCell(npts, mapped.data());
}

// @p out gets the four cell blocks (verts, lines, polys, strips), the cell data of @p source in
// @p cellOrder and its field data.
void SetCells(vtkPolyData* out, vtkSmartPointer<vtkCellArray> blocks[4], vtkPolyData* source,
  const std::vector<vtkIdType>& cellOrder)
{
  out->SetVerts(blocks[0]);
  out->SetLines(blocks[1]);
  out->SetPolys(blocks[2]);
  out->SetStrips(blocks[3]);
  PermuteAttributes(source->GetCellData(), out->GetCellData(), cellOrder);
  out->GetFieldData()->ShallowCopy(source->GetFieldData());
}

// The piece with points in increasing global id and cells in increasing global cell id (by
// their sorted point global ids without global cell ids), each cell type on its own. Points
// sharing a global id are merged into one (the owned copy if there is one), cells sharing a
// global cell id likewise: ghost layers met from two sides can bring a point or cell twice.
vtkSmartPointer<vtkPolyData> Renumber(vtkPolyData* input, const std::vector<vtkIdType>& gids,
  vtkIdType& merged, std::vector<vtkIdType>& order, std::vector<vtkIdType>& cellOrder)
{
  const vtkIdType numInput = input->GetNumberOfPoints();
  std::vector<vtkIdType> sorted(static_cast<size_t>(numInput));
  std::iota(sorted.begin(), sorted.end(), 0);
  std::stable_sort(
    sorted.begin(), sorted.end(), [&](vtkIdType a, vtkIdType b) { return gids[a] < gids[b]; });
  vtkUnsignedCharArray* pointGhosts = input->GetPointGhostArray();
  auto isGhost = [](vtkUnsignedCharArray* ghosts, vtkIdType id, unsigned char flag) {
    return ghosts && (ghosts->GetValue(id) & flag) != 0;
  };
  order.clear(); // representative input point of each output point
  std::vector<vtkIdType> newId(sorted.size());
  for (size_t k = 0; k < sorted.size();)
  {
    size_t end = k;
    vtkIdType representative = sorted[k];
    while (end < sorted.size() && gids[sorted[end]] == gids[sorted[k]])
    {
      if (isGhost(pointGhosts, representative, vtkDataSetAttributes::DUPLICATEPOINT) &&
        !isGhost(pointGhosts, sorted[end], vtkDataSetAttributes::DUPLICATEPOINT))
      {
        representative = sorted[end];
      }
      newId[sorted[end]] = static_cast<vtkIdType>(order.size());
      ++end;
    }
    order.push_back(representative);
    k = end;
  }
  const vtkIdType numPoints = static_cast<vtkIdType>(order.size());
  merged = numInput - numPoints;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (vtkPoints* inPoints = input->GetPoints())
  {
    vtkNew<vtkPoints> points;
    points->SetDataType(inPoints->GetDataType());
    points->SetNumberOfPoints(numPoints);
    vtkNew<vtkIdList> ids;
    ids->SetNumberOfIds(numPoints);
    std::copy(order.begin(), order.end(), ids->GetPointer(0));
    if (numPoints > 0)
    {
      inPoints->GetData()->GetTuples(ids, points->GetData());
    }
    out->SetPoints(points);
  }
  PermuteAttributes(input->GetPointData(), out->GetPointData(), order);

  vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds();
  if (cellIds && cellIds->GetNumberOfComponents() != 1)
  {
    cellIds = nullptr;
  }
  cellOrder.clear(); // input cell of each output cell
  vtkIdType first = 0; // id of the block's first cell: verts, lines, polys, strips
  vtkCellArray* blocks[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
    input->GetStrips() };
  vtkSmartPointer<vtkCellArray> renumbered[4];
  for (int b = 0; b < 4; ++b)
  {
    renumbered[b] = vtkSmartPointer<vtkCellArray>::New();
    vtkCellArray* cells = blocks[b];
    const vtkIdType numCells = cells ? cells->GetNumberOfCells() : 0;
    std::vector<std::vector<vtkIdType>> keys(static_cast<size_t>(numCells));
    std::vector<vtkIdType> local(static_cast<size_t>(numCells));
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      cells->GetCellAtId(c, npts, pts);
      if (cellIds)
      {
        keys[c].push_back(static_cast<vtkIdType>(cellIds->GetTuple1(first + c)));
      }
      else
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          keys[c].push_back(gids[pts[k]]);
        }
        std::sort(keys[c].begin(), keys[c].end());
      }
    }
    std::iota(local.begin(), local.end(), 0);
    std::stable_sort(
      local.begin(), local.end(), [&](vtkIdType a, vtkIdType b) { return keys[a] < keys[b]; });
    std::vector<vtkIdType> mapped;
    vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
    for (size_t k = 0; k < local.size(); ++k)
    {
      const vtkIdType c = local[k];
      if (cellIds && k > 0 && keys[c] == keys[local[k - 1]])
      {
        // The same global cell again: keep one (the owned copy when the first is a ghost).
        if (isGhost(cellGhosts, cellOrder.back(), vtkDataSetAttributes::DUPLICATECELL) &&
          !isGhost(cellGhosts, first + c, vtkDataSetAttributes::DUPLICATECELL))
        {
          cellOrder.back() = first + c;
        }
        ++merged;
        continue;
      }
      AppendMapped(cells, c, newId, renumbered[b], mapped);
      cellOrder.push_back(first + c);
    }
    first += numCells;
  }
  SetCells(out, renumbered, input, cellOrder);
  return out;
}
// The faces (polygons and strips) of a piece over its distinct global point ids, which
// CompleteLayers grows by the faces other ranks own.
struct Shell
{
  std::vector<vtkIdType> Gid;               // per distinct point
  std::vector<double> Xyz;                  // per distinct point
  std::vector<unsigned char> Owned;         // per distinct point: some copy is not a ghost
  std::unordered_map<vtkIdType, vtkIdType> Index; // global id -> distinct point
  std::vector<std::vector<vtkIdType>> Incident;   // per distinct point: its faces
  std::vector<std::vector<vtkIdType>> Faces;      // per face: its distinct points
  std::vector<unsigned char> Block;         // per face: 2 polygon, 3 strip
  std::vector<unsigned char> OwnedFace;     // per face: not a ghost cell of the piece
  std::vector<vtkIdType> FaceGid;           // per face: global cell id, or -1

  vtkIdType AddPoint(vtkIdType gid, const double xyz[3], bool owned)
  {
    auto found = this->Index.emplace(gid, static_cast<vtkIdType>(this->Gid.size()));
    if (found.second)
    {
      this->Gid.push_back(gid);
      this->Xyz.insert(this->Xyz.end(), xyz, xyz + 3);
      this->Owned.push_back(owned ? 1 : 0);
      this->Incident.emplace_back();
    }
    else if (owned)
    {
      this->Owned[found.first->second] = 1;
    }
    return found.first->second;
  }

  void AddFace(std::vector<vtkIdType> points, unsigned char block, bool owned, vtkIdType gid)
  {
    const vtkIdType f = static_cast<vtkIdType>(this->Faces.size());
    for (size_t k = 0; k < points.size(); ++k)
    {
      if (std::find(points.begin(), points.begin() + k, points[k]) == points.begin() + k)
      {
        this->Incident[points[k]].push_back(f);
      }
    }
    this->Faces.push_back(std::move(points));
    this->Block.push_back(block);
    this->OwnedFace.push_back(owned ? 1 : 0);
    this->FaceGid.push_back(gid);
  }

  // Whether the piece has a face of that block on the same global points already.
  bool HasFace(const std::vector<vtkIdType>& points, unsigned char block) const
  {
    std::vector<vtkIdType> key(points), other;
    std::sort(key.begin(), key.end());
    for (vtkIdType f : this->Incident[points[0]])
    {
      if (this->Block[f] != block || this->Faces[f].size() != points.size())
      {
        continue;
      }
      other = this->Faces[f];
      std::sort(other.begin(), other.end());
      if (other == key)
      {
        return true;
      }
    }
    return false;
  }
};

// Collective. The piece @p input (global point ids @p gids, one per input point) grown, in
// @p rounds rounds, by the faces other ranks own, until every point within rounds - 1 rings of
// an owned point has all its faces: round k asks every rank for its owned faces around the
// points k - 1 rings from the owned ones (rings counted over the faces the piece has by then,
// which are exact up to k - 1 rings once the rounds before are done). This is what
// vtkGhostCellsGenerator should give with that many levels, and does not always give in VTK 9.2
// where three or more pieces meet. Returns nullptr when this rank gains no face; otherwise the input
// with the new points and faces appended (ghosts: DUPLICATEPOINT, DUPLICATECELL; their other
// point and cell values zero) and @p addedCells flags the new cells.
vtkSmartPointer<vtkPolyData> CompleteLayers(vtkMultiProcessController* controller,
  vtkPolyData* input, const std::vector<vtkIdType>& gids, int rounds,
  std::vector<unsigned char>& addedCells)
{
  const int size = controller->GetNumberOfProcesses();
  const int me = controller->GetLocalProcessId();
  const vtkIdType numInput = input ? input->GetNumberOfPoints() : 0;
  vtkUnsignedCharArray* pointGhosts = input ? input->GetPointGhostArray() : nullptr;
  vtkUnsignedCharArray* cellGhosts = input ? input->GetCellGhostArray() : nullptr;
  vtkDataArray* cellIds = input ? input->GetCellData()->GetGlobalIds() : nullptr;
  if (cellIds && cellIds->GetNumberOfComponents() != 1)
  {
    cellIds = nullptr;
  }

  Shell shell;
  std::vector<vtkIdType> distinct(static_cast<size_t>(numInput));
  for (vtkIdType p = 0; p < numInput; ++p)
  {
    double xyz[3];
    input->GetPoint(p, xyz);
    const bool ghost =
      pointGhosts && (pointGhosts->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT);
    distinct[p] = shell.AddPoint(gids[p], xyz, !ghost);
  }
  const vtkIdType numDistinct = static_cast<vtkIdType>(shell.Gid.size());
  vtkCellArray* blocks[2] = { input ? input->GetPolys() : nullptr,
    input ? input->GetStrips() : nullptr };
  vtkIdType first = input ? input->GetNumberOfVerts() + input->GetNumberOfLines() : 0;
  for (int b = 0; b < 2; ++b)
  {
    const vtkIdType numCells = blocks[b] ? blocks[b]->GetNumberOfCells() : 0;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      blocks[b]->GetCellAtId(c, npts, pts);
      if (npts < 1)
      {
        continue;
      }
      std::vector<vtkIdType> points(static_cast<size_t>(npts));
      for (vtkIdType k = 0; k < npts; ++k)
      {
        points[k] = distinct[pts[k]];
      }
      const vtkIdType cell = first + c;
      const bool ghost =
        cellGhosts && (cellGhosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL);
      shell.AddFace(std::move(points), static_cast<unsigned char>(2 + b), !ghost,
        cellIds ? static_cast<vtkIdType>(cellIds->GetTuple1(cell)) : -1);
    }
    first += numCells;
  }
  const vtkIdType numFaces = static_cast<vtkIdType>(shell.Faces.size());

  // Round k asks for the points k - 1 rings from the owned ones: the owned points first, then
  // those the faces of the points asked last round reach for the first time (their faces are
  // all there by then, so these rings are the whole surface's).
  std::vector<unsigned char> reached(static_cast<size_t>(numDistinct), 0);
  std::vector<vtkIdType> request;
  for (vtkIdType p = 0; p < numDistinct; ++p)
  {
    if (shell.Owned[p])
    {
      reached[p] = 1;
      request.push_back(p);
    }
  }
  long long gained = 0;
  for (int round = 1; round <= rounds; ++round)
  {
    if (round > 1)
    {
      reached.resize(shell.Gid.size(), 0);
      std::vector<vtkIdType> next;
      for (vtkIdType p : request)
      {
        for (vtkIdType f : shell.Incident[p])
        {
          for (vtkIdType q : shell.Faces[f])
          {
            if (!reached[q])
            {
              reached[q] = 1;
              next.push_back(q);
            }
          }
        }
      }
      std::sort(next.begin(), next.end());
      request.swap(next);
    }
    std::vector<vtkIdType> requestIds(request.size());
    for (size_t k = 0; k < request.size(); ++k)
    {
      requestIds[k] = shell.Gid[request[k]];
    }
    std::vector<vtkIdType> lengths(static_cast<size_t>(size), 0);
    const vtkIdType myLength = static_cast<vtkIdType>(requestIds.size());
    controller->AllGather(&myLength, lengths.data(), 1);
    std::vector<vtkIdType> offsets(static_cast<size_t>(size) + 1, 0);
    std::partial_sum(lengths.begin(), lengths.end(), offsets.begin() + 1);
    if (offsets[size] == 0)
    {
      break; // every piece holds all it can reach
    }
    std::vector<vtkIdType> requests(static_cast<size_t>(std::max<vtkIdType>(offsets[size], 1)));
    controller->AllGatherV(
      requestIds.data(), requests.data(), myLength, lengths.data(), offsets.data());

    // Answers: the faces this rank owns around the points each other rank asked for, as
    // (block, size, global cell id, global point ids...) and the points' coordinates.
    std::vector<std::vector<vtkIdType>> replyIds(static_cast<size_t>(size));
    std::vector<std::vector<double>> replyXyz(static_cast<size_t>(size));
    std::vector<int> sentTo(static_cast<size_t>(numFaces), -1);
    for (int s = 0; s < size; ++s)
    {
      if (s == me)
      {
        continue;
      }
      for (vtkIdType k = offsets[s]; k < offsets[s + 1]; ++k)
      {
        auto it = shell.Index.find(requests[k]);
        if (it == shell.Index.end())
        {
          continue;
        }
        for (vtkIdType f : shell.Incident[it->second])
        {
          if (f >= numFaces || !shell.OwnedFace[f] || sentTo[f] == s)
          {
            continue;
          }
          sentTo[f] = s;
          const std::vector<vtkIdType>& points = shell.Faces[f];
          replyIds[s].push_back(shell.Block[f]);
          replyIds[s].push_back(static_cast<vtkIdType>(points.size()));
          replyIds[s].push_back(shell.FaceGid[f]);
          for (vtkIdType q : points)
          {
            replyIds[s].push_back(shell.Gid[q]);
            replyXyz[s].insert(
              replyXyz[s].end(), shell.Xyz.begin() + 3 * q, shell.Xyz.begin() + 3 * (q + 1));
          }
        }
      }
    }
    // counts[2 (r size + s) + j]: lengths of rank r's answer to rank s (ids, coordinates).
    std::vector<long long> mine(static_cast<size_t>(2 * size * size), 0), counts(mine.size(), 0);
    for (int s = 0; s < size; ++s)
    {
      mine[2 * (static_cast<size_t>(me) * size + s)] = static_cast<long long>(replyIds[s].size());
      mine[2 * (static_cast<size_t>(me) * size + s) + 1] =
        static_cast<long long>(replyXyz[s].size());
    }
    controller->AllReduce(
      mine.data(), counts.data(), static_cast<vtkIdType>(mine.size()), vtkCommunicator::SUM_OP);
    std::vector<int> partners;
    std::vector<vtkIdType> sendIds, recvIds, sendXyz, recvXyz;
    for (int r = 0; r < size; ++r)
    {
      const size_t out = 2 * (static_cast<size_t>(me) * size + r);
      const size_t in = 2 * (static_cast<size_t>(r) * size + me);
      if (r != me && (counts[out] > 0 || counts[in] > 0))
      {
        partners.push_back(r);
        sendIds.push_back(counts[out]);
        sendXyz.push_back(counts[out + 1]);
        recvIds.push_back(counts[in]);
        recvXyz.push_back(counts[in + 1]);
      }
    }
    std::vector<std::vector<vtkIdType>> gotIds(partners.size());
    std::vector<std::vector<double>> gotXyz(partners.size());
    PairwiseExchange<vtkIdType>(
      controller, partners, sendIds, recvIds, LayersTag,
      [&](size_t k) -> const std::vector<vtkIdType>& { return replyIds[partners[k]]; },
      [&](size_t k, const std::vector<vtkIdType>& in) { gotIds[k] = in; });
    PairwiseExchange<double>(
      controller, partners, sendXyz, recvXyz, LayersTag + 1,
      [&](size_t k) -> const std::vector<double>& { return replyXyz[partners[k]]; },
      [&](size_t k, const std::vector<double>& in) { gotXyz[k] = in; });

    for (size_t k = 0; k < partners.size(); ++k)
    {
      const std::vector<vtkIdType>& ids = gotIds[k];
      const double* xyz = gotXyz[k].data();
      for (size_t at = 0; at + 3 <= ids.size();)
      {
        const unsigned char block = static_cast<unsigned char>(ids[at]);
        const size_t npts = static_cast<size_t>(ids[at + 1]);
        const vtkIdType faceGid = ids[at + 2];
        std::vector<vtkIdType> points(npts);
        for (size_t j = 0; j < npts; ++j)
        {
          points[j] = shell.AddPoint(ids[at + 3 + j], xyz, false);
          xyz += 3;
        }
        at += 3 + npts;
        if (!shell.HasFace(points, block))
        {
          shell.AddFace(std::move(points), block, false, faceGid);
          ++gained;
        }
      }
    }
  }
  if (gained == 0)
  {
    return nullptr;
  }

  // The input, then the new points and faces.
  const vtkIdType numPoints = numInput + static_cast<vtkIdType>(shell.Gid.size()) - numDistinct;
  std::vector<vtkIdType> at(shell.Gid.size()); // distinct point -> point of the result
  for (vtkIdType p = numInput - 1; p >= 0; --p)
  {
    at[distinct[p]] = p;
  }
  for (vtkIdType q = numDistinct; q < static_cast<vtkIdType>(shell.Gid.size()); ++q)
  {
    at[q] = numInput + (q - numDistinct);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(input && input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_DOUBLE);
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType p = 0; p < numInput; ++p)
  {
    points->SetPoint(p, input->GetPoint(p));
  }
  for (vtkIdType q = numDistinct; q < static_cast<vtkIdType>(shell.Gid.size()); ++q)
  {
    points->SetPoint(at[q], shell.Xyz.data() + 3 * q);
  }
  out->SetPoints(points);
  std::vector<vtkIdType> order(static_cast<size_t>(numPoints), -1);
  std::iota(order.begin(), order.begin() + numInput, 0);
  PermuteAttributes(input->GetPointData(), out->GetPointData(), order);
  vtkUnsignedCharArray* ghosts = out->GetPointGhostArray();
  if (!ghosts)
  {
    ghosts = out->AllocatePointGhostArray();
  }
  vtkDataArray* outIds = out->GetPointData()->GetGlobalIds();
  for (vtkIdType q = numDistinct; q < static_cast<vtkIdType>(shell.Gid.size()); ++q)
  {
    ghosts->SetValue(at[q], vtkDataSetAttributes::DUPLICATEPOINT);
    outIds->SetTuple1(at[q], static_cast<double>(shell.Gid[q]));
  }

  std::vector<vtkIdType> cellOrder;
  const vtkIdType numOther = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (vtkIdType c = 0; c < numOther; ++c)
  {
    cellOrder.push_back(c);
  }
  vtkSmartPointer<vtkCellArray> grown[2];
  vtkIdType firstInput = numOther;
  std::vector<vtkIdType> newCellGid;
  for (int b = 0; b < 2; ++b)
  {
    grown[b] = vtkSmartPointer<vtkCellArray>::New();
    if (blocks[b])
    {
      grown[b]->DeepCopy(blocks[b]);
    }
    const vtkIdType numCells = blocks[b] ? blocks[b]->GetNumberOfCells() : 0;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      cellOrder.push_back(firstInput + c);
    }
    firstInput += numCells;
    std::vector<vtkIdType> ids;
    for (vtkIdType f = numFaces; f < static_cast<vtkIdType>(shell.Faces.size()); ++f)
    {
      if (shell.Block[f] != 2 + b)
      {
        continue;
      }
      ids.clear();
      for (vtkIdType q : shell.Faces[f])
      {
        ids.push_back(at[q]);
      }
      grown[b]->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      cellOrder.push_back(-1);
      newCellGid.push_back(shell.FaceGid[f]);
    }
  }
  if (input->GetVerts())
  {
    out->SetVerts(input->GetVerts());
  }
  if (input->GetLines())
  {
    out->SetLines(input->GetLines());
  }
  out->SetPolys(grown[0]);
  out->SetStrips(grown[1]);
  PermuteAttributes(input->GetCellData(), out->GetCellData(), cellOrder);
  vtkUnsignedCharArray* cellFlags = out->GetCellGhostArray();
  if (!cellFlags)
  {
    cellFlags = out->AllocateCellGhostArray();
  }
  vtkDataArray* outCellIds = out->GetCellData()->GetGlobalIds();
  addedCells.assign(cellOrder.size(), 0);
  size_t added = 0;
  for (size_t c = 0; c < cellOrder.size(); ++c)
  {
    if (cellOrder[c] < 0)
    {
      addedCells[c] = 1;
      cellFlags->SetValue(static_cast<vtkIdType>(c), vtkDataSetAttributes::DUPLICATECELL);
      if (outCellIds)
      {
        outCellIds->SetTuple1(static_cast<vtkIdType>(c), static_cast<double>(newCellGid[added]));
      }
      ++added;
    }
  }
  out->GetFieldData()->ShallowCopy(input->GetFieldData());
  return out;
}
} // namespace

//------------------------------------------------------------------------------
vtkMultiProcessController* GetParallelController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return (controller && controller->GetNumberOfProcesses() > 1) ? controller : nullptr;
}

//------------------------------------------------------------------------------
void RequestGhostLevels(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int levels, int port)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[port]->GetInformationObject(0);
  if (!inInfo || !outInfo)
  {
    return;
  }
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!GetParallelController())
  {
    return; // serial: nothing changes (ghosts would be smoothed as owned points)
  }
  const int downstream = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  const int upstream = inInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? inInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), std::max({ levels, downstream, upstream }));
}

//------------------------------------------------------------------------------
vtkPolyData* DistributedMesh::Initialize(vtkPolyData* input, vtkAlgorithm* self, int rings)
{
  this->Piece = nullptr;
  this->AddedPoints.clear();
  this->AddedCells.clear();
  this->Controller = nullptr;
  this->NumberOfProcesses = 1;
  this->LocalProcessId = 0;
  this->NumberOfGhostPoints = 0;
  this->Ghost.clear();
  this->GhostCells.clear();
  this->GlobalIds.clear();
  this->Partners.clear();
  this->Send.clear();
  this->Recv.clear();

  vtkMultiProcessController* controller = GetParallelController();
  if (!controller)
  {
    return input;
  }
  const int size = controller->GetNumberOfProcesses();
  const int me = controller->GetLocalProcessId();
  vtkIdType numPoints = input ? input->GetNumberOfPoints() : 0;
  vtkPolyData* original = input;

  std::vector<vtkIdType> gids(static_cast<size_t>(numPoints), -1);
  // The piece to work on: @p raw, whose points have the global ids @p ids, canonically
  // numbered; gids then lists the piece's global ids, one per point, increasing.
  std::vector<vtkIdType> order, cellOrder;
  const auto renumber = [&](vtkPolyData* raw, const std::vector<vtkIdType>& ids) {
    gids = ids;
    vtkIdType merged = 0;
    this->Piece = Renumber(raw, gids, merged, order, cellOrder);
    input = this->Piece;
    numPoints = input->GetNumberOfPoints();
    std::sort(gids.begin(), gids.end());
    gids.erase(std::unique(gids.begin(), gids.end()), gids.end());
  };
  const auto readIds = [](vtkPolyData* data) {
    vtkDataArray* array = data->GetPointData()->GetGlobalIds();
    std::vector<vtkIdType> ids(static_cast<size_t>(data->GetNumberOfPoints()));
    for (size_t p = 0; p < ids.size(); ++p)
    {
      ids[p] = static_cast<vtkIdType>(array->GetTuple1(static_cast<vtkIdType>(p)));
    }
    return ids;
  };
  std::vector<vtkIdType> inputIds; // the global id of each input point
  vtkDataArray* globalIds = input ? input->GetPointData()->GetGlobalIds() : nullptr;
  if (globalIds && globalIds->GetNumberOfComponents() == 1)
  {
    inputIds = readIds(input);
    // Work on the canonically numbered piece from here on.
    renumber(input, inputIds);
  }
  else
  {
    globalIds = nullptr;
  }

  // Owned and ghost points.
  std::vector<unsigned char> ghost;
  std::vector<vtkIdType> ghostPoints;
  auto findGhosts = [&]() {
    ghost.assign(static_cast<size_t>(numPoints), 0);
    ghostPoints.clear();
    vtkUnsignedCharArray* ghosts = input ? input->GetPointGhostArray() : nullptr;
    for (vtkIdType p = 0; ghosts && p < numPoints; ++p)
    {
      if (ghosts->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT)
      {
        ghost[p] = 1;
        ghostPoints.push_back(p);
      }
    }
  };
  findGhosts();

  // Does any rank have ghosts, and does every rank with points have global ids?
  long long local[3] = { static_cast<long long>(ghostPoints.size()),
    (numPoints > 0 && !globalIds) ? 1 : 0, numPoints > 0 ? 1 : 0 };
  long long global[3] = { 0, 0, 0 };
  controller->AllReduce(local, global, 3, vtkCommunicator::SUM_OP);
  if (global[0] == 0)
  {
    // Nothing to exchange: one rank holds the whole surface, or nobody made ghosts. Reductions
    // still make the figures global.
    if (global[2] > 1 && me == 0)
    {
      vtkWarningWithObjectMacro(self,
        << global[2]
        << " ranks hold pieces of the surface but none has ghost points: each piece is processed "
           "alone (differing from the serial result near its borders) and points shared by "
           "pieces are counted by each. Put vtkGhostCellsGenerator (ParaView: Ghost Cells "
           "Generator) in "
           "front of the filter.");
    }
    this->Controller = controller;
    this->NumberOfProcesses = size;
    this->LocalProcessId = me;
    if (globalIds)
    {
      this->GlobalIds.swap(gids);
    }
    return input;
  }
  if (global[1] > 0)
  {
    vtkErrorWithObjectMacro(self,
      "The distributed input has ghost points but "
        << global[1]
        << " ranks have no global point ids (a GlobalIds point array) to match them by. Generate "
           "them first (vtkGenerateGlobalIds, ParaView's \"Generate Global Ids\"); each "
           "piece is now processed alone and differs from the serial result near its borders.");
    this->Piece = nullptr;
    return original;
  }

  if (rings > 0)
  {
    // The faces within reach that the ghost layers lack, from the ranks that own them.
    std::vector<unsigned char> addedCells;
    vtkSmartPointer<vtkPolyData> grown =
      CompleteLayers(controller, original, inputIds, rings + 1, addedCells);
    if (grown)
    {
      renumber(grown, readIds(grown));
      const vtkIdType numOriginal = original->GetNumberOfPoints();
      this->AddedPoints.resize(order.size());
      for (size_t p = 0; p < order.size(); ++p)
      {
        this->AddedPoints[p] = order[p] >= numOriginal ? 1 : 0;
      }
      this->AddedCells.resize(cellOrder.size());
      for (size_t c = 0; c < cellOrder.size(); ++c)
      {
        this->AddedCells[c] = addedCells[cellOrder[c]];
      }
      findGhosts();
    }
  }

  // All ghost ids of all ranks.
  std::vector<vtkIdType> lengths(static_cast<size_t>(size), 0);
  vtkIdType myLength = static_cast<vtkIdType>(ghostPoints.size());
  controller->AllGather(&myLength, lengths.data(), 1);
  std::vector<vtkIdType> offsets(static_cast<size_t>(size) + 1, 0);
  std::partial_sum(lengths.begin(), lengths.end(), offsets.begin() + 1);
  std::vector<vtkIdType> myGhostIds(ghostPoints.size());
  for (size_t k = 0; k < ghostPoints.size(); ++k)
  {
    myGhostIds[k] = gids[ghostPoints[k]];
  }
  std::vector<vtkIdType> allGhostIds(static_cast<size_t>(std::max<vtkIdType>(offsets[size], 1)));
  controller->AllGatherV(
    myGhostIds.data(), allGhostIds.data(), myLength, lengths.data(), offsets.data());

  // Which of the other ranks' ghosts do I own?
  std::unordered_map<vtkIdType, vtkIdType> owned;
  owned.reserve(static_cast<size_t>(numPoints - myLength));
  long long duplicates = 0;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    if (!ghost[p] && !owned.emplace(gids[p], p).second)
    {
      ++duplicates;
    }
  }
  std::vector<std::vector<vtkIdType>> sendLocal(static_cast<size_t>(size));
  std::vector<std::vector<vtkIdType>> sendIndex(static_cast<size_t>(size));
  for (int s = 0; s < size; ++s)
  {
    if (s == me)
    {
      continue;
    }
    for (vtkIdType k = offsets[s]; k < offsets[s + 1]; ++k)
    {
      auto it = owned.find(allGhostIds[k]);
      if (it != owned.end())
      {
        sendLocal[s].push_back(it->second);
        sendIndex[s].push_back(k - offsets[s]);
      }
    }
  }
  // counts[r * size + s]: ghosts of s owned by r.
  std::vector<long long> mine(static_cast<size_t>(size) * size, 0), counts(mine.size(), 0);
  for (int s = 0; s < size; ++s)
  {
    mine[static_cast<size_t>(me) * size + s] = static_cast<long long>(sendLocal[s].size());
  }
  controller->AllReduce(
    mine.data(), counts.data(), static_cast<vtkIdType>(mine.size()), vtkCommunicator::SUM_OP);
  long long localDuplicates = duplicates, globalDuplicates = 0;
  controller->AllReduce(&localDuplicates, &globalDuplicates, 1, vtkCommunicator::SUM_OP);
  long long mismatched = 0;
  for (int s = 0; s < size; ++s)
  {
    long long sum = 0;
    for (int r = 0; r < size; ++r)
    {
      sum += counts[static_cast<size_t>(r) * size + s];
    }
    mismatched += std::abs(sum - static_cast<long long>(lengths[s]));
  }

  std::vector<int> partners;
  std::vector<vtkIdType> sendLengths, recvLengths;
  for (int r = 0; r < size; ++r)
  {
    const long long out = counts[static_cast<size_t>(me) * size + r];
    const long long in = counts[static_cast<size_t>(r) * size + me];
    if (r != me && (out > 0 || in > 0))
    {
      partners.push_back(r);
      sendLengths.push_back(out);
      recvLengths.push_back(in);
    }
  }

  // The requester learns which of its ghosts each partner owns.
  std::vector<std::vector<vtkIdType>> recvLocal(partners.size());
  std::vector<unsigned char> received(ghostPoints.size(), 0);
  long long localMisses = 0;
  PairwiseExchange<vtkIdType>(
    controller, partners, sendLengths, recvLengths, SetupTag,
    [&](size_t k) -> const std::vector<vtkIdType>& { return sendIndex[partners[k]]; },
    [&](size_t k, const std::vector<vtkIdType>& in) {
      recvLocal[k].reserve(in.size());
      for (vtkIdType index : in)
      {
        if (index < 0 || index >= myLength || received[index])
        {
          ++localMisses;
          continue;
        }
        received[index] = 1;
        recvLocal[k].push_back(ghostPoints[index]);
      }
    });
  localMisses += std::count(received.begin(), received.end(), 0);
  long long globalMisses = 0;
  controller->AllReduce(&localMisses, &globalMisses, 1, vtkCommunicator::SUM_OP);
  if (mismatched > 0 || globalMisses > 0 || globalDuplicates > 0)
  {
    vtkErrorWithObjectMacro(self,
      "The pieces of the distributed input do not fit together: "
        << globalDuplicates << " global point ids are owned twice on one rank, and "
        << std::max(mismatched, globalMisses)
        << " ghost points are owned by no rank or by several. Each point must be owned (not "
           "flagged DUPLICATEPOINT) by exactly one rank: vtkGhostCellsGenerator produces such "
           "pieces. Each piece is now processed alone.");
    this->Piece = nullptr;
    return original;
  }

  this->Controller = controller;
  this->NumberOfProcesses = size;
  this->LocalProcessId = me;
  this->NumberOfGhostPoints = myLength;
  this->Ghost.swap(ghost);
  this->GlobalIds.swap(gids);
  if (vtkUnsignedCharArray* cellGhosts = input ? input->GetCellGhostArray() : nullptr)
  {
    this->GhostCells.resize(static_cast<size_t>(input->GetNumberOfCells()));
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      this->GhostCells[c] = (cellGhosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) != 0;
    }
  }
  this->Partners.swap(partners);
  this->Send.resize(this->Partners.size());
  for (size_t k = 0; k < this->Partners.size(); ++k)
  {
    this->Send[k].swap(sendLocal[this->Partners[k]]);
  }
  this->Recv.swap(recvLocal);
  return input;
}

//------------------------------------------------------------------------------
void DistributedMesh::RemoveAddedCells(vtkPolyData* output) const
{
  if (this->AddedPoints.empty() || !output ||
    output->GetNumberOfPoints() != static_cast<vtkIdType>(this->AddedPoints.size()) ||
    output->GetNumberOfCells() != static_cast<vtkIdType>(this->AddedCells.size()))
  {
    return;
  }
  std::vector<vtkIdType> keep, newId(this->AddedPoints.size(), -1);
  for (size_t p = 0; p < this->AddedPoints.size(); ++p)
  {
    if (!this->AddedPoints[p])
    {
      newId[p] = static_cast<vtkIdType>(keep.size());
      keep.push_back(static_cast<vtkIdType>(p));
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(output->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(keep.size()));
  for (size_t k = 0; k < keep.size(); ++k)
  {
    points->SetPoint(static_cast<vtkIdType>(k), output->GetPoint(keep[k]));
  }
  result->SetPoints(points);
  PermuteAttributes(output->GetPointData(), result->GetPointData(), keep);
  std::vector<vtkIdType> cellKeep, mapped;
  vtkIdType first = 0;
  vtkCellArray* blocks[4] = { output->GetVerts(), output->GetLines(), output->GetPolys(),
    output->GetStrips() };
  vtkSmartPointer<vtkCellArray> kept[4];
  for (int b = 0; b < 4; ++b)
  {
    kept[b] = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType numCells = blocks[b] ? blocks[b]->GetNumberOfCells() : 0;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (this->AddedCells[first + c])
      {
        continue;
      }
      AppendMapped(blocks[b], c, newId, kept[b], mapped);
      cellKeep.push_back(first + c);
    }
    first += numCells;
  }
  SetCells(result, kept, output, cellKeep);
  output->ShallowCopy(result);
}

//------------------------------------------------------------------------------
void DistributedMesh::MaskGhosts(unsigned char* mask) const
{
  for (size_t p = 0; p < this->Ghost.size(); ++p)
  {
    if (this->Ghost[p])
    {
      mask[p] = 0;
    }
  }
}

//------------------------------------------------------------------------------
template <typename T>
void DistributedMesh::Exchange(T* values, int components) const
{
  if (!this->Controller || this->Partners.empty())
  {
    return;
  }
  std::vector<vtkIdType> sendLengths, recvLengths;
  for (size_t k = 0; k < this->Partners.size(); ++k)
  {
    sendLengths.push_back(static_cast<vtkIdType>(this->Send[k].size()) * components);
    recvLengths.push_back(static_cast<vtkIdType>(this->Recv[k].size()) * components);
  }
  std::vector<T> out;
  PairwiseExchange<T>(
    this->Controller, this->Partners, sendLengths, recvLengths, ValuesTag,
    [&](size_t k) -> const std::vector<T>& {
      out.clear();
      for (vtkIdType p : this->Send[k])
      {
        out.insert(out.end(), values + components * p, values + components * (p + 1));
      }
      return out;
    },
    [&](size_t k, const std::vector<T>& in) {
      const std::vector<vtkIdType>& ids = this->Recv[k];
      for (size_t j = 0; j < ids.size(); ++j)
      {
        std::copy(in.begin() + components * j, in.begin() + components * (j + 1),
          values + components * ids[j]);
      }
    });
}

void DistributedMesh::UpdateGhosts(double* values, int components) const
{
  this->Exchange(values, components);
}

void DistributedMesh::UpdateGhosts(int* values, int components) const
{
  this->Exchange(values, components);
}

//------------------------------------------------------------------------------
bool DistributedMesh::Everywhere(bool local) const
{
  if (!this->Controller)
  {
    return local;
  }
  int in = local ? 1 : 0, out = 0;
  this->Controller->AllReduce(&in, &out, 1, vtkCommunicator::MIN_OP);
  return out != 0;
}

void DistributedMesh::Sum(double* values, int n) const
{
  if (!this->Controller || n <= 0)
  {
    return;
  }
  // Reduce and broadcast: bitwise the same result on every rank.
  std::vector<double> in(values, values + n);
  this->Controller->Reduce(in.data(), values, n, vtkCommunicator::SUM_OP, 0);
  this->Controller->Broadcast(values, n, 0);
}

void DistributedMesh::Max(double* values, int n) const
{
  if (!this->Controller || n <= 0)
  {
    return;
  }
  std::vector<double> in(values, values + n);
  this->Controller->AllReduce(in.data(), values, n, vtkCommunicator::MAX_OP);
}

double DistributedMesh::Sum(double local) const
{
  this->Sum(&local, 1);
  return local;
}

double DistributedMesh::Max(double local) const
{
  this->Max(&local, 1);
  return local;
}

vtkIdType DistributedMesh::SumCount(vtkIdType local) const
{
  if (!this->Controller)
  {
    return local;
  }
  long long in = local, out = 0;
  this->Controller->AllReduce(&in, &out, 1, vtkCommunicator::SUM_OP);
  return static_cast<vtkIdType>(out);
}

vtkIdType DistributedMesh::MaxCount(vtkIdType local) const
{
  if (!this->Controller)
  {
    return local;
  }
  long long in = local, out = 0;
  this->Controller->AllReduce(&in, &out, 1, vtkCommunicator::MAX_OP);
  return static_cast<vtkIdType>(out);
}

void DistributedMesh::Reduce(
  std::initializer_list<double*> sums, std::initializer_list<double*> maxima) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> values;
  for (double* v : sums)
  {
    values.push_back(*v);
  }
  this->Sum(values.data(), static_cast<int>(values.size()));
  size_t k = 0;
  for (double* v : sums)
  {
    *v = values[k++];
  }
  values.clear();
  for (double* v : maxima)
  {
    values.push_back(*v);
  }
  this->Max(values.data(), static_cast<int>(values.size()));
  k = 0;
  for (double* v : maxima)
  {
    *v = values[k++];
  }
}

//------------------------------------------------------------------------------
double DistributedMesh::MeanEdgeLength(const MeshTopology& topology, const double* points) const
{
  if (!this->Controller)
  {
    return topology.GetMeanEdgeLength();
  }
  double figures[2] = { 0.0, 0.0 }; // length sum, edge count
  const bool haveIds = !this->GlobalIds.empty();
  for (vtkIdType p = 0; p < topology.GetNumberOfPoints(); ++p)
  {
    if (!this->IsOwned(p))
    {
      continue;
    }
    const vtkIdType* ring = topology.NeighborsBegin(p);
    for (vtkIdType k = 0, n = topology.NeighborCount(p); k < n; ++k)
    {
      const vtkIdType q = ring[k];
      // Without ghosts the pieces share no edge: count each local edge once.
      if (haveIds ? this->GlobalIds[q] < this->GlobalIds[p] : q < p)
      {
        continue;
      }
      const double* a = points + 3 * p;
      const double* b = points + 3 * q;
      figures[0] += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
      figures[1] += 1.0;
    }
  }
  this->Sum(figures, 2);
  return figures[1] > 0.0 ? figures[0] / figures[1] : 0.0;
}

//------------------------------------------------------------------------------
void DistributedMesh::Statistics(const std::vector<double>& values, int percent, vtkIdType& count,
  double& mean, double& rms, double& maximum, double& percentile) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> measured;
  double sums[2] = { 0.0, 0.0 };
  double largest = 0.0;
  for (size_t p = 0; p < values.size(); ++p)
  {
    if (this->IsOwned(static_cast<vtkIdType>(p)) && std::isfinite(values[p]))
    {
      measured.push_back(values[p]);
      sums[0] += values[p];
      sums[1] += values[p] * values[p];
      largest = std::max(largest, values[p]);
    }
  }
  count = this->SumCount(static_cast<vtkIdType>(measured.size()));
  this->Sum(sums, 2);
  largest = this->Max(largest);
  if (count == 0)
  {
    mean = rms = maximum = percentile = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  mean = sums[0] / static_cast<double>(count);
  rms = std::sqrt(sums[1] / static_cast<double>(count));
  maximum = largest;
  // The k-th smallest: the least bit pattern b with #{values <= b} >= k (non-negative doubles
  // order as their bit patterns).
  const vtkIdType k = (percent * count + 99) / 100;
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  std::uint64_t low = 0, high = bits(largest);
  while (low < high)
  {
    const std::uint64_t middle = low + (high - low) / 2;
    vtkIdType below = 0;
    for (double v : measured)
    {
      below += bits(v) <= middle;
    }
    if (this->SumCount(below) >= k)
    {
      high = middle;
    }
    else
    {
      low = middle + 1;
    }
  }
  std::memcpy(&percentile, &low, sizeof percentile);
}

//------------------------------------------------------------------------------
bool DistributedMesh::ClosedVolume(
  const MeshTopology& topology, const double* points, double& volume) const
{
  if (!this->Controller)
  {
    if (topology.GetNumberOfFaces() == 0 || !topology.IsClosed())
    {
      return false;
    }
    volume = EnclosedVolume(topology, points);
    return true;
  }
  // A point common to all ranks: the owned point of lowest global id.
  long long lowest = std::numeric_limits<long long>::max(), globalLowest = 0;
  long long open = 0, faces = 0;
  for (vtkIdType p = 0; p < topology.GetNumberOfPoints(); ++p)
  {
    if (this->IsOwned(p))
    {
      if (topology.Flags(p) & NonFinite)
      {
        ++open;
      }
      else if (topology.IsReferenced(p) && !this->GlobalIds.empty())
      {
        lowest = std::min<long long>(lowest, this->GlobalIds[p]);
      }
    }
  }
  this->Controller->AllReduce(&lowest, &globalLowest, 1, vtkCommunicator::MIN_OP);
  double origin[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType p = 0; p < topology.GetNumberOfPoints(); ++p)
  {
    if (this->IsOwned(p) && !this->GlobalIds.empty() && this->GlobalIds[p] == globalLowest)
    {
      std::copy(points + 3 * p, points + 3 * p + 3, origin);
    }
  }
  this->Sum(origin, 3); // one rank contributes, the others add zeros

  double sum = 0.0;
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    if (!this->IsOwnedCell(topology.FaceCell(f)))
    {
      continue;
    }
    ++faces;
    const vtkIdType* ids = topology.FaceBegin(f);
    const vtkIdType n = topology.FaceSize(f);
    for (vtkIdType k = 0; k < n; ++k)
    {
      // Faces using edge (a, b): both sorted incidence lists contain them.
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      const vtkIdType* fa = topology.PointFacesBegin(a);
      const vtkIdType* fb = topology.PointFacesBegin(b);
      const vtkIdType na = topology.PointFaceCount(a), nb = topology.PointFaceCount(b);
      vtkIdType shared = 0;
      for (vtkIdType i = 0, j = 0; i < na && j < nb;)
      {
        if (fa[i] < fb[j])
        {
          ++i;
        }
        else if (fb[j] < fa[i])
        {
          ++j;
        }
        else
        {
          ++shared;
          ++i;
          ++j;
        }
      }
      open += shared != 2;
    }
    const double* p0 = points + 3 * ids[0];
    const double x[3] = { p0[0] - origin[0], p0[1] - origin[1], p0[2] - origin[2] };
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      const double* p1 = points + 3 * ids[k];
      const double* p2 = points + 3 * ids[k + 1];
      const double y[3] = { p1[0] - origin[0], p1[1] - origin[1], p1[2] - origin[2] };
      const double z[3] = { p2[0] - origin[0], p2[1] - origin[1], p2[2] - origin[2] };
      sum += x[0] * (y[1] * z[2] - y[2] * z[1]) + x[1] * (y[2] * z[0] - y[0] * z[2]) +
        x[2] * (y[0] * z[1] - y[1] * z[0]);
    }
  }
  long long counts[2] = { open, faces }, total[2] = { 0, 0 };
  this->Controller->AllReduce(counts, total, 2, vtkCommunicator::SUM_OP);
  sum = this->Sum(sum);
  if (total[0] > 0 || total[1] == 0)
  {
    return false;
  }
  volume = sum / 6.0;
  return true;
}

//------------------------------------------------------------------------------
vtkIdType DistributedMesh::CountShortGhostLayers(const MeshTopology& topology, int rings) const
{
  if (!this->Controller)
  {
    return 0;
  }
  const vtkIdType numPoints = topology.GetNumberOfPoints();
  // A ghost point misses faces when its owner sees more of them.
  std::vector<int> faces(static_cast<size_t>(numPoints), 0);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    faces[p] = static_cast<int>(topology.PointFaceCount(p));
  }
  this->UpdateGhosts(faces.data(), 1);
  std::vector<int> distance(static_cast<size_t>(numPoints), -1);
  std::vector<vtkIdType> front;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    if (!this->IsOwned(p) && topology.PointFaceCount(p) < faces[p])
    {
      distance[p] = 0;
      front.push_back(p);
    }
  }
  vtkIdType reached = 0;
  for (int ring = 1; ring <= rings && !front.empty(); ++ring)
  {
    std::vector<vtkIdType> next;
    for (vtkIdType p : front)
    {
      const vtkIdType* ids = topology.NeighborsBegin(p);
      for (vtkIdType k = 0, n = topology.NeighborCount(p); k < n; ++k)
      {
        if (distance[ids[k]] < 0)
        {
          distance[ids[k]] = ring;
          next.push_back(ids[k]);
          reached += this->IsOwned(ids[k]) ? 1 : 0;
        }
      }
    }
    front.swap(next);
  }
  return this->SumCount(reached);
}

} // namespace polysmooth
