// The l-ring neighbourhoods every fit starts from (polysmooth::NeighborhoodCollector) against a
// plain breadth-first search by graph distance: ring k must be exactly the points at distance k,
// the centre excluded, each point once, ring after ring, the padding past the end copies of the
// centre, over many collections by one collector (which marks visited points with stamps it
// does not clear between collections). This test reaches into the module's private classes, as
// the benchmark does.
#include "PolySmoothTestUtilities.h"
#include "vtkPolySmoothTopology.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
// Graph distances from @p center up to @p rings (-1 beyond), by the topology's 1-rings.
std::vector<int> Distances(const polysmooth::MeshTopology& topology, vtkIdType center, int rings)
{
  std::vector<int> distance(static_cast<size_t>(topology.GetNumberOfPoints()), -1);
  std::vector<vtkIdType> front{ center };
  distance[center] = 0;
  for (int r = 1; r <= rings && !front.empty(); ++r)
  {
    std::vector<vtkIdType> next;
    for (vtkIdType p : front)
    {
      const vtkIdType* nbr = topology.NeighborsBegin(p);
      for (vtkIdType k = 0; k < topology.NeighborCount(p); ++k)
      {
        if (distance[nbr[k]] < 0)
        {
          distance[nbr[k]] = r;
          next.push_back(nbr[k]);
        }
      }
    }
    front.swap(next);
  }
  return distance;
}
} // namespace

int TestNeighborhoodCollector(int, char*[])
{
  Checker check("TestNeighborhoodCollector");

  // A panel with a boundary (shorter rings there) and irregular valences from its noise-free
  // triangulation of a curved surface.
  vtkNew<vtkSyntheticPanelSource> source;
  source->SetResolution(50, 40);
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  const std::vector<double> points = polysmooth::CopyPoints(mesh);
  polysmooth::MeshTopology topology;
  check.Expect(topology.Build(mesh, points.data()), "topology built");
  const vtkIdType numPoints = topology.GetNumberOfPoints();

  polysmooth::NeighborhoodCollector collector;
  collector.Initialize(numPoints);
  // Every centre several times at every width up to 4; every collection's size checked against
  // the search by distance, every 7th point by point.
  const int collections = 20000;
  int checked = 0, wrong = 0;
  std::vector<size_t> expectedSizes(static_cast<size_t>(numPoints) * 4, 0);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    const std::vector<int> distance = Distances(topology, p, 4);
    for (int r = 1; r <= 4; ++r)
    {
      expectedSizes[4 * p + (r - 1)] = static_cast<size_t>(
        std::count_if(distance.begin(), distance.end(), [r](int d) { return d >= 1 && d <= r; }));
    }
  }
  for (int c = 0; c < collections; ++c)
  {
    const vtkIdType center = static_cast<vtkIdType>((c * 7919LL) % numPoints);
    const int rings = 1 + c % 4;
    collector.Collect(topology, center, rings);
    const size_t n = collector.GetNumberOfPoints();
    if (n != expectedSizes[4 * center + (rings - 1)])
    {
      ++wrong;
      continue;
    }
    if (c % 7 != 0)
    {
      continue;
    }
    ++checked;
    const std::vector<int> distance = Distances(topology, center, rings);
    const vtkIdType* ids = collector.GetPoints();
    bool ok = true;
    int previous = 1;
    for (size_t k = 0; k < n; ++k)
    {
      const int d = distance[ids[k]];
      // Each point once, at its distance, ring by ring.
      ok = ok && d >= previous && d <= rings && std::count(ids, ids + n, ids[k]) == 1;
      previous = std::max(previous, d);
    }
    for (size_t k = 0; k < polysmooth::NeighborhoodCollector::Padding; ++k)
    {
      ok = ok && ids[n + k] == center;
    }
    wrong += ok ? 0 : 1;
  }
  check.Expect(wrong == 0,
    std::to_string(wrong) + " of " + std::to_string(collections) +
      " collections differ from the points within their rings");
  check.Expect(checked > 2000, "enough collections checked point by point");
  check.Info(std::to_string(collections) + " collections, " + std::to_string(checked) +
    " checked point by point, all equal to the search by distance");
  return check.Result();
}
