// The working arrays of the module (polysmooth::UninitializedArray over AllocateBytes and
// ReleaseBytes): small ones from malloc, those of 2 MiB and more mapped on their own at a
// huge-page boundary and unmapped when released. Every size must hold and keep what is written,
// Grow() must keep the contents across that threshold, a move must hand the memory over, and
// large arrays released must go back to the system (Linux: the resident size drops back).
// This test reaches into the module's private classes, as the benchmark does.
#include "PolySmoothTestUtilities.h"
#include "vtkPolySmoothTopology.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <new>
#include <string>
#include <utility>

#if defined(__linux__)
#include <unistd.h> // sysconf
#endif

using namespace polysmooth_test;

namespace
{
constexpr std::size_t MiB = std::size_t(1) << 20;

// Fills @p a with a pattern of its indices and checks it back.
bool Holds(polysmooth::UninitializedArray<std::uint32_t>& a, std::uint32_t salt)
{
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    a[k] = static_cast<std::uint32_t>(k) * 2654435761u + salt;
  }
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    if (a[k] != static_cast<std::uint32_t>(k) * 2654435761u + salt)
    {
      return false;
    }
  }
  return true;
}

// The resident size of the process in MiB (Linux), -1 where it cannot be read.
double ResidentMiB()
{
  double resident = -1.0;
#if defined(__linux__)
  if (std::FILE* statm = std::fopen("/proc/self/statm", "r"))
  {
    long size = 0, pages = 0;
    if (std::fscanf(statm, "%ld %ld", &size, &pages) == 2)
    {
      resident = static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / MiB;
    }
    std::fclose(statm);
  }
#endif
  return resident;
}
} // namespace

int TestUninitializedArray(int, char*[])
{
  Checker check("TestUninitializedArray");

  // Sizes around the 2 MiB threshold and well past it, in elements of 4 bytes.
  const std::size_t sizes[] = { 0, 1, 1000, 2 * MiB / 4 - 1, 2 * MiB / 4, 2 * MiB / 4 + 1,
    5 * MiB / 4 + 3, 64 * MiB / 4 };
  for (std::size_t size : sizes)
  {
    polysmooth::UninitializedArray<std::uint32_t> a;
    a.Allocate(size);
    check.Expect(a.size() == size && (size == 0) == (a.data() == nullptr),
      "size " + std::to_string(size) + ": allocated");
    check.Expect(Holds(a, 7), "size " + std::to_string(size) + ": holds what is written");
    if (size * 4 >= 2 * MiB)
    {
      check.Expect(reinterpret_cast<std::uintptr_t>(a.data()) % (2 * MiB) == 0,
        "size " + std::to_string(size) + ": starts on a huge-page boundary");
    }
    const std::uint32_t* before = a.data();
    a.Allocate(size); // the same size: kept as it is
    check.Expect(a.data() == before && (size == 0 || a[size - 1] ==
                   static_cast<std::uint32_t>(size - 1) * 2654435761u + 7),
      "size " + std::to_string(size) + ": Allocate() of the same size keeps the contents");
  }

  // A size whose rounding to huge pages would wrap around is refused, not mapped short.
  bool refused = false;
  try
  {
    polysmooth::AllocateBytes(std::numeric_limits<std::size_t>::max() - 1000);
  }
  catch (const std::bad_alloc&)
  {
    refused = true;
  }
  check.Expect(refused, "an allocation of nearly SIZE_MAX bytes throws std::bad_alloc");

  // Grow() from malloc'd to mapped memory and between mapped sizes keeps the first elements.
  polysmooth::UninitializedArray<std::uint32_t> grown;
  grown.Allocate(1000);
  check.Expect(Holds(grown, 3), "a small array holds what is written");
  grown.Grow(3 * MiB / 4);
  bool kept = grown.size() == 3 * MiB / 4;
  for (std::size_t k = 0; k < 1000 && kept; ++k)
  {
    kept = grown[k] == static_cast<std::uint32_t>(k) * 2654435761u + 3;
  }
  check.Expect(kept, "Grow() past 2 MiB keeps the first elements");
  check.Expect(Holds(grown, 5), "the grown array holds what is written");
  grown.Grow(7 * MiB / 4);
  kept = grown.size() == 7 * MiB / 4;
  for (std::size_t k = 0; k < 3 * MiB / 4 && kept; ++k)
  {
    kept = grown[k] == static_cast<std::uint32_t>(k) * 2654435761u + 5;
  }
  check.Expect(kept, "Grow() between mapped sizes keeps the elements");

  // A move hands the memory over and leaves the source empty.
  const std::uint32_t* memory = grown.data();
  polysmooth::UninitializedArray<std::uint32_t> moved(std::move(grown));
  check.Expect(moved.data() == memory && moved.size() == 7 * MiB / 4 && grown.data() == nullptr &&
      grown.size() == 0,
    "a move hands the array over");
  polysmooth::UninitializedArray<std::uint32_t> assigned;
  assigned.Allocate(10);
  assigned = std::move(moved);
  check.Expect(assigned.data() == memory && moved.data() == nullptr, "a move assignment too");

  // Large arrays filled and released one after the other: each must go back to the system, so
  // that the resident size returns to where it was.
  const double start = ResidentMiB();
  double during = 0.0;
  bool filled = true;
  for (int round = 0; round < 20; ++round)
  {
    polysmooth::UninitializedArray<std::uint32_t> a;
    a.Allocate(32 * MiB / 4 + static_cast<std::size_t>(round % 3) * MiB);
    filled = filled && Holds(a, static_cast<std::uint32_t>(round));
    during = std::max(during, ResidentMiB());
  }
  const double after = ResidentMiB();
  check.Expect(filled, "20 arrays of 32 to 34 MiB hold what is written");
  if (start >= 0.0)
  {
    check.Expect(during - start >= 30.0,
      "resident while an array of 32 MiB is filled: " + std::to_string(during - start) +
        " MiB more than before (expected at least 30)");
    check.Expect(after - start < 8.0,
      "resident after the arrays are released: " + std::to_string(after - start) +
        " MiB more than before (expected less than 8)");
    check.Info("resident: " + std::to_string(start) + " MiB before, at most " +
      std::to_string(during) + " while filling, " + std::to_string(after) + " after");
  }
  return check.Result();
}
