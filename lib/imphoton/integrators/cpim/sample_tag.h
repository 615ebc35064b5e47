#pragma once
// The 32-bit tags that cpim's steps hand each other, their bit layout in one place.
//
// SampleTag: what a camera sample, and an imphoton it stores (Imphoton::pixel), belongs to —
//   bit 31      the sample's parity (0 or 1), which the variance split of
//               PhaseImage::quarters needs;
//   bit 30      set: the index is a filter group (of the parity's list), else a pixel;
//   bits 0..29  the index, below kIndexLimit = 2^30 (a pixel: the camera allows 2^28
//               pixels; a filter group: at most one per camera sample of the phase).
// SplatTag: a continuation splat's imphoton — bit 31 the light-path half, bits 0..30 the
//   imphoton's index in the map.
#include <cstdint>
#include <stdexcept>

namespace imphoton {

class SampleTag {
  public:
    static constexpr uint32_t kIndexLimit = 1u << 30;

    static SampleTag pixel(uint32_t pixel, int parity) { return make(pixel, parity, 0); }
    static SampleTag group(uint32_t group, int parity) { return make(group, parity, kGroupBit); }
    static SampleTag fromBits(uint32_t bits) { return SampleTag(bits); }

    uint32_t bits() const { return m_bits; }
    int parity() const { return static_cast<int>(m_bits >> 31); }
    bool isGroup() const { return (m_bits & kGroupBit) != 0; }
    uint32_t index() const { return m_bits & (kIndexLimit - 1); }
    /// A group tag whose group index moves by `offset` (row-local groups into the phase's list).
    SampleTag offsetGroup(uint32_t offset) const {
        return isGroup() ? group(index() + offset, parity()) : *this;
    }

  private:
    static constexpr uint32_t kGroupBit = 1u << 30;
    static constexpr uint32_t kParityBit = 1u << 31;
    explicit SampleTag(uint32_t bits) : m_bits(bits) {}
    static SampleTag make(uint32_t index, int parity, uint32_t kind) {
        if (index >= kIndexLimit || parity < 0 || parity > 1)
            throw std::logic_error("SampleTag: index or parity out of range");
        return SampleTag(index | kind | (parity ? kParityBit : 0u));
    }
    uint32_t m_bits;
};

class SplatTag {
  public:
    static constexpr uint32_t kIndexLimit = 1u << 31;
    static SplatTag of(uint32_t imphoton, int half) {
        if (imphoton >= kIndexLimit || half < 0 || half > 1)
            throw std::logic_error("SplatTag: imphoton index or light-path half out of range");
        return SplatTag(imphoton | (half ? kIndexLimit : 0u));
    }
    uint32_t imphoton() const { return m_bits & (kIndexLimit - 1); }
    int half() const { return static_cast<int>(m_bits >> 31); }

  private:
    explicit SplatTag(uint32_t bits) : m_bits(bits) {}
    uint32_t m_bits;
};

}  // namespace imphoton
