#include "imphoton/integrators/cpim.h"
#include "imphoton/integrators/path_tracer.h"
#include "imphoton/integrators/photon_mapper.h"

namespace imphoton {

std::unique_ptr<Integrator> makeIntegrator(const std::string& method) {
    if (method == "pt") return std::make_unique<PathTracer>();
    if (method == "pm") return std::make_unique<PhotonMapper>();
    if (method == "cpim") return std::make_unique<Cpim>();
    return nullptr;
}

}  // namespace imphoton
