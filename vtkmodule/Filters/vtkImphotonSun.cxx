#include "vtkImphotonSun.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <string>
#include <vector>

#include "environment_fields.h"
#include "imphoton/core/error.h"
#include "imphoton/sky/cie_sky.h"
#include "imphoton/sky/civil_time.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/solar_position.h"
#include "table_output.h"

using namespace imphoton;

vtkStandardNewMacro(vtkImphotonSun);

vtkImphotonSun::vtkImphotonSun() {
    this->SetNumberOfInputPorts(0);
    this->SetSky("cie-clear");
    this->SetTime("2026-06-21T12:00:00+00:00");
}

vtkImphotonSun::~vtkImphotonSun() {
    this->SetTime(nullptr);
    this->SetEndTime(nullptr);
    this->SetSky(nullptr);
}

int vtkImphotonSun::RequestData(vtkInformation*, vtkInformationVector**,
                                vtkInformationVector* outputVector) {
    vtkTable* out = vtkTable::GetData(outputVector);
    out->Initialize();
    const std::string who = "vtkImphotonSun: ";
    try {
        sky::Site site;
        site.latitudeDeg = this->Latitude;
        site.longitudeDeg = this->Longitude;
        site.elevationM = this->Elevation;
        site.pressureMbar = this->Pressure;
        site.temperatureC = this->Temperature;
        site.deltaTS = this->DeltaT;
        const std::string timeText = this->Time ? this->Time : "";
        const std::string skyName = this->Sky && *this->Sky ? this->Sky : "cie-clear";
        sky::CivilTime t0, t1;
        int type;
        try {
            sky::validateSite(site);
            t0 = sky::parseIso8601(timeText);
            t1 = this->EndTime && *this->EndTime ? sky::parseIso8601(this->EndTime) : t0;
            type = sky::cieSkyTypeFromName(skyName);
        } catch (const InputError& e) {
            throw InputError(who + e.what());
        }
        const sky::SkyCondition cond = sky::skyConditionOfCieType(type);
        const double jd0 = sky::julianDay(t0), jd1 = sky::julianDay(t1);
        if (jd1 < jd0) throw InputError(who + "EndTime is before Time");
        const double step = this->TimeStep / 1440.0;
        const size_t rows = static_cast<size_t>(std::floor((jd1 - jd0) / step + 1e-9)) + 1;
        if (rows > 1000000) throw InputError(who + "the series would have over a million rows");

        vtkNew<vtkStringArray> times;
        times->SetName("Time");
        std::vector<double> jd, zen, az, el, e, n, u, dni, dhi, ghi;
        for (size_t k = 0; k < rows; ++k) {
            const double j = jd0 + static_cast<double>(k) * step;
            const std::string iso = sky::formatIso8601(j, t0.offsetMinutes);
            const sky::CivilTime local = sky::parseIso8601(iso);
            const sky::Daylight day =
                sky::daylightAt(j, sky::dayOfYear(local), site, cond, this->Turbidity);
            const sky::SolarPosition& p = day.sun;
            const Vec3d& d = day.sunEnu;
            times->InsertNextValue(iso);
            jd.push_back(j);
            zen.push_back(p.zenithDeg);
            az.push_back(p.azimuthDeg);
            el.push_back(p.elevationDeg);
            e.push_back(d.x);
            n.push_back(d.y);
            u.push_back(d.z);
            dni.push_back(day.directNormalLx);
            dhi.push_back(day.diffuseHorizontalLx);
            ghi.push_back(day.globalHorizontalLx);
        }
        out->AddColumn(times);
        vtkfilters::TableColumns c(out);
        c.add("JulianDay", jd);
        c.add("Zenith", zen);
        c.add("Azimuth", az);
        c.add("SunElevation", el);
        c.add("SunEast", e);
        c.add("SunNorth", n);
        c.add("SunUp", u);
        c.add("DirectNormalIlluminance", dni);
        c.add("DiffuseHorizontalIlluminance", dhi);
        c.add("GlobalHorizontalIlluminance", ghi);
        this->SunDirection[0] = e[0];
        this->SunDirection[1] = n[0];
        this->SunDirection[2] = u[0];

        vtkfilters::writeEnvironmentFields(site, timeText, skyName, this->Turbidity,
                                           out->GetFieldData());
        vtkNew<vtkDoubleArray> dir;
        dir->SetName("SunDirection");
        dir->SetNumberOfComponents(3);
        dir->InsertNextTuple(this->SunDirection);
        out->GetFieldData()->AddArray(dir);
    } catch (const std::exception& ex) {
        out->Initialize();
        vtkErrorMacro(<< ex.what());
        this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 1;
}

void vtkImphotonSun::PrintSelf(ostream& os, vtkIndent indent) {
    this->Superclass::PrintSelf(os, indent);
    os << indent << "Latitude: " << this->Latitude << "\nLongitude: " << this->Longitude
       << "\nElevation: " << this->Elevation << "\n";
    os << indent << "Pressure: " << this->Pressure << "\nTemperature: " << this->Temperature
       << "\nDeltaT: " << this->DeltaT << "\n";
    os << indent << "Time: " << (this->Time ? this->Time : "(none)") << "\n";
    os << indent << "EndTime: " << (this->EndTime ? this->EndTime : "(none)") << "\n";
    os << indent << "TimeStep: " << this->TimeStep << "\n";
    os << indent << "Sky: " << (this->Sky ? this->Sky : "(none)") << "\n";
    os << indent << "Turbidity: " << this->Turbidity << "\n";
}
