#include "imphoton/study/validation.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imphoton/core/error.h"

namespace imphoton::study {

std::vector<ValidationCase> readValidationCases(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the case list");
    nlohmann::json j;
    try {
        f >> j;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": invalid JSON");
    }
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array())
        throw InputError(path + ": expected an object with a 'cases' array");
    const auto base = std::filesystem::path(path).parent_path();
    std::vector<ValidationCase> out;
    for (size_t i = 0; i < j["cases"].size(); ++i) {
        const auto& c = j["cases"][i];
        const std::string where = path + ": cases[" + std::to_string(i) + "]";
        if (!c.is_object() || !c.contains("case") || !c.contains("scene") ||
            !c.contains("analytic") || !c["analytic"].is_number())
            throw InputError(where + ": needs 'case', 'scene' and a numeric 'analytic'");
        ValidationCase v;
        v.name = c["case"].get<std::string>();
        v.scene = (base / c["scene"].get<std::string>()).lexically_normal().string();
        v.analytic = c["analytic"].get<double>();
        if (c.contains("formula")) v.formula = c["formula"].get<std::string>();
        if (c.contains("region")) {
            const auto& r = c["region"];
            if (!r.is_array() || r.size() != 4)
                throw InputError(where + ".region: must be [x0, x1, y0, y1]");
            v.hasRegion = true;
            v.x0 = r[0].get<int>(), v.x1 = r[1].get<int>(), v.y0 = r[2].get<int>(),
            v.y1 = r[3].get<int>();
        }
        out.push_back(v);
    }
    return out;
}

std::string validationJson(const std::vector<ValidationRow>& rows) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
        j.push_back({{"case", r.caseName},
                     {"method", r.method},
                     {"computed", r.computed},
                     {"analytic", r.analytic},
                     {"relative_error", r.relativeError},
                     {"estimated_error", r.estimatedError},
                     {"time_s", r.timeS},
                     {"pass", r.pass}});
    return j.dump(2) + "\n";
}

std::string validationMarkdown(const std::vector<ValidationRow>& rows) {
    std::ostringstream o;
    o << "| case | method | computed | analytic | relative error | estimated error | time (s) | "
         "pass |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    char b[256];
    for (const auto& r : rows) {
        std::snprintf(b, sizeof b, "| %s | %s | %.6g | %.6g | %+.3f %% | %.3f %% | %.2f | %s |\n",
                      r.caseName.c_str(), r.method.c_str(), r.computed, r.analytic,
                      100 * r.relativeError, 100 * r.estimatedError, r.timeS,
                      r.pass ? "yes" : "**no**");
        o << b;
    }
    return o.str();
}

}  // namespace imphoton::study
