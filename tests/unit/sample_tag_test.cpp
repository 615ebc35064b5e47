// cpim's tags: every field survives its encoding, and what does not fit is refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "imphoton/integrators/cpim/sample_tag.h"

using namespace imphoton;

TEST(SampleTag, PixelAndGroupTagsKeepIndexParityAndKind) {
    for (uint32_t index : {0u, 1u, 12345u, (1u << 28) - 1, SampleTag::kIndexLimit - 1})
        for (int parity : {0, 1}) {
            const SampleTag p = SampleTag::fromBits(SampleTag::pixel(index, parity).bits());
            EXPECT_FALSE(p.isGroup());
            EXPECT_EQ(p.index(), index);
            EXPECT_EQ(p.parity(), parity);
            const SampleTag g = SampleTag::fromBits(SampleTag::group(index, parity).bits());
            EXPECT_TRUE(g.isGroup());
            EXPECT_EQ(g.index(), index);
            EXPECT_EQ(g.parity(), parity);
        }
    // A row-local group moves into the phase's list; a pixel stays where it is.
    EXPECT_EQ(SampleTag::group(7, 1).offsetGroup(100).index(), 107u);
    EXPECT_EQ(SampleTag::group(7, 1).offsetGroup(100).parity(), 1);
    EXPECT_EQ(SampleTag::pixel(7, 1).offsetGroup(100).index(), 7u);
}

TEST(SampleTag, OutOfRangeIsRefusedNotWrapped) {
    EXPECT_THROW(SampleTag::pixel(SampleTag::kIndexLimit, 0), std::logic_error);
    EXPECT_THROW(SampleTag::group(0, 2), std::logic_error);
    EXPECT_THROW(SampleTag::group(SampleTag::kIndexLimit - 1, 0).offsetGroup(1), std::logic_error);
    EXPECT_THROW(SplatTag::of(SplatTag::kIndexLimit, 0), std::logic_error);
}

TEST(SplatTag, KeepsImphotonAndLightPathHalf) {
    for (uint32_t i : {0u, 99u, SplatTag::kIndexLimit - 1})
        for (int half : {0, 1}) {
            EXPECT_EQ(SplatTag::of(i, half).imphoton(), i);
            EXPECT_EQ(SplatTag::of(i, half).half(), half);
        }
}
