#version 450 core
// One flat colour for every wall; edges are axis-aligned, so no anti-aliasing is needed.
layout(location = 0) out vec4 colour;

void main() { colour = vec4(0.30, 0.31, 0.33, 1.0); }
