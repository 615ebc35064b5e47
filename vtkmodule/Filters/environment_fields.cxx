#include "environment_fields.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include "imphoton/core/error.h"
#include "imphoton/sky/cie_sky.h"

namespace imphoton::vtkfilters {

namespace {
const char* const kSiteComponents[6] = {"Latitude", "Longitude",   "Elevation",
                                        "Pressure", "Temperature", "DeltaT"};
}  // namespace

void writeEnvironmentFields(const sky::Site& site, const std::string& timeIso,
                            const std::string& skyName, double turbidity, vtkFieldData* fd) {
    vtkNew<vtkDoubleArray> s;
    s->SetName("EnvironmentSite");
    s->SetNumberOfComponents(6);
    for (int i = 0; i < 6; ++i) s->SetComponentName(i, kSiteComponents[i]);
    const double v[6] = {site.latitudeDeg,  site.longitudeDeg, site.elevationM,
                         site.pressureMbar, site.temperatureC, site.deltaTS};
    s->InsertNextTuple(v);
    fd->AddArray(s);
    for (const auto& [name, text] :
         {std::pair<const char*, std::string>{"EnvironmentTime", timeIso},
          {"EnvironmentSky", skyName}}) {
        vtkNew<vtkStringArray> a;
        a->SetName(name);
        a->InsertNextValue(text);
        fd->AddArray(a);
    }
    vtkNew<vtkDoubleArray> t;
    t->SetName("EnvironmentTurbidity");
    t->InsertNextValue(turbidity);
    fd->AddArray(t);
}

std::optional<sky::EnvironmentDesc> readEnvironmentFields(vtkFieldData* fd,
                                                          const std::string& who) {
    auto* site =
        fd ? vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("EnvironmentSite")) : nullptr;
    if (!site) return std::nullopt;
    auto* time = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EnvironmentTime"));
    auto* skyName = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EnvironmentSky"));
    auto* turbidity = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("EnvironmentTurbidity"));
    if (site->GetNumberOfComponents() != 6 || site->GetNumberOfTuples() < 1 || !time ||
        time->GetNumberOfValues() < 1 || !skyName || skyName->GetNumberOfValues() < 1 ||
        !turbidity || turbidity->GetNumberOfTuples() < 1)
        throw InputError(who +
                         "the environment fields are incomplete (EnvironmentSite with 6 "
                         "components, EnvironmentTime, EnvironmentSky, EnvironmentTurbidity)");
    sky::EnvironmentDesc e;
    const double* v = site->GetTuple(0);
    e.site.latitudeDeg = v[0];
    e.site.longitudeDeg = v[1];
    e.site.elevationM = v[2];
    e.site.pressureMbar = v[3];
    e.site.temperatureC = v[4];
    e.site.deltaTS = v[5];
    e.turbidity = turbidity->GetValue(0);
    try {
        e.time = sky::parseIso8601(time->GetValue(0));
        sky::validateSite(e.site);
        e.cieSkyType = sky::cieSkyTypeFromName(skyName->GetValue(0));
    } catch (const InputError& err) {
        throw InputError(who + "environment: " + err.what());
    }
    return e;
}

}  // namespace imphoton::vtkfilters
