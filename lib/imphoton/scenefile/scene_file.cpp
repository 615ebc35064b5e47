#include "imphoton/scenefile/scene_file.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "imphoton/core/error.h"
#include "imphoton/hud/hud_build.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/png.h"
#include "imphoton/io/text_file.h"
#include "imphoton/scenefile/hud_block.h"
#include "imphoton/scenefile/json_node.h"
#include "imphoton/sky/cie_sky.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/site_frame.h"
#include "imphoton/sky/solar_position.h"

namespace imphoton::scenefile {

namespace {

using json = nlohmann::json;
using detail::Node;
using detail::typeName;
namespace fs = std::filesystem;

// Where geo-placed objects go: the environment's site and the scene frame's heading.
struct GeoPlacement {
    bool valid = false;
    sky::Geodetic origin;
    double headingDeg = 0;
    bool vehicleFrame = false;
    /// East-North-Up (or vehicle-frame) offset of a geodetic point from the site.
    Vec3d offsetOf(const sky::Geodetic& g) const {
        const Vec3d e = sky::SiteFrame(origin).toEnu(g);
        if (!vehicleFrame) return e;
        const double h = headingDeg * std::numbers::pi / 180.0;
        return {e.x * std::cos(h) - e.y * std::sin(h), e.x * std::sin(h) + e.y * std::cos(h), e.z};
    }
};

struct Ctx {
    std::string label;
    fs::path baseDir;
    const MeshLoader* meshLoader;
    std::vector<std::string>* warnings;
    GeoPlacement geo;
    std::string resolve(const std::string& p) const {
        const fs::path fp(p);
        return (fp.is_absolute() ? fp : baseDir / fp).lexically_normal().string();
    }
};

void positive(Node& n, const std::string& key, double v) {
    if (!(v > 0)) n.failAt(n.keyPath(key), "must be > 0");
}

CameraDesc parseCamera(Node n) {
    CameraDesc c;
    const std::string type = n.string("type", "perspective");
    if (type == "perspective")
        c.type = CameraType::Perspective;
    else if (type == "fisheye")
        c.type = CameraType::Fisheye;
    else
        n.failAt(n.keyPath("type"),
                 "unknown camera type '" + type + "' (expected perspective or fisheye)");
    c.position = n.vec3("position");
    c.lookAt = n.vec3("look_at");
    c.up = n.vec3("up", {0, 0, 1});
    c.fovDeg = n.number("fov_deg", c.type == CameraType::Fisheye ? 180.0 : 40.0);
    const double maxFov = c.type == CameraType::Perspective ? 179.0 : 360.0;
    if (!(c.fovDeg > 0 && c.fovDeg <= maxFov))
        n.failAt(n.keyPath("fov_deg"), "must be in (0, " + Node::num(maxFov) + "]");
    c.width = n.integer("width", 320);
    c.height = n.integer("height", 240);
    if (c.width <= 0) n.failAt(n.keyPath("width"), "must be a positive integer");
    if (c.height <= 0) n.failAt(n.keyPath("height"), "must be a positive integer");
    if (static_cast<int64_t>(c.width) * c.height > (int64_t{1} << 28))
        n.fail("image of " + std::to_string(c.width) + " x " + std::to_string(c.height) +
               " pixels is too large");
    if (c.type == CameraType::Fisheye) {
        const std::string proj = n.string("projection", "equidistant");
        if (proj == "equidistant")
            c.projection = FisheyeProjection::Equidistant;
        else if (proj == "equisolid")
            c.projection = FisheyeProjection::Equisolid;
        else
            n.failAt(n.keyPath("projection"),
                     "unknown projection '" + proj + "' (expected equidistant or equisolid)");
    }
    const Vec3d fwd = c.lookAt - c.position;
    if (length(fwd) == 0) n.failAt(n.keyPath("look_at"), "must differ from position");
    if (length(c.up) == 0 || length(cross(normalize(fwd), normalize(c.up))) < 1e-6)
        n.failAt(n.keyPath("up"), "must not be zero or parallel to the view direction");
    n.finish();
    return c;
}

Material parseMaterial(Node n, const std::string& name, const Ctx& ctx) {
    const std::string type = n.string("type");
    Material m;
    if (type == "diffuse") {
        m = Material::diffuse(n.rgb("reflectance", 0, 1));
    } else if (type == "mirror") {
        m = Material::mirror(n.rgb("reflectance", 0, 1, Rgb(1.f)));
    } else if (type == "dielectric") {
        const double ior = n.number("ior", 1.5);
        if (!(ior > 1)) n.failAt(n.keyPath("ior"), "must be > 1");
        m = Material::dielectric(static_cast<float>(ior));
    } else if (type == "coated") {
        const Rgb r = n.rgb("reflectance", 0, 1), t = n.rgb("transmittance", 0, 1);
        for (int i = 0; i < 3; ++i)
            if (r[i] + t[i] > 1.f + 1e-6f) n.fail("reflectance + transmittance must not exceed 1");
        m = Material::coated(r, t);
    } else if (type == "glossy") {
        const double rough = n.number("roughness", 0.2);
        if (!(rough > 0 && rough <= 1)) n.failAt(n.keyPath("roughness"), "must be in (0, 1]");
        m = Material::glossy(n.rgb("reflectance", 0, 1, Rgb(0.9f)), static_cast<float>(rough));
    } else if (type == "emitter") {
        m = Material::emitter(n.rgb("luminance", 0, kInf), n.rgb("reflectance", 0, 1, Rgb(0.f)));
        m.twoSided = n.boolean("two_sided", false);
        m.blackLevel = static_cast<float>(n.number("black_level", 0.0));
        if (m.blackLevel < 0 || m.blackLevel > 1)
            n.failAt(n.keyPath("black_level"), "must be in [0, 1]");
        if (n.has("texture")) {
            const std::string file = ctx.resolve(n.string("texture"));
            try {
                m.texture = std::make_shared<ImageRgb>(io::readImage(file));
            } catch (const InputError& e) {
                n.failAt(n.keyPath("texture"), e.what());
            }
        }
    } else if (type == "absorber") {
    } else {
        n.failAt(
            n.keyPath("type"),
            "unknown material type '" + type +
                "' (expected diffuse, mirror, dielectric, coated, glossy, emitter or absorber)");
    }
    m.name = name;
    n.finish();
    return m;
}

ObjectDesc parseObject(Node n, const std::map<std::string, uint32_t>& materials, const Ctx& ctx) {
    ObjectDesc o;
    o.name = n.label() + ": " + n.path();
    const std::string matName = n.string("material");
    const auto it = materials.find(matName);
    if (it == materials.end())
        n.failAt(n.keyPath("material"), "unknown material '" + matName + "'");
    o.material = it->second;
    if (n.has("name")) o.name += " (" + n.string("name") + ")";
    const bool hasMesh = n.has("mesh"), hasShape = n.has("shape");
    if (hasMesh == hasShape) n.fail("needs exactly one of 'mesh' (a file) or 'shape'");
    if (hasMesh) {
        const std::string file = ctx.resolve(n.string("mesh"));
        if (!*ctx.meshLoader)
            n.failAt(n.keyPath("mesh"), "mesh files need the VTK readers, which this build lacks");
        if (!fs::exists(file)) n.failAt(n.keyPath("mesh"), "file not found: " + file);
        try {
            o.mesh = (*ctx.meshLoader)(file);
        } catch (const InputError& e) {
            n.failAt(n.keyPath("mesh"), e.what());
        }
        const double scale = n.number("scale", 1.0);
        positive(n, "scale", scale);
        const Vec3d tr = n.vec3("translate", {0, 0, 0});
        for (auto& p : o.mesh.positions) p = p * scale + tr;
        if (o.mesh.triangles.empty()) n.failAt(n.keyPath("mesh"), "file has no triangles: " + file);
        o.name += " (" + file + ")";
    } else {
        const std::string shape = n.string("shape");
        o.convex = true;
        if (shape == "sphere") {
            o.kind = ObjectDesc::Kind::Sphere;
            o.center = n.vec3("center");
            o.radius = n.number("radius");
            positive(n, "radius", o.radius);
        } else if (shape == "rectangle") {
            o.mesh = makeRectangle(n.vec3("corner"), n.vec3("u"), n.vec3("v"));
        } else if (shape == "quad") {
            const json& v = n.get("vertices");
            if (!v.is_array() || v.size() != 4)
                n.failAt(n.keyPath("vertices"), "must be an array of 4 points");
            std::array<Vec3d, 4> q;
            for (int i = 0; i < 4; ++i) {
                if (!v[i].is_array() || v[i].size() != 3 || !v[i][0].is_number() ||
                    !v[i][1].is_number() || !v[i][2].is_number())
                    n.failAt(n.keyPath("vertices") + "[" + std::to_string(i) + "]",
                             "must be an array of 3 numbers");
                q[i] = {v[i][0].get<double>(), v[i][1].get<double>(), v[i][2].get<double>()};
            }
            o.mesh = makeQuad(q);
        } else if (shape == "box") {
            const Vec3d size = n.vec3("size");
            if (!(size.x > 0 && size.y > 0 && size.z > 0))
                n.failAt(n.keyPath("size"), "must be > 0 in x, y and z");
            o.mesh = makeBox(n.vec3("center"), size, n.number("rotation_z_deg", 0.0));
        } else if (shape == "disk") {
            const double r = n.number("radius");
            positive(n, "radius", r);
            const Vec3d nrm = n.vec3("normal", {0, 0, 1});
            if (length(nrm) == 0) n.failAt(n.keyPath("normal"), "must not be zero");
            const int seg = n.integer("segments", 64);
            if (seg < 3) n.failAt(n.keyPath("segments"), "must be >= 3");
            o.mesh = makeDisk(n.vec3("center"), nrm, r, seg);
        } else {
            n.failAt(n.keyPath("shape"), "unknown shape '" + shape +
                                             "' (expected sphere, rectangle, quad, box or disk)");
        }
    }
    if (n.has("geo")) {
        // Placed by latitude, longitude and height: the shape's coordinates are then relative
        // to that point (a second building, a distant landmark).
        if (!ctx.geo.valid)
            n.failAt(n.keyPath("geo"), "needs environment.site to place objects geographically");
        Node g = n.child("geo");
        sky::Geodetic p{g.number("latitude"), g.number("longitude"), g.number("height", 0)};
        if (std::fabs(p.latitudeDeg) > 90 || std::fabs(p.longitudeDeg) > 180)
            g.fail("latitude must be in [-90, 90] and longitude in [-180, 180]");
        g.finish();
        const Vec3d off = ctx.geo.offsetOf(p);
        o.center = o.center + off;
        for (Vec3d& v : o.mesh.positions) v = v + off;
    }
    n.finish();
    return o;
}

LightDesc parseLight(Node n, const Ctx& ctx) {
    LightDesc l;
    const std::string type = n.string("type");
    if (type == "point" || type == "spot") {
        l.type = type == "point" ? LightDesc::Type::Point : LightDesc::Type::Spot;
        l.position = n.vec3("position");
        l.intensity = n.rgb("intensity", 0, kInf);
        if (l.type == LightDesc::Type::Spot) {
            l.direction = n.vec3("direction");
            if (length(l.direction) == 0) n.failAt(n.keyPath("direction"), "must not be zero");
            l.innerDeg = n.number("inner_deg", 30);
            l.outerDeg = n.number("outer_deg", 35);
            if (!(l.innerDeg >= 0 && l.innerDeg <= l.outerDeg && l.outerDeg <= 180))
                n.fail("need 0 <= inner_deg <= outer_deg <= 180");
        }
    } else if (type == "sun") {
        l.type = LightDesc::Type::Sun;
        l.direction = n.vec3("direction");
        if (length(l.direction) == 0) n.failAt(n.keyPath("direction"), "must not be zero");
        l.illuminance = n.rgb("illuminance", 0, kInf);
        l.angularDiameterDeg = n.number("angular_diameter_deg", 0.533);
        if (!(l.angularDiameterDeg > 0 && l.angularDiameterDeg < 90))
            n.failAt(n.keyPath("angular_diameter_deg"), "must be in (0, 90)");
    } else if (type == "sky") {
        const std::string model = n.string("model", "uniform");
        if (model != "uniform")
            n.failAt(n.keyPath("model"), "unknown sky model '" + model + "' (expected uniform)");
        l.type = LightDesc::Type::UniformSky;
        l.luminance = n.rgb("luminance", 0, kInf);
    } else if (type == "envmap") {
        l.type = LightDesc::Type::EnvMap;
        const std::string file = ctx.resolve(n.string("file"));
        try {
            l.envmap = std::make_shared<ImageRgb>(io::readExrRgb(file));
        } catch (const InputError& e) {
            n.failAt(n.keyPath("file"), e.what());
        }
        for (const Rgb& p : l.envmap->pixels)
            if (!p.isFinite() || p.r < 0 || p.g < 0 || p.b < 0)
                n.failAt(n.keyPath("file"),
                         "environment map has negative or non-finite pixels: " + file);
        l.scale = n.number("scale", 1.0);
        if (l.scale < 0) n.failAt(n.keyPath("scale"), "must not be negative");
    } else {
        n.failAt(n.keyPath("type"),
                 "unknown light type '" + type + "' (expected point, spot, sun, sky or envmap)");
    }
    n.finish();
    return l;
}

// "environment": the sun and sky of a site and a moment (NREL SPA for the position, the CIE
// general sky for the sky's luminance distribution, the clear-sky models of sky/daylight.h for
// the magnitudes). The scene's frame is East-North-Up at the site, or the vehicle's frame
// (X right, Y forward, Z up) when "vehicle_heading_deg" (from north, clockwise) is given.
std::vector<LightDesc> parseEnvironment(Node n, std::string* summary, GeoPlacement* geo) {
    Node site = n.child("site");
    sky::Site s;
    s.latitudeDeg = site.number("latitude");
    s.longitudeDeg = site.number("longitude");
    s.elevationM = site.number("elevation", 0);
    s.pressureMbar = site.number("pressure", s.pressureMbar);
    s.temperatureC = site.number("temperature", s.temperatureC);
    s.deltaTS = site.number("delta_t", s.deltaTS);
    const std::string timeText = site.string("time");
    sky::CivilTime t;
    try {
        t = sky::parseIso8601(timeText);
        sky::validateSite(s);
    } catch (const InputError& e) {
        site.fail(e.what());
    }
    site.finish();
    const std::string skyName = n.string("sky", "cie-clear");
    int type = 12;
    try {
        type = sky::cieSkyTypeFromName(skyName);
    } catch (const InputError& e) {
        n.failAt(n.keyPath("sky"), e.what());
    }
    const sky::SkyCondition cond = sky::skyConditionOfCieType(type);
    const double turbidity = n.number("turbidity", 2.5);
    if (!(turbidity >= 1 && turbidity <= 10))
        n.failAt(n.keyPath("turbidity"), "must be in [1, 10]");
    const double nightLuminance = n.number("night_sky_luminance", 1e-3);
    if (nightLuminance < 0) n.failAt(n.keyPath("night_sky_luminance"), "must not be negative");
    const double groundRho = n.number("ground_reflectance", 0);
    if (groundRho < 0 || groundRho > 1)
        n.failAt(n.keyPath("ground_reflectance"), "must be in [0, 1]");
    double heading = n.number("vehicle_heading_deg", 0);
    bool vehicleFrame = n.has("vehicle_heading_deg");
    if (n.has("route")) {
        // The vehicle's heading at one waypoint of a route (geodesic, GeographicLib).
        if (vehicleFrame) n.fail("give either vehicle_heading_deg or route, not both");
        const json& r = n.get("route");
        if (!r.is_array())
            n.failAt(n.keyPath("route"), "must be an array of [latitude, longitude]");
        std::vector<sky::Geodetic> w;
        for (size_t i = 0; i < r.size(); ++i) {
            if (!r[i].is_array() || r[i].size() != 2 || !r[i][0].is_number() ||
                !r[i][1].is_number())
                n.failAt(n.keyPath("route") + "[" + std::to_string(i) + "]",
                         "must be [latitude, longitude]");
            w.push_back({r[i][0].get<double>(), r[i][1].get<double>(), 0});
        }
        const int index = n.integer("route_index", 0);
        if (index < 0 || index >= static_cast<int>(w.size()))
            n.failAt(n.keyPath("route_index"), "must index a waypoint of the route");
        try {
            heading = sky::routeHeadingsDeg(w)[static_cast<size_t>(index)];
        } catch (const InputError& e) {
            n.failAt(n.keyPath("route"), e.what());
        }
        vehicleFrame = true;
    }
    geo->valid = true;
    geo->origin = {s.latitudeDeg, s.longitudeDeg, s.elevationM};
    geo->headingDeg = heading;
    geo->vehicleFrame = vehicleFrame;

    const sky::Daylight day =
        sky::daylightAt(sky::julianDay(t), sky::dayOfYear(t), s, cond, turbidity);
    const sky::SolarPosition& p = day.sun;
    double dni = day.directNormalLx, dhi = day.diffuseHorizontalLx;
    if (n.has("direct_normal_illuminance")) dni = n.number("direct_normal_illuminance");
    if (n.has("diffuse_horizontal_illuminance")) dhi = n.number("diffuse_horizontal_illuminance");
    if (dni < 0) n.failAt(n.keyPath("direct_normal_illuminance"), "must not be negative");
    if (dhi < 0) n.failAt(n.keyPath("diffuse_horizontal_illuminance"), "must not be negative");
    n.finish();

    // ENU -> scene frame.
    const double h = heading * std::numbers::pi / 180.0;
    auto toScene = [&](Vec3d d) -> Vec3d {
        if (!vehicleFrame) return d;
        const Vec3d right{std::cos(h), -std::sin(h), 0}, forward{std::sin(h), std::cos(h), 0};
        return {dot(d, right), dot(d, forward), d.z};
    };
    const Vec3d sunEnu = day.sunEnu;
    std::vector<LightDesc> lights;
    if (dni > 0 && p.elevationDeg > -0.27) {
        LightDesc sun;
        sun.type = LightDesc::Type::Sun;
        sun.direction = toScene(sunEnu);
        sun.illuminance = Rgb(static_cast<float>(dni));
        lights.push_back(sun);
    }
    const double globalHorizontal = dhi + dni * std::max(0.0, sunEnu.z);
    const double groundLuminance = groundRho * globalHorizontal / std::numbers::pi;
    if (dhi > 0) {
        // The sky image is made in ENU and turned into the scene frame by rotating the sun
        // vector: the CIE distribution depends only on the sun's direction.
        LightDesc skyLight;
        skyLight.type = LightDesc::Type::EnvMap;
        skyLight.envmap = std::make_shared<ImageRgb>(
            sky::makeCieSkyImage(type, toScene(sunEnu), dhi, 512, 256, groundLuminance));
        lights.push_back(skyLight);
    } else if (!n.has("diffuse_horizontal_illuminance")) {
        // Twilight down to -18°, then the night sky: a uniform sky of the model's illuminance.
        const double e = p.elevationDeg > -18 ? sky::twilightHorizontalIlluminance(
                                                    p.elevationDeg, cond, nightLuminance)
                                              : std::numbers::pi * nightLuminance;
        if (e > 0 && nightLuminance > 0) {
            LightDesc night;
            night.type = LightDesc::Type::UniformSky;
            night.luminance = Rgb(static_cast<float>(e / std::numbers::pi));
            lights.push_back(night);
        }
        dhi = e;
    }
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "sun zenith %.4f deg, azimuth %.4f deg; CIE sky type %d; direct normal %.0f lx, diffuse "
        "horizontal %.0f lx",
        p.zenithDeg, p.azimuthDeg, type, dni, dhi);
    *summary = buf;
    return lights;
}

RenderSettings parseRender(Node n) {
    RenderSettings r;
    r.method = n.string("method", "auto");
    if (r.method != "auto" && r.method != "pt" && r.method != "pm" && r.method != "cpim")
        n.failAt(n.keyPath("method"),
                 "unknown method '" + r.method + "' (expected auto, pt, pm or cpim)");
    r.timeS = n.number("time", 0);
    if (r.timeS < 0) n.failAt(n.keyPath("time"), "must be >= 0 seconds");
    r.targetError = n.number("target_error", 0);
    if (r.targetError < 0) n.failAt(n.keyPath("target_error"), "must be >= 0");
    const int seed = n.integer("seed", 1);
    if (seed < 0) n.failAt(n.keyPath("seed"), "must be >= 0");
    r.seed = static_cast<uint64_t>(seed);
    r.spp = n.integer("spp", 0);
    if (r.spp < 0) n.failAt(n.keyPath("spp"), "must be >= 0");
    r.phases = n.integer("phases", 0);
    if (r.phases < 0) n.failAt(n.keyPath("phases"), "must be >= 0");
    r.samplesPerPhase = n.integer("samples_per_phase", r.samplesPerPhase);
    if (r.samplesPerPhase < 1) n.failAt(n.keyPath("samples_per_phase"), "must be >= 1");
    r.maxDepth = n.integer("max_depth", r.maxDepth);
    if (r.maxDepth < 1) n.failAt(n.keyPath("max_depth"), "must be >= 1");
    const int lightPaths = n.integer("light_paths_per_phase", 0);
    if (lightPaths < 0) n.failAt(n.keyPath("light_paths_per_phase"), "must be >= 0");
    r.photon.lightPathsPerPhase = static_cast<uint64_t>(lightPaths);
    r.photon.radiusFactor = static_cast<float>(n.number("radius_factor", r.photon.radiusFactor));
    if (!(r.photon.radiusFactor > 0)) n.failAt(n.keyPath("radius_factor"), "must be > 0");
    r.photon.imphotonRadiusFactor =
        static_cast<float>(n.number("imphoton_radius_factor", r.photon.imphotonRadiusFactor));
    if (!(r.photon.imphotonRadiusFactor > 0))
        n.failAt(n.keyPath("imphoton_radius_factor"), "must be > 0");
    r.photon.causticRadiusFactor =
        static_cast<float>(n.number("caustic_radius_factor", r.photon.causticRadiusFactor));
    if (!(r.photon.causticRadiusFactor > 0))
        n.failAt(n.keyPath("caustic_radius_factor"), "must be > 0");
    r.photon.filterRadiusFactor =
        static_cast<float>(n.number("filter_radius_factor", r.photon.filterRadiusFactor));
    if (!(r.photon.filterRadiusFactor >= 0))
        n.failAt(n.keyPath("filter_radius_factor"), "must be >= 0 (0: no filtering)");
    r.photon.alpha = static_cast<float>(n.number("alpha", r.photon.alpha));
    if (!(r.photon.alpha > 0 && r.photon.alpha <= 1))
        n.failAt(n.keyPath("alpha"), "must be in (0, 1]");
    r.photon.mergeDepth = n.integer("merge_depth", r.photon.mergeDepth);
    if (r.photon.mergeDepth < 2) n.failAt(n.keyPath("merge_depth"), "must be >= 2");
    n.finish();
    return r;
}

}  // namespace

SceneFile parseScene(const std::string& text, const std::string& label, const std::string& baseDir,
                     const MeshLoader& meshLoader, bool requireContent) {
    const json j = detail::parseJsonText(text, label);
    SceneFile out;
    Ctx ctx{label, baseDir, &meshLoader, &out.warnings, {}};
    Node root(j, "", &ctx.label);

    // A "hud" block brings its own camera: the driver's eye.
    const bool hasHud = root.has("hud");
    if (hasHud && root.has("camera"))
        root.failAt("camera",
                    "not allowed with a 'hud' block (the driver's eye is the camera; "
                    "set hud.view and hud.eye instead)");
    if (!hasHud) out.scene.camera = parseCamera(root.child("camera"));

    // The environment first: geo-placed objects need its site.
    std::vector<LightDesc> environmentLights;
    if (root.has("environment"))
        environmentLights =
            parseEnvironment(root.child("environment"), &out.environmentSummary, &ctx.geo);

    std::map<std::string, uint32_t> matIndex;
    if (root.has("materials")) {
        const json& mats = root.get("materials");
        if (!mats.is_object()) root.failAt("materials", "must be an object of named materials");
        for (auto it = mats.begin(); it != mats.end(); ++it) {
            matIndex[it.key()] = static_cast<uint32_t>(out.scene.materials.size());
            out.scene.materials.push_back(parseMaterial(
                Node(it.value(), "materials." + it.key(), &ctx.label), it.key(), ctx));
        }
    }
    if (root.has("objects")) {
        const json& objs = root.get("objects");
        if (!objs.is_array()) root.failAt("objects", "must be an array");
        for (size_t i = 0; i < objs.size(); ++i)
            out.scene.objects.push_back(parseObject(
                Node(objs[i], "objects[" + std::to_string(i) + "]", &ctx.label), matIndex, ctx));
    }
    if (root.has("lights")) {
        const json& ls = root.get("lights");
        if (!ls.is_array()) root.failAt("lights", "must be an array");
        for (size_t i = 0; i < ls.size(); ++i)
            out.scene.lights.push_back(
                parseLight(Node(ls[i], "lights[" + std::to_string(i) + "]", &ctx.label), ctx));
    }

    for (LightDesc& l : environmentLights) out.scene.lights.push_back(std::move(l));
    if (hasHud) {
        const hud::HudParams hp = detail::parseHudBlock(
            root.child("hud"), [&](const std::string& f) { return ctx.resolve(f); });
        std::shared_ptr<const ImageRgb> picture;
        if (!hp.imagePath.empty()) {
            try {
                picture = std::make_shared<ImageRgb>(io::readImage(hp.imagePath));
            } catch (const InputError& e) {
                throw InputError(label + ": hud.pgu.image: " + e.what());
            }
        }
        try {
            out.hud = hud::buildHud(hp, &out.scene, picture);
        } catch (const InputError& e) {
            throw InputError(label + ": " + e.what());
        }
    }
    if (root.has("render")) out.render = parseRender(root.child("render"));
    root.finish();

    if (requireContent && out.scene.objects.empty() && out.scene.lights.empty())
        throw InputError(label + ": scene is empty: no objects and no lights");
    for (const ObjectDesc& o : out.scene.objects)
        if (o.kind == ObjectDesc::Kind::Mesh)
            for (const Vec3d& p : o.mesh.positions)
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                    throw InputError(o.name +
                                     ": vertex coordinates must be finite (found NaN or Inf)");
    return out;
}

SceneFile loadSceneFile(const std::string& path, const MeshLoader& meshLoader) {
    const std::string text = io::readTextFile(path, "scene file");
    const fs::path base = fs::path(path).parent_path();
    return parseScene(text, path, base.empty() ? "." : base.string(), meshLoader);
}

}  // namespace imphoton::scenefile
