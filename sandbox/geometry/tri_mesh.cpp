#include "sandbox/geometry/tri_mesh.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "sandbox/core/errors.h"

namespace rasp {

Aabb TriMesh::bounds() const {
    Aabb box;
    for (const Vec3& v : vertices) box.extend(v);
    return box;
}

double TriMesh::volume() const {
    // Divergence theorem with F = x/3: V = Σ_T (1/3) ∫_T x·n dA = Σ_T a·((b−a)×(c−a))/6 = Σ a·(b×c)/6.
    // Using vertices relative to the first vertex keeps the sum well conditioned far from the origin.
    if (vertices.empty()) return 0.0;
    const Vec3 o = vertices[0];
    double six = 0;
    for (const auto& t : triangles) {
        const Vec3 a = vertices[t[0]] - o, b = vertices[t[1]] - o, c = vertices[t[2]] - o;
        six += a.dot(b.cross(c));
    }
    return six / 6.0;
}

double TriMesh::area() const {
    double sum = 0;
    for (const auto& t : triangles)
        sum += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
    return sum;
}

bool TriMesh::isWatertight() const {
    if (triangles.empty()) return false;
    // Directed edges (from, to). Closed and consistently oriented ⇔ every directed edge occurs exactly
    // once and its reverse occurs exactly once.
    std::vector<std::pair<int, int>> edges;
    edges.reserve(triangles.size() * 3);
    for (const auto& t : triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
        for (int k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
    }
    std::sort(edges.begin(), edges.end());
    for (size_t i = 0; i < edges.size(); ++i) {
        if (i + 1 < edges.size() && edges[i + 1] == edges[i]) return false;  // same direction twice
        const std::pair<int, int> rev(edges[i].second, edges[i].first);
        if (!std::binary_search(edges.begin(), edges.end(), rev)) return false;  // open edge
    }
    return true;
}

bool TriMesh::isValid() const {
    const int n = static_cast<int>(vertices.size());
    for (const Vec3& v : vertices)
        if (!v.allFinite()) return false;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k)
            if (t[k] < 0 || t[k] >= n) return false;
    return true;
}

Vec3 TriMesh::faceNormal(int i) const {
    const auto& t = triangles.at(static_cast<size_t>(i));
    const Vec3 n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

void TriMesh::scale(double s) {
    if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("TriMesh::scale: factor must be finite and > 0");
    for (Vec3& v : vertices) v *= s;
}

void TriMesh::translate(const Vec3& t) {
    for (Vec3& v : vertices) v += t;
}

void TriMesh::transform(const Mat3& R, const Vec3& t) {
    for (Vec3& v : vertices) v = R * v + t;
    if (R.determinant() < 0)
        for (auto& tri : triangles) std::swap(tri[1], tri[2]);
}

void TriMesh::append(const TriMesh& other) {
    const int off = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    triangles.reserve(triangles.size() + other.triangles.size());
    for (const auto& t : other.triangles) triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
}

void TriMesh::weldIdenticalVertices() {
    const size_t n = vertices.size();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    auto less = [&](int i, int j) {
        const Vec3 &a = vertices[i], &b = vertices[j];
        if (a.x() != b.x()) return a.x() < b.x();
        if (a.y() != b.y()) return a.y() < b.y();
        if (a.z() != b.z()) return a.z() < b.z();
        return i < j;
    };
    std::sort(order.begin(), order.end(), less);
    // Representative of each group of identical positions: its smallest original index.
    std::vector<int> rep(n);
    for (size_t k = 0; k < n; ++k) {
        const int i = order[k];
        rep[i] = (k > 0 && vertices[order[k - 1]] == vertices[i]) ? rep[order[k - 1]] : i;
    }
    // Keep referenced representatives in original order.
    std::vector<int> newIndex(n, -1);
    std::vector<char> used(n, 0);
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) used[rep[t[k]]] = 1;
    std::vector<Vec3> kept;
    kept.reserve(n);
    for (size_t i = 0; i < n; ++i)
        if (used[i]) {
            newIndex[i] = static_cast<int>(kept.size());
            kept.push_back(vertices[i]);
        }
    for (auto& t : triangles)
        for (int k = 0; k < 3; ++k) t[k] = newIndex[rep[t[k]]];
    vertices = std::move(kept);
}

TriMesh makeBoxMesh(const Vec3& size) {
    if (!(size.array() > 0).all() || !size.allFinite())
        throw std::invalid_argument("makeBoxMesh: every edge length must be finite and > 0");
    const Vec3 h = 0.5 * size;
    TriMesh m;
    // Vertex i has coordinate signs (bit0 → x, bit1 → y, bit2 → z): 0 = −, 1 = +.
    for (int i = 0; i < 8; ++i)
        m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    // Each face as a quad counter-clockwise seen from outside, split along its first diagonal.
    const int quads[6][4] = {
        {0, 4, 6, 2},  // −x
        {1, 3, 7, 5},  // +x
        {0, 1, 5, 4},  // −y
        {2, 6, 7, 3},  // +y
        {0, 2, 3, 1},  // −z
        {4, 5, 7, 6},  // +z
    };
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

TriMesh makeCylinderMesh(double radius, double height, int segments) {
    constexpr double kPi = 3.14159265358979323846;
    if (!(radius > 0) || !(height > 0) || !std::isfinite(radius) || !std::isfinite(height))
        throw std::invalid_argument("makeCylinderMesh: radius and height must be finite and > 0");
    if (segments < 3) throw std::invalid_argument("makeCylinderMesh: segments must be >= 3");
    const double hz = 0.5 * height;
    const int n = segments;
    TriMesh m;
    m.vertices.reserve(2 * n + 2);
    for (int i = 0; i < n; ++i) {
        const double phi = 2.0 * kPi * i / n;
        const double x = radius * std::cos(phi), y = radius * std::sin(phi);
        m.vertices.emplace_back(x, y, -hz);  // 2i: bottom ring
        m.vertices.emplace_back(x, y, hz);   // 2i+1: top ring
    }
    const int bottomCentre = 2 * n, topCentre = 2 * n + 1;
    m.vertices.emplace_back(0, 0, -hz);
    m.vertices.emplace_back(0, 0, hz);
    m.triangles.reserve(4 * n);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
        m.triangles.push_back({b0, b1, t1});  // side, outward (counter-clockwise seen from outside)
        m.triangles.push_back({b0, t1, t0});
        m.triangles.push_back({bottomCentre, b1, b0});  // bottom cap, normal −z
        m.triangles.push_back({topCentre, t0, t1});     // top cap, normal +z
    }
    return m;
}

namespace {

void putU32(unsigned char* p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
[[noreturn]] void throwWriteError(const std::string& path, const std::string& what) {
    throw InputError("cannot write STL '" + path + "': " + what);
}

void putF32(unsigned char* p, float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    putU32(p, u);
}

}  // namespace

void writeStlBinary(const TriMesh& mesh, const std::string& path, const std::string& unit) {
    if (!mesh.isValid()) throw std::invalid_argument("writeStlBinary: mesh has out-of-range indices or non-finite vertices");
    const std::string tmp = path + ".tmp";
    auto fail = [&path](const std::string& what) { throwWriteError(path, what); };
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throwWriteError(path, std::strerror(errno));
    unsigned char header[84] = {};
    // The header must not start with "solid" (the ASCII marker); STL has no unit field, so say it here.
    const std::string title = ("rasp-dem binary STL, units " + unit).substr(0, 80);
    std::memcpy(header, title.data(), title.size());
    putU32(header + 80, static_cast<uint32_t>(mesh.triangles.size()));
    bool ok = std::fwrite(header, 1, sizeof(header), f) == sizeof(header);
    std::vector<unsigned char> buf;
    constexpr size_t kRec = 50;
    buf.resize(kRec * std::min<size_t>(mesh.triangles.size(), 4096));
    size_t inBuf = 0;
    for (size_t i = 0; i < mesh.triangles.size() && ok; ++i) {
        unsigned char* r = buf.data() + kRec * inBuf;
        const auto& t = mesh.triangles[i];
        const Vec3 n = mesh.faceNormal(static_cast<int>(i));
        for (int k = 0; k < 3; ++k) putF32(r + 4 * k, static_cast<float>(n[k]));
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 3; ++k) putF32(r + 12 + 12 * v + 4 * k, static_cast<float>(mesh.vertices[t[v]][k]));
        r[48] = r[49] = 0;  // attribute byte count
        if (++inBuf * kRec == buf.size() || i + 1 == mesh.triangles.size()) {
            ok = std::fwrite(buf.data(), 1, inBuf * kRec, f) == inBuf * kRec;
            inBuf = 0;
        }
    }
    const int savedErrno = errno;
    if (std::fclose(f) != 0) ok = false;
    if (!ok) {
        std::remove(tmp.c_str());
        fail(std::strerror(savedErrno ? savedErrno : EIO));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        fail(std::string("rename from '") + tmp + "' failed: " + std::strerror(e));
    }
}

}  // namespace rasp
