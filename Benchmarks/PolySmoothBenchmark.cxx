// PolySmoothBenchmark: wall-clock cost of vtkPolynomialSmoothingFilter on meshes generated in
// memory, next to VTK's vtkWindowedSincPolyDataFilter and vtkSmoothPolyDataFilter on the same
// mesh in the same process. It prints markdown; run-benchmark.sh runs it once per mesh and once
// per full-schedule case (peak RSS is a whole-process figure, so each case that reports one
// gets its own process).
//
//   PolySmoothBenchmark [--mesh panel100k|panel1m|sphere1m] [--threads 1,2] [--orders 2,3,4]
//                       [--widths 1,2,3,4,5,6] [--erosion DEGREES] [--repeat N]
//                       [--min-time SECONDS] [--warm-up SECONDS]
//                       [--schedule | --preset auto|robust|paper | --machine | --after-idle]
//
// Sweep (default): one iteration per order and constant width, at each thread count. The time of an
// iteration is that of the second iteration of a two-iteration run, from the filter's progress
// event at the end of the first iteration to the one at the end of the second. The difference of
// two whole runs (a one-iteration run minus a zero-iteration run, up to 6aacc06) carried the noise
// of both: its two-thread speed-ups in the README's runs 5 to 11 went from 1.43 to 2.64, far above
// the 2 x that two threads can give. The fixed cost of a run (zero iterations: copy, topology,
// input checks, output) is reported on its own with the topology alone
// (polysmooth::MeshTopology::Build: faces, adjacency, 1-rings), and so is the first iteration of an
// order-3, width-3 run, which also first touches the iteration's working arrays. Before each thread
// count's timed runs in a round the filter runs untimed once, or again and again for --warm-up
// SECONDS (default 0: once).
// --schedule: the paper's full schedule (order 3, widths 6 down to 2, 10 iterations, erosion
// 5 degrees unless --erosion says otherwise) at one thread count, one markdown row; with
// --preset auto|robust|paper (implies --schedule) that preset's whole run instead. The row's
// "x sinc" is the run's time over 20 iterations of vtkWindowedSincPolyDataFilter on the same
// mesh and thread count.
// --machine: what two threads can gain on this machine at all, from two kernels that touch no
// memory: one that keeps the vector units busy every cycle (as the fit's SIMD loops try to),
// one that waits on a chain of dependent operations. Two virtual cores that are hyperthreads
// of one physical core (the guest cannot tell) give the second kernel 2 x and the first far
// less; the smoothing's speed-up is bounded by the first.
// --after-idle: one-iteration runs of the first order and width right after an untimed run of
// the filter, after vtkSmoothPolyDataFilter (one thread), after 0.2 s of one thread spinning,
// and the run after that one: why the sweep runs its references first and the filter once
// untimed before it times anything.
//
// Every figure is the wall time of a run, the shortest of --repeat N (default 1): the sweep
// makes N rounds of all its cases at all thread counts, the schedule N runs in a row. On a
// shared machine other processes only ever add time, so the shortest run is the closest to
// the cost of the code itself. --min-time SECONDS (default 0): the sweep goes on making rounds
// after the N-th until its rounds have taken that long, so that a small mesh, whose rounds are
// short, gets more of them and a slow spell of the host can pass within its sweep. "busy" is the
// CPU time over the wall time and thread count of the runs kept: well below 100% means other
// processes had the cores.
#include "vtkPolySmoothTopology.h" // private to the module: timed on its own
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSmoothPolyDataFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <sys/resource.h>

#include <algorithm>
#include <thread>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
//------------------------------------------------------------------------------------------------
// Meshes

// A standard normal number from a splitmix64 stream (Box-Muller, cosine branch).
class Gaussian
{
public:
  explicit Gaussian(std::uint64_t seed)
    : State(seed)
  {
  }
  double operator()()
  {
    const double u1 = this->Uniform();
    const double u2 = this->Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

private:
  double Uniform()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) / 9007199254740992.0;
  }
  std::uint64_t State;
};

vtkSmartPointer<vtkPolyData> MakePanel(int nx, int ny)
{
  vtkNew<vtkSyntheticPanelSource> source;
  source->SetResolution(nx, ny);
  source->SetNoiseLevel(0.05);
  source->Update();
  return source->GetOutput();
}

// Geodesic icosphere of the given frequency (every icosahedron edge cut into that many parts,
// 10 f^2 + 2 points, valence 6 except at the 12 corners), unit radius, with Gaussian radial
// noise of 0.05 mean edge lengths.
vtkSmartPointer<vtkPolyData> MakeSphere(int frequency)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const double corners[12][3] = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 },
    { 0, -1, g }, { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 },
    { -g, 0, -1 }, { -g, 0, 1 } };
  const int faces[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  const int f = frequency;
  // Point ids: 12 corners, then f - 1 per icosahedron edge (from its lower corner id), then
  // the interior points face by face.
  std::map<std::pair<int, int>, int> edgeIds;
  for (const auto& face : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = std::min(face[k], face[(k + 1) % 3]);
      const int b = std::max(face[k], face[(k + 1) % 3]);
      edgeIds.emplace(std::make_pair(a, b), static_cast<int>(edgeIds.size()));
    }
  }
  const vtkIdType interiorPerFace = static_cast<vtkIdType>(f - 1) * (f - 2) / 2;
  const vtkIdType edgeBase = 12;
  const vtkIdType faceBase = edgeBase + static_cast<vtkIdType>(edgeIds.size()) * (f - 1);
  const vtkIdType numPoints = faceBase + 20 * interiorPerFace;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(20 * static_cast<vtkIdType>(f) * f, 60 * static_cast<vtkIdType>(f) * f);
  for (int fi = 0; fi < 20; ++fi)
  {
    const int* c = faces[fi];
    // Lattice point (i, j): weights f - i - j, i, j on corners c[0], c[1], c[2].
    auto id = [&](int i, int j) -> vtkIdType {
      const int w[3] = { f - i - j, i, j };
      int nonzero[3], count = 0;
      for (int k = 0; k < 3; ++k)
      {
        if (w[k] != 0)
        {
          nonzero[count++] = k;
        }
      }
      if (count == 1)
      {
        return c[nonzero[0]];
      }
      if (count == 2)
      {
        const int a = c[nonzero[0]], b = c[nonzero[1]];
        const int wa = w[nonzero[0]];
        const int lower = std::min(a, b);
        const int stepsFromLower = (lower == a) ? f - wa : wa;
        return edgeBase + static_cast<vtkIdType>(edgeIds.at({ lower, std::max(a, b) })) * (f - 1) +
          (stepsFromLower - 1);
      }
      // Interior: 1 <= j, 1 <= i, i + j <= f - 1.
      const vtkIdType row = j - 1; // rows j = 1 .. f - 2 hold f - 1 - j points each
      const vtkIdType before = row * (f - 2) - row * (row - 1) / 2;
      return faceBase + fi * interiorPerFace + before + (i - 1);
    };
    for (int j = 0; j <= f; ++j)
    {
      for (int i = 0; i + j <= f; ++i)
      {
        const double w[3] = { static_cast<double>(f - i - j), static_cast<double>(i),
          static_cast<double>(j) };
        double x[3] = { 0.0, 0.0, 0.0 };
        for (int k = 0; k < 3; ++k)
        {
          for (int d = 0; d < 3; ++d)
          {
            x[d] += w[k] * corners[c[k]][d];
          }
        }
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        for (double& v : x)
        {
          v /= r;
        }
        points->SetPoint(id(i, j), x);
        if (i + j < f)
        {
          const vtkIdType up[3] = { id(i, j), id(i + 1, j), id(i, j + 1) };
          polys->InsertNextCell(3, up);
        }
        if (i + j < f - 1)
        {
          const vtkIdType down[3] = { id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) };
          polys->InsertNextCell(3, down);
        }
      }
    }
  }

  // Mean edge length over the triangles' edges (each interior edge twice: the same mean).
  double sum = 0.0;
  vtkIdType count = 0;
  {
    vtkIdType n;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k < n; ++k)
      {
        double a[3], b[3];
        points->GetPoint(ids[k], a);
        points->GetPoint(ids[(k + 1) % n], b);
        sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        ++count;
      }
    }
  }
  const double sigma = 0.05 * sum / count;
  Gaussian gaussian(1);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const double scale = 1.0 + sigma * gaussian();
    for (double& v : x)
    {
      v *= scale;
    }
    points->SetPoint(p, x);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

struct MeshChoice
{
  const char* Name;
  const char* Description;
  std::function<vtkSmartPointer<vtkPolyData>()> Make;
};

const std::vector<MeshChoice>& Meshes()
{
  static const std::vector<MeshChoice> meshes = {
    { "panel100k", "vtkSyntheticPanelSource 365 x 274, NoiseLevel 0.05",
      [] { return MakePanel(365, 274); } },
    { "panel1m", "vtkSyntheticPanelSource 1155 x 866, NoiseLevel 0.05",
      [] { return MakePanel(1155, 866); } },
    { "sphere1m", "geodesic icosphere of frequency 316, radial noise 0.05 mean edge lengths",
      [] { return MakeSphere(316); } },
  };
  return meshes;
}

//------------------------------------------------------------------------------------------------
// Timing

double PeakRSSMegabytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

double CPUSeconds()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Wall seconds since @p start.
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Wall and CPU seconds of one call.
struct Timing
{
  double Wall = 0.0;
  double CPU = 0.0;
};

template <typename F>
Timing Time(F&& run)
{
  const double cpu = CPUSeconds();
  const auto start = std::chrono::steady_clock::now();
  run();
  const double wall = SecondsSince(start);
  return { wall, CPUSeconds() - cpu };
}

struct SmoothRun
{
  double Seconds = 0.0;
  double CPU = 0.0;
  // The fastest of the iterations after the first, from the filter's progress events (one at
  // the end of each iteration); 0 for fewer than two iterations.
  double LaterIteration = 0.0;
  double MeanNeighborhood = 0.0; // points per fit, over the fitted vertices
  vtkIdType Unmoved = 0;
};

// The ends of a run's iterations: the filter reports progress (k + 1) / N at the end of
// iteration k of N. Other progress events (the executive's 0 before the request) are skipped.
struct IterationClock
{
  size_t Iterations = 0;
  std::vector<std::chrono::steady_clock::time_point> Ends;

  static void Observe(vtkObject*, unsigned long, void* client, void* callData)
  {
    auto* clock = static_cast<IterationClock*>(client);
    const double amount = *static_cast<const double*>(callData);
    const size_t k = clock->Ends.size();
    if (k < clock->Iterations &&
      amount >= (static_cast<double>(k) + 1.0) / static_cast<double>(clock->Iterations) - 1e-9)
    {
      clock->Ends.push_back(std::chrono::steady_clock::now());
    }
  }
  double FastestLater() const
  {
    double fastest = 0.0;
    for (size_t k = 1; k < this->Ends.size(); ++k)
    {
      const double seconds =
        std::chrono::duration<double>(this->Ends[k] - this->Ends[k - 1]).count();
      fastest = k == 1 ? seconds : std::min(fastest, seconds);
    }
    return fastest;
  }
};

double Seconds(const SmoothRun& run)
{
  return run.Seconds;
}

double Seconds(double seconds)
{
  return seconds;
}

SmoothRun RunPolySmooth(
  vtkPolyData* mesh, int order, int startWidth, int endWidth, int iterations, double erosion)
{
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetInputData(mesh);
  filter->SetPolynomialOrder(order);
  filter->SetStartWidth(startWidth);
  filter->SetEndWidth(endWidth);
  filter->SetNumberOfIterations(iterations);
  filter->SetErosionAngle(erosion);
  IterationClock clock;
  clock.Iterations = static_cast<size_t>(std::max(0, iterations));
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(IterationClock::Observe);
  progress->SetClientData(&clock);
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  SmoothRun run;
  const Timing timing = Time([&] { filter->Update(); });
  run.Seconds = timing.Wall;
  run.CPU = timing.CPU;
  run.LaterIteration = clock.FastestLater();
  run.Unmoved = filter->GetNumberOfUnmovedVertices();
  if (vtkDataArray* size = filter->GetOutput()->GetPointData()->GetArray("NeighborhoodSize"))
  {
    double sum = 0.0;
    vtkIdType fitted = 0;
    for (vtkIdType p = 0; p < size->GetNumberOfTuples(); ++p)
    {
      const double s = size->GetComponent(p, 0);
      if (s > 0)
      {
        sum += s;
        ++fitted;
      }
    }
    run.MeanNeighborhood = fitted ? sum / fitted : 0.0;
  }
  return run;
}

// A whole run of the filter at one of its presets (vtkPolynomialSmoothingFilter::AUTO, ...).
SmoothRun RunPreset(vtkPolyData* mesh, int preset)
{
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetInputData(mesh);
  filter->SetPreset(preset);
  SmoothRun run;
  const Timing timing = Time([&] { filter->Update(); });
  run.Seconds = timing.Wall;
  run.CPU = timing.CPU;
  run.Unmoved = filter->GetNumberOfUnmovedVertices();
  return run;
}

double RunWindowedSinc(vtkPolyData* mesh)
{
  vtkNew<vtkWindowedSincPolyDataFilter> filter;
  filter->SetInputData(mesh);
  filter->SetNumberOfIterations(20);
  filter->SetPassBand(0.1);
  return Time([&] { filter->Update(); }).Wall;
}

double RunLaplacian(vtkPolyData* mesh)
{
  vtkNew<vtkSmoothPolyDataFilter> filter;
  filter->SetInputData(mesh);
  filter->SetNumberOfIterations(20);
  return Time([&] { filter->Update(); }).Wall;
}

// The topology alone, polysmooth::MeshTopology::Build: faces, point-faces, 1-rings. The double
// copy of the points it reads is made before the clock starts (up to b852a18 it was timed with
// it); the copy is part of a run's fixed cost, not of the adjacency.
double RunTopology(vtkPolyData* mesh)
{
  const std::vector<double> points = polysmooth::CopyPoints(mesh);
  return Time([&] {
    polysmooth::MeshTopology topology;
    topology.Build(mesh, points.data());
  }).Wall;
}

// The run of @p repeat with the shortest wall time.
template <typename F>
auto Fastest(int repeat, F&& run) -> decltype(run())
{
  auto best = run();
  for (int r = 1; r < repeat; ++r)
  {
    auto next = run();
    if (Seconds(next) < Seconds(best))
    {
      best = next;
    }
  }
  return best;
}

//------------------------------------------------------------------------------------------------
// The machine's own two-thread ceiling

// Twelve independent chains of four-wide multiply-adds: more than the latency of a multiply
// and an add times the units that issue them, so the vector units, not the chains, set the pace.
POLYSMOOTH_MULTIVERSION double ThroughputKernel(long rounds)
{
#if defined(__GNUC__)
  typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
  const Quad m = { 1.0000001, 1.0000002, 1.0000003, 1.0000004 };
  const Quad c = { 1e-7, 2e-7, 3e-7, 4e-7 };
  Quad a[12];
  for (int k = 0; k < 12; ++k)
  {
    a[k] = Quad{ 1.0 * k, 1.0 * k + 0.25, 1.0 * k + 0.5, 1.0 * k + 0.75 };
  }
  for (long r = 0; r < rounds; ++r)
  {
    for (int k = 0; k < 12; ++k)
    {
      a[k] = a[k] * m + c;
    }
  }
  double sum = 0.0;
  for (int k = 0; k < 12; ++k)
  {
    sum += (a[k][0] + a[k][1]) + (a[k][2] + a[k][3]);
  }
  return sum;
#else
  double a[48];
  for (int k = 0; k < 48; ++k)
  {
    a[k] = 0.25 * k;
  }
  for (long r = 0; r < rounds; ++r)
  {
    for (int k = 0; k < 48; ++k)
    {
      a[k] = a[k] * 1.0000001 + 1e-7;
    }
  }
  double sum = 0.0;
  for (int k = 0; k < 48; ++k)
  {
    sum += a[k];
  }
  return sum;
#endif
}

// One chain of dependent multiply-adds: every operation waits for the one before.
double LatencyKernel(long rounds)
{
  double x = 1.0, y = 0.5;
  for (long r = 0; r < rounds; ++r)
  {
    x = x * 1.0000001 + y;
    y = y * 0.9999999 - 1e-9;
  }
  return x + y;
}

// Seconds for @p threads threads to run @p kernel once each, side by side. Each result goes to
// a volatile, so the kernels are not optimised away.
double RunSideBySide(int threads, double (*kernel)(long), long rounds)
{
  return Time([&] {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
    {
      workers.emplace_back([&] {
        volatile double result = kernel(rounds);
        (void)result;
      });
    }
    for (std::thread& w : workers)
    {
      w.join();
    }
  }).Wall;
}

void Machine(int most, int repeat)
{
  struct Kernel
  {
    const char* Name;
    double (*Run)(long);
    long Rounds;
    double One = 0.0;
    double Many = 0.0;
  };
  Kernel kernels[] = { { "vector throughput (12 chains of 4-wide multiply-adds)", ThroughputKernel,
                         20000000 },
    { "latency (one chain of dependent multiply-adds)", LatencyKernel, 100000000 } };
  // Interleaved rounds, the fastest of each kept, as in the sweep.
  for (int round = 0; round < std::max(3, repeat); ++round)
  {
    for (Kernel& k : kernels)
    {
      const double one = RunSideBySide(1, k.Run, k.Rounds);
      const double many = RunSideBySide(most, k.Run, k.Rounds);
      k.One = round == 0 ? one : std::min(k.One, one);
      k.Many = round == 0 ? many : std::min(k.Many, many);
    }
  }
  std::printf("| kernel (no memory traffic) | 1 thread (s) | %d threads side by side (s) | "
              "speed-up |\n|---|---:|---:|---:|\n",
    most);
  for (const Kernel& k : kernels)
  {
    std::printf("| %s | %.3f | %.3f | %.2f |\n", k.Name, k.One, k.Many, most * k.One / k.Many);
  }
  std::printf("\n");
}

//------------------------------------------------------------------------------------------------
// Command line

std::vector<int> ParseList(const char* text)
{
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}

struct Options
{
  std::string Mesh = "panel100k";
  std::vector<int> Threads{ 1, 2 };
  std::vector<int> Orders{ 2, 3, 4 };
  std::vector<int> Widths{ 1, 2, 3, 4, 5, 6 };
  double Erosion = -1.0; // sweep: 180, schedule: 5
  int Repeat = 1;
  double MinTime = 0.0; // seconds the sweep's rounds take at least (at least Repeat rounds)
  double WarmUp = 0.0;  // seconds of untimed runs before a sweep's timed ones (at least one run)
  bool Schedule = false;
  int Preset = -1; // schedule: a preset's whole run instead of the paper's schedule
  bool Machine = false;
  bool AfterIdle = false;
};

bool Parse(int argc, char* argv[], Options& options)
{
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    const bool hasValue = k + 1 < argc;
    if (arg == "--schedule")
    {
      options.Schedule = true;
    }
    else if (arg == "--preset" && hasValue)
    {
      const std::string preset = argv[++k];
      options.Preset = preset == "auto" ? vtkPolynomialSmoothingFilter::AUTO
        : preset == "robust"            ? vtkPolynomialSmoothingFilter::ROBUST
        : preset == "paper"             ? vtkPolynomialSmoothingFilter::PAPER
                                        : -2;
      if (options.Preset == -2)
      {
        std::fprintf(stderr, "--preset takes auto, robust or paper\n");
        return false;
      }
      options.Schedule = true;
    }
    else if (arg == "--machine")
    {
      options.Machine = true;
    }
    else if (arg == "--after-idle")
    {
      options.AfterIdle = true;
    }
    else if (arg == "--mesh" && hasValue)
    {
      options.Mesh = argv[++k];
    }
    else if (arg == "--threads" && hasValue)
    {
      options.Threads = ParseList(argv[++k]);
    }
    else if (arg == "--orders" && hasValue)
    {
      options.Orders = ParseList(argv[++k]);
    }
    else if (arg == "--widths" && hasValue)
    {
      options.Widths = ParseList(argv[++k]);
    }
    else if (arg == "--repeat" && hasValue)
    {
      options.Repeat = std::max(1, std::atoi(argv[++k]));
    }
    else if (arg == "--erosion" && hasValue)
    {
      options.Erosion = std::atof(argv[++k]);
    }
    else if (arg == "--min-time" && hasValue)
    {
      options.MinTime = std::max(0.0, std::atof(argv[++k]));
    }
    else if (arg == "--warm-up" && hasValue)
    {
      options.WarmUp = std::max(0.0, std::atof(argv[++k]));
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--mesh panel100k|panel1m|sphere1m] [--threads 1,2] [--orders 2,3,4]\n"
        "       [--widths 1,2,3,4,5,6] [--erosion DEGREES] [--repeat N]\n"
        "       [--min-time SECONDS] [--warm-up SECONDS]\n"
        "       [--schedule | --preset auto|robust|paper | --machine | --after-idle]\n",
        argv[0]);
      return false;
    }
  }
  if (options.Erosion < 0.0)
  {
    options.Erosion = options.Schedule ? 5.0 : 180.0;
  }
  return true;
}

//------------------------------------------------------------------------------------------------
// The two modes

void Sweep(vtkPolyData* mesh, const MeshChoice& choice, const Options& options)
{
  const double n = static_cast<double>(mesh->GetNumberOfPoints());
  struct PerThreads
  {
    double Setup = 0.0;
    double Topology = 0.0;
    double Sinc = 0.0;
    double Laplacian = 0.0;
    double Wall = 0.0; // of the sweep's runs, for "busy"
    double CPU = 0.0;
    std::map<std::pair<int, int>, SmoothRun> Runs; // the one with the fastest later iteration
    std::map<std::pair<int, int>, double> Whole;   // the fastest two-iteration run
  };
  std::map<int, PerThreads> results;
  // Rounds of every case at every thread count, the fastest of each kept: a slow spell of the
  // machine then spoils one round of each case, not every run of one case. At least Repeat
  // rounds, and more until they have taken MinTime seconds.
  auto keep = [](double& best, double seconds) {
    best = best > 0.0 ? std::min(best, seconds) : seconds;
  };
  const auto sweepStart = std::chrono::steady_clock::now();
  int rounds = 0;
  for (; rounds < options.Repeat || SecondsSince(sweepStart) < options.MinTime; ++rounds)
  {
    for (int threads : options.Threads)
    {
      vtkSMPTools::Initialize(threads);
      PerThreads& r = results[threads];
      // The references first, then an untimed run of the smoothing filter (or untimed runs
      // for --warm-up seconds), and only then the timed zero-iteration run and the cases.
      // vtkSmoothPolyDataFilter runs on one thread (and so does every run of the one-thread
      // pass before the two-thread one), and on this virtual machine a run that follows a
      // spell of one idle core is slower whatever it does (--after-idle).
      keep(r.Topology, RunTopology(mesh));
      keep(r.Sinc, RunWindowedSinc(mesh));
      keep(r.Laplacian, RunLaplacian(mesh));
      const auto warmUp = std::chrono::steady_clock::now();
      do
      {
        RunPolySmooth(mesh, 3, 1, 1, 1, options.Erosion);
      } while (SecondsSince(warmUp) < options.WarmUp);
      keep(r.Setup, RunPolySmooth(mesh, 3, 1, 1, 0, options.Erosion).Seconds);
      for (int order : options.Orders)
      {
        for (int width : options.Widths)
        {
          const SmoothRun run = RunPolySmooth(mesh, order, width, width, 2, options.Erosion);
          auto found = r.Runs.find({ order, width });
          if (found == r.Runs.end() || run.LaterIteration < found->second.LaterIteration)
          {
            r.Runs[{ order, width }] = run;
          }
          keep(r.Whole[{ order, width }], run.Seconds);
        }
      }
    }
  }
  const double sweepSeconds = SecondsSince(sweepStart);
  for (auto& entry : results)
  {
    PerThreads& r = entry.second;
    for (const auto& run : r.Runs)
    {
      r.Wall += run.second.Seconds;
      r.CPU += run.second.CPU;
    }
  }
  const bool speedUp = results.count(1) && results.size() > 1;
  const int most = options.Threads.back();
  auto iteration = [&](int threads, int order, int width) {
    return results[threads].Runs.at({ order, width }).LaterIteration;
  };

  std::printf("### %s: %lld points, %lld triangles (%s)\n\n", choice.Name,
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()), choice.Description);
  std::printf("One iteration at a constant width, erosion %g degrees, the fastest of %d rounds "
              "(%.0f s). "
              "time: seconds of the second iteration of a two-iteration run, from the "
              "filter's progress event at the end of the first to the one at the end of the "
              "second; rate: million vertex-updates per second per core; x sinc: the iteration "
              "over one iteration of vtkWindowedSincPolyDataFilter at the same thread "
              "count.\n\n",
    options.Erosion, rounds, sweepSeconds);
  std::printf("| order | width | points/fit |");
  for (int threads : options.Threads)
  {
    std::printf(" time %dT | rate %dT | x sinc %dT |", threads, threads, threads);
  }
  std::printf(speedUp ? " speed-up %dT/1T |\n|---:|---:|---:|" : "\n|---:|---:|---:|", most);
  for (size_t k = 0; k < options.Threads.size(); ++k)
  {
    std::printf("---:|---:|---:|");
  }
  std::printf(speedUp ? "---:|\n" : "\n");
  for (int order : options.Orders)
  {
    for (int width : options.Widths)
    {
      const SmoothRun& first = results.begin()->second.Runs[{ order, width }];
      std::printf("| %d | %d | %.1f |", order, width, first.MeanNeighborhood);
      for (int threads : options.Threads)
      {
        const double seconds = iteration(threads, order, width);
        std::printf(" %.3f | %.3f | %.1f |", seconds, n / seconds / threads / 1e6,
          seconds / (results[threads].Sinc / 20.0));
      }
      if (speedUp)
      {
        std::printf(" %.2f |", iteration(1, order, width) / iteration(most, order, width));
      }
      std::printf("\n");
    }
  }
  std::printf("\n");
  for (int threads : options.Threads)
  {
    const PerThreads& r = results[threads];
    std::printf("- %dT: fixed cost of a run (zero iterations) %.3f s, of which topology %.3f s",
      threads, r.Setup, r.Topology);
    const auto reference = r.Runs.find({ 3, 3 });
    if (reference != r.Runs.end())
    {
      // A two-iteration run is the fixed cost, the first iteration and the second.
      const double later = reference->second.LaterIteration;
      std::printf(" (%.0f%% and %.0f%% of an order-3 width-3 iteration); order 3, width 3: "
                  "first iteration of a run %.3f s (the two-iteration run minus the "
                  "zero-iteration run and the second iteration)",
        100.0 * r.Setup / later, 100.0 * r.Topology / later,
        r.Whole.at({ 3, 3 }) - r.Setup - later);
    }
    std::printf("; vtkWindowedSincPolyDataFilter, 20 iterations, pass band 0.1: %.3f s "
                "(%.2f M updates/s/core); vtkSmoothPolyDataFilter, 20 iterations: %.3f s "
                "(%.2f M updates/s/core); busy %.0f%%\n",
      r.Sinc, 20.0 * n / r.Sinc / threads / 1e6, r.Laplacian, 20.0 * n / r.Laplacian / threads / 1e6,
      100.0 * r.CPU / (r.Wall * threads));
  }
  std::printf("- peak RSS of this run (every case above, one process): %.0f MB\n\n",
    PeakRSSMegabytes());
}

void Schedule(vtkPolyData* mesh, const MeshChoice& choice, const Options& options)
{
  const double meshRSS = PeakRSSMegabytes();
  const int threads = options.Threads.empty() ? 1 : options.Threads.front();
  vtkSMPTools::Initialize(threads);
  const SmoothRun run = Fastest(options.Repeat, [&] {
    return options.Preset >= 0 ? RunPreset(mesh, options.Preset)
                               : RunPolySmooth(mesh, 3, 6, 2, 10, options.Erosion);
  });
  const double peakRSS = PeakRSSMegabytes(); // before the reference adds its own
  const double sinc = Fastest(options.Repeat, [&] { return RunWindowedSinc(mesh); });
  const double n = static_cast<double>(mesh->GetNumberOfPoints());
  // | mesh | threads | time | rate | x sinc | unmoved | busy | RSS of the mesh | peak RSS |
  std::printf("| %s | %d | %.2f | %.3f | %.1f | %lld | %.0f%% | %.0f | %.0f |\n", choice.Name,
    threads, run.Seconds, 10.0 * n / run.Seconds / threads / 1e6, run.Seconds / sinc,
    static_cast<long long>(run.Unmoved), 100.0 * run.CPU / (run.Seconds * threads), meshRSS,
    peakRSS);
}

//------------------------------------------------------------------------------------------------
// What runs before a timed run

// The main thread spins for @p seconds, touching no memory, while the other cores idle.
void Spin(double seconds)
{
  const auto start = std::chrono::steady_clock::now();
  volatile double x = 1.0;
  while (SecondsSince(start) < seconds)
  {
    for (int k = 0; k < 1000; ++k)
    {
      x = x * 1.0000001;
    }
  }
}

// One-iteration runs of the first order and width, each right after one of three things: an
// untimed run of the same filter, vtkSmoothPolyDataFilter (20 iterations, one thread), or 0.2 s
// of one thread spinning; and a second run right after the first of those after the spin.
// Interleaved rounds, the fastest of each kept, as in the sweep.
void AfterIdle(vtkPolyData* mesh, const MeshChoice& choice, const Options& options)
{
  const int order = options.Orders.front();
  const int width = options.Widths.front();
  auto run = [&] { return RunPolySmooth(mesh, order, width, width, 1, options.Erosion).Seconds; };
  std::map<int, std::array<double, 4>> best;
  for (int round = 0; round < options.Repeat; ++round)
  {
    for (int threads : options.Threads)
    {
      vtkSMPTools::Initialize(threads);
      std::array<double, 4> seconds;
      run();
      seconds[0] = run();
      RunLaplacian(mesh);
      seconds[1] = run();
      Spin(0.2);
      seconds[2] = run();
      seconds[3] = run();
      std::array<double, 4>& b = best[threads];
      for (int k = 0; k < 4; ++k)
      {
        b[k] = round == 0 ? seconds[k] : std::min(b[k], seconds[k]);
      }
    }
  }
  std::printf("### %s: a one-iteration run (order %d, width %d, erosion %g degrees) after three "
              "things, the fastest of %d rounds\n\n",
    choice.Name, order, width, options.Erosion, options.Repeat);
  std::printf("| threads | after an untimed run (s) | after vtkSmoothPolyDataFilter (s) | after 0.2 s "
              "of one thread spinning (s) | the run after that one (s) |\n"
              "|---:|---:|---:|---:|---:|\n");
  for (const auto& entry : best)
  {
    const std::array<double, 4>& b = entry.second;
    std::printf("| %d | %.4f | %.4f | %.4f | %.4f |\n", entry.first, b[0], b[1], b[2], b[3]);
  }
  std::printf("\n");
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  if (!Parse(argc, argv, options))
  {
    return 2;
  }
  const MeshChoice* choice = nullptr;
  for (const MeshChoice& m : Meshes())
  {
    if (options.Mesh == m.Name)
    {
      choice = &m;
    }
  }
  if (!choice || options.Threads.empty())
  {
    std::fprintf(stderr, "unknown mesh '%s' or no thread count\n", options.Mesh.c_str());
    return 2;
  }
  vtkSMPTools::SetBackend("STDThread");
  if (std::strcmp(vtkSMPTools::GetBackend(), "STDThread") != 0)
  {
    std::fprintf(stderr, "warning: SMP backend is %s, thread counts have no effect\n",
      vtkSMPTools::GetBackend());
  }
  if (options.Machine)
  {
    Machine(options.Threads.back(), options.Repeat);
    return 0;
  }
  vtkSmartPointer<vtkPolyData> mesh = choice->Make();
  if (options.Schedule)
  {
    Schedule(mesh, *choice, options);
  }
  else if (options.AfterIdle)
  {
    AfterIdle(mesh, *choice, options);
  }
  else
  {
    Sweep(mesh, *choice, options);
  }
  return 0;
}
