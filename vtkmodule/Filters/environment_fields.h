#pragma once
// The environment that vtkImphotonSun hands to vtkImphotonRenderer's second input, as field
// data of its table: "EnvironmentSite" (latitude, longitude in degrees, elevation in m,
// pressure in mbar, temperature in °C, delta T in s), "EnvironmentTime" (ISO 8601),
// "EnvironmentSky" (cie-clear, cie-overcast, cie-intermediate, cie-type-N) and
// "EnvironmentTurbidity". Plain C++ (not wrapped).
#include <optional>
#include <string>

#include "imphoton/sky/environment.h"

class vtkFieldData;

namespace imphoton::vtkfilters {

/// Writes the fields; the values are those of a scene file's "environment" block.
void writeEnvironmentFields(const sky::Site& site, const std::string& timeIso,
                            const std::string& skyName, double turbidity, vtkFieldData* fd);

/// The environment the fields describe (ENU frame), or nothing when `fd` has none of them.
/// Throws InputError (prefixed with `who`) for fields that are incomplete or invalid.
std::optional<sky::EnvironmentDesc> readEnvironmentFields(vtkFieldData* fd, const std::string& who);

}  // namespace imphoton::vtkfilters
