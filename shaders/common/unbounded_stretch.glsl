// The stretch bound of the search (common/stretch_walk.glsl) for cameras that declare none of
// their own (CAM_STRETCH_BOUND): the trivial one, the whole plane and every depth, as
// Camera::stretch_bound's default (cameras/camera.h). hierarchical walks stretches only on
// cameras with CameraCaps::stretch_bound, so on the others it is never reached.
#ifndef CAM_STRETCH_BOUND
bool cam_stretch_bound(vec3 origin, vec3 dir, float t0, float t1, out vec4 box, out vec2 depth) {
  box = vec4(-3.0e38, -3.0e38, 3.0e38, 3.0e38);
  depth = vec2(-3.0e38, 3.0e38);
  return true;
}
#endif
