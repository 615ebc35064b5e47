#include "imphoton/integrators/cpim/imphoton_pass.h"

#include "imphoton/integrators/cpim/sample_tag.h"

namespace imphoton {

uint64_t buildImphotonMap(std::vector<CpimRow>& rows, ImphotonMap* imphotons, FilterGroups* filter,
                          PhaseStats* st) {
    imphotons->clear();
    filter->clear();
    uint64_t gatherCandidates = 0;
    for (CpimRow& ro : rows) {
        st->rays += ro.rays;
        st->cameraCost += static_cast<double>(ro.rays);
        gatherCandidates += ro.gathers.candidates;
        st->lightEvents += ro.gathers.accepted;
        st->droppedSamples += ro.dropped;
        // Filter-group indices are row-local until here.
        const uint32_t offset[2] = {static_cast<uint32_t>(filter->list(0).size()),
                                    static_cast<uint32_t>(filter->list(1).size())};
        for (size_t i = 0; i < ro.records.size(); ++i) {
            Imphoton rec = ro.records[i];
            const SampleTag tag = SampleTag::fromBits(rec.pixel);
            rec.pixel = tag.offsetGroup(offset[tag.parity()]).bits();
            imphotons->add(ro.spheres[i].first, ro.spheres[i].second, rec);
        }
        filter->append(ro.filter);
    }
    rows.clear();
    imphotons->build();
    return gatherCandidates;
}

}  // namespace imphoton
