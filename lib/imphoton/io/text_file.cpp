#include "imphoton/io/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "imphoton/core/error.h"

namespace imphoton::io {

std::string readTextFile(const std::string& path, const std::string& what) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path + ": cannot open the " + what);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

void writeTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what) {
    const std::string tmp = path + ".partial";
    {
        std::ofstream f(tmp, std::ios::binary);
        if (!f) throw std::runtime_error(path + ": cannot write the " + what);
        f << text;
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace imphoton::io
