#include "imphoton/integrators/integrator.h"

#include "imphoton/core/error.h"

namespace imphoton {

void Integrator::restoreCarriedState(const std::vector<int64_t>& state) {
    if (!state.empty())
        throw InputError("resume: the saved integrator state does not belong to this method");
}

}  // namespace imphoton
