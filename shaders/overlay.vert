#version 450 core
// Overlay: triangles in pixels from the image's top-left corner.
layout(location = kAttrPosition) in vec2 position;  // [px]
layout(location = kAttrTexel) in vec2 texel;        // glyph atlas [texels]; < 0: solid
layout(location = kAttrColour) in vec4 colour;

out vec2 atlas_texel;
flat out vec4 fill;

void main() {
  atlas_texel = texel;
  fill = colour;
  gl_Position = vec4(position * view.pixel_to_ndc.xy + view.pixel_to_ndc.zw, 0.0, 1.0);
}
