// Offscreen renderer: OSMesa (llvmpipe) with an OpenGL 3.3 core context.
//
// What a frame is made of
//   1. Clear to the background colour.
//   2. Meshes: triangles with flat (or smooth) headlight shading.
//   3. Spheres: ray-cast impostors (render/frames/shaders.h), one instanced quad per sphere that is not hidden
//      behind nearer spheres (render/frames/occlusion_culling.h).
//   4. glFinish, then the RGBA buffer that OSMesa rendered into is copied to an RGB Image, flipped to
//      top-row-first, and the overlay (time stamp, colour bar) is drawn into it in our bitmap font.
//
// Why the camera frame on the CPU. Sphere centres and mesh vertices are transformed to the camera frame
// in double precision before they are handed to OpenGL as floats; the GPU side then needs only the
// intrinsics. World coordinates of a scene are centimetres from the origin, particles are 0.5 mm, and a
// float view matrix applied on the GPU would cost precision for nothing.
//
// Why impostors and not tessellated spheres. Measured at 1280 × 800 on this machine (2 cores, llvmpipe,
// LLVM 15, Mesa 22.3) with the scene of the `render benchmark` test (40 000 spheres of 0.5 mm radius at
// random in an 80 × 20 × 12 mm box, about 14 px across, plus two 3 000-triangle cylinders):
//     instanced icospheres, 80 triangles           2.3 frames/s   (visibly polygonal)
//     instanced icospheres, 320 triangles          0.6–0.7 frames/s
//     impostors, every sphere drawn                7–9 frames/s   (exact outline)
//     impostors after occlusion culling            16–17 frames/s (same bytes as every sphere drawn)
// Tessellated spheres are limited by vertex processing and triangle set-up, which llvmpipe does on the
// calling thread; sorting them front to back changed nothing. An impostor costs per covered pixel, and
// its outline is the exact perspective silhouette (the tests check its pixels against the pinhole
// model). Writing gl_FragDepth turns off llvmpipe's early depth test, so hidden spheres would still be
// shaded; render/frames/occlusion_culling.h removes those that nearer spheres certainly hide, on the CPU,
// while llvmpipe's threads draw the meshes. The two benchmark cylinders are a large share of a frame:
// their end caps are fans of hundreds of slivers, which llvmpipe rasterises slowly.
//
// Deterministic output. No multisampling, dithering or blending; llvmpipe rasterises each tile in
// primitive submission order whatever its thread count, and the inputs are submitted in the caller's
// order (culling only leaves spheres out), so the same FrameContent gives the same bytes.
//
// The projection matrix, from the pinhole model (render/camera/camera.h). OpenGL maps clip coordinates to
// window coordinates x_w = (x_c/w_c + 1) W/2, y_w = (y_c/w_c + 1) H/2, with the centre of the pixel in
// column i, GL row j (counted from the bottom) at (i + ½, j + ½). OpenCV's pixel (u, v) = (i, r), row r
// counted from the top, is GL row j = H − 1 − r, so x_w = u + ½ and y_w = H − v − ½. With u = fx x/z + cx,
// v = fy y/z + cy and w_c = z (camera frame: x right, y down, z forward) this is solved by
//     x_c = (2 fx/W) x + ((2 cx + 1)/W − 1) z
//     y_c = −(2 fy/H) y + (1 − (2 cy + 1)/H) z
//     z_c = A z + B,  A = (f + n)/(f − n),  B = −2 f n/(f − n)   (z = n → −1, z = f → +1)
//     w_c = z
// and a vertex lands exactly where project() puts it (both offsets vanish for cx = (W−1)/2, cy = (H−1)/2).
// Near and far planes bracket the frame's content (nearFar()).
#include "render/frames/offscreen_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "render/frames/occlusion_culling.h"
#include "render/frames/shaders.h"

namespace rasp {

namespace {

constexpr int kMaxSide = 16384;

/// One sphere instance as uploaded (20 bytes).
struct SphereVertex {
    float center[3];  ///< camera frame [m]
    float radius;     ///< [m]
    uint8_t color[4];
};

/// One mesh triangle corner as uploaded (28 bytes).
struct MeshVertex {
    float position[3];  ///< camera frame [m]
    float normal[3];    ///< camera frame
    uint8_t color[4];
};

std::string glErrorName(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        default: return "GL error " + std::to_string(e);
    }
}

void checkGl(const char* where) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw std::runtime_error(std::string("OpenGL error in ") + where + ": " + glErrorName(e));
}

GLuint compileShader(GLenum type, const char* source, const char* name) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(std::string("cannot compile shader ") + name + ": " + log);
    }
    return s;
}

GLuint linkProgram(const char* vertex, const char* fragment, const char* name) {
    const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex, name);
    const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragment, name);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw std::runtime_error(std::string("cannot link shader program ") + name + ": " + log);
    }
    return p;
}

/// Column-major 4×4 clip matrix of the pinhole camera (derivation at the top of this file).
std::array<float, 16> pinholeClipMatrix(const PinholeCamera& cam, double n, double f) {
    const double W = cam.width, H = cam.height;
    double m[4][4] = {};  // m[row][col]
    m[0][0] = 2.0 * cam.fx / W;
    m[0][2] = (2.0 * cam.cx + 1.0) / W - 1.0;
    m[1][1] = -2.0 * cam.fy / H;
    m[1][2] = 1.0 - (2.0 * cam.cy + 1.0) / H;
    m[2][2] = (f + n) / (f - n);
    m[2][3] = -2.0 * f * n / (f - n);
    m[3][2] = 1.0;
    std::array<float, 16> out{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[4 * c + r] = static_cast<float>(m[r][c]);
    return out;
}

void toFloat3(const Vec3& v, float* out) {
    out[0] = static_cast<float>(v.x());
    out[1] = static_cast<float>(v.y());
    out[2] = static_cast<float>(v.z());
}

/// Depth range [m] of what is drawn: spheres padded by their quads, mesh corners. Content behind the
/// camera is clipped, so near is kept positive (at least 1e-5 of far).
struct DepthRange {
    double zMin = std::numeric_limits<double>::infinity();
    double zMax = -std::numeric_limits<double>::infinity();
    void extend(double lo, double hi) {
        zMin = std::min(zMin, lo);
        zMax = std::max(zMax, hi);
    }
    std::pair<double, double> nearFar() const {
        if (!(zMax > 0.0)) return {1.0, 2.0};  // nothing in front of the camera
        const double far = zMax * 1.01;
        const double near = std::max(zMin * 0.99, far * 1e-5);
        return {near, far};
    }
};

}  // namespace

struct OffscreenRenderer::Impl {
    int width = 0, height = 0;
    OSMesaContext context = nullptr;
    std::vector<uint8_t> buffer;  ///< RGBA, bottom row first (OSMesa's default Y-up)
    GLuint sphereProgram = 0, meshProgram = 0;
    GLuint sphereVao = 0, sphereVbo = 0, meshVao = 0, meshVbo = 0;
    bool occlusionCulling = true;
    RenderStats stats;
    // Reused between frames.
    std::vector<Vec3> centersCam;
    std::vector<uint8_t> hidden;
    std::vector<SphereVertex> spheres;
    std::vector<MeshVertex> meshVertices;

    // The steps of render(), in their order.
    void spheresToCamera(const PinholeCamera& camera, const FrameContent& content, DepthRange& depth);
    void appendMesh(const PinholeCamera& camera, const MeshDraw& d, DepthRange& depth);
    void clearAndDrawMeshes(const Rgb8& bg, const std::array<float, 16>& proj);
    void collectSpheres(const PinholeCamera& camera, const FrameContent& content);
    void drawSpheres(const PinholeCamera& camera, const std::array<float, 16>& proj, float depthA, float depthB);
    Image readImage() const;

    void makeCurrent() {
        if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width) + " x " +
                                     std::to_string(height) + " buffer");
    }

    void release() {
        if (!context) return;
        if (OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
            glDeleteBuffers(1, &sphereVbo);
            glDeleteBuffers(1, &meshVbo);
            glDeleteVertexArrays(1, &sphereVao);
            glDeleteVertexArrays(1, &meshVao);
            glDeleteProgram(sphereProgram);
            glDeleteProgram(meshProgram);
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbind: no dangling current context
        }
        OSMesaDestroyContext(context);
        context = nullptr;
    }
};

OffscreenRenderer::OffscreenRenderer(int width, int height) : impl_(std::make_unique<Impl>()) {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
        throw std::invalid_argument("OffscreenRenderer: size " + std::to_string(width) + " x " + std::to_string(height) +
                                    " px is outside [1, " + std::to_string(kMaxSide) + "]");
    Impl& m = *impl_;
    m.width = width;
    m.height = height;
    m.buffer.assign(static_cast<size_t>(width) * height * 4, 0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    m.context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!m.context)
        throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context (RGBA, 24-bit depth); is Mesa's "
                                 "libOSMesa (package libosmesa6) built with the gallium llvmpipe driver?");
    try {
        m.makeCurrent();
        m.sphereProgram = linkProgram(shaders::kSphereVertex, shaders::kSphereFragment, "sphere impostor");
        m.meshProgram = linkProgram(shaders::kMeshVertex, shaders::kMeshFragment, "mesh");

        glGenVertexArrays(1, &m.sphereVao);
        glGenBuffers(1, &m.sphereVbo);
        glBindVertexArray(m.sphereVao);
        glBindBuffer(GL_ARRAY_BUFFER, m.sphereVbo);
        const GLsizei ss = sizeof(SphereVertex);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, ss, reinterpret_cast<void*>(offsetof(SphereVertex, center)));
        glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, ss, reinterpret_cast<void*>(offsetof(SphereVertex, radius)));
        glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, ss,
                              reinterpret_cast<void*>(offsetof(SphereVertex, color)));
        for (GLuint a = 0; a < 3; ++a) {
            glEnableVertexAttribArray(a);
            glVertexAttribDivisor(a, 1);  // per sphere, not per quad corner
        }

        glGenVertexArrays(1, &m.meshVao);
        glGenBuffers(1, &m.meshVbo);
        glBindVertexArray(m.meshVao);
        glBindBuffer(GL_ARRAY_BUFFER, m.meshVbo);
        const GLsizei ms = sizeof(MeshVertex);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, ms, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, ms, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
        glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, ms, reinterpret_cast<void*>(offsetof(MeshVertex, color)));
        for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
        glBindVertexArray(0);

        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glDisable(GL_DITHER);
        checkGl("renderer set-up");
    } catch (...) {
        m.release();
        throw;
    }
}

OffscreenRenderer::~OffscreenRenderer() { impl_->release(); }

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }
void OffscreenRenderer::setOcclusionCulling(bool on) { impl_->occlusionCulling = on; }
RenderStats OffscreenRenderer::lastStats() const { return impl_->stats; }

std::string OffscreenRenderer::glDescription() const {
    impl_->makeCurrent();
    const auto str = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return str(GL_RENDERER) + ", " + str(GL_VERSION);
}

namespace {
void checkFrameInputs(int width, int height, const PinholeCamera& camera, const FrameContent& content) {
    if (camera.width != width || camera.height != height)
        throw std::invalid_argument("OffscreenRenderer::render: camera '" + camera.name + "' is " +
                                    std::to_string(camera.width) + " x " + std::to_string(camera.height) +
                                    " px, the renderer " + std::to_string(width) + " x " + std::to_string(height));
    const size_t nSpheres = content.sphereCenters.size();
    if (content.sphereRadii.size() != nSpheres || content.sphereColors.size() != nSpheres)
        throw std::invalid_argument("OffscreenRenderer::render: " + std::to_string(nSpheres) + " sphere centres but " +
                                    std::to_string(content.sphereRadii.size()) + " radii and " +
                                    std::to_string(content.sphereColors.size()) + " colours");
}
}  // namespace

void OffscreenRenderer::Impl::spheresToCamera(const PinholeCamera& camera, const FrameContent& content,
                                              DepthRange& depth) {
    // The depth range covers every sphere that can be seen, drawn or culled, so that culling cannot
    // change the depth mapping (and hence a pixel).
    const size_t nSpheres = content.sphereCenters.size();
    centersCam.resize(nSpheres);
    for (size_t i = 0; i < nSpheres; ++i) {
        const double r = content.sphereRadii[i];
        const Vec3& c = centersCam[i] = camera.toCamera(content.sphereCenters[i]);
        if (r > 0.0 && std::isfinite(r) && c.allFinite() && c.z() + r > 0.0)
            depth.extend(c.z() - 3.0 * r, c.z() + 3.0 * r);  // the impostor quad leans up to ~2 r in z
    }
}

void OffscreenRenderer::Impl::appendMesh(const PinholeCamera& camera, const MeshDraw& d, DepthRange& depth) {
    if (!d.mesh) throw std::invalid_argument("OffscreenRenderer::render: MeshDraw without a mesh");
    const TriMesh& mesh = *d.mesh;
    const Mat3 Rc = camera.R * d.rotation;              // mesh frame → camera frame
    const Vec3 tc = camera.R * d.origin + camera.t;
    std::vector<Vec3> p(mesh.vertices.size());
    for (size_t k = 0; k < p.size(); ++k) {
        p[k] = Rc * mesh.vertices[k] + tc;
        depth.extend(p[k].z(), p[k].z());
    }
    std::vector<Vec3> vertexNormal;
    if (d.smooth) {
        vertexNormal.assign(p.size(), Vec3::Zero());
        for (const auto& tri : mesh.triangles) {
            const Vec3 n = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]);  // |n| = 2 · area
            for (int v : tri) vertexNormal[v] += n;
        }
    }
    for (const auto& tri : mesh.triangles) {
        const Vec3 face = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]);
        for (int v : tri) {
            Vec3 n = d.smooth ? vertexNormal[v] : face;
            const double len = n.norm();
            n = len > 0.0 ? Vec3(n / len) : Vec3(0, 0, -1);
            MeshVertex mv;
            toFloat3(p[v], mv.position);
            toFloat3(n, mv.normal);
            mv.color[0] = d.color.r;
            mv.color[1] = d.color.g;
            mv.color[2] = d.color.b;
            mv.color[3] = 255;
            meshVertices.push_back(mv);
        }
    }
}

void OffscreenRenderer::Impl::clearAndDrawMeshes(const Rgb8& bg, const std::array<float, 16>& proj) {
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!meshVertices.empty()) {
        glUseProgram(meshProgram);
        glUniformMatrix4fv(glGetUniformLocation(meshProgram, "u_proj"), 1, GL_FALSE, proj.data());
        glUniform2f(glGetUniformLocation(meshProgram, "u_shading"), shaders::kAmbient, shaders::kDiffuse);
        glBindVertexArray(meshVao);
        glBindBuffer(GL_ARRAY_BUFFER, meshVbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshVertices.size() * sizeof(MeshVertex)),
                     meshVertices.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(meshVertices.size()));
    }
}

void OffscreenRenderer::Impl::collectSpheres(const PinholeCamera& camera, const FrameContent& content) {
    // Spheres to draw, in the caller's order. Skipped: non-positive or non-finite radius, entirely
    // behind the camera, containing the eye (no outside view of them exists), or hidden behind nearer
    // spheres. (A sphere whose centre is behind the camera but which reaches in front of it has its
    // impostor quad behind the eye and is not drawn; cameras sit outside the particle cloud.)
    const size_t nSpheres = content.sphereCenters.size();
    hidden.assign(nSpheres, 0);
    if (occlusionCulling) hidden = findHiddenSpheres(camera, centersCam, content.sphereRadii);
    spheres.clear();
    spheres.reserve(nSpheres);
    for (size_t i = 0; i < nSpheres; ++i) {
        const double r = content.sphereRadii[i];
        const Vec3& c = centersCam[i];
        if (hidden[i] || !(r > 0.0) || !std::isfinite(r) || !c.allFinite() || c.z() + r <= 0.0 ||
            c.norm() <= r * 1.0001)
            continue;
        SphereVertex s;
        toFloat3(c, s.center);
        s.radius = static_cast<float>(r);
        const Rgb8 col = content.sphereColors[i];
        s.color[0] = col.r;
        s.color[1] = col.g;
        s.color[2] = col.b;
        s.color[3] = 255;
        spheres.push_back(s);
    }
    stats = {nSpheres, spheres.size()};
}

void OffscreenRenderer::Impl::drawSpheres(const PinholeCamera& camera, const std::array<float, 16>& proj,
                                          float depthA, float depthB) {
    if (spheres.empty()) return;
    glUseProgram(sphereProgram);
    glUniformMatrix4fv(glGetUniformLocation(sphereProgram, "u_proj"), 1, GL_FALSE, proj.data());
    glUniform4f(glGetUniformLocation(sphereProgram, "u_intrinsics"), static_cast<float>(camera.fx),
                static_cast<float>(camera.fy), static_cast<float>(camera.cx), static_cast<float>(camera.cy));
    glUniform1f(glGetUniformLocation(sphereProgram, "u_height"), static_cast<float>(camera.height));
    glUniform2f(glGetUniformLocation(sphereProgram, "u_depthAB"), depthA, depthB);
    glUniform2f(glGetUniformLocation(sphereProgram, "u_shading"), shaders::kAmbient, shaders::kDiffuse);
    glBindVertexArray(sphereVao);
    glBindBuffer(GL_ARRAY_BUFFER, sphereVbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(spheres.size() * sizeof(SphereVertex)),
                 spheres.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(spheres.size()));
}

Image OffscreenRenderer::Impl::readImage() const {
    // OSMesa's buffer is bottom row first; the Image is top row first.
    Image image;
    image.width = width;
    image.height = height;
    image.rgb.resize(static_cast<size_t>(width) * height * 3);
    for (int row = 0; row < height; ++row) {
        const uint8_t* src = &buffer[static_cast<size_t>(height - 1 - row) * width * 4];
        uint8_t* dst = &image.rgb[static_cast<size_t>(row) * width * 3];
        for (int x = 0; x < width; ++x) {
            dst[3 * x] = src[4 * x];
            dst[3 * x + 1] = src[4 * x + 1];
            dst[3 * x + 2] = src[4 * x + 2];
        }
    }
    return image;
}

Image OffscreenRenderer::render(const PinholeCamera& camera, const FrameContent& content) {
    Impl& m = *impl_;
    checkFrameInputs(m.width, m.height, camera, content);
    DepthRange depth;

    // Spheres → camera frame; meshes → camera frame, one vertex per triangle corner.
    m.spheresToCamera(camera, content, depth);
    m.meshVertices.clear();
    for (const MeshDraw& d : content.meshes) m.appendMesh(camera, d, depth);

    const auto [zNear, zFar] = depth.nearFar();
    const std::array<float, 16> proj = pinholeClipMatrix(camera, zNear, zFar);
    const float depthA = static_cast<float>((zFar + zNear) / (zFar - zNear));
    const float depthB = static_cast<float>(-2.0 * zFar * zNear / (zFar - zNear));

    m.makeCurrent();
    const Rgb8 bg = content.background;
    m.clearAndDrawMeshes(bg, proj);
    // llvmpipe's threads rasterise the clear and the meshes while this thread culls the spheres.
    glFlush();
    m.collectSpheres(camera, content);
    m.drawSpheres(camera, proj, depthA, depthB);
    glBindVertexArray(0);
    glFinish();
    checkGl("render");

    Image image = m.readImage();
    if (!content.overlayLines.empty()) drawOverlayLines(image, content.overlayLines, bg);
    if (content.colorBar) drawColorBar(image, *content.colorBar, bg);
    return image;
}

}  // namespace rasp
