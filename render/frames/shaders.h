#pragma once
// GLSL 3.30 core sources of the two passes of render/frames/offscreen_renderer.cpp. All positions arrive in the
// OpenCV camera frame (x right, y down, z forward, metres), transformed on the CPU in double precision;
// `u_proj` maps that frame to clip space so that rasterised points land at the pixel that
// PinholeCamera::project() predicts (derivation in offscreen_renderer.cpp, pinholeClipMatrix()).
//
// Spheres are ray-cast impostors. The vertex shader spans a square around each sphere, in the plane
// tangent to the sphere at its point nearest the eye and perpendicular to the eye–centre line, large
// enough to contain the sphere's silhouette cone. The fragment shader casts the ray of its pixel centre
// through the pinhole model (gl_FragCoord → (u, v) → direction ((u − cx)/fx, (v − cy)/fy, 1)), keeps the
// pixel only if the ray meets the sphere, and writes the true depth of the hit, so the silhouette is the
// exact perspective outline (an ellipse off axis) and overlapping spheres and meshes intersect correctly.
// Shading: Lambert with a headlight (light from the eye along the ray) plus ambient.
namespace rasp::shaders {

/// Ambient and diffuse weights of the headlight shading (ambient + diffuse = 1: a surface facing the
/// camera shows its colour unchanged).
constexpr float kAmbient = 0.3f, kDiffuse = 0.7f;

inline constexpr const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec3 a_center;   // camera frame [m]
layout(location = 1) in float a_radius;  // [m]
layout(location = 2) in vec3 a_color;
uniform mat4 u_proj;
flat out vec3 v_center;
flat out float v_radius;
flat out vec3 v_color;
void main() {
    v_center = a_center;
    v_radius = a_radius;
    v_color = a_color;
    // Triangle-strip corners (-1,-1), (1,-1), (-1,1), (1,1).
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    float d = length(a_center);
    vec3 axis = a_center / d;
    vec3 helper = abs(axis.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 e1 = normalize(cross(axis, helper));
    vec3 e2 = cross(axis, e1);
    // The tangent plane at distance d - r meets the silhouette cone (half-angle asin(r/d)) in a circle of
    // radius (d - r) r / sqrt(d^2 - r^2); the square around it, 2 % larger, covers every pixel-centre
    // ray that hits the sphere. Every point of the plane is nearer than the sphere along its ray.
    float h = (d - a_radius) * a_radius / sqrt(d * d - a_radius * a_radius) * 1.02;
    vec3 p = axis * (d - a_radius) + h * (corner.x * e1 + corner.y * e2);
    gl_Position = u_proj * vec4(p, 1.0);
}
)";

inline constexpr const char* kSphereFragment = R"(#version 330 core
uniform vec4 u_intrinsics;  // fx, fy, cx, cy [px]
uniform float u_height;     // image height [px]
uniform vec2 u_depthAB;     // z_ndc = A + B / z of the projection matrix
uniform vec2 u_shading;     // ambient, diffuse
flat in vec3 v_center;
flat in float v_radius;
flat in vec3 v_color;
out vec4 o_color;
void main() {
    // Pixel centre in OpenCV pixel coordinates: GL window x = u + 0.5, y = height - (v + 0.5).
    float u = gl_FragCoord.x - 0.5;
    float v = u_height - gl_FragCoord.y - 0.5;
    vec3 dir = vec3((u - u_intrinsics.z) / u_intrinsics.x, (v - u_intrinsics.w) / u_intrinsics.y, 1.0);
    float dd = dot(dir, dir);
    // Closest approach of the ray to the centre, measured from the centre (no cancellation of |c|^2 - r^2).
    float t0 = dot(dir, v_center) / dd;
    vec3 off = v_center - t0 * dir;
    float h2 = dot(off, off);
    float r2 = v_radius * v_radius;
    if (h2 > r2) discard;
    float t = t0 - sqrt((r2 - h2) / dd);
    vec3 hit = t * dir;
    vec3 n = (hit - v_center) / v_radius;
    vec3 toEye = -dir * inversesqrt(dd);
    float lambert = max(dot(n, toEye), 0.0);
    o_color = vec4(v_color * (u_shading.x + u_shading.y * lambert), 1.0);
    gl_FragDepth = 0.5 * (u_depthAB.x + u_depthAB.y / hit.z) + 0.5;
}
)";

inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // camera frame [m]
layout(location = 1) in vec3 a_normal;    // camera frame, unit
layout(location = 2) in vec3 a_color;
uniform mat4 u_proj;
out vec3 v_position;
out vec3 v_normal;
flat out vec3 v_color;
void main() {
    v_position = a_position;
    v_normal = a_normal;
    v_color = a_color;
    gl_Position = u_proj * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kMeshFragment = R"(#version 330 core
uniform vec2 u_shading;  // ambient, diffuse
in vec3 v_position;
in vec3 v_normal;
flat in vec3 v_color;
out vec4 o_color;
void main() {
    // Two-sided headlight: imported meshes may be wound either way, and cut-away views show inner faces.
    float lambert = abs(dot(normalize(v_normal), normalize(-v_position)));
    o_color = vec4(v_color * (u_shading.x + u_shading.y * lambert), 1.0);
}
)";

}  // namespace rasp::shaders
