// Offscreen rendering (render/): the pinhole camera and its calibration file, the camera block of a scene,
// and rendered frames checked against the pinhole model written out independently here: a sphere's
// silhouette centroid and size, a mesh rectangle's pixel extent, occlusion by true depth, non-blank and
// byte-identical frames, PNG files. Images are small so that the sanitizer build stays fast.
#include <doctest/doctest.h>
#include <png.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tests/temp_dir.h"
#include "render/image/bitmap_font.h"
#include "render/camera/camera.h"
#include "render/camera/camera_parse.h"
#include "render/image/color_map.h"
#include "render/image/image.h"
#include "render/frames/offscreen_renderer.h"
#include "render/image/overlay.h"
#include "sandbox/core/errors.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

using namespace rasp;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

CameraDef fovCamera(const Vec3& position, const Vec3& lookAt, const Vec3& up, double vfovDeg, int w, int h) {
    CameraDef d;
    d.name = "test";
    d.position = position;
    d.lookAt = lookAt;
    d.up = up;
    d.verticalFovDeg = vfovDeg;
    d.width = w;
    d.height = h;
    d.fps = 1000;
    return d;
}

/// The pinhole model of render/camera/camera.h written out from its definition, without PinholeCamera: camera
/// z along look_at − position, x = z × up (right), y = z × x (down); f = (H/2)/tan(vfov/2) or
/// focal·H/sensor height; pixel centres at integers, principal point ((W−1)/2, (H−1)/2).
struct ReferencePinhole {
    Vec3 eye, right, down, forward;
    double f, cx, cy;
    explicit ReferencePinhole(const CameraDef& d) {
        eye = d.position;
        forward = (d.lookAt - d.position) / (d.lookAt - d.position).norm();
        right = forward.cross(d.up);
        right /= right.norm();
        down = forward.cross(right);
        f = d.verticalFovDeg ? d.height / 2.0 / std::tan(*d.verticalFovDeg / 2.0 * kPi / 180.0)
                             : *d.focalLengthMm / (*d.sensorHeightMm / d.height);
        cx = (d.width - 1) / 2.0;
        cy = (d.height - 1) / 2.0;
    }
    Vec3 cam(const Vec3& X) const { return {right.dot(X - eye), down.dot(X - eye), forward.dot(X - eye)}; }
    double u(const Vec3& X) const { return f * cam(X).x() / cam(X).z() + cx; }
    double v(const Vec3& X) const { return f * cam(X).y() / cam(X).z() + cy; }
    /// World point at pixel (u, v) and camera depth z.
    Vec3 unproject(double uu, double vv, double z) const {
        return eye + z * forward + ((uu - cx) / f * z) * right + ((vv - cy) / f * z) * down;
    }

    /// The exact perspective outline of a sphere is an ellipse, symmetric about the line from the
    /// principal point through the projected centre, spanning radial distances f·tan(θ ± α) (θ: angle
    /// of the centre off the axis, sin α = r/d). Its semi-axes are a = f sinα cosα / (cos²θ − sin²α)
    /// along that line and b = f sinα / √(cos²θ − sin²α) across it (conic section of the tangent cone).
    struct Ellipse {
        double u, v, a, b;
    };
    Ellipse silhouette(const Vec3& centre, double r) const {
        const Vec3 c = cam(centre);
        const double d = c.norm(), theta = std::acos(c.z() / d), alpha = std::asin(r / d);
        const double rho = f * (std::tan(theta + alpha) + std::tan(theta - alpha)) / 2.0;
        const double q = std::hypot(c.x(), c.y());
        const double ux = q > 0 ? c.x() / q : 0.0, uy = q > 0 ? c.y() / q : 0.0;
        const double k = std::cos(theta) * std::cos(theta) - std::sin(alpha) * std::sin(alpha);
        return {cx + rho * ux, cy + rho * uy, f * std::sin(alpha) * std::cos(alpha) / k, f * std::sin(alpha) / std::sqrt(k)};
    }
};

/// Centroid (column, row) and count of pixels that differ from `background`.
struct Blob {
    double u = 0, v = 0;
    long count = 0;
    int minCol = 1 << 30, maxCol = -1, minRow = 1 << 30, maxRow = -1;
};
Blob blobOf(const Image& im, Rgb8 background) {
    Blob b;
    double su = 0, sv = 0;
    for (int row = 0; row < im.height; ++row)
        for (int col = 0; col < im.width; ++col)
            if (im.at(col, row) != background) {
                su += col;
                sv += row;
                ++b.count;
                b.minCol = std::min(b.minCol, col);
                b.maxCol = std::max(b.maxCol, col);
                b.minRow = std::min(b.minRow, row);
                b.maxRow = std::max(b.maxRow, row);
            }
    if (b.count) {
        b.u = su / b.count;
        b.v = sv / b.count;
    }
    return b;
}

FrameContent oneSphere(const Vec3& centre, double r) {
    FrameContent fc;
    fc.sphereCenters = {centre};
    fc.sphereRadii = {r};
    fc.sphereColors = {Rgb8{255, 255, 255}};
    fc.background = {0, 0, 0};
    return fc;
}

/// Message of the InputError that `f` throws ("" if none).
template <class F>
std::string inputErrorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// Directories carry the file's tag: rasp_test_render_TAG_PID.
struct TempDir : rasp::test::TempDir {
    explicit TempDir(const char* tag) : rasp::test::TempDir(std::string("render_") + tag) {}
};

/// Four camera poses with a sphere off the optical axis in each: side view, top view with y up, an
/// oblique view, and a lens + sensor camera rolled by a tilted up vector.
struct PoseCase {
    std::string what;
    CameraDef def;
    Vec3 sphere;
    double radius;
};
std::vector<PoseCase> poseCases() {
    std::vector<PoseCase> cases;
    cases.push_back({"side view along -x", fovCamera({0.10, 0, 0.02}, {0, 0, 0.02}, {0, 0, 1}, 40, 160, 120),
                     {0.0, 0.014, 0.030}, 0.007});
    cases.push_back({"top view, y up in the image", fovCamera({0.01, 0.02, 0.15}, {0, 0, 0}, {0, 1, 0}, 30, 128, 96),
                     {-0.012, -0.008, 0.004}, 0.009});
    cases.push_back({"oblique view", fovCamera({-0.08, 0.06, 0.05}, {0.005, -0.002, 0.003}, {0, 0, 1}, 35, 144, 112),
                     {0.012, 0.004, 0.018}, 0.008});
    CameraDef lens = fovCamera({0.05, -0.09, 0.03}, {0, 0, 0.005}, {0.3, 0.1, 1.0}, 30, 150, 100);
    lens.verticalFovDeg.reset();
    lens.focalLengthMm = 35.0;
    lens.sensorHeightMm = 10.0;
    cases.push_back({"lens and sensor, rolled", lens, {-0.004, -0.010, 0.0}, 0.005});
    return cases;
}

}  // namespace

TEST_CASE("pinhole intrinsics follow the field of view with OpenCV pixel centres at integers") {
    const PinholeCamera cam = PinholeCamera::fromDef(fovCamera({1, 0, 0}, {0, 0, 0}, {0, 0, 1}, 60, 640, 480));
    CHECK(cam.fy == doctest::Approx(240.0 / std::tan(kPi / 6)).epsilon(1e-14));
    CHECK(cam.fx == cam.fy);
    CHECK(cam.cx == 319.5);
    CHECK(cam.cy == 239.5);
    CHECK(cam.verticalFovDeg() == doctest::Approx(60).epsilon(1e-12));
    // The point on the optical axis projects to the image middle; the top edge of the field of view to
    // the top edge of the image, half a pixel above row 0.
    const PixelProjection mid = cam.project({0, 0, 0});
    CHECK(mid.u == doctest::Approx(319.5));
    CHECK(mid.v == doctest::Approx(239.5));
    CHECK(mid.depth == doctest::Approx(1.0));
    const PixelProjection top = cam.project({0, 0, std::tan(kPi / 6)});
    CHECK(top.v == doctest::Approx(-0.5).epsilon(1e-12));
    CHECK(std::isnan(cam.project({2, 0, 0}).u));  // behind the camera
}

TEST_CASE("pinhole focal length and sensor height give the same intrinsics as the equivalent field of view") {
    CameraDef lens = fovCamera({0, -0.2, 0.05}, {0, 0, 0}, {0, 0, 1}, 1, 1280, 800);
    lens.verticalFovDeg.reset();
    lens.focalLengthMm = 50.0;
    lens.sensorHeightMm = 12.8;       // 16 µm pixels
    lens.sensorWidthMm = 20.48;       // square pixels: 12.8 · 1280/800
    const double vfov = 2.0 * std::atan(12.8 / 2.0 / 50.0) * 180.0 / kPi;
    CameraDef fov = lens;
    fov.focalLengthMm.reset();
    fov.sensorHeightMm.reset();
    fov.sensorWidthMm.reset();
    fov.verticalFovDeg = vfov;
    const PinholeCamera a = PinholeCamera::fromDef(lens), b = PinholeCamera::fromDef(fov);
    CHECK(a.fy == doctest::Approx(50.0 / 0.016).epsilon(1e-12));  // focal / pixel pitch = 3125 px
    CHECK(a.fx == doctest::Approx(b.fx).epsilon(1e-12));
    CHECK(a.fy == doctest::Approx(b.fy).epsilon(1e-12));
    CHECK(a.cx == b.cx);
    CHECK(a.cy == b.cy);
    CHECK((a.R - b.R).norm() == 0.0);
    CHECK(a.verticalFovDeg() == doctest::Approx(vfov).epsilon(1e-12));
}

TEST_CASE("pinhole extrinsics put the look-at point on the optical axis with up at the top of the image") {
    for (const PoseCase& c : poseCases()) {
        CAPTURE(c.what);
        const PinholeCamera cam = PinholeCamera::fromDef(c.def);
        CHECK((cam.R * cam.R.transpose() - Mat3::Identity()).norm() < 1e-14);
        CHECK(cam.R.determinant() == doctest::Approx(1.0));
        CHECK((cam.position() - c.def.position).norm() < 1e-15);
        const PixelProjection p = cam.project(c.def.lookAt);
        CHECK(p.u == doctest::Approx(cam.cx));
        CHECK(p.v == doctest::Approx(cam.cy));
        CHECK(p.depth == doctest::Approx((c.def.lookAt - c.def.position).norm()));
        // A point displaced along `up` from the look-at point appears above it (smaller row).
        CHECK(cam.project(c.def.lookAt + 1e-3 * c.def.up.normalized()).v < cam.cy);
        // The Rodrigues vector rebuilds R.
        const Vec3 rv = cam.rodrigues();
        const Mat3 back = rv.norm() > 0 ? Mat3(Eigen::AngleAxisd(rv.norm(), rv.normalized())) : Mat3::Identity();
        CHECK((back - cam.R).norm() < 1e-12);
    }
}

TEST_CASE("rendered sphere centroid lands at the pinhole prediction within 0.5 px for four camera poses") {
    for (const PoseCase& c : poseCases()) {
        CAPTURE(c.what);
        const PinholeCamera cam = PinholeCamera::fromDef(c.def);
        const ReferencePinhole ref(c.def);
        OffscreenRenderer renderer(c.def.width, c.def.height);
        const Image im = renderer.render(cam, oneSphere(c.sphere, c.radius));
        const Blob blob = blobOf(im, {0, 0, 0});
        REQUIRE(blob.count > 100);
        // Whole sphere inside the image, so the centroid is that of the full outline.
        REQUIRE(blob.minCol > 0);
        REQUIRE(blob.minRow > 0);
        REQUIRE(blob.maxCol < im.width - 1);
        REQUIRE(blob.maxRow < im.height - 1);
        const double u = ref.u(c.sphere), v = ref.v(c.sphere);
        CAPTURE(u);
        CAPTURE(v);
        CAPTURE(blob.u);
        CAPTURE(blob.v);
        CHECK(std::abs(blob.u - u) < 0.5);
        CHECK(std::abs(blob.v - v) < 0.5);
        // PinholeCamera::project() agrees with the reference formula.
        CHECK(cam.project(c.sphere).u == doctest::Approx(u).epsilon(1e-12));
        CHECK(cam.project(c.sphere).v == doctest::Approx(v).epsilon(1e-12));
        // Sharper: off axis the outline is an ellipse whose centre lies slightly outward of the projected
        // centre; the rendered centroid matches that exact centre to pixel-quantisation accuracy.
        const ReferencePinhole::Ellipse e = ref.silhouette(c.sphere, c.radius);
        CHECK(std::abs(blob.u - e.u) < 0.15);
        CHECK(std::abs(blob.v - e.v) < 0.15);
        // Sharpest: the rendered pixels are the pixel centres whose pinhole ray meets the sphere, up to
        // float rounding on the rim.
        const Vec3 centre = ref.cam(c.sphere);
        long mismatched = 0;
        for (int row = 0; row < im.height; ++row)
            for (int col = 0; col < im.width; ++col) {
                const Vec3 ray = Vec3((col - ref.cx) / ref.f, (row - ref.cy) / ref.f, 1.0).normalized();
                const bool hit = (centre - centre.dot(ray) * ray).norm() <= c.radius;
                mismatched += hit != (im.at(col, row) != Rgb8{0, 0, 0});
            }
        CHECK(mismatched <= 2);
    }
}

TEST_CASE("rendered sphere apparent diameter is 2 f r over depth within 1 px for four camera poses") {
    for (const PoseCase& c : poseCases()) {
        CAPTURE(c.what);
        const PinholeCamera cam = PinholeCamera::fromDef(c.def);
        const ReferencePinhole ref(c.def);
        OffscreenRenderer renderer(c.def.width, c.def.height);
        const Blob blob = blobOf(renderer.render(cam, oneSphere(c.sphere, c.radius)), {0, 0, 0});
        const double depth = ref.cam(c.sphere).z();
        const double measured = 2.0 * std::sqrt(blob.count / kPi);  // diameter of the circle of equal area
        CAPTURE(measured);
        CAPTURE(2.0 * ref.f * c.radius / depth);
        CHECK(std::abs(measured - 2.0 * ref.f * c.radius / depth) < 1.0);
        // And the area is that of the exact outline, π a b.
        const ReferencePinhole::Ellipse e = ref.silhouette(c.sphere, c.radius);
        CHECK(std::abs(measured - 2.0 * std::sqrt(e.a * e.b)) < 0.3);
    }
}

TEST_CASE("rendered mesh rectangle covers exactly the pixel centres inside its projected corners") {
    for (const PoseCase& c : poseCases()) {
        CAPTURE(c.what);
        const PinholeCamera cam = PinholeCamera::fromDef(c.def);
        const ReferencePinhole ref(c.def);
        // A rectangle parallel to the image plane at depth z whose projected edges fall between pixel
        // centres: columns 20.3 .. 61.6, rows 15.4 .. 50.8.
        const double z = ref.cam(c.sphere).z();
        const double u0 = 20.3, u1 = 61.6, v0 = 15.4, v1 = 50.8;
        TriMesh quad;
        quad.vertices = {ref.unproject(u0, v0, z), ref.unproject(u1, v0, z), ref.unproject(u1, v1, z),
                         ref.unproject(u0, v1, z)};
        quad.triangles = {{0, 1, 2}, {0, 2, 3}};
        FrameContent fc;
        fc.background = {0, 0, 0};
        fc.meshes.push_back({&quad, Mat3::Identity(), Vec3::Zero(), Rgb8{200, 100, 50}, false});
        OffscreenRenderer renderer(c.def.width, c.def.height);
        const Blob blob = blobOf(renderer.render(cam, fc), {0, 0, 0});
        CHECK(blob.minCol == 21);
        CHECK(blob.maxCol == 61);
        CHECK(blob.minRow == 16);
        CHECK(blob.maxRow == 50);
        CHECK(blob.count == (61 - 21 + 1) * (50 - 16 + 1));
    }
}

TEST_CASE("rendered spheres and meshes occlude each other by their true depth") {
    // A sphere cut by a square facing the camera half a radius in front of its centre: only the cap in
    // front of the square is seen, inside the circle where the sphere meets the square (radius
    // √(r² − (r/2)²) at distance D − r/2 from the eye), against the full outline (the tangent cone,
    // tan α = r/√(D² − r²)): area ratio (tan β / tan α)².
    const double D = 0.1, r = 0.005;
    const CameraDef def = fovCamera({D, 0, 0}, {0, 0, 0}, {0, 0, 1}, 20, 128, 128);
    const PinholeCamera cam = PinholeCamera::fromDef(def);
    const double tanBeta = std::sqrt(0.75) * r / (D - 0.5 * r), tanAlpha = r / std::sqrt(D * D - r * r);
    TriMesh wall = makeBoxMesh({1e-6, 0.02, 0.02});  // thin square facing +x
    FrameContent fc = oneSphere({0, 0, 0}, r);
    fc.meshes.push_back({&wall, Mat3::Identity(), Vec3(0.5 * r, 0, 0), Rgb8{0, 0, 255}, false});
    OffscreenRenderer renderer(def.width, def.height);
    auto countWhiteAndBlue = [&](const Image& im) {
        std::pair<long, long> n{0, 0};
        for (int row = 0; row < im.height; ++row)
            for (int col = 0; col < im.width; ++col) {
                const Rgb8 p = im.at(col, row);
                if (p.r > 0 && p.r == p.g && p.g == p.b) ++n.first;
                if (p.r == 0 && p.g == 0 && p.b > 0) ++n.second;
            }
        return n;
    };
    const long full = blobOf(renderer.render(cam, oneSphere({0, 0, 0}, r)), {0, 0, 0}).count;
    const auto [white, blue] = countWhiteAndBlue(renderer.render(cam, fc));
    CAPTURE(white);
    CAPTURE(full);
    CHECK(white == doctest::Approx(full * (tanBeta / tanAlpha) * (tanBeta / tanAlpha)).epsilon(0.02));
    CHECK(blue > 3 * full);  // the wall around the cap
    // Wall behind the sphere: the whole outline is seen.
    fc.meshes[0].origin = Vec3(-1.5 * r, 0, 0);
    CHECK(countWhiteAndBlue(renderer.render(cam, fc)).first == full);
}

TEST_CASE("rendered frames are not blank and a rerender gives identical bytes") {
    const CameraDef def = fovCamera({0.03, -0.12, 0.04}, {0, 0, 0.004}, {0, 0, 1}, 25, 160, 100);
    const PinholeCamera cam = PinholeCamera::fromDef(def);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(-0.02, 0.02), uy(-0.005, 0.005), uz(0.0, 0.008), us(0.0, 5.0);
    FrameContent fc;
    ParticleColoring coloring;
    for (int i = 0; i < 600; ++i) {
        fc.sphereCenters.push_back({ux(rng), uy(rng), uz(rng)});
        fc.sphereRadii.push_back(0.0005);
        fc.sphereColors.push_back(particleColor(coloring, i, us(rng)));
    }
    TriMesh cutter = makeCylinderMesh(0.006, 0.004, 48);
    const Mat3 axisAlongY = Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()).toRotationMatrix();
    fc.meshes.push_back({&cutter, axisAlongY, Vec3(-0.008, 0, -0.004), Rgb8{170, 175, 185}, false});
    fc.meshes.push_back({&cutter, axisAlongY, Vec3(0.008, 0, -0.004), Rgb8{170, 175, 185}, true});
    fc.overlayLines = {formatTimeStamp(0.0123)};
    fc.colorBar = ColorBarSpec{0.0, 5.0, "speed [m/s]"};

    OffscreenRenderer renderer(def.width, def.height);
    const Image a = renderer.render(cam, fc);
    long notBackground = 0;
    std::set<uint32_t> colours;
    for (int row = 0; row < a.height; ++row)
        for (int col = 0; col < a.width; ++col) {
            const Rgb8 p = a.at(col, row);
            if (p != fc.background) ++notBackground;
            colours.insert(p.r << 16 | p.g << 8 | p.b);
        }
    CHECK(notBackground > a.width * a.height / 10);
    CHECK(colours.size() > 50);
    const Image b = renderer.render(cam, fc);
    CHECK(a.rgb == b.rgb);
    OffscreenRenderer fresh(def.width, def.height);
    CHECK(fresh.render(cam, fc).rgb == a.rgb);
    CHECK(encodePng(a) == encodePng(b));
}

TEST_CASE("rendered frames with occlusion culling equal those without byte for byte") {
    // A dense bed (3 000 spheres of 1 mm, overlapping, 12 mm deep) seen from the side and from above at
    // an angle: most spheres are hidden, and skipping them must not change a single pixel.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(-0.02, 0.02), uy(-0.006, 0.006), uz(0.0, 0.006);
    FrameContent fc;
    for (int i = 0; i < 3000; ++i) {
        fc.sphereCenters.push_back({ux(rng), uy(rng), uz(rng)});
        fc.sphereRadii.push_back(0.001 * (0.8 + 0.4 * (i % 5) / 4.0));
        fc.sphereColors.push_back(idColor(i));
    }
    TriMesh wall = makeBoxMesh({0.05, 0.001, 0.02});
    fc.meshes.push_back({&wall, Mat3::Identity(), Vec3(0, 0.004, 0.003), Rgb8{90, 90, 200}, false});
    for (const CameraDef& def : {fovCamera({0.0, -0.06, 0.003}, {0, 0, 0.003}, {0, 0, 1}, 30, 256, 128),
                                 fovCamera({0.02, -0.04, 0.05}, {0, 0, 0.002}, {0, 0, 1}, 40, 200, 150)}) {
        const PinholeCamera cam = PinholeCamera::fromDef(def);
        OffscreenRenderer renderer(def.width, def.height);
        const Image culled = renderer.render(cam, fc);
        const RenderStats stats = renderer.lastStats();
        renderer.setOcclusionCulling(false);
        const Image all = renderer.render(cam, fc);
        CHECK(renderer.lastStats().spheresDrawn == fc.sphereCenters.size());
        CAPTURE(stats.spheresDrawn);
        CHECK(stats.spheresDrawn < fc.sphereCenters.size() * 2 / 3);
        CHECK(culled.rgb == all.rgb);
    }
}

TEST_CASE("rendered PNG files decode to the image and carry no time or text chunks") {
    TempDir tmp("png");
    Image im(7, 5, Rgb8{10, 20, 30});
    im.set(0, 0, {255, 0, 0});
    im.set(6, 4, {0, 255, 0});
    writePng(im, tmp / "a.png");
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    REQUIRE(png_image_begin_read_from_file(&png, (tmp / "a.png").c_str()));
    png.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(png));
    REQUIRE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr));
    CHECK(png.width == 7);
    CHECK(png.height == 5);
    CHECK(pixels == im.rgb);
    // Chunk types after the 8-byte signature: length (4), type (4), data, CRC (4).
    const std::string bytes = encodePng(im);
    std::vector<std::string> chunks;
    for (size_t at = 8; at + 8 <= bytes.size();) {
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
        const size_t len = (size_t(p[0]) << 24) | (size_t(p[1]) << 16) | (size_t(p[2]) << 8) | p[3];
        chunks.push_back(bytes.substr(at + 4, 4));
        at += 12 + len;
    }
    REQUIRE(!chunks.empty());
    CHECK(chunks.front() == "IHDR");
    CHECK(chunks.back() == "IEND");
    for (const std::string& c : chunks) {
        CHECK(c != "tIME");
        CHECK(c != "tEXt");
        CHECK(c != "zTXt");
        CHECK(c != "iTXt");
    }
    CHECK(fs::exists(tmp / "a.png"));
    CHECK(std::distance(fs::directory_iterator(tmp.dir), fs::directory_iterator()) == 1);  // no temporary left
}

TEST_CASE("rendered colours: viridis meets its published end points and mid point, ids are stable") {
    // mpl-colormaps _viridis_data[0], [255] and the mean of [127] and [128] (the map at s = 0.5).
    auto near = [](Rgb8 c, double r, double g, double b) {
        return std::abs(c.r - r * 255) <= 0.51 && std::abs(c.g - g * 255) <= 0.51 && std::abs(c.b - b * 255) <= 0.51;
    };
    CHECK(near(viridis(0.0), 0.267004, 0.004874, 0.329415));
    CHECK(near(viridis(1.0), 0.993248, 0.906157, 0.143936));
    // Entries 127 and 128 are (0.128729, 0.563265, 0.551229) and (0.127568, 0.566949, 0.550556); the
    // anchors every 8 entries interpolate them to within 2/255.
    const Rgb8 mid = viridis(0.5);
    CHECK(std::abs(mid.r - 0.1281485 * 255) <= 2.0);
    CHECK(std::abs(mid.g - 0.565107 * 255) <= 2.0);
    CHECK(std::abs(mid.b - 0.5508925 * 255) <= 2.0);
    CHECK(viridis(-3.0) == viridis(0.0));
    CHECK(viridis(7.0) == viridis(1.0));
    CHECK(viridis(std::nan("")) == viridis(0.0));
    CHECK(idColor(12345) == idColor(12345));
    std::set<uint32_t> palette;
    for (uint64_t id = 0; id < 200; ++id) palette.insert(idColor(id).r << 16 | idColor(id).g << 8 | idColor(id).b);
    CHECK(palette.size() == 10);
    ParticleColoring fixed;
    fixed.mode = ColorBy::Fixed;
    fixed.fixed = {1, 2, 3};
    CHECK(particleColor(fixed, 5, 100.0) == Rgb8{1, 2, 3});
}

TEST_CASE("rendered overlay text and colour bar are drawn inside the image in contrasting colours") {
    Image im(200, 120, Rgb8{30, 30, 30});
    CHECK(textWidth("t = 1.0000 ms", 1) == 13 * 6 - 1);
    drawOverlayLines(im, {formatTimeStamp(0.001)}, {30, 30, 30});
    CHECK(formatTimeStamp(0.001) == "t = 1.0000 ms");
    long white = 0;
    for (int row = 0; row < 4 + 7; ++row)
        for (int col = 0; col < 4 + textWidth("t = 1.0000 ms", 1); ++col) white += im.at(col, row) == Rgb8{255, 255, 255};
    CHECK(white > 40);
    drawColorBar(im, ColorBarSpec{0.0, 5.0, "speed [m/s]"}, {30, 30, 30});
    // Top of the bar is the map's maximum, bottom its minimum.
    const int x = 200 - 4 - 2, top = (120 - 60) / 2, bottom = top + 59;
    CHECK(im.at(x, top) == viridis(1.0 - 0.5 / 60));
    CHECK(im.at(x, bottom) == viridis(0.5 / 60));
    // Text on a light background is black.
    CHECK(overlayTextColor({240, 240, 240}) == Rgb8{0, 0, 0});
    CHECK(overlayTextColor({20, 20, 20}) == Rgb8{255, 255, 255});
}

TEST_CASE("rendered motion blur averages sub-frames taken across the exposure") {
    CameraDef def = fovCamera({1, 0, 0}, {0, 0, 0}, {0, 0, 1}, 30, 4, 4);
    def.exposureS = 1e-4;
    def.subframes = 4;
    const std::vector<double> t = subframeTimes(def, 0.01);
    REQUIRE(t.size() == 4);
    CHECK(t[0] == doctest::Approx(0.01 + 0.125e-4));
    CHECK(t[3] == doctest::Approx(0.01 + 0.875e-4));
    def.exposureS = 0;
    def.subframes = 1;
    CHECK(subframeTimes(def, 0.5) == std::vector<double>{0.5});
    const Image a(2, 1, Rgb8{0, 100, 255}), b(2, 1, Rgb8{1, 101, 255});
    const Image m = averageImages({a, b});
    CHECK(m.at(0, 0) == Rgb8{1, 101, 255});  // 0.5 rounds up
    CHECK(averageImages({a, a, b}).at(1, 0) == Rgb8{0, 100, 255});
    CHECK_THROWS_AS(averageImages({a, Image(3, 1)}), std::invalid_argument);
}

TEST_CASE("bad camera input is rejected with a message naming the problem") {
    const CameraDef good = fovCamera({0.1, 0, 0.02}, {0, 0, 0.02}, {0, 0, 1}, 40, 160, 120);
    CHECK_NOTHROW(validateCameraDef(good));
    struct Bad {
        const char* what;
        void (*edit)(CameraDef&);
        const char* expected;
    };
    const Bad bad[] = {
        {"look_at equal to position", [](CameraDef& d) { d.lookAt = d.position; },
         "look_at: look_at [0.1, 0, 0.02] equals position"},
        {"up along the view", [](CameraDef& d) { d.up = Vec3(-2, 0, 0); },
         "up: up [-2, 0, 0] is parallel to the viewing direction"},
        {"up zero", [](CameraDef& d) { d.up = Vec3::Zero(); }, "up: expected a non-zero up direction"},
        {"zero width", [](CameraDef& d) { d.width = 0; },
         "resolution: expected width and height in [1, 16384] px, found 0 x 120"},
        {"negative height", [](CameraDef& d) { d.height = -5; }, "found 160 x -5"},
        {"fov 0", [](CameraDef& d) { d.verticalFovDeg = 0.0; },
         "vertical_fov_deg: expected a field of view in (0, 180) deg, found 0"},
        {"fov 180", [](CameraDef& d) { d.verticalFovDeg = 180.0; }, "found 180"},
        {"fov and lens", [](CameraDef& d) { d.focalLengthMm = 50.0; }, "not both"},
        {"neither fov nor lens", [](CameraDef& d) { d.verticalFovDeg.reset(); }, "missing the field of view"},
        {"lens without sensor", [](CameraDef& d) { d.verticalFovDeg.reset(); d.focalLengthMm = 50.0; },
         "sensor_height_mm: focal_length_mm needs sensor_height_mm"},
        {"non-square pixels",
         [](CameraDef& d) {
             d.verticalFovDeg.reset();
             d.focalLengthMm = 50.0;
             d.sensorHeightMm = 12.0;
             d.sensorWidthMm = 12.0;  // 160 x 120 px needs 16 mm
         },
         "sensor_width_mm: pixels are square"},
        {"nan position", [](CameraDef& d) { d.position.x() = std::nan(""); },
         "position: expected finite coordinates"},
        {"fps zero", [](CameraDef& d) { d.fps = 0; }, "fps: expected a frame rate > 0"},
        {"exposure longer than a frame", [](CameraDef& d) { d.exposureS = 0.002; },
         "exposure_s: expected an exposure time in [0, 1/fps] = [0, 0.001] s, found 0.002"},
        {"sub-frames without exposure", [](CameraDef& d) { d.subframes = 4; },
         "subframes: 4 sub-frames need an exposure time"},
        {"empty speed range", [](CameraDef& d) { d.coloring.speedMin = 2; d.coloring.speedMax = 2; },
         "speed_range: expected [min, max] with 0 <= min < max"},
        {"bad name", [](CameraDef& d) { d.name = "a/b"; }, "name: expected a non-empty name"},
    };
    for (const Bad& b : bad) {
        const std::string what = b.what;
        CAPTURE(what);
        CameraDef d = good;
        b.edit(d);
        const std::string msg = inputErrorOf([&] { validateCameraDef(d); });
        CAPTURE(msg);
        CHECK(contains(msg, b.expected));
        CHECK(contains(msg, "camera '"));
        CHECK(inputErrorOf([&] { PinholeCamera::fromDef(d); }) == msg);
    }
    CHECK_THROWS_AS(OffscreenRenderer(0, 10), std::invalid_argument);
    OffscreenRenderer small(8, 8);
    CHECK_THROWS_AS(small.render(PinholeCamera::fromDef(good), FrameContent{}), std::invalid_argument);
}

TEST_CASE("camera block parsing reads every key with its unit") {
    const YamlDocument doc = YamlDocument::fromString(R"(camera:
  name: side_view
  position: [0.10, -0.05, 0.02]
  look_at: [0, 0, 0.005]
  up: [0, 0, 1]
  focal_length_mm: 50
  sensor_height_mm: 12.8
  sensor_width_mm: 20.48
  resolution: [1280, 800]
  fps: 10000
  exposure_s: 5.0e-5
  subframes: 4
  color_by: fixed
  color: "#ff8000"
  speed_range: [0.5, 6]
  background: [1, 1, 1]
  colorbar: false
  timestamp: false
  playback_fps: 25
)", "scenes/cam.yaml");
    const CameraDef d = parseCameraDef(doc.root().at("camera", ""));
    CHECK(d.name == "side_view");
    CHECK(d.position == Vec3(0.10, -0.05, 0.02));
    CHECK(d.lookAt == Vec3(0, 0, 0.005));
    CHECK(!d.verticalFovDeg);
    CHECK(*d.focalLengthMm == 50);
    CHECK(*d.sensorHeightMm == 12.8);
    CHECK(*d.sensorWidthMm == 20.48);
    CHECK(d.width == 1280);
    CHECK(d.height == 800);
    CHECK(d.fps == 10000);
    CHECK(d.exposureS == 5.0e-5);
    CHECK(d.subframes == 4);
    CHECK(d.coloring.mode == ColorBy::Fixed);
    CHECK(d.coloring.fixed == Rgb8{255, 128, 0});
    CHECK(d.coloring.speedMin == 0.5);
    CHECK(d.coloring.speedMax == 6);
    CHECK(d.background == Rgb8{255, 255, 255});
    CHECK(!d.showColorBar);
    CHECK(!d.showTime);
    CHECK(d.playbackFps == 25);
    // Defaults.
    const CameraDef m = parseCameraDef(YamlDocument::fromString(
        "{position: [1, 0, 0], look_at: [0, 0, 0], vertical_fov_deg: 30, resolution: [64, 48], fps: 100}", "m.yaml").root());
    CHECK(m.name == "camera");
    CHECK(m.up == Vec3(0, 0, 1));
    CHECK(m.coloring.mode == ColorBy::Speed);
    CHECK(m.exposureS == 0);
    CHECK(m.subframes == 1);
    CHECK(m.showColorBar);
    CHECK(m.showTime);
}

TEST_CASE("camera block errors name the file, line and key") {
    const std::string base =
        "position: [1, 0, 0]\nlook_at: [0, 0, 0]\nvertical_fov_deg: 30\nresolution: [64, 48]\nfps: 100\n";
    auto errorOf = [](const std::string& yaml) {
        return inputErrorOf([&] { parseCameraDef(YamlDocument::fromString(yaml, "scenes/c.yaml").root()); });
    };
    CHECK(errorOf(base).empty());
    std::string msg = errorOf(base + "fov: 3\n");
    CHECK(contains(msg, "unknown key 'fov' at scenes/c.yaml:6"));
    msg = errorOf("position: [1, 0, 0]\nlook_at: [1, 0, 0]\nvertical_fov_deg: 30\nresolution: [64, 48]\nfps: 100\n");
    CHECK(contains(msg, "scenes/c.yaml:2 (look_at): look_at [1, 0, 0] equals position [1, 0, 0]"));
    msg = errorOf(base + "up: [5, 0, 0]\n");
    CHECK(contains(msg, "scenes/c.yaml:6 (up): up [5, 0, 0] is parallel"));
    msg = errorOf("position: [1, 0, 0]\nlook_at: [0, 0, 0]\nvertical_fov_deg: 30\nresolution: [0, 48]\nfps: 100\n");
    CHECK(contains(msg, "scenes/c.yaml:4 (resolution.0)"));
    msg = errorOf("position: [1, 0, 0]\nlook_at: [0, 0, 0]\nvertical_fov_deg: 30\nresolution: [64]\nfps: 100\n");
    CHECK(contains(msg, "(resolution): expected [width, height] in pixels"));
    msg = errorOf("position: [1, 0, 0]\nlook_at: [0, 0, 0]\nvertical_fov_deg: 180\nresolution: [64, 48]\nfps: 100\n");
    CHECK(contains(msg, "scenes/c.yaml:3 (vertical_fov_deg)"));
    msg = errorOf(base + "focal_length_mm: 50\n");
    CHECK(contains(msg, "exactly one of 'vertical_fov_deg', 'focal_length_mm'"));
    msg = errorOf(base + "sensor_height_mm: 5\n");
    CHECK(contains(msg, "(sensor_height_mm): a sensor size goes with focal_length_mm"));
    msg = errorOf(base + "color_by: velocity\n");
    CHECK(contains(msg, "(color_by)"));
    msg = errorOf(base + "color: [1, 2, 0]\n");
    CHECK(contains(msg, "(color.1)"));
    msg = errorOf(base + "background: '#12345'\n");
    CHECK(contains(msg, "(background): expected a colour"));
    msg = errorOf(base + "exposure_s: 0.1\n");
    CHECK(contains(msg, "scenes/c.yaml:6 (exposure_s): expected an exposure time in [0, 1/fps]"));
}

TEST_CASE("camera calibration file holds OpenCV intrinsics and extrinsics that read back exactly") {
    const PoseCase c = poseCases()[2];
    const PinholeCamera cam = PinholeCamera::fromDef(c.def);
    TempDir tmp("calib");
    const std::string path = tmp / "test_calibration.yml";
    cam.writeCalibrationFile(path);
    std::string text = cam.calibrationYaml();
    REQUIRE(text.rfind("%YAML:1.0\n", 0) == 0);
    // OpenCV's "%YAML:1.0" directive is not standard YAML; yaml-cpp reads the rest.
    const YAML::Node y = YAML::LoadFile(path.c_str()) ;
    CHECK(y["image_width"].as<int>() == cam.width);
    CHECK(y["image_height"].as<int>() == cam.height);
    auto data = [&](const char* key) { return y[key]["data"].as<std::vector<double>>(); };
    const std::vector<double> K = data("camera_matrix");
    REQUIRE(K.size() == 9);
    CHECK(K[0] == cam.fx);
    CHECK(K[2] == cam.cx);
    CHECK(K[4] == cam.fy);
    CHECK(K[5] == cam.cy);
    CHECK(K[8] == 1.0);
    CHECK(y["camera_matrix"]["rows"].as<int>() == 3);
    CHECK(data("distortion_coefficients") == std::vector<double>(5, 0.0));
    const std::vector<double> Rd = data("rotation_matrix"), td = data("translation_vector"), rv = data("rvec"),
                              pos = data("camera_position");
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) CHECK(Rd[3 * i + j] == cam.R(i, j));
        CHECK(td[i] == cam.t[i]);
        CHECK(rv[i] == cam.rodrigues()[i]);
        CHECK(pos[i] == cam.position()[i]);
    }
    CHECK(y["camera_name"].as<std::string>() == "test");
    CHECK(contains(y["pixel_convention"].as<std::string>(), "(u, v) = (i, j)"));
}
