// Seed derivation for per-consumer random streams. Idea: SplitMix64 (S. Vigna, "Further
// scramblings of Marsaglia's xorshift generators", 2017) as a mixing function, so every
// consumer (robot index, purpose) gets an independent std::mt19937_64 from the world seed.
#pragma once

#include <cstdint>
#include <random>

namespace turf::world::detail {

/// What a random stream is used for (part of its seed).
enum class RngPurpose : std::uint64_t {
  JointNoise = 1,
  ImuNoise = 2,
  FootPlacement = 3,   ///< walk realism: per-step foot placement errors
  TurnSlip = 4,        ///< walk realism: per-step turn slip noise
  StepScale = 5,       ///< walk realism: the per-episode step-length scale
  CameraRealism = 10,  ///< camera realism: exposure, white balance, noise
};

/// SplitMix64 finaliser: a bijective 64-bit mix.
inline std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Seed of the stream of `purpose` for robot `robot_index`, derived from the world seed.
inline std::uint64_t streamSeed(std::uint64_t world_seed, int robot_index, RngPurpose purpose) {
  const std::uint64_t key = splitMix64(static_cast<std::uint64_t>(robot_index) * 0x100ULL +
                                       static_cast<std::uint64_t>(purpose));
  return splitMix64(world_seed ^ key);
}

/// Zero-mean Gaussian sample; exactly 0, and no draw, when the deviation is not positive (so a
/// noise term that is off leaves its stream untouched).
inline double gaussian(std::mt19937_64& rng, double sigma) {
  if (!(sigma > 0.0)) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

/// A ready generator for one consumer.
inline std::mt19937_64 makeStream(std::uint64_t world_seed, int robot_index, RngPurpose purpose) {
  return std::mt19937_64(streamSeed(world_seed, robot_index, purpose));
}

}  // namespace turf::world::detail
