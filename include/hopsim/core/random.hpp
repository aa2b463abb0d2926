// Seeded random numbers that are the same on every platform (the standard
// distributions are not).
#pragma once

#include <random>

namespace hopsim {

// Uniform in [-1, 1) from 53 random bits.
inline double symmetric_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2 - 1; }

}  // namespace hopsim
