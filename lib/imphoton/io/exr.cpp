#include "imphoton/io/exr.h"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "imphoton/core/error.h"

namespace imphoton::io {

ExrAttributes renderAttributes(const RenderResult& r, const RenderSettings& s, const Camera& cam,
                               const std::string& scene) {
    ExrAttributes attrs;
    attrs.strings["imphoton:units"] = "cd/m^2";
    attrs.strings["imphoton:method"] = r.method;
    attrs.strings["imphoton:scene"] = scene;
    attrs.strings["imphoton:projection"] =
        cam.type() == CameraType::Perspective
            ? "perspective"
            : (cam.projection() == FisheyeProjection::Equidistant ? "equidistant" : "equisolid");
    attrs.strings["imphoton:stop_reason"] = r.stopReason;
    attrs.numbers["imphoton:fov_deg"] = cam.fovDeg();
    attrs.numbers["imphoton:phases"] = static_cast<double>(r.phases.size());
    attrs.numbers["imphoton:spp"] = r.phases.empty() ? 0 : r.phases.back().samplesPerPixel;
    attrs.numbers["imphoton:seed"] = static_cast<double>(s.seed);
    attrs.numbers["imphoton:time_s"] = r.totalTimeS;
    const double err = r.phases.empty() ? -1.0 : r.phases.back().estimatedError;
    attrs.numbers["imphoton:estimated_error"] = std::isfinite(err) ? err : -1.0;
    if (!r.phases.empty() && std::isfinite(err)) {
        attrs.numbers["imphoton:noise_error"] = r.phases.back().noiseError;
        attrs.numbers["imphoton:bias_error"] = r.phases.back().biasError;
    }
    attrs.numbers["imphoton:dropped_samples"] = static_cast<double>(r.droppedSamples);
    return attrs;
}

void writeFilmExr(const std::string& path, const Film& film, const ExrAttributes& attrs) {
    const int w = film.width(), h = film.height();
    const size_t n = static_cast<size_t>(w) * h;
    std::vector<float> R(n), G(n), B(n), Y(n), E(n), Bias(film.hasBias() ? n : 0);
    for (size_t i = 0; i < n; ++i) {
        if (film.hasBias()) Bias[i] = static_cast<float>(film.meanBiasY(i));
        const Rgb c = film.mean(i);
        R[i] = c.r, G[i] = c.g, B[i] = c.b;
        Y[i] = static_cast<float>(film.meanY(i));
        const double se = film.stdErrY(i);
        E[i] = std::isfinite(se) ? static_cast<float>(se) : std::numeric_limits<float>::infinity();
    }
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* c : {"R", "G", "B", "Y", "Y.stderr"})
        header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    if (film.hasBias()) header.channels().insert("Y.bias", Imf::Channel(Imf::FLOAT));
    for (const auto& [k, v] : attrs.strings) header.insert(k, Imf::StringAttribute(v));
    for (const auto& [k, v] : attrs.numbers) header.insert(k, Imf::DoubleAttribute(v));
    Imf::FrameBuffer fb;
    auto slice = [&](const char* name, std::vector<float>& data) {
        fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data()), sizeof(float),
                                   sizeof(float) * static_cast<size_t>(w)));
    };
    slice("R", R), slice("G", G), slice("B", B), slice("Y", Y), slice("Y.stderr", E);
    if (film.hasBias()) slice("Y.bias", Bias);
    // Write to a temporary and rename: an interrupted write never leaves a broken file.
    const std::string tmp = path + ".partial";
    {
        Imf::OutputFile file(tmp.c_str(), header);
        file.setFrameBuffer(fb);
        file.writePixels(h);
    }
    std::filesystem::rename(tmp, path);
}

namespace {

struct RawExr {
    int width = 0, height = 0;
    std::map<std::string, std::vector<float>> channels;
    ExrAttributes attrs;
};

// The data windows an EXR header declares, checked before OpenEXR sees the file: OpenEXR
// sizes its offset tables from the declared window, so a 1 kB file claiming 2^31 scanlines
// would make it allocate gigabytes before any error. Scans the attribute lists (name\0,
// type\0, int32 size, value) of every part; stops quietly where the bytes run out or do not
// look like a header, leaving the diagnosis to OpenEXR.
void checkDeclaredSize(const char* data, size_t n, const std::string& path, int64_t maxPixels) {
    auto i32 = [&](size_t at) {
        uint32_t v = 0;
        for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(data[at + k]);
        return static_cast<int32_t>(v);
    };
    if (n < 8 || i32(0) != 20000630) return;
    size_t at = 8;
    for (int part = 0; part < 1024 && at < n; ++part) {
        if (part > 0 && data[at] == 0) return;  // the end of a multi-part header list
        while (at < n) {
            const size_t nameEnd = std::string_view(data + at, n - at).find('\0');
            if (nameEnd == std::string_view::npos) return;
            const std::string_view name(data + at, nameEnd);
            at += nameEnd + 1;
            if (name.empty()) break;  // the end of this part's header
            const size_t typeEnd = std::string_view(data + at, n - at).find('\0');
            if (typeEnd == std::string_view::npos) return;
            const std::string_view type(data + at, typeEnd);
            at += typeEnd + 1;
            if (at + 4 > n) return;
            const int32_t size = i32(at);
            at += 4;
            if (size < 0 || at + static_cast<size_t>(size) > n) return;
            if (name == "dataWindow" && type == "box2i" && size == 16) {
                const int64_t w = int64_t{i32(at + 8)} - i32(at) + 1;
                const int64_t h = int64_t{i32(at + 12)} - i32(at + 4) + 1;
                if (w <= 0 || h <= 0 || w * h > maxPixels)
                    throw InputError(path + ": image of " + std::to_string(w) + " x " +
                                     std::to_string(h) + " pixels is empty or too large");
            }
            at += static_cast<size_t>(size);
        }
        if (!(i32(4) & 0x1000)) return;  // single part
    }
}

// Reads every channel as float from an open stream; `label` names the source in messages.
RawExr readRaw(Imf::IStream& stream, const std::string& path, int64_t maxPixels) {
    RawExr out;
    try {
        Imf::InputFile file(stream);
        const Imath::Box2i dw = file.header().dataWindow();
        // In 64 bits: a hostile header's window can overflow int arithmetic.
        const int64_t w = int64_t{dw.max.x} - dw.min.x + 1, h = int64_t{dw.max.y} - dw.min.y + 1;
        if (w <= 0 || h <= 0 || w * h > maxPixels)
            throw InputError(path + ": image of " + std::to_string(w) + " x " + std::to_string(h) +
                             " pixels is empty or too large");
        out.width = static_cast<int>(w);
        out.height = static_cast<int>(h);
        const size_t n = static_cast<size_t>(out.width) * out.height;
        Imf::FrameBuffer fb;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end();
             ++it) {
            // Only what imphoton reads: a header may list any number of channels.
            const std::string name = it.name();
            if (name != "R" && name != "G" && name != "B" && name != "Y" && name != "Y.stderr" &&
                name != "Y.bias")
                continue;
            auto& v = out.channels[name];
            v.assign(n, 0.f);
            char* base =
                reinterpret_cast<char*>(v.data()) -
                (static_cast<ptrdiff_t>(dw.min.x) + static_cast<ptrdiff_t>(dw.min.y) * out.width) *
                    static_cast<ptrdiff_t>(sizeof(float));
            fb.insert(it.name(),
                      Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * out.width));
        }
        if (!out.channels.empty()) {  // none wanted: the callers say which were missing
            file.setFrameBuffer(fb);
            file.readPixels(dw.min.y, dw.max.y);
        }
        for (auto it = file.header().begin(); it != file.header().end(); ++it) {
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                out.attrs.strings[it.name()] = s->value();
            else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&it.attribute()))
                out.attrs.numbers[it.name()] = d->value();
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path + ": not a readable OpenEXR file (" + e.what() + ")");
    }
    return out;
}

RawExr readRaw(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
    {
        std::ifstream head(path, std::ios::binary);
        std::string bytes(1 << 16, '\0');
        head.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        checkDeclaredSize(bytes.data(), static_cast<size_t>(head.gcount()), path, kMaxExrPixels);
    }
    try {
        Imf::StdIFStream stream(path.c_str());
        return readRaw(stream, path, kMaxExrPixels);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path + ": not a readable OpenEXR file (" + e.what() + ")");
    }
}

ExrLuminance luminanceOf(RawExr raw, const std::string& path);

}  // namespace

ImageRgb readExrRgb(const std::string& path) {
    RawExr raw = readRaw(path);
    ImageRgb img;
    img.width = raw.width;
    img.height = raw.height;
    const size_t n = static_cast<size_t>(raw.width) * raw.height;
    img.pixels.resize(n);
    const bool rgb = raw.channels.count("R") && raw.channels.count("G") && raw.channels.count("B");
    if (!rgb && !raw.channels.count("Y"))
        throw InputError(path + ": has neither R, G, B nor Y channels");
    for (size_t i = 0; i < n; ++i) {
        img.pixels[i] = rgb ? Rgb(raw.channels["R"][i], raw.channels["G"][i], raw.channels["B"][i])
                            : Rgb(raw.channels["Y"][i]);
    }
    return img;
}

ExrLuminance readExrLuminance(const std::string& path) {
    return luminanceOf(readRaw(path), path);
}

ExrLuminance readExrLuminanceFromMemory(const std::string& bytes, const std::string& label,
                                        int64_t maxPixels) {
    checkDeclaredSize(bytes.data(), bytes.size(), label, maxPixels);
    Imf::StdISStream stream;
    stream.str(bytes);
    try {
        return luminanceOf(readRaw(stream, label, maxPixels), label);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(label + ": not a readable OpenEXR file (" + e.what() + ")");
    }
}

namespace {

ExrLuminance luminanceOf(RawExr raw, const std::string& path) {
    ExrLuminance out;
    out.width = raw.width;
    out.height = raw.height;
    out.attrs = raw.attrs;
    const size_t n = static_cast<size_t>(raw.width) * raw.height;
    const bool rgb = raw.channels.count("R") && raw.channels.count("G") && raw.channels.count("B");
    if (raw.channels.count("Y")) {
        out.Y = raw.channels["Y"];
    } else if (rgb) {
        out.Y.resize(n);
        for (size_t i = 0; i < n; ++i)
            out.Y[i] =
                Rgb(raw.channels["R"][i], raw.channels["G"][i], raw.channels["B"][i]).luminance();
    } else {
        throw InputError(path + ": has no Y channel (nor R, G, B to compute it from)");
    }
    if (raw.channels.count("Y.stderr")) out.Ystderr = raw.channels["Y.stderr"];
    if (raw.channels.count("Y.bias")) out.Ybias = raw.channels["Y.bias"];
    if (rgb) {
        out.rgb.resize(n);
        for (size_t i = 0; i < n; ++i)
            out.rgb[i] = Rgb(raw.channels["R"][i], raw.channels["G"][i], raw.channels["B"][i]);
    }
    return out;
}

}  // namespace

}  // namespace imphoton::io
