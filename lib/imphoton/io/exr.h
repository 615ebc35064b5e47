#pragma once
// OpenEXR in and out (OpenEXR is used only in exr.cpp).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "imphoton/core/image.h"
#include "imphoton/render/film.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/camera.h"

namespace imphoton::io {

/// Header attributes written with the image: strings and numbers.
struct ExrAttributes {
    std::map<std::string, std::string> strings;
    std::map<std::string, double> numbers;
};

/// The header of a rendered image: units, method, scene, the camera's projection and field
/// of view, stop reason, phases, samples per pixel, seed, render time, estimated error (-1
/// when unknown) and dropped samples.
ExrAttributes renderAttributes(const RenderResult& r, const RenderSettings& s, const Camera& cam,
                               const std::string& scene);

/// Writes R, G, B, Y (cd/m²) and Y.stderr as 32-bit float channels (half floats end at
/// 65504, far below the sun's 1.6e9 cd/m²). Throws std::runtime_error on I/O failure.
void writeFilmExr(const std::string& path, const Film& film, const ExrAttributes& attrs);

/// Reads an RGB(A) or Y-only EXR as linear RGB. Throws InputError naming the file.
ImageRgb readExrRgb(const std::string& path);

/// A luminance image with its header, for analysis and tests.
struct ExrLuminance {
    int width = 0, height = 0;
    std::vector<float> Y, Ystderr;  ///< Ystderr empty if the file has no such channel
    std::vector<float> Ybias;       ///< the photon methods' Y.bias; empty if not in the file
    std::vector<Rgb> rgb;           ///< empty if the file has no R, G, B
    ExrAttributes attrs;
};
ExrLuminance readExrLuminance(const std::string& path);
/// The largest image read: the renderer's own limit (16384 x 16384 pixels).
constexpr int64_t kMaxExrPixels = int64_t{1} << 28;
/// The same from the bytes of a file (fuzzing, embedded data); `label` names it in messages.
/// Larger images than `maxPixels` are an InputError.
ExrLuminance readExrLuminanceFromMemory(const std::string& bytes, const std::string& label,
                                        int64_t maxPixels = kMaxExrPixels);

}  // namespace imphoton::io
