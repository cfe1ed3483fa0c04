/// @file fuzz_support.h
/// What every fuzz target shares: an invariant check that aborts (so that
/// libFuzzer records the input), and the seed corpus writer behind
/// HFR_FUZZ_WRITE_SEEDS=<dir> (encode() of valid and edge-case messages).
#pragma once

#include "human_friendly_robot/bridge/codec.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define FUZZ_CHECK(cond)                                                                  \
  do                                                                                      \
  {                                                                                       \
    if (!(cond))                                                                          \
    {                                                                                     \
      std::fprintf(stderr, "FUZZ_CHECK failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

namespace hfr::fuzz {

/// Writes encode(seed) of each of @p seeds to <dir>/seed_<i>; exits on failure.
template <class T>
void writeSeedFiles(const std::string& dir, const std::vector<T>& seeds)
{
  for (size_t i = 0; i < seeds.size(); ++i)
  {
    const std::vector<uint8_t> bytes = bridge::encode(seeds[i]);
    const std::string path = dir + "/seed_" + std::to_string(i);
    FILE* out = std::fopen(path.c_str(), "wb");
    if (!out)
    {
      std::perror(path.c_str());
      std::exit(1);
    }
    std::fwrite(bytes.data(), 1, bytes.size(), out);
    std::fclose(out);
  }
}

}  // namespace hfr::fuzz

/// Defines LLVMFuzzerInitialize: with HFR_FUZZ_WRITE_SEEDS=<dir>, write the
/// seeds that @p make_seeds returns into <dir> and exit.
#define HFR_FUZZ_SEEDS(make_seeds)                                    \
  extern "C" int LLVMFuzzerInitialize(int*, char***)                  \
  {                                                                   \
    if (const char* dir = std::getenv("HFR_FUZZ_WRITE_SEEDS"))        \
    {                                                                 \
      hfr::fuzz::writeSeedFiles(dir, make_seeds());                   \
      std::exit(0);                                                   \
    }                                                                 \
    return 0;                                                         \
  }
