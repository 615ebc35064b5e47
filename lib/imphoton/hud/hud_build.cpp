#include "imphoton/hud/hud_build.h"

#include <cmath>
#include <numbers>

#include "imphoton/hud/hud_polarization.h"
#include "imphoton/hud/symbols.h"

namespace imphoton::hud {

namespace {

uint32_t addMaterial(SceneDescription* s, Material m, const std::string& name) {
    m.name = name;
    s->materials.push_back(std::move(m));
    return static_cast<uint32_t>(s->materials.size() - 1);
}

void addObject(SceneDescription* s, const std::string& name, MeshD mesh, uint32_t material,
               bool convex = true) {
    ObjectDesc o;
    o.name = "hud: " + name;
    o.kind = ObjectDesc::Kind::Mesh;
    o.mesh = std::move(mesh);
    o.material = material;
    o.convex = convex;
    s->objects.push_back(std::move(o));
}

// A closed slab between the inner quad q and the outer surface (a point on it and its normal),
// each inner corner moved along n to the outer plane: parallel faces for the slab, a wedge when
// the outer normal is tilted. Faces outward.
MeshD makeSlab(const std::array<Vec3d, 4>& q, Vec3d n, Vec3d outerPoint, Vec3d outerNormal) {
    MeshD m;
    for (const Vec3d& p : q) m.positions.push_back(p);
    for (const Vec3d& p : q)
        m.positions.push_back(p + n * (dot(outerPoint - p, outerNormal) / dot(n, outerNormal)));
    const std::array<std::array<uint32_t, 4>, 6> faces = {
        {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
    Vec3d c{0, 0, 0};
    for (const Vec3d& p : m.positions) c = c + p * (1.0 / 8);
    for (auto f : faces) {
        // Orient each face away from the slab's centre.
        const Vec3d fn =
            cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]);
        if (dot(fn, m.positions[f[0]] - c) < 0) std::swap(f[1], f[3]);
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

// The spherical concave mirror: the aperture rectangle in the vertex tangent plane projected
// onto the sphere, with exact normals as shading normals, facing the centre of curvature.
MeshD makeConcave(const HudOptics& o, int nu, int nv) {
    MeshD m;
    const Rect& r = o.concave;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            const double u = (2.0 * i / nu - 1) * r.halfU, v = (2.0 * j / nv - 1) * r.halfV;
            const Vec3d q = r.centre + r.axisU * u + r.axisV * v;
            const Vec3d p = concaveSurfacePoint(o, q);
            m.positions.push_back(p);
            m.normals.push_back(toFloat(concaveNormalAt(o, p)));
            m.uvs.push_back({static_cast<float>(i) / nu, static_cast<float>(j) / nv});
        }
    const Vec3d facing = o.concaveNormal;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const auto a = static_cast<uint32_t>(j * (nu + 1) + i), b = a + 1,
                       c = a + static_cast<uint32_t>(nu + 1), d = c + 1;
            std::array<uint32_t, 3> t0{a, b, d}, t1{a, d, c};
            const Vec3d fn =
                cross(m.positions[b] - m.positions[a], m.positions[d] - m.positions[a]);
            if (dot(fn, facing) < 0) std::swap(t0[1], t0[2]), std::swap(t1[1], t1[2]);
            m.triangles.push_back(t0);
            m.triangles.push_back(t1);
        }
    return m;
}

MeshD rectMesh(const Rect& r) {
    return makeRectangle(r.centre - r.axisU * r.halfU - r.axisV * r.halfV, r.axisU * (2 * r.halfU),
                         r.axisV * (2 * r.halfV));
}

// Axis-aligned rectangle in a plane of constant z, facing +z (or -z).
MeshD horizontal(double x0, double x1, double y0, double y1, double z, bool up) {
    if (up) return makeRectangle({x0, y0, z}, {x1 - x0, 0, 0}, {0, y1 - y0, 0});
    return makeRectangle({x0, y0, z}, {0, y1 - y0, 0}, {x1 - x0, 0, 0});
}

// The cabin's extent across (X0..X1) and its dashboard and roof heights, shared by the parts.
struct CabinBox {
    double X0, X1, zd, zr;
    CabinBox(const HudParams& p, const HudOptics& o)
        : X0(o.carCentreX - p.cabinWidth / 2),
          X1(o.carCentreX + p.cabinWidth / 2),
          zd(p.dashboardHeight),
          zr(p.roofHeight) {}
};

// The diffuse materials of the cabin (the optics' own are HudBuild's).
struct CabinMaterials {
    uint32_t dash, housing, headliner, body, seats;
};

// The picture on the LCD: the one given, or the symbols drawn at the LCD's aspect.
void choosePicture(const HudParams& p, const HudOptics& o, std::shared_ptr<const ImageRgb> picture,
                   HudBuild& b) {
    if (picture) {
        b.picture = std::move(picture);
        b.pictureSource = p.imagePath;
    } else {
        const int w = 300;
        const int h = std::max(16, static_cast<int>(std::lround(w * o.pgu.halfV / o.pgu.halfU)));
        b.picture = std::make_shared<ImageRgb>(drawSymbols(p.symbols, w, h));
        b.pictureSource = p.symbols;
    }
}

CabinMaterials addMaterials(const HudParams& p, const HudOptics& o, SceneDescription* s,
                            HudBuild& b) {
    CabinMaterials m;
    b.windshieldMaterial =
        p.windshieldModel == "coated"
            ? addMaterial(s,
                          Material::coated(Rgb(static_cast<float>(p.combinerReflectance)),
                                           Rgb(static_cast<float>(p.combinerTransmittance))),
                          "hud.windshield")
            : addMaterial(s, Material::dielectric(static_cast<float>(p.windshieldIor)),
                          "hud.windshield");
    b.concaveMaterial = addMaterial(
        s, Material::mirror(Rgb(static_cast<float>(p.concaveReflectance))), "hud.concave_mirror");
    b.foldMaterial = addMaterial(s, Material::mirror(Rgb(static_cast<float>(p.foldReflectance))),
                                 "hud.fold_mirror");
    Material lcd = Material::emitter(Rgb(static_cast<float>(p.ledLuminance)),
                                     Rgb(static_cast<float>(p.pguReflectance)));
    lcd.blackLevel = static_cast<float>(1.0 / p.contrastRatio);
    if (p.pguPolarized) lcd.polarizationAxis = toFloat(pguPolarizationAxis(o, p));
    lcd.texture = o.pguMirrored ? std::make_shared<ImageRgb>(mirrored(*b.picture)) : b.picture;
    b.pguMaterial = addMaterial(s, std::move(lcd), "hud.lcd");
    m.dash = addMaterial(s, Material::diffuse(Rgb(static_cast<float>(p.dashboardReflectance))),
                         "hud.dashboard");
    m.housing = addMaterial(s, Material::diffuse(Rgb(0.03f)), "hud.housing");
    m.headliner = addMaterial(s, Material::diffuse(Rgb(static_cast<float>(p.headlinerReflectance))),
                              "hud.headliner");
    m.body =
        addMaterial(s, Material::diffuse(Rgb(static_cast<float>(p.bodyReflectance))), "hud.body");
    m.seats = addMaterial(s, Material::diffuse(Rgb(0.1f)), "hud.seats");
    return m;
}

// The windshield (with its p film), the two mirrors and the LCD.
void addOptics(const HudParams& p, const HudOptics& o, const CabinBox& c, SceneDescription* s,
               const HudBuild& b) {
    const double X0 = c.X0, X1 = c.X1, zd = c.zd, zr = c.zr;
    const std::array<Vec3d, 4> inner = {
        Vec3d{X0, o.windshieldBottomY, zd}, Vec3d{X1, o.windshieldBottomY, zd},
        Vec3d{X1, o.windshieldTopY, zr}, Vec3d{X0, o.windshieldTopY, zr}};
    if (p.windshieldModel == "coated")
        addObject(s, "windshield", makeQuad(inner), b.windshieldMaterial);
    else
        addObject(s, "windshield", makeSlab(inner, o.windshieldNormal, o.outerPoint, o.outerNormal),
                  b.windshieldMaterial);
    if (p.pFilmReflectance > 0) {
        // The p-reflecting film, midway between the glass's surfaces: s light passes it whole.
        const uint32_t film =
            addMaterial(s, Material::coatedSP(0, p.pFilmReflectance, 1, 1 - p.pFilmReflectance),
                        "hud.windshield_film");
        std::array<Vec3d, 4> mid = inner;
        for (Vec3d& q : mid)
            q = q + o.windshieldNormal * (0.5 * dot(o.outerPoint - q, o.outerNormal) /
                                          dot(o.windshieldNormal, o.outerNormal));
        addObject(s, "windshield film", makeQuad(mid), film);
    }
    addObject(s, "concave mirror", makeConcave(o, 32, 16), b.concaveMaterial, false);
    addObject(s, "fold mirror", rectMesh(o.fold), b.foldMaterial);
    // The LCD faces the fold mirror with the picture upright as seen through the optics:
    // when image-right x image-up points away, the texture is mirrored and u reversed.
    {
        const Rect& r = o.pgu;
        const Vec3d u = o.pguMirrored ? r.axisU * -1.0 : r.axisU;
        addObject(s, "LCD",
                  makeRectangle(r.centre - u * r.halfU - r.axisV * r.halfV, u * (2 * r.halfU),
                                r.axisV * (2 * r.halfV)),
                  b.pguMaterial);
    }
}

// The dashboard with the opening, and the housing under it.
void addDashboard(const HudOptics& o, const CabinBox& c, SceneDescription* s,
                  const CabinMaterials& m) {
    const double X0 = c.X0, X1 = c.X1, zd = c.zd;
    const Rect& h = o.dashOpening;
    const double hx0 = h.centre.x - h.halfU, hx1 = h.centre.x + h.halfU;
    const double hy0 = h.centre.y - h.halfV, hy1 = h.centre.y + h.halfV;
    const double yR = o.dashboardRearY, yF = o.windshieldBottomY, zf = o.dashboardFloorZ;
    addObject(s, "dashboard left", horizontal(X0, hx0, yR, yF, zd, true), m.dash);
    addObject(s, "dashboard right", horizontal(hx1, X1, yR, yF, zd, true), m.dash);
    addObject(s, "dashboard front", horizontal(hx0, hx1, hy1, yF, zd, true), m.dash);
    addObject(s, "dashboard rear", horizontal(hx0, hx1, yR, hy0, zd, true), m.dash);
    addObject(s, "dashboard face", makeRectangle({X0, yR, zf}, {X1 - X0, 0, 0}, {0, 0, zd - zf}),
              m.dash);
    addObject(s, "housing floor", horizontal(X0, X1, yR, yF, zf, true), m.housing);
    addObject(s, "housing front", makeRectangle({X0, yF, zf}, {0, 0, zd - zf}, {X1 - X0, 0, 0}),
              m.housing);
}

// The cabin: roof, doors, seat back, hood.
void addCabin(const HudOptics& o, const CabinBox& c, SceneDescription* s, const CabinMaterials& m) {
    const double X0 = c.X0, X1 = c.X1, zd = c.zd, zr = c.zr;
    const double yF = o.windshieldBottomY, yR = o.dashboardRearY;
    const double yBack = o.eye.y - 0.6;
    addObject(s, "roof", horizontal(X0, X1, yBack, o.windshieldTopY, zr, false), m.headliner);
    for (double x : {X0, X1})
        addObject(s, x == X0 ? "left door" : "right door",
                  makeRectangle({x, yBack, 0.3}, {0, yF - yBack, 0}, {0, 0, zd - 0.3}), m.body);
    addObject(s, "seat back", makeRectangle({X0, yBack, 0.3}, {0, 0, zr - 0.3}, {X1 - X0, 0, 0}),
              m.seats);
    addObject(s, "cabin floor", horizontal(X0, X1, yBack, yR, 0.3, true), m.seats);
    addObject(s, "hood",
              makeQuad({Vec3d{X0, yF, zd - 0.02}, Vec3d{X1, yF, zd - 0.02},
                        Vec3d{X1, o.hoodFrontY, zd - 0.12}, Vec3d{X0, o.hoodFrontY, zd - 0.12}}),
              m.body);
}

// The eye: the driver's view, through the sunglasses if worn.
void placeEye(const HudParams& p, const HudOptics& o, SceneDescription* s) {
    s->camera.type = CameraType::Perspective;
    s->camera.position = o.eye;
    s->camera.lookAt = o.eye + o.viewDir;
    s->camera.up = {0, 0, 1};
    s->camera.fovDeg = p.viewFovDeg;
    s->camera.width = p.viewWidth;
    s->camera.height = p.viewHeight;
    if (p.sunglasses) {
        s->camera.analyzerAxis = p.sunglassesAxis;
        s->camera.analyzerTransmittance = p.sunglassesTransmittance;
        s->camera.analyzerExtinction = p.sunglassesExtinction;
    }
}

}  // namespace

HudBuild buildHud(const HudParams& p, SceneDescription* s,
                  std::shared_ptr<const ImageRgb> picture) {
    HudBuild b;
    b.params = p;
    b.optics = designOptics(p);
    b.params.virtualImageDistance = b.optics.virtualImageDistance;  // a flat mirror's follows
    b.params.wedgeMrad = b.optics.wedgeMrad;                        // "auto" resolved
    const HudOptics& o = b.optics;
    choosePicture(p, o, std::move(picture), b);

    b.firstObject = s->objects.size();
    const CabinMaterials m = addMaterials(p, o, s, b);
    const CabinBox c(p, o);
    addOptics(p, o, c, s, b);
    addDashboard(o, c, s, m);
    addCabin(o, c, s, m);
    b.objectCount = s->objects.size() - b.firstObject;
    placeEye(p, o, s);
    return b;
}

}  // namespace imphoton::hud
