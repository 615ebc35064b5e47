#pragma once
// The validation suite's case list (data/validation/cases.json) and its result table.
#include <string>
#include <vector>

namespace imphoton::study {

struct ValidationCase {
    std::string name, scene, formula;  ///< scene resolved against the list's folder
    double analytic = 0;
    bool hasRegion = false;
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  ///< pixel region [x0, x1) x [y0, y1)
};

struct ValidationRow {
    std::string caseName, method;
    double computed = 0, analytic = 0, relativeError = 0, estimatedError = 0, timeS = 0;
    bool pass = false;
};

/// Throws InputError naming the file and the key at fault.
std::vector<ValidationCase> readValidationCases(const std::string& path);
/// The JSON list of rows: case, method, computed, analytic, relative_error, estimated_error,
/// time_s, pass.
std::string validationJson(const std::vector<ValidationRow>& rows);
/// A Markdown table of the rows.
std::string validationMarkdown(const std::vector<ValidationRow>& rows);

}  // namespace imphoton::study
