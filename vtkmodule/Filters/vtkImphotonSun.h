/**
 * @class vtkImphotonSun
 * @brief The sun's position and daylight illuminances for a site and a time, or a series.
 *
 * A source with one vtkTable output: one row per instant from Time to EndTime (inclusive;
 * EndTime empty: Time only) every TimeStep minutes. Columns: Time (ISO 8601 with the offset
 * of Time), JulianDay, Zenith, Azimuth (from north, clockwise), SunElevation (degrees,
 * refraction included), SunEast, SunNorth, SunUp (unit vector toward the sun, East-North-Up),
 * DirectNormalIlluminance, DiffuseHorizontalIlluminance, GlobalHorizontalIlluminance (lx).
 * NREL SPA (Reda & Andreas 2004) for the position; the clear-sky models of imphoton's
 * sky library for the magnitudes — the same numbers as `imphoton sun`.
 *
 * Field data: the environment of the first instant — "EnvironmentSite" (latitude,
 * longitude, elevation, pressure, temperature, delta T), "EnvironmentTime", "EnvironmentSky"
 * and "EnvironmentTurbidity", the values of a scene file's environment block, so that
 * connected to vtkImphotonRenderer's second input it lights the scene with this sun and the
 * CIE sky — and "SunDirection" (3 components).
 */
#ifndef vtkImphotonSun_h
#define vtkImphotonSun_h

#include "ImphotonFiltersModule.h"
#include "vtkTableAlgorithm.h"

class IMPHOTONFILTERS_EXPORT vtkImphotonSun : public vtkTableAlgorithm {
  public:
    static vtkImphotonSun* New();
    vtkTypeMacro(vtkImphotonSun, vtkTableAlgorithm);
    void PrintSelf(ostream& os, vtkIndent indent) override;

    ///@{
    /// Site: latitude (north positive) and longitude (east positive) in degrees, elevation (m),
    /// mean pressure (mbar) and temperature (C) for refraction, TT - UT1 (s).
    vtkSetClampMacro(Latitude, double, -90.0, 90.0);
    vtkGetMacro(Latitude, double);
    vtkSetClampMacro(Longitude, double, -180.0, 180.0);
    vtkGetMacro(Longitude, double);
    vtkSetMacro(Elevation, double);
    vtkGetMacro(Elevation, double);
    vtkSetMacro(Pressure, double);
    vtkGetMacro(Pressure, double);
    vtkSetMacro(Temperature, double);
    vtkGetMacro(Temperature, double);
    vtkSetMacro(DeltaT, double);
    vtkGetMacro(DeltaT, double);
    ///@}

    ///@{
    /// ISO 8601 times with their UTC offset, e.g. "2026-06-21T08:30:00+02:00".
    vtkSetStringMacro(Time);
    vtkGetStringMacro(Time);
    vtkSetStringMacro(EndTime);
    vtkGetStringMacro(EndTime);
    /// Minutes between rows of a series.
    vtkSetClampMacro(TimeStep, double, 0.01, 525600.0);
    vtkGetMacro(TimeStep, double);
    ///@}

    ///@{
    /// Sky as in the scene file: "cie-clear" (default), "cie-overcast", "cie-intermediate" or
    /// "cie-type-N"; CIE luminous turbidity of the clear-sky beam.
    vtkSetStringMacro(Sky);
    vtkGetStringMacro(Sky);
    vtkSetClampMacro(Turbidity, double, 1.0, 10.0);
    vtkGetMacro(Turbidity, double);
    ///@}

    /// Unit vector toward the sun (East, North, Up) at Time, after an update.
    vtkGetVector3Macro(SunDirection, double);

  protected:
    vtkImphotonSun();
    ~vtkImphotonSun() override;
    int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

    double Latitude = 0, Longitude = 0, Elevation = 0;
    double Pressure = 1013.25, Temperature = 12, DeltaT = 69.2;
    char* Time = nullptr;
    char* EndTime = nullptr;
    double TimeStep = 60;
    char* Sky = nullptr;
    double Turbidity = 2.5;
    double SunDirection[3] = {0, 0, 1};

  private:
    vtkImphotonSun(const vtkImphotonSun&) = delete;
    void operator=(const vtkImphotonSun&) = delete;
};

#endif
