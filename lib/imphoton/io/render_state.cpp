#include "imphoton/io/render_state.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "imphoton/core/digest.h"
#include "imphoton/core/error.h"

namespace imphoton::io {

namespace {

constexpr char kMagic[] = "IMPHOTON-STATE\n";
constexpr uint32_t kFormat = 3;  // 2: the film's bias accumulators; 3: the block plan
static_assert(std::is_trivially_copyable_v<PhaseRecord>, "phase records are stored as bytes");

std::string exact(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

template <class T>
void put(std::ostream& o, const std::vector<T>& v) {
    const uint64_t n = v.size();
    o.write(reinterpret_cast<const char*>(&n), sizeof n);
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

template <class T>
std::vector<T> get(std::istream& in, const std::string& path, uint64_t maxCount) {
    uint64_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!in || n > maxCount) throw InputError(path + ": the state file is truncated or damaged");
    std::vector<T> v(n);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in) throw InputError(path + ": the state file is truncated");
    return v;
}

}  // namespace

RunIdentity runIdentity(const RenderSettings& s, const std::string& method, int width, int height,
                        const std::string& sceneText) {
    const PhotonSettings& p = s.photon;
    return {{"scene digest", textDigest(sceneText)},
            {"width", std::to_string(width)},
            {"height", std::to_string(height)},
            {"method", method},
            {"seed", std::to_string(s.seed)},
            {"samples per phase", std::to_string(s.samplesPerPhase)},
            {"phase offset", std::to_string(s.phaseOffset)},
            {"phase stride", std::to_string(s.phaseStride)},
            {"max depth", std::to_string(s.maxDepth)},
            {"polarization", s.polarization ? "on" : "auto"},
            {"light paths per phase", std::to_string(p.lightPathsPerPhase)},
            {"radius factor", exact(p.radiusFactor)},
            {"imphoton radius factor", exact(p.imphotonRadiusFactor)},
            {"caustic radius factor", exact(p.causticRadiusFactor)},
            {"filter radius factor", exact(p.filterRadiusFactor)},
            {"alpha", exact(p.alpha)},
            {"merge depth", std::to_string(p.mergeDepth)},
            {"guide light paths", lightGuideWord(p.guideLightPaths)}};
}

void writeRenderState(const std::string& path, const RenderResult& r, const RunIdentity& id) {
    nlohmann::json j;
    j["identity"] = nlohmann::json::array();
    for (const auto& [k, v] : id) j["identity"].push_back({k, v});
    j["method"] = r.method;
    j["method_reason"] = r.methodReason;
    j["polarization"] = r.polarization;
    j["width"] = r.film.width();
    j["height"] = r.film.height();
    j["phases"] = r.film.phases();
    j["dropped_samples"] = r.droppedSamples;
    j["truncated_paths"] = r.truncatedPaths;
    j["time_s"] = exact(r.totalTimeS);
    j["integrator_state"] = r.integratorState;
    j["block_light_paths"] = r.blockPlan.lightPaths;
    j["block_carried"] = r.blockPlan.carried;
    const std::string meta = j.dump();

    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o) throw InputError(path + ": cannot write the state file");
        o.write(kMagic, sizeof kMagic - 1);
        const uint32_t head[2] = {kFormat, static_cast<uint32_t>(sizeof(PhaseRecord))};
        o.write(reinterpret_cast<const char*>(head), sizeof head);
        put(o, std::vector<char>(meta.begin(), meta.end()));
        put(o, r.phases);
        put(o, r.balanceState);
        put(o, r.film.viewMask());
        put(o, r.film.sumRgb());
        put(o, r.film.meanYs());
        put(o, r.film.m2Ys());
        put(o, r.film.meanBiases());
        put(o, r.film.blockMeanBiases());
        put(o, r.film.blockM2Biases());
        if (!o.flush()) throw InputError(path + ": cannot write the state file (disk full?)");
    }
    std::filesystem::rename(tmp, path);
}

namespace {

RenderResult readBody(std::istream& in, const std::string& path, const nlohmann::json& j,
                      const RunIdentity& expected) {
    RunIdentity saved;
    for (const auto& kv : j.at("identity"))
        saved.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    for (const auto& [k, v] : expected) {
        std::string was = "(missing)";
        for (const auto& [sk, sv] : saved)
            if (sk == k) was = sv;
        if (was != v)
            throw InputError(path + ": the saved run differs from this one in its " + k + " (" +
                             was + " there, " + v + " here); resume only the run that wrote it");
    }
    RenderResult r;
    r.method = j.at("method").get<std::string>();
    r.methodReason = j.at("method_reason").get<std::string>();
    r.polarization = j.at("polarization").get<std::string>();
    r.droppedSamples = j.at("dropped_samples").get<uint64_t>();
    r.truncatedPaths = j.at("truncated_paths").get<uint64_t>();
    r.totalTimeS = std::stod(j.at("time_s").get<std::string>());
    r.integratorState = j.at("integrator_state").get<std::vector<int64_t>>();
    r.blockPlan.lightPaths = j.at("block_light_paths").get<uint64_t>();
    r.blockPlan.carried = j.at("block_carried").get<std::vector<int64_t>>();
    const int width = j.at("width").get<int>(), height = j.at("height").get<int>();
    const int phases = j.at("phases").get<int>();
    constexpr uint64_t kMax = uint64_t{1} << 40;
    r.phases = get<PhaseRecord>(in, path, kMax);
    r.balanceState = get<double>(in, path, 64);
    std::vector<uint8_t> view = get<uint8_t>(in, path, kMax);
    std::vector<double> sumRgb = get<double>(in, path, kMax);
    std::vector<double> meanY = get<double>(in, path, kMax);
    std::vector<double> m2Y = get<double>(in, path, kMax);
    std::vector<double> meanB = get<double>(in, path, kMax);
    std::vector<double> blockMeanB = get<double>(in, path, kMax);
    std::vector<double> blockM2B = get<double>(in, path, kMax);
    if (static_cast<size_t>(phases) != r.phases.size())
        throw InputError(path + ": the state file is damaged (film and phase records disagree)");
    r.film = Film::fromAccumulators(width, height, std::move(view), phases, std::move(sumRgb),
                                    std::move(meanY), std::move(m2Y), std::move(meanB),
                                    std::move(blockMeanB), std::move(blockM2B));
    return r;
}

}  // namespace

RenderResult readRenderState(const std::string& path, const RunIdentity& expected) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the state file");
    char magic[sizeof kMagic - 1] = {};
    in.read(magic, sizeof magic);
    if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw InputError(path + ": not an imphoton state file");
    uint32_t head[2] = {};
    in.read(reinterpret_cast<char*>(head), sizeof head);
    if (!in || head[0] != kFormat || head[1] != sizeof(PhaseRecord))
        throw InputError(path + ": written by another imphoton build (state format " +
                         std::to_string(head[0]) + "); only that build can resume it");
    const std::vector<char> metaBytes = get<char>(in, path, uint64_t{1} << 24);
    try {
        const nlohmann::json j = nlohmann::json::parse(metaBytes.begin(), metaBytes.end());
        return readBody(in, path, j, expected);
    } catch (const nlohmann::json::exception&) {
        throw InputError(path +
                         ": the state file is damaged (its header is not what it should be)");
    }
}

}  // namespace imphoton::io
