// Binding indices shared by C++ and GLSL. This one file is compiled as C++ and is also pasted
// by ShaderProgram after the #version line of every shader, so a location or binding index
// is written once and the two sides cannot drift apart. Keep it plain ASCII and keep to what
// both preprocessors understand (#ifdef, #define, // comments).
#ifndef CRATER_RENDER_GL_BINDINGS_HPP
#define CRATER_RENDER_GL_BINDINGS_HPP

#ifdef __cplusplus
namespace crater::binding {
#define CRATER_BINDING(name, value) inline constexpr int name = value;
#else
#define CRATER_BINDING(name, value) const int name = value;
#endif

// Vertex attribute locations of the wall and overlay passes. The disk, photoelastic, chain and
// projectile passes have none: their vertex shaders read their body's record from the
// instance buffer at gl_VertexID / 6 ("vertex pulling"), because llvmpipe runs its whole
// vertex pipeline once per instance of an instanced draw, which costs ~0.6 us per disk.
CRATER_BINDING(kAttrPosition, 0)    // vec2 wall vertex [m] or overlay vertex [px]
CRATER_BINDING(kAttrTexel, 1)       // vec2 glyph atlas texel [texels]; negative = solid fill
CRATER_BINDING(kAttrColour, 2)      // vec4 overlay colour, normalised bytes

// Buffer and texture bindings.
CRATER_BINDING(kViewBlock, 0)       // uniform block View, one per frame
CRATER_BINDING(kContactBuffer, 1)   // shader storage: contact loads of the photoelastic pass
CRATER_BINDING(kInstanceBuffer, 2)  // shader storage: one record per disk, chain or projectile
CRATER_BINDING(kGlyphAtlasUnit, 0)  // texture unit of the overlay's glyph atlas (R8)
CRATER_BINDING(kColormapUnit, 1)    // texture unit of the colour map, 256 x 1 RGBA8

// Explicit uniform locations of per-pass values.
CRATER_BINDING(kUniformFringeValue, 0)  // photoelastic: fringe value f_sigma [N/m]

#ifdef __cplusplus
/// The View block as laid out by std140: three vec4 then a float, padded to 16 bytes.
struct ViewBlock {
  float world_to_ndc[4];   ///< ndc = world * xy + zw, world relative to the view centre [m]
  float pixel_to_ndc[4];   ///< ndc = pixel * xy + zw, pixels from the image's top-left corner
  float pixels_per_metre;  ///< [px/m]
  float padding[3];
};
}  // namespace crater::binding
#else
layout(std140, binding = kViewBlock) uniform View {
  vec4 world_to_ndc;
  vec4 pixel_to_ndc;
  float pixels_per_metre;
} view;

// Corner k of the two triangles (0-1-2, 0-2-3 of a square) that vertex k of a body's six
// draws, in [-1, 1]^2.
vec2 quadCorner(int k) {
  const vec2 kCorners[6] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0),
                                  vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
  return kCorners[k];
}
#endif

#undef CRATER_BINDING
#endif
