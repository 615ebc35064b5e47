#pragma once
// A stable 64-bit digest of a text (FNV-1a), for recognising a scene or study file that has
// changed since a run saved its state (std::hash is not stable between builds).
#include <cstdint>
#include <cstdio>
#include <string>

namespace imphoton {

inline uint64_t fnv1a64(const std::string& s) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

/// fnv1a64 as 16 hex digits.
inline std::string textDigest(const std::string& s) {
    char b[24];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(fnv1a64(s)));
    return b;
}

}  // namespace imphoton
