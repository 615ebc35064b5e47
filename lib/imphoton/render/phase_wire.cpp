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
    Writer() = default;
    explicit Writer(std::string* into) : m_into(into) {}
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        out().append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    template <class T>
    void putVector(const std::vector<T>& v) {
        put(static_cast<uint64_t>(v.size()));
        out().append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    std::string take() { return std::move(m_bytes); }

  private:
    std::string& out() { return m_into ? *m_into : m_bytes; }
    std::string m_bytes;
    std::string* m_into = nullptr;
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
    void getVector(std::vector<T>* v) {
        const uint64_t n = get<uint64_t>();
        if (n > (m_bytes.size() - m_at) / sizeof(T)) fail();
        v->resize(static_cast<size_t>(n));
        std::memcpy(v->data(), m_bytes.data() + m_at, v->size() * sizeof(T));
        m_at += v->size() * sizeof(T);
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
    r.getVector(&p.carried);
    r.end();
    return p;
}

void encodePhaseOutcome(const PhaseOutcome& o, std::string* into) {
    Writer w(into);
    w.put(o.stats);
    w.put(o.timeS);
    w.put(o.image.width);
    w.put(o.image.height);
    w.putVector(o.image.pixels);
    w.putVector(o.image.quarters);
    w.putVector(o.image.bias);
}

void decodePhaseOutcome(const std::string& bytes, PhaseOutcome* o) {
    Reader r(bytes);
    o->stats = r.get<PhaseStats>();
    o->timeS = r.get<double>();
    o->image.width = r.get<int>();
    o->image.height = r.get<int>();
    r.getVector(&o->image.pixels);
    r.getVector(&o->image.quarters);
    r.getVector(&o->image.bias);
    r.end();
}

}  // namespace imphoton
