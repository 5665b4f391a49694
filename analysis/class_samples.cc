#include "analysis/class_samples.h"

#include <random>

namespace quadcert::analysis {

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL ^ (stream + 0x632BE59BD9B4E019ULL) ^ (i * 0xD1B54A32D192ED03ULL);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

Eigen::VectorXd class_sample(const DisturbanceClass& cls, std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::mt19937_64 rng(mix_seed(seed, stream, i));
  return i % 2 == 0 ? cls.bang_bang(rng) : cls.random_walk(rng);
}

const char* class_sample_kind(std::uint64_t i) { return i % 2 == 0 ? "bang_bang" : "random_walk"; }

}  // namespace quadcert::analysis
