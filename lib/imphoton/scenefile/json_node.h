#pragma once
// Reading one JSON object of a scene or study file strictly: every key asked for is remembered so
// that finish() can reject the rest (Mitsuba's unqueried-key rule), and every message is
// prefixed with the file and the key path ("scene.json: materials.glass.ior: must be > 1").
// Used by the scene-file and study-file readers.
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"

namespace imphoton::scenefile::detail {

using json = nlohmann::json;

/// Parses JSON text; a syntax error is "LABEL: invalid JSON: ... at line L, column C" (without
/// nlohmann's "[json.exception.parse_error.101] " prefix).
inline json parseJsonText(const std::string& text, const std::string& label) {
    try {
        return json::parse(text);
    } catch (const json::exception& e) {
        const std::string what = e.what();
        const auto p = what.find("] ");
        throw InputError(label +
                         ": invalid JSON: " + (p != std::string::npos ? what.substr(p + 2) : what));
    }
}

inline std::string typeName(const json& j) {
    return j.is_null() ? "null" : j.type_name();
}

class Node {
  public:
    Node(const json& j, std::string path, const std::string* label)
        : m_j(j), m_path(std::move(path)), m_label(label) {
        if (!m_j.is_object()) fail("must be an object, got " + typeName(m_j));
    }

    [[noreturn]] void fail(const std::string& msg) const { failAt(m_path, msg); }
    [[noreturn]] void failAt(const std::string& path, const std::string& msg) const {
        throw InputError(*m_label + ": " + (path.empty() ? std::string() : path + ": ") + msg);
    }
    std::string keyPath(const std::string& key) const {
        return m_path.empty() ? key : m_path + "." + key;
    }

    bool has(const std::string& key) {
        m_used.insert(key);
        return m_j.contains(key);
    }
    const json& get(const std::string& key) {
        if (!has(key)) fail("missing required key '" + key + "'");
        return m_j.at(key);
    }
    Node child(const std::string& key) { return Node(get(key), keyPath(key), m_label); }

    double number(const std::string& key) {
        const json& v = get(key);
        if (!v.is_number()) failAt(keyPath(key), "must be a number, got " + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d)) failAt(keyPath(key), "must be finite");
        return d;
    }
    double number(const std::string& key, double def) { return has(key) ? number(key) : def; }
    int integer(const std::string& key, int def) {
        if (!has(key)) return def;
        const json& v = m_j.at(key);
        if (!v.is_number_integer()) failAt(keyPath(key), "must be an integer, got " + typeName(v));
        const auto i = v.get<int64_t>();
        if (i < INT32_MIN || i > INT32_MAX) failAt(keyPath(key), "out of range");
        return static_cast<int>(i);
    }
    bool boolean(const std::string& key, bool def) {
        if (!has(key)) return def;
        const json& v = m_j.at(key);
        if (!v.is_boolean()) failAt(keyPath(key), "must be true or false, got " + typeName(v));
        return v.get<bool>();
    }
    std::string string(const std::string& key) {
        const json& v = get(key);
        if (!v.is_string()) failAt(keyPath(key), "must be a string, got " + typeName(v));
        return v.get<std::string>();
    }
    std::string string(const std::string& key, const std::string& def) {
        return has(key) ? string(key) : def;
    }
    Vec3d vec3(const std::string& key) {
        const json& v = get(key);
        if (!v.is_array() || v.size() != 3) failAt(keyPath(key), "must be an array of 3 numbers");
        double c[3];
        for (int i = 0; i < 3; ++i) {
            if (!v[i].is_number()) failAt(keyPath(key), "must be an array of 3 numbers");
            c[i] = v[i].get<double>();
            if (!std::isfinite(c[i])) failAt(keyPath(key), "must be finite");
        }
        return {c[0], c[1], c[2]};
    }
    Vec3d vec3(const std::string& key, Vec3d def) { return has(key) ? vec3(key) : def; }
    /// A grey value or an [r,g,b] triple, each component in [lo, hi].
    Rgb rgb(const std::string& key, double lo, double hi) {
        const json& v = get(key);
        double c[3];
        if (v.is_number()) {
            c[0] = c[1] = c[2] = v.get<double>();
        } else if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() &&
                   v[2].is_number()) {
            for (int i = 0; i < 3; ++i) c[i] = v[i].get<double>();
        } else {
            failAt(keyPath(key), "must be a number or an array [r, g, b]");
        }
        for (double x : c) {
            if (!std::isfinite(x)) failAt(keyPath(key), "must be finite");
            if (x < lo)
                failAt(keyPath(key), lo == 0 ? "must not be negative" : "must be >= " + num(lo));
            if (x > hi) failAt(keyPath(key), "must be <= " + num(hi));
        }
        return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
    }
    Rgb rgb(const std::string& key, double lo, double hi, Rgb def) {
        return has(key) ? rgb(key, lo, hi) : def;
    }

    void finish() const {
        for (auto it = m_j.begin(); it != m_j.end(); ++it)
            if (!m_used.count(it.key())) failAt(keyPath(it.key()), "unknown key");
    }
    static std::string num(double d) {
        std::ostringstream o;
        o << d;
        return o.str();
    }
    const std::string& path() const { return m_path; }
    const std::string& label() const { return *m_label; }

  private:
    const json& m_j;
    std::string m_path;
    const std::string* m_label;
    std::set<std::string> m_used;
};

}  // namespace imphoton::scenefile::detail
