#pragma once
// 8/16-bit images through OpenCV (used only in png.cpp): textures in, previews out.
#include <cstdint>
#include <string>
#include <vector>

#include "imphoton/core/image.h"
#include "imphoton/render/film.h"

namespace imphoton::io {

/// Reads PNG/JPEG/TIFF as linear RGB in [0, 1] (sRGB decoded). Throws InputError.
ImageRgb readImage(const std::string& path);

/// A mask image (PNG etc.): true where the pixel is not black. Throws InputError.
struct Mask {
    int width = 0, height = 0;
    std::vector<uint8_t> inside;
};
Mask readMask(const std::string& path);

/// Tone-mapped preview: exposure from the log-average luminance (key 0.18), Reinhard's
/// L/(1+L) on luminance with hue kept, sRGB encoding. Only for looking at; the numbers are
/// in the EXR.
void writePreviewPng(const std::string& path, const Film& film);
/// An 8-bit image (e.g. a false-colour picture) as a PNG file; `what` names it in the
/// message of a write failure (std::runtime_error).
void writePng(const std::string& path, const ImageRgb8& img, const std::string& what);
/// The same PNG as bytes (for embedding in a report).
std::vector<unsigned char> encodePng(const ImageRgb8& img);
/// A linear [0, 1] image as an 8-bit sRGB PNG (e.g. an LCD picture). Throws on I/O errors.
void writeImagePng(const std::string& path, const ImageRgb& img);

}  // namespace imphoton::io
