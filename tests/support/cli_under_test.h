#pragma once
// The `imphoton` program a command-line test runs: the build's own (IMPHOTON_CLI, compiled in),
// or the one named by the environment variable IMPHOTON_CLI, so that the same tests run against
// the variant built without MPI and without the VTK readers (tests/CMakeLists.txt, 'nompi').
#include <cstdlib>
#include <string>

namespace imphoton::test {

inline std::string cliUnderTest() {
    const char* v = std::getenv("IMPHOTON_CLI");
    return v && *v ? std::string(v) : std::string(IMPHOTON_CLI);
}

// Whether that program reads mesh files (IMPHOTON_CLI_WITHOUT_VTK=1 says it does not).
inline bool cliReadsMeshes() {
    const char* v = std::getenv("IMPHOTON_CLI_WITHOUT_VTK");
    return !(v && std::string(v) == "1");
}

}  // namespace imphoton::test
