#include "imphoton/study/study.h"

#include <cctype>
#include <filesystem>

#include "imphoton/core/digest.h"
#include "imphoton/io/text_file.h"
#include "imphoton/scenefile/json_node.h"

namespace imphoton::study {

namespace {

using scenefile::detail::json;
using scenefile::detail::Node;
using scenefile::detail::parseJsonText;
namespace fs = std::filesystem;

// Splits "a.b[2].c" into keys and indices; throws std::invalid_argument on bad syntax.
struct Step {
    std::string key;
    int index = -1;  ///< >= 0: an array element
};
std::vector<Step> splitPath(const std::string& path) {
    std::vector<Step> steps;
    size_t i = 0;
    while (i < path.size()) {
        if (path[i] == '[') {
            const size_t close = path.find(']', i);
            if (close == std::string::npos) throw std::invalid_argument("unclosed '['");
            const std::string num = path.substr(i + 1, close - i - 1);
            if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos)
                throw std::invalid_argument("index must be a non-negative integer");
            steps.push_back({"", std::stoi(num)});
            i = close + 1;
            if (i < path.size() && path[i] == '.') ++i;
            continue;
        }
        const size_t end = path.find_first_of(".[", i);
        const std::string key = path.substr(i, end == std::string::npos ? end : end - i);
        if (key.empty()) throw std::invalid_argument("empty key");
        steps.push_back({key, -1});
        if (end == std::string::npos) break;
        i = end + (path[end] == '.' ? 1 : 0);
        if (path[end] == '.' && i == path.size()) throw std::invalid_argument("ends with '.'");
    }
    if (steps.empty()) throw std::invalid_argument("empty path");
    return steps;
}

void setPath(json& root, const std::string& path, const json& value) {
    const std::vector<Step> steps = splitPath(path);
    json* cur = &root;
    for (size_t s = 0; s < steps.size(); ++s) {
        const bool last = s + 1 == steps.size();
        const Step& st = steps[s];
        if (st.index >= 0) {
            if (!cur->is_array())
                throw std::invalid_argument("[" + std::to_string(st.index) +
                                            "] indexes something not an array");
            if (st.index >= static_cast<int>(cur->size()))
                throw std::invalid_argument("index " + std::to_string(st.index) +
                                            " is past the end (" + std::to_string(cur->size()) +
                                            " elements)");
            if (last) {
                if (value.is_null())
                    cur->erase(static_cast<size_t>(st.index));
                else
                    (*cur)[static_cast<size_t>(st.index)] = value;
                return;
            }
            cur = &(*cur)[static_cast<size_t>(st.index)];
            continue;
        }
        if (!cur->is_object())
            throw std::invalid_argument("'" + st.key + "' is looked up in something not an object");
        if (last) {
            if (value.is_null())
                cur->erase(st.key);
            else
                (*cur)[st.key] = value;
            return;
        }
        if (!cur->contains(st.key)) (*cur)[st.key] = json::object();
        cur = &(*cur)[st.key];
    }
}

// "sun in view", in any case, in the condition's name.
bool saysSunInView(std::string name) {
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return name.find("sun in view") != std::string::npos;
}

}  // namespace

std::string applyOverride(const std::string& jsonText, const std::string& path,
                          const std::string& valueJson) {
    json j = parseJsonText(jsonText, "override base");
    try {
        setPath(j, path, parseJsonText(valueJson, "override value"));
    } catch (const std::invalid_argument& e) {
        throw InputError("override '" + path + "': " + e.what());
    }
    return j.dump();
}

Study loadStudy(const std::string& path) {
    Study st;
    st.path = path;
    const std::string text = io::readTextFile(path, "study file");
    st.digest = textDigest(text);
    const json j = parseJsonText(text, path);
    Node root(j, "", &st.path);
    const fs::path dir = fs::path(path).parent_path();
    const fs::path base(root.string("base"));
    st.basePath = (base.is_absolute() ? base : dir / base).lexically_normal().string();
    st.baseDir = fs::path(st.basePath).parent_path().string();
    if (st.baseDir.empty()) st.baseDir = ".";
    st.timeS = root.number("time", st.timeS);
    if (!(st.timeS > 0)) root.failAt("time", "must be > 0 s");
    if (root.has("observer")) {
        Node o = root.child("observer");
        st.observer.ageYears = o.number("age", st.observer.ageYears);
        st.observer.exposureS = o.number("exposure_s", st.observer.exposureS);
        st.observer.k = o.number("k", st.observer.k);
        if (!(st.observer.ageYears > 0 && st.observer.ageYears < 75))
            o.failAt("observer.age", "must be in (0, 75) (Adrian's age factor)");
        if (!(st.observer.exposureS > 0)) o.failAt("observer.exposure_s", "must be > 0");
        if (!(st.observer.k > 0)) o.failAt("observer.k", "must be > 0");
        // Polarized sunglasses for every condition: the HUD block's eye.sunglasses (true, or
        // an object with the axis), which a condition may set otherwise.
        if (o.has("sunglasses")) {
            const json& g = o.get("sunglasses");
            if (!(g.is_boolean() || g.is_object() || g.is_array()))
                o.failAt("observer.sunglasses",
                         std::string("must be ") + hud::HudParams::kSunglassesForms);
            st.sunglassesJson = g.dump();
        }
        o.finish();
    }
    if (root.has("criteria")) {
        Node c = root.child("criteria");
        st.criteria.symbolMinContrastRatio =
            c.number("symbol_min_contrast_ratio", st.criteria.symbolMinContrastRatio);
        st.criteria.symbolMinVl = c.number("symbol_min_vl", st.criteria.symbolMinVl);
        st.criteria.spotMaxVl = c.number("spot_max_vl", st.criteria.spotMaxVl);
        c.finish();
    }
    if (root.has("glare")) {
        Node g = root.child("glare");
        st.fisheyeSize = g.integer("fisheye_size", st.fisheyeSize);
        st.glareTimeFraction = g.number("time_fraction", st.glareTimeFraction);
        if (st.fisheyeSize < 16) g.failAt("glare.fisheye_size", "must be >= 16 px");
        if (!(st.glareTimeFraction > 0 && st.glareTimeFraction < 1))
            g.failAt("glare.time_fraction", "must be in (0, 1)");
        g.finish();
    }
    const json& conds = root.get("conditions");
    if (!conds.is_array() || conds.empty())
        root.failAt("conditions", "must be a non-empty array of {\"name\", \"set\"}");
    const json baseJson = parseJsonText(io::readTextFile(st.basePath, "base scene"), st.basePath);
    for (size_t i = 0; i < conds.size(); ++i) {
        const std::string where = "conditions[" + std::to_string(i) + "]";
        Node c(conds[i], where, &st.path);
        StudyCondition sc;
        sc.name = c.string("name");
        if (sc.name.empty()) c.failAt(where + ".name", "must not be empty");
        for (const StudyCondition& other : st.conditions)
            if (other.name == sc.name) c.failAt(where + ".name", "'" + sc.name + "' is used twice");
        json scene = baseJson;
        if (!st.sunglassesJson.empty())
            setPath(scene, "hud.eye.sunglasses", json::parse(st.sunglassesJson));
        if (c.has("set")) {
            const json& set = c.get("set");
            if (!set.is_object()) c.failAt(where + ".set", "must be an object of path: value");
            for (auto it = set.begin(); it != set.end(); ++it) {
                try {
                    setPath(scene, it.key(), it.value());
                } catch (const std::invalid_argument& e) {
                    c.failAt(where + ".set.\"" + it.key() + "\"", e.what());
                }
            }
        }
        if (c.has("expect")) {
            Node e = c.child("expect");
            if (e.has("sun_in_view")) sc.expectSunInView = e.boolean("sun_in_view", false);
            e.finish();
        } else if (saysSunInView(sc.name)) {
            sc.expectSunInView = true;
        }
        c.finish();
        sc.sceneText = scene.dump();
        sc.label = path + ": " + where + " (" + sc.name + ") on " + st.basePath;
        st.conditions.push_back(std::move(sc));
    }
    root.finish();
    return st;
}

}  // namespace imphoton::study
