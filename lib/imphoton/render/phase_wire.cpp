#include "imphoton/render/phase_wire.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace imphoton {

namespace {

static_assert(std::is_trivially_copyable_v<PhaseStats>, "phase statistics travel as bytes");
static_assert(std::is_trivially_copyable_v<Rgb>, "pixels travel as bytes");

class Writer {
  public:
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        m_bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    template <class T>
    void putVector(const std::vector<T>& v) {
        put(static_cast<uint64_t>(v.size()));
        m_bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    std::string take() { return std::move(m_bytes); }

  private:
    std::string m_bytes;
};

class Reader {
  public:
    explicit Reader(const std::string& bytes) : m_bytes(bytes) {}
    template <class T>
    T get() {
        T v;
        need(sizeof v);
        std::memcpy(&v, m_bytes.data() + m_at, sizeof v);
        m_at += sizeof v;
        return v;
    }
    template <class T>
    std::vector<T> getVector() {
        const uint64_t n = get<uint64_t>();
        if (n > (m_bytes.size() - m_at) / sizeof(T)) fail();
        std::vector<T> v(static_cast<size_t>(n));
        std::memcpy(v.data(), m_bytes.data() + m_at, v.size() * sizeof(T));
        m_at += v.size() * sizeof(T);
        return v;
    }
    void end() const {
        if (m_at != m_bytes.size()) fail();
    }

  private:
    void need(size_t n) const {
        if (m_bytes.size() - m_at < n) fail();
    }
    [[noreturn]] static void fail() {
        // Ranks of one binary cannot disagree on the layout: a broken message is a bug.
        throw std::logic_error("a message between ranks is damaged (phase_wire)");
    }
    const std::string& m_bytes;
    size_t m_at = 0;
};

}  // namespace

std::string encodeRoundPlan(const RoundPlan& p) {
    Writer w;
    w.put(static_cast<uint8_t>(p.stop));
    w.put(p.first);
    w.put(p.count);
    w.put(p.lightPaths);
    w.putVector(p.carried);
    return w.take();
}

RoundPlan decodeRoundPlan(const std::string& bytes) {
    Reader r(bytes);
    RoundPlan p;
    p.stop = r.get<uint8_t>() != 0;
    p.first = r.get<uint32_t>();
    p.count = r.get<uint32_t>();
    p.lightPaths = r.get<uint64_t>();
    p.carried = r.getVector<int64_t>();
    r.end();
    return p;
}

std::string encodePhaseOutcome(const PhaseOutcome& o) {
    Writer w;
    w.put(o.stats);
    w.put(o.timeS);
    w.put(o.image.width);
    w.put(o.image.height);
    w.putVector(o.image.pixels);
    w.putVector(o.image.quarters);
    w.putVector(o.image.bias);
    return w.take();
}

PhaseOutcome decodePhaseOutcome(const std::string& bytes) {
    Reader r(bytes);
    PhaseOutcome o;
    o.stats = r.get<PhaseStats>();
    o.timeS = r.get<double>();
    o.image.width = r.get<int>();
    o.image.height = r.get<int>();
    o.image.pixels = r.getVector<Rgb>();
    o.image.quarters = r.getVector<float>();
    o.image.bias = r.getVector<float>();
    r.end();
    return o;
}

}  // namespace imphoton
