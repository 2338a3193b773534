/**
 * @file vtkPolySmoothNoiseStream.h
 * @brief Private: the deterministic Gaussian noise of the synthetic panel and the quality
 * benchmark (splitmix64 + Box-Muller, the same numbers on every platform).
 */
#ifndef vtkPolySmoothNoiseStream_h
#define vtkPolySmoothNoiseStream_h

#include "vtkMath.h"

#include <cmath>
#include <cstdint>

namespace polysmooth
{

/// The m-th standard normal number (m = 0, 1, ...) of the splitmix64 stream of @p seed:
/// Box-Muller on outputs 2m + 1 and 2m + 2, readable in any order.
class NoiseStream
{
public:
  explicit NoiseStream(std::uint64_t seed)
    : Seed(seed)
  {
  }
  double Normal(std::uint64_t m) const
  {
    const double u1 = this->Uniform(2 * m + 1), u2 = this->Uniform(2 * m + 2);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * vtkMath::Pi() * u2);
  }

private:
  double Uniform(std::uint64_t index) const
  {
    std::uint64_t z = this->Seed + index * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }

  std::uint64_t Seed;
};

} // namespace polysmooth

#endif
