#pragma once
// PCG32 (O'Neill 2014, pcg-random.org, "XSH RR" output), one stream per path.
// A path's generator is seeded from (seed, phase, path index) only, so an image does not
// depend on how paths are distributed over threads.
#include <cstdint>

namespace imphoton {

/// SplitMix64 finaliser: decorrelates structured seeds.
inline constexpr uint64_t mix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

class Pcg32 {
  public:
    Pcg32() { seed(0, 0); }
    Pcg32(uint64_t initState, uint64_t stream) { seed(initState, stream); }

    /// The generator of path `index` in phase `phase` of a render with user seed `seed`.
    static Pcg32 forPath(uint64_t seed, uint64_t phase, uint64_t index) {
        const uint64_t s = mix64(seed ^ mix64(phase * 0x632be59bd9b4e019ull + 1));
        return Pcg32(mix64(s ^ index), s + (index << 1));
    }

    void seed(uint64_t initState, uint64_t stream) {
        m_state = 0;
        m_inc = (stream << 1u) | 1u;
        nextU32();
        m_state += initState;
        nextU32();
    }
    uint32_t nextU32() {
        const uint64_t old = m_state;
        m_state = old * 6364136223846793005ull + m_inc;
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
    }
    /// Uniform in [0, 1): 24 random bits, so the result is never rounded up to 1.
    float uniform() { return static_cast<float>(nextU32() >> 8) * 0x1p-24f; }

  private:
    uint64_t m_state = 0, m_inc = 1;
};

}  // namespace imphoton
