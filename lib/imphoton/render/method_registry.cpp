#include "imphoton/render/method_registry.h"

#include "imphoton/core/error.h"
#include "imphoton/integrators/cpim/cpim.h"
#include "imphoton/integrators/path_tracer.h"
#include "imphoton/integrators/photon_mapper.h"

namespace imphoton {

namespace {
constexpr std::string_view kAuto = "auto";
}  // namespace

const std::vector<const Method*>& methods() {
    static const std::vector<const Method*> all = {&pathTracerMethod(), &photonMapperMethod(),
                                                   &cpimMethod()};
    return all;
}

const Method* findMethod(std::string_view name) {
    for (const Method* m : methods())
        if (m->name == name) return m;
    return nullptr;
}

bool isMethodName(std::string_view name) {
    return name == kAuto || findMethod(name);
}

std::vector<std::string> methodNames(bool withAuto) {
    std::vector<std::string> names;
    if (withAuto) names.emplace_back(kAuto);
    for (const Method* m : methods()) names.emplace_back(m->name);
    return names;
}

std::string methodNameList(bool withAuto) {
    const std::vector<std::string> names = methodNames(withAuto);
    std::string s;
    for (size_t i = 0; i < names.size(); ++i)
        s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return s;
}

std::unique_ptr<Integrator> makeIntegrator(std::string_view name) {
    const Method* m = findMethod(name);
    return m ? m->make() : nullptr;
}

MethodChoice chooseMethod(const std::string& requested, const TransportAnalysis& t) {
    if (!isMethodName(requested))
        throw InputError("render.method: unknown method '" + requested + "' (expected " +
                         methodNameList() + ")");
    // All three methods carry polarized light along their specular chains, camera and light
    // side alike (polarized_chain.h): the choice does not depend on it.
    if (const Method* m = findMethod(requested)) return {m, "requested"};
    if (t.caustics)
        return {&cpimMethod(), "auto: caustics are possible (" + t.causticsReason + "): cpim"};
    if (!t.indirect)
        return {&pathTracerMethod(), "auto: no caustic (" + t.causticsReason +
                                         ") and no indirect light (" + t.indirectReason +
                                         "): the maps would be empty, path tracing only"};
    // Measured (BENCHMARKS.md, time to 5 %): on the Cornell box cpim with its path-space
    // filter reaches it 2.4x sooner than pm and 2.8x sooner than pt.
    return {&cpimMethod(), "auto: indirect light only (" + t.indirectReason + "), no caustics (" +
                               t.causticsReason + "): cpim without its caustic map"};
}

}  // namespace imphoton
