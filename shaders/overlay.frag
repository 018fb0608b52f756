#version 450 core
// Solid fills, or glyphs: glyph quads sit on whole pixels, so each pixel centre lands inside
// exactly one atlas texel and texelFetch gives FreeType's own anti-aliased coverage.
in vec2 atlas_texel;
flat in vec4 fill;

layout(binding = kGlyphAtlasUnit) uniform sampler2D atlas;

layout(location = 0) out vec4 colour;

void main() {
  float alpha = fill.a;
  if (atlas_texel.x >= 0.0) alpha *= texelFetch(atlas, ivec2(floor(atlas_texel)), 0).r;
  if (alpha <= 0.0) discard;
  colour = vec4(fill.rgb, alpha);
}
