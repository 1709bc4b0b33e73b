#include "sandbox/output/vtk_writer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sandbox/core/atomic_file.h"

namespace rasp {

namespace {

// Vec3 arrays are written straight from memory as 3n doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

bool littleEndianHost() {
    const uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

void appendBase64(std::string& out, const unsigned char* p, size_t n) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    size_t i = 0;
    for (; i + 3 <= n; i += 3) {
        uint32_t v = (uint32_t(p[i]) << 16) | (uint32_t(p[i + 1]) << 8) | p[i + 2];
        out += abc[v >> 18];
        out += abc[(v >> 12) & 63];
        out += abc[(v >> 6) & 63];
        out += abc[v & 63];
    }
    if (n - i == 1) {
        uint32_t v = uint32_t(p[i]) << 16;
        out += abc[v >> 18];
        out += abc[(v >> 12) & 63];
        out += "==";
    } else if (n - i == 2) {
        uint32_t v = (uint32_t(p[i]) << 16) | (uint32_t(p[i + 1]) << 8);
        out += abc[v >> 18];
        out += abc[(v >> 12) & 63];
        out += abc[(v >> 6) & 63];
        out += '=';
    }
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string xmlUnescape(const std::string& s) {
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (size_t i = 0; i < s.size();) {
        bool matched = false;
        if (s[i] == '&') {
            for (const auto& [name, ch] : entities) {
                size_t len = std::strlen(name);
                if (s.compare(i, len, name) == 0) {
                    out += ch;
                    i += len;
                    matched = true;
                    break;
                }
            }
        }
        if (!matched) out += s[i++];
    }
    return out;
}

/// Shortest text that reads back to the same double (locale-independent, unlike printf).
std::string formatDouble(double d) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, r.ptr);
}

/// One inline binary <DataArray>: base64(UInt64 byte count || raw values), encoded as a single stream
/// because vtkXMLWriter writes header and data between one StartWriting()/EndWriting() pair and the
/// reader decodes them the same way.
void appendDataArray(std::string& out, const char* type, const std::string& name, int components,
                     const void* data, size_t bytes, const char* indent, const char* extraAttrs = "") {
    out += indent;
    out += "<DataArray type=\"";
    out += type;
    out += "\" Name=\"" + xmlEscape(name) + "\"";
    if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    out += extraAttrs;
    out += " format=\"binary\">";
    std::vector<unsigned char> buf(sizeof(uint64_t) + bytes);
    const uint64_t header = bytes;
    std::memcpy(buf.data(), &header, sizeof header);
    if (bytes) std::memcpy(buf.data() + sizeof header, data, bytes);
    appendBase64(out, buf.data(), buf.size());
    out += "</DataArray>\n";
}

void appendDoubles(std::string& out, const std::string& name, const std::vector<double>& v, const char* indent) {
    appendDataArray(out, "Float64", name, 1, v.data(), v.size() * sizeof(double), indent);
}

void appendVec3s(std::string& out, const std::string& name, const std::vector<Vec3>& v, const char* indent) {
    appendDataArray(out, "Float64", name, 3, v.data(), v.size() * sizeof(Vec3), indent);
}

void appendInt64s(std::string& out, const std::string& name, const std::vector<int64_t>& v, const char* indent) {
    appendDataArray(out, "Int64", name, 1, v.data(), v.size() * sizeof(int64_t), indent);
}

void checkSize(size_t got, size_t want, const std::string& what, const std::string& path) {
    if (got != 0 && got != want)
        throw std::invalid_argument("writing '" + path + "': " + what + " has " + std::to_string(got) +
                                    " entries, expected " + std::to_string(want));
}

void checkScalars(const NamedScalars& s, size_t want, const std::string& path) {
    for (const auto& [name, values] : s) {
        if (values.size() != want)
            throw std::invalid_argument("writing '" + path + "': array '" + name + "' has " +
                                        std::to_string(values.size()) + " entries, expected " +
                                        std::to_string(want));
    }
}

std::string fileHeader() {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
    s += littleEndianHost() ? "LittleEndian" : "BigEndian";
    s += "\" header_type=\"UInt64\">\n  <PolyData>\n";
    return s;
}

void appendTimeValue(std::string& out, double time) {
    if (!std::isfinite(time)) return;
    // ParaView shows this as the dataset's time when a single file is opened on its own.
    out += "    <FieldData>\n";
    appendDataArray(out, "Float64", "TimeValue", 1, &time, sizeof time, "      ", " NumberOfTuples=\"1\"");
    out += "    </FieldData>\n";
}

const char* kFooter = "    </Piece>\n  </PolyData>\n</VTKFile>\n";
const char* kArrayIndent = "        ";

}  // namespace

void writeParticlesVtp(const std::string& path, const ParticleSnapshot& p) {
    const size_t n = p.position.size();
    checkSize(p.velocity.size(), n, "velocity", path);
    checkSize(p.angularVelocity.size(), n, "angular velocity", path);
    checkSize(p.radius.size(), n, "radius", path);
    checkSize(p.id.size(), n, "id", path);
    checkScalars(p.extraScalars, n, path);

    std::string out = fileHeader();
    out.reserve(size_t(double(n) * 12 * 8 * 1.4) + 4096);
    appendTimeValue(out, p.time);
    const std::string ns = std::to_string(n);
    out += "    <Piece NumberOfPoints=\"" + ns + "\" NumberOfVerts=\"" + ns +
           "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

    // Scalars/Vectors mark the arrays ParaView activates by default (Glyph scale, orientation).
    out += "      <PointData";
    if (!p.radius.empty()) out += " Scalars=\"radius\"";
    if (!p.velocity.empty()) out += " Vectors=\"velocity\"";
    out += ">\n";
    if (!p.velocity.empty()) {
        appendVec3s(out, "velocity", p.velocity, kArrayIndent);
        std::vector<double> speed(n);
        for (size_t i = 0; i < n; ++i) speed[i] = p.velocity[i].norm();
        appendDoubles(out, "speed", speed, kArrayIndent);
    }
    if (!p.angularVelocity.empty()) appendVec3s(out, "angular_velocity", p.angularVelocity, kArrayIndent);
    if (!p.radius.empty()) appendDoubles(out, "radius", p.radius, kArrayIndent);
    if (!p.id.empty()) appendInt64s(out, "id", p.id, kArrayIndent);
    for (const auto& [name, values] : p.extraScalars) appendDoubles(out, name, values, kArrayIndent);
    out += "      </PointData>\n";

    out += "      <Points>\n";
    appendVec3s(out, "Points", p.position, kArrayIndent);
    out += "      </Points>\n";

    // One vertex cell per point: connectivity 0..n-1, offsets (end of each cell) 1..n.
    std::vector<int64_t> connectivity(n), offsets(n);
    for (size_t i = 0; i < n; ++i) {
        connectivity[i] = int64_t(i);
        offsets[i] = int64_t(i + 1);
    }
    out += "      <Verts>\n";
    appendInt64s(out, "connectivity", connectivity, kArrayIndent);
    appendInt64s(out, "offsets", offsets, kArrayIndent);
    out += "      </Verts>\n";
    out += kFooter;
    writeFileAtomic(path, out);
}

void writeMeshVtp(const std::string& path, const MeshSnapshot& m) {
    const size_t nv = m.vertices.size(), nt = m.triangles.size();
    checkSize(m.velocity.size(), nv, "velocity", path);
    checkScalars(m.pointScalars, nv, path);
    checkScalars(m.cellScalars, nt, path);

    std::vector<int64_t> connectivity;
    connectivity.reserve(3 * nt);
    std::vector<int64_t> offsets(nt);
    for (size_t t = 0; t < nt; ++t) {
        for (int k : m.triangles[t]) {
            // An index past the end makes ParaView read garbage or crash; refuse to write it.
            if (k < 0 || size_t(k) >= nv)
                throw std::invalid_argument("writing '" + path + "': triangle " + std::to_string(t) +
                                            " has vertex index " + std::to_string(k) + ", mesh has " +
                                            std::to_string(nv) + " vertices");
            connectivity.push_back(k);
        }
        offsets[t] = int64_t(3 * (t + 1));
    }

    std::string out = fileHeader();
    appendTimeValue(out, m.time);
    out += "    <Piece NumberOfPoints=\"" + std::to_string(nv) +
           "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
           std::to_string(nt) + "\">\n";
    out += m.velocity.empty() ? "      <PointData>\n" : "      <PointData Vectors=\"velocity\">\n";
    if (!m.velocity.empty()) appendVec3s(out, "velocity", m.velocity, kArrayIndent);
    for (const auto& [name, values] : m.pointScalars) appendDoubles(out, name, values, kArrayIndent);
    out += "      </PointData>\n      <CellData>\n";
    for (const auto& [name, values] : m.cellScalars) appendDoubles(out, name, values, kArrayIndent);
    out += "      </CellData>\n      <Points>\n";
    appendVec3s(out, "Points", m.vertices, kArrayIndent);
    out += "      </Points>\n      <Polys>\n";
    appendInt64s(out, "connectivity", connectivity, kArrayIndent);
    appendInt64s(out, "offsets", offsets, kArrayIndent);
    out += "      </Polys>\n";
    out += kFooter;
    writeFileAtomic(path, out);
}

std::vector<Vec3> rigidSurfaceVelocity(const std::vector<Vec3>& worldVertices, const Vec3& linearVelocity,
                                       const Vec3& angularVelocity, const Vec3& center) {
    std::vector<Vec3> v(worldVertices.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = linearVelocity + angularVelocity.cross(worldVertices[i] - center);
    return v;
}

// ---- PvdCollection ----

PvdCollection PvdCollection::load(const std::string& path) {
    PvdCollection c(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) return c;  // no series yet
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    auto bad = [&](const std::string& what) {
        return std::runtime_error("cannot read PVD collection '" + path + "': " + what);
    };
    if (text.find("<Collection") == std::string::npos) throw bad("no <Collection> element");

    for (size_t pos = text.find("<DataSet"); pos != std::string::npos; pos = text.find("<DataSet", pos)) {
        size_t end = text.find('>', pos);
        if (end == std::string::npos) throw bad("unterminated <DataSet> element");
        std::string timestep, file, part = "0";
        bool haveTime = false, haveFile = false;
        // Attributes: name="value" or name='value' (values cannot contain '>' unescaped).
        for (size_t i = pos + 8; i < end;) {
            while (i < end && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == '/')) ++i;
            if (i >= end) break;
            size_t eq = text.find('=', i);
            if (eq == std::string::npos || eq > end) throw bad("malformed <DataSet> attributes");
            std::string name = text.substr(i, eq - i);
            while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
            size_t q = eq + 1;
            while (q < end && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
            if (q >= end || (text[q] != '"' && text[q] != '\'')) throw bad("unquoted attribute '" + name + "'");
            size_t close = text.find(text[q], q + 1);
            if (close == std::string::npos || close > end) throw bad("unterminated attribute '" + name + "'");
            std::string value = xmlUnescape(text.substr(q + 1, close - q - 1));
            if (name == "timestep") { timestep = value; haveTime = true; }
            else if (name == "file") { file = value; haveFile = true; }
            else if (name == "part") { part = value; }
            i = close + 1;
        }
        if (!haveTime || !haveFile) throw bad("<DataSet> without timestep or file");
        Entry e{0.0, file, 0};
        auto rt = std::from_chars(timestep.data(), timestep.data() + timestep.size(), e.time);
        if (rt.ec != std::errc() || rt.ptr != timestep.data() + timestep.size())
            throw bad("invalid timestep '" + timestep + "'");
        auto rp = std::from_chars(part.data(), part.data() + part.size(), e.part);
        if (rp.ec != std::errc() || rp.ptr != part.data() + part.size()) throw bad("invalid part '" + part + "'");
        c.entries_.push_back(std::move(e));
        pos = end;
    }
    return c;
}

void PvdCollection::add(double time, const std::string& relativeFile, int part) {
    for (auto& e : entries_) {
        if (e.time == time && e.part == part) {
            e.file = relativeFile;
            return;
        }
    }
    entries_.push_back({time, relativeFile, part});
}

void PvdCollection::dropAfter(double t) {
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [t](const Entry& e) { return e.time > t; }),
                   entries_.end());
}

void PvdCollection::write() const {
    std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
    out += littleEndianHost() ? "LittleEndian" : "BigEndian";
    out += "\">\n  <Collection>\n";
    for (const auto& e : entries_) {
        out += "    <DataSet timestep=\"" + formatDouble(e.time) + "\" group=\"\" part=\"" +
               std::to_string(e.part) + "\" file=\"" + xmlEscape(e.file) + "\"/>\n";
    }
    out += "  </Collection>\n</VTKFile>\n";
    writeFileAtomic(path_, out);
}

}  // namespace rasp
