// cam_clip_position for cameras whose raster capture is subdivided (no lines_image_to_lines):
// the vertex at its projected pixel with w = its depth, since the subdivision predicts where the
// rasterizer draws an edge's midpoint from that; reverse-Z, 1 at near (cam.eye_near.w) and 0 at
// far (cam.right_far.w), over an image of cam.image.xy pixels. Vertices without a projection go
// behind the near plane, which clips their triangles. Include after cam_project.
vec4 cam_clip_position(vec3 p) {
  vec2 pixel;
  float depth;
  if (!cam_project(p, pixel, depth)) return vec4(0.0, 0.0, -1.0, 1.0);
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4((2.0 * pixel / cam.image.xy - 1.0) * depth, n * (f - depth) / (f - n), depth);
}
