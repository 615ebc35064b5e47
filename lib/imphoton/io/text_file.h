#pragma once
// Whole text files: reading one (an InputError naming the file when it cannot be opened) and
// writing one atomically (to PATH.partial, then renamed, so an interrupted run never leaves a
// half-written file).
#include <string>

namespace imphoton::io {

/// `what` names the file's role in the message: "PATH: cannot open the WHAT".
std::string readTextFile(const std::string& path, const std::string& what);
/// Throws std::runtime_error "PATH: cannot write the WHAT".
void writeTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what);

}  // namespace imphoton::io
