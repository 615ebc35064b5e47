#include "imphoton/integrators/integrator.h"

#include "imphoton/core/error.h"

namespace imphoton {

void Integrator::checkCarried(const std::vector<int64_t>& carried) const {
    if (carried.size() != initialCarried().size())
        throw InputError("resume: the saved integrator state does not belong to this method");
}

}  // namespace imphoton
