// The scene's GLSL 3.30 programs (internal to hud/scene). One lighting model for every surface:
// a sun (Lambert) with a shadow map (one tap, the sampler's linear compare filters 2x2), a sky
// ambient term, and exponential distance fog towards the horizon's colour.
#pragma once

namespace hudsim::scene::shaders {

// Shared by the lit programs. The fog is computed per vertex (HUDSIM_SCENE_FOG, vertex stages);
// per pixel: the sun with its shadow and the sky light (HUDSIM_SCENE_LIGHTING, fragment stages).
// Per-pixel work is what llvmpipe pays for, four times over with MSAA: keep it short.
#define HUDSIM_SCENE_FOG                                                                          \
  "uniform vec3 eye;\n"                                                                           \
  "uniform float fog_density;\n"                                                                  \
  "float fog_of(vec3 world) { return clamp(1.0 - exp(-fog_density * length(world - eye)), 0.0, 1.0); }\n"
#define HUDSIM_SCENE_LIGHTING                                                                     \
  "uniform vec3 sun_dir;\n"                                                                       \
  "uniform vec3 fog_rgb;\n"                                                                       \
  "uniform sampler2DShadow shadow_map;\n"                                                         \
  "uniform int use_shadow;\n"                                                                     \
  "float sun_visibility(vec4 ls) {\n"                                                             \
  "  if (use_shadow == 0) return 1.0;\n"                                                          \
  "  vec3 p = ls.xyz / ls.w * 0.5 + 0.5;\n"                                                       \
  "  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;\n"      \
  "  return texture(shadow_map, vec3(p.xy, p.z - 0.0015));  /* linear compare: 2x2 PCF */\n"     \
  "}\n"                                                                                           \
  "vec3 shade(vec3 albedo, vec3 n, float fog, vec4 ls) {\n"                                       \
  "  float lambert = max(dot(n, sun_dir), 0.0);\n"                                                \
  "  float sky = 0.65 + 0.35 * n.z;\n"                                                            \
  "  vec3 lit = albedo * (vec3(1.0, 0.96, 0.88) * 0.85 * lambert * sun_visibility(ls) +\n"       \
  "                       vec3(0.55, 0.62, 0.75) * 0.42 * sky);\n"                                \
  "  return mix(lit, fog_rgb, fog);\n"                                                            \
  "}\n"

// Body meshes: per-vertex colour, one model matrix per body.
inline constexpr const char* kMeshVertex = "#version 330 core\n" HUDSIM_SCENE_FOG R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
uniform mat4 model;
uniform mat4 view_proj;
uniform mat4 light_view_proj;
out vec3 v_normal;
out vec3 v_to_eye;
out vec3 v_colour;
out vec4 v_light;
out float v_fog;
void main() {
  vec4 w = model * vec4(position, 1.0);
  v_to_eye = eye - w.xyz;
  v_normal = mat3(model) * normal;
  v_colour = colour;
  v_light = light_view_proj * w;
  v_fog = fog_of(w.xyz);
  gl_Position = view_proj * w;
}
)";
inline constexpr const char* kMeshFragment = "#version 330 core\n" HUDSIM_SCENE_LIGHTING R"(
in vec3 v_normal;
in vec3 v_to_eye;
in vec3 v_colour;
in vec4 v_light;
in float v_fog;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  if (dot(n, v_to_eye) < 0.0) n = -n;  // two-sided: the normal towards the viewer
  frag = vec4(shade(v_colour, n, v_fog, v_light), 1.0);
}
)";

// Depth only, from the sun (shadow casters).
inline constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model;
uniform mat4 light_view_proj;
void main() { gl_Position = light_view_proj * model * vec4(position, 1.0); }
)";
inline constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// The ground and the sand: soil where the sand is thin, sand where it is deep; a faint 1 m grid
// on the soil; the dump zone and the pile painted on by rectangle, looked at only inside their
// common bounds: the renderer writes one call per mark, with its rectangle as constants, in place
// of /*MARKS*/ (llvmpipe runs a loop over uniform arrays far slower). The soil's two-tone variation is per vertex.
inline constexpr const char* kTerrainVertex = "#version 330 core\n" HUDSIM_SCENE_FOG R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float depth;
uniform mat4 view_proj;
uniform mat4 light_view_proj;
out vec3 v_normal;
out vec2 v_xy;
out float v_depth;
out vec4 v_light;
out float v_fog;
out float v_patch;
void main() {
  vec2 p = position.xy;
  v_xy = p;
  v_normal = normal;
  v_depth = depth;
  v_light = light_view_proj * vec4(position, 1.0);
  v_fog = fog_of(position);
  v_patch = 0.5 + 0.5 * sin(p.x * 0.9 + sin(p.y * 0.7)) * sin(p.y * 0.8 + 0.5 * sin(p.x * 0.6));
  gl_Position = view_proj * vec4(position, 1.0);
}
)";
inline constexpr const char* kTerrainFragment = "#version 330 core\n" HUDSIM_SCENE_LIGHTING R"(
in vec3 v_normal;
in vec2 v_xy;
in float v_depth;
in vec4 v_light;
in float v_fog;
in float v_patch;
uniform vec4 mark_bounds;    // all marks' rectangles, x0, y0, x1, y1
uniform float line_scale;    // grid line weight (0: no grid)
out vec4 frag;
// 1 inside a band of width w along the rectangle's border, 0 elsewhere (anti-aliased over aa).
float border(vec2 p, vec4 r, float w, float aa) {
  vec2 lo = p - r.xy, hi = r.zw - p;
  float inside = min(min(lo.x, lo.y), min(hi.x, hi.y));
  return clamp(inside / aa + 0.5, 0.0, 1.0) * clamp((w - inside) / aa + 0.5, 0.0, 1.0);
}
// The dump zone: a blue tint inside, blue and white dashes along the border.
vec3 zone_mark(vec3 albedo, vec2 p, vec4 r, float aa) {
  float inside = step(r.x, p.x) * step(p.x, r.z) * step(r.y, p.y) * step(p.y, r.w);
  albedo = mix(albedo, vec3(0.10, 0.45, 0.95), 0.18 * inside);
  float dash = step(0.5, fract(p.x + p.y));
  return mix(albedo, mix(vec3(0.95), vec3(0.05, 0.40, 0.95), dash), border(p, r, 0.22, aa));
}
// A pile's footprint: red dashes.
vec3 pile_mark(vec3 albedo, vec2 p, vec4 r, float aa) {
  float dash = step(0.5, fract((p.x - p.y) * 1.5));
  return mix(albedo, vec3(0.92, 0.25, 0.10), dash * border(p, r, 0.12, aa));
}
void main() {
  vec2 p = v_xy;
  vec2 fw = max(fwidth(p), vec2(1e-4));
  vec2 g = abs(fract(p + 0.5) - 0.5) / fw;
  float grid = 1.0 - clamp(min(g.x, g.y), 0.0, 1.0);
  vec3 soil = vec3(0.34, 0.36, 0.22) * ((0.9 + 0.14 * v_patch) * (1.0 - 0.18 * grid * line_scale));
  vec3 sand = vec3(0.80, 0.66, 0.42) * (0.94 + 0.06 * v_patch);
  vec3 albedo = mix(soil, sand, clamp((v_depth - 0.004) * 27.8, 0.0, 1.0));
  if (p.x >= mark_bounds.x && p.y >= mark_bounds.y && p.x <= mark_bounds.z && p.y <= mark_bounds.w) {
    float aa = max(fw.x, fw.y);
    /*MARKS*/
  }
  frag = vec4(shade(albedo, normalize(v_normal), v_fog, v_light), 1.0);
}
)";

// Sand particles: one low-poly sphere, instanced at each particle's centre.
inline constexpr const char* kParticleVertex = "#version 330 core\n" HUDSIM_SCENE_FOG R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 centre;
uniform mat4 view_proj;
uniform mat4 light_view_proj;
uniform float radius;
out vec3 v_normal;
out vec4 v_light;
out float v_fog;
void main() {
  vec3 w = centre + radius * position;
  v_normal = position;
  v_light = light_view_proj * vec4(w, 1.0);
  v_fog = fog_of(w);
  gl_Position = view_proj * vec4(w, 1.0);
}
)";
inline constexpr const char* kParticleFragment = "#version 330 core\n" HUDSIM_SCENE_LIGHTING R"(
in vec3 v_normal;
in vec4 v_light;
in float v_fog;
out vec4 frag;
void main() { frag = vec4(shade(vec3(0.74, 0.58, 0.34), normalize(v_normal), v_fog, v_light), 1.0); }
)";

// The sky: a full-screen triangle; the colour from the view ray's elevation, and the sun's disc.
// The ray (far point minus near point of the pixel) is an affine function of the pixel's position,
// so it is computed at the three corners and interpolated, exactly; per pixel only the colour.
// s^64 by squaring. (Per pixel, the unprojection and pow(s, 64) cost ~7 ms of CPU a 1280x720
// frame on llvmpipe, a quarter of the single-sampled frame.)
inline constexpr const char* kSkyVertex = R"(#version 330 core
uniform mat4 inv_view_proj;
out vec3 v_ray;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  vec4 a = inv_view_proj * vec4(p, -1.0, 1.0);
  vec4 b = inv_view_proj * vec4(p, 1.0, 1.0);
  v_ray = b.xyz / b.w - a.xyz / a.w;
  gl_Position = vec4(p, 0.9999, 1.0);
}
)";
inline constexpr const char* kSkyFragment = R"(#version 330 core
in vec3 v_ray;
uniform vec3 sun_dir;
uniform vec3 fog_rgb;
out vec4 frag;
void main() {
  vec3 d = normalize(v_ray);
  float up = clamp(d.z, 0.0, 1.0);
  vec3 zenith = vec3(0.22, 0.45, 0.80);
  vec3 sky = mix(fog_rgb, zenith, pow(up, 0.55));
  float s = max(dot(d, sun_dir), 0.0);
  float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8, s32 = s16 * s16;
  sky += vec3(1.0, 0.92, 0.75) * (smoothstep(0.9990, 0.9996, s) + 0.25 * (s32 * s32));
  if (d.z < 0.0) sky = mix(fog_rgb, vec3(0.36, 0.37, 0.30), clamp(-d.z * 4.0, 0.0, 1.0));
  frag = vec4(sky, 1.0);
}
)";

// The path so far (top camera): a flat ribbon of one colour.
inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view_proj;
void main() { gl_Position = view_proj * vec4(position, 1.0); }
)";
inline constexpr const char* kFlatFragment = R"(#version 330 core
uniform vec3 colour;
out vec4 frag;
void main() { frag = vec4(colour, 1.0); }
)";

#undef HUDSIM_SCENE_LIGHTING
#undef HUDSIM_SCENE_FOG

}  // namespace hudsim::scene::shaders
