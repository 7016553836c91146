#include "safepath/scenario/noise.hpp"

#include <cmath>

#include "safepath/core/seeds.hpp"

namespace safepath::scenario {

double lattice_uniform(std::uint64_t seed, long i, long j) {
  const std::uint64_t h = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(i) * 0x8DA6B343ull) ^
                                splitmix64(static_cast<std::uint64_t>(j) * 0xD8163841ull + 1));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double value_noise(std::uint64_t seed, double x, double y, double scale) {
  const double gx = x / scale, gy = y / scale;
  const long i = static_cast<long>(std::floor(gx)), j = static_cast<long>(std::floor(gy));
  const double tx = gx - i, ty = gy - j;
  // Quintic fade keeps the noise C2 so "smooth" regions really are smooth.
  auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  const double sx = fade(tx), sy = fade(ty);
  const double v00 = lattice_uniform(seed, i, j), v10 = lattice_uniform(seed, i + 1, j);
  const double v01 = lattice_uniform(seed, i, j + 1), v11 = lattice_uniform(seed, i + 1, j + 1);
  const double south = v00 + sx * (v10 - v00);
  const double north = v01 + sx * (v11 - v01);
  return south + sy * (north - south);
}

double fractal_noise(std::uint64_t seed, double x, double y, double scale, int octaves, double gain) {
  double sum = 0, norm = 0, amp = 1;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value_noise(seeds::noise_octave(seed, o), x, y, scale);
    norm += amp;
    amp *= gain;
    scale *= 0.5;
  }
  return sum / norm;
}

}  // namespace safepath::scenario
