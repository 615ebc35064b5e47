#pragma once
// Errors for bad input. Every message names where the problem is: the file and the key
// path inside it (e.g. "scene.json: materials.glass.ior: must be > 1").
#include <stdexcept>
#include <string>

namespace imphoton {

class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace imphoton
