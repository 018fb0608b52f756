#version 450 core
// Walls: plain triangles in world coordinates.
layout(location = kAttrPosition) in vec2 position;  // [m], relative to the view centre

void main() {
  gl_Position = vec4(position * view.world_to_ndc.xy + view.world_to_ndc.zw, 0.0, 1.0);
}
