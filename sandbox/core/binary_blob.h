#pragma once
// Little binary writer/reader for the files and restart blobs we own (restart files, observer states,
// saved frame states). Plain-old-data values are stored as their bytes (little-endian on every machine
// we build for), vectors and strings with a uint64 length first. T must be memcpy-safe (arithmetic types,
// Eigen fixed-size matrices, structs of those; not checked with is_trivially_copyable because Eigen's
// matrices declare their copy constructors). The reader checks every length against
// what is left, so a truncated or foreign file is an InputError naming it, never a read past the end.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "sandbox/core/errors.h"

namespace rasp {

struct BlobWriter {
    std::string buf;

    template <class T>
    void pod(const T& v) {
        buf.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void vec(const std::vector<T>& v) {
        pod(uint64_t(v.size()));
        if (!v.empty()) buf.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void str(const std::string& s) {
        pod(uint64_t(s.size()));
        buf += s;
    }
};

class BlobReader {
public:
    /// `what` names the data in messages: "restart file 'out/restart/x.bin'", "camera state".
    BlobReader(const std::string& buf, std::string what, size_t pos = 0) : buf_(buf), what_(std::move(what)), pos_(pos) {}

    template <class T>
    void pod(T& v) {
        need(sizeof(T));
        std::memcpy(static_cast<void*>(&v), buf_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
    }
    template <class T>
    T pod() {
        T v{};
        pod(v);
        return v;
    }
    template <class T>
    void vec(std::vector<T>& v) {
        const uint64_t n = pod<uint64_t>();
        if (n > (buf_.size() - pos_) / sizeof(T)) fail();
        v.resize(n);
        if (n > 0) std::memcpy(static_cast<void*>(v.data()), buf_.data() + pos_, n * sizeof(T));
        pos_ += n * sizeof(T);
    }
    void str(std::string& s) {
        const uint64_t n = pod<uint64_t>();
        need(n);
        s.assign(buf_, pos_, n);
        pos_ += n;
    }
    size_t position() const { return pos_; }
    bool atEnd() const { return pos_ == buf_.size(); }
    [[noreturn]] void fail() const { throw InputError(what_ + " is truncated or corrupt"); }

private:
    void need(uint64_t n) const {
        if (n > buf_.size() - pos_) fail();
    }
    const std::string& buf_;
    std::string what_;
    size_t pos_;
};

}  // namespace rasp
