#pragma once
// The registry of rendering methods (pt, pm, cpim) and the choice behind "auto".
#include <string>
#include <string_view>
#include <vector>

#include "imphoton/integrators/method.h"

namespace imphoton {

/// Every method, in the order the documentation lists them.
const std::vector<const Method*>& methods();
/// The method of that name; nullptr for an unknown one and for "auto".
const Method* findMethod(std::string_view name);
/// True for "auto" and every method's name.
bool isMethodName(std::string_view name);
/// The names a user may give: "auto" first when `withAuto`, then every method's.
std::vector<std::string> methodNames(bool withAuto = true);
/// "auto, pt, pm or cpim", for messages.
std::string methodNameList(bool withAuto = true);
/// A new integrator of the named method; nullptr for an unknown name.
std::unique_ptr<Integrator> makeIntegrator(std::string_view name);

struct MethodChoice {
    const Method* method = nullptr;
    std::string reason;  ///< "requested", or why auto chose it
};
/// The method to render a scene with this transport: the requested one, or for "auto" the
/// fastest to a given error as measured (BENCHMARKS.md). Throws InputError for an unknown
/// name: "render.method: unknown method 'x' (expected auto, pt, pm or cpim)".
MethodChoice chooseMethod(const std::string& requested, const TransportAnalysis& t);

}  // namespace imphoton
