// Graph camera (cameras/graph: graph.h has the model, frustum_graph.cpp builds the frusta), in
// the dialect of device_dialect.h: its kernels compile this text and the C++ camera includes it
// (GraphMath), so its queries are written once. What only the kernels run sits outside
// __cplusplus.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#ifndef __cplusplus
#include "device_interface.h"
#include "device_dialect.h"

// The sizes this camera's tables use (GraphCamera::shader_constants): loops run to these known
// bounds, which the compiler unrolls, and without early exits. On lavapipe that halves the cost
// of a projection through one or two frusta against loops bounded by values read from the block
// with early exits, and doubles it through six (every frustum is tested). Unused clip slots are
// zero planes, which every point passes, so each piece may loop over the largest clip count.
layout(constant_id = kGraphPiecesConstant) const int kGraphPieces = kGraphMaxPieces;
layout(constant_id = kGraphClipsConstant) const int kGraphClips = kGraphMaxClips;
layout(constant_id = kGraphChainConstant) const int kGraphChain = kGraphMaxChain;

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { GraphBlock cam; };

// Raster capture draws every frustum as its own instance: its matrix places the vertex, its
// planes clip, and the fragment stage computes the polyline depth.
#define CAM_CAPTURE_PIECES 1

// Perspective DDA runs frustum by frustum (see Camera::projective_spans).
#define CAM_PROJECTIVE_PIECES 1
#define CAM_PIECE_MAP 1
#define CAM_MAX_SPANS kGraphMaxPieces

// The unit roundoff of the arithmetic (C++: of real).
float graph_epsilon() { return 1.1920929e-7; }
#endif

#include "common/view_frame.glsl"
#include "common/pinhole_math.glsl"

real graph_plane(vec4 plane, vec3 x) { return dot(vec3(plane), x) + plane.w; }

// World point -> (u w, v w, w) of the root image, through piece i's projective map.
vec3 graph_image_h(int i, vec3 x) {
  return vec3(graph_plane(cam.pieces[i].rows[0], x), graph_plane(cam.pieces[i].rows[1], x),
              graph_plane(cam.pieces[i].rows[2], x));
}

bool graph_in_image(vec2 pixel, real band) {
  return pixel.x >= -band && pixel.y >= -band && pixel.x <= cam.image.x + band &&
         pixel.y <= cam.image.y + band;  // false for NaN
}

// How deep x lies inside piece i by its clip planes: their least value (normalized, so world
// units; negative outside; 1e30 for a piece without clip planes).
real graph_clip_slack(int i, vec3 x) {
  real slack = real(1e30);
  int clips = int(cam.pieces[i].counts.x);
  for (int k = 0; k < kGraphClips; ++k)
    if (k < clips) slack = min(slack, graph_plane(cam.pieces[i].clips[k], x));
  return slack;
}

// Whether x lies in front of piece i's eye and images inside the guarded rectangle.
bool graph_images_inside(int i, vec3 x) {
  vec3 h = graph_image_h(i, x);
  real band = cam.counts.z + real(32) * graph_epsilon() * (cam.image.x + cam.image.y);
  return h.z > real(0) && graph_in_image(vec2(h) / h.z, band);
}

// The piece x lies deepest in, if that is within rounding of it; -1 outside every frustum.
// Deepest, not the first within rounding: beside a split seam the first would take a point
// up to the rounding tolerance into its neighbour, and float (whose tolerance is a thousandth of
// a pixel wide) would image it through the wrong frustum where double does not. Ties within
// double's rounding (a point on a plane two pieces share) go to the first: the frustum in front
// of a bend plane, child 0 of a split, as a pixel on the split's line does (graph_step). In
// float that margin is below a unit of rounding, so float compares strictly.
int graph_locate(vec3 x) {
  real reach = length(x - vec3(cam.eye_near)) + real(1);
  real tie = real(32) * real(2.220446e-16) * reach;
  int found = -1;
  real best = real(-32) * graph_epsilon() * reach;
  for (int i = 0; i < kGraphPieces; ++i) {
    // The clip planes first: a piece they do not put deepest cannot win, so only a piece that
    // could is projected for the image test.
    real slack = graph_clip_slack(i, x);
    if ((found < 0 ? slack >= best : slack > best + tie) && graph_images_inside(i, x)) {
      found = i;
      best = slack;
    }
  }
  return found;
}

// The polyline's length back to the root (the root leg in z); false where the chain breaks.
bool graph_depth(int i, vec3 x, OUT(real) depth) {
  depth = real(0);
  int n = int(cam.pieces[i].counts.y);
  for (int k = 0; k < kGraphChain; ++k) {
    if (k >= n) break;
    int j = int(cam.pieces[i].chain[k / 4][k % 4]);
    vec3 e = vec3(cam.nodes[j].eye_exit);
    vec4 entry = cam.nodes[j].entry;
    real along = dot(vec3(entry), x - e);
    if (!(along > real(0))) return false;
    vec3 q = e + (x - e) * (-graph_plane(entry, e) / along);
    depth += length(x - q);
    x = q;
  }
  depth += dot(vec3(cam.forward), x - vec3(cam.eye_near));
  return !isinf(depth) && !isnan(depth);
}

bool cam_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) {
  pixel = vec2(0);
  depth = real(0);
  int i = graph_locate(p);
  if (i < 0 || !graph_depth(i, p, depth) || !cam_in_depth_range(depth)) return false;
  vec3 h = graph_image_h(i, p);
  pixel = vec2(h) / h.z;
  return !any(isinf(pixel)) && !any(isnan(pixel));
}

// One step along the polyline of `pixel` at `node`, whose leg is origin + depth per_depth from
// depth `begin`: a split passes to the child on the pixel's side of the split's line in the
// image (or, where the node has no one line, the child the leg's direction points to; or child
// `side`, 0 or 1, when the caller gives one); a bend or merge passes to the child's leg from where this leg
// crosses the exit plane, never behind the leg's start (rounding can put the crossing there; NaN
// also reads as the start). Returns 0 where the polyline ends in this node (nothing changed), 1
// after a split, 2 after a new leg (which begins at the new `begin`).
// The line decides to the rounding of the pixel itself; the leg's direction only to that of a
// direction, some 1e-7 rad, which is 1e-7 fx pixels (a thousandth of a pixel in narrow views).
int graph_step(INOUT(int) node, vec2 pixel, INOUT(vec3) origin, INOUT(vec3) per_depth,
               INOUT(real) begin, int side) {
  int exit = int(cam.nodes[node].eye_exit.w);
  vec4 plane = cam.nodes[node].exit_plane;
  vec4 links = cam.nodes[node].links;
  if (exit == 2) {
    vec4 seam = cam.nodes[node].seam;
    bool by_line = seam.x != real(0) || seam.y != real(0);
    // A pixel within double's rounding of the line goes to child 0, as graph_locate does.
    real on_line = real(4) * real(2.220446e-16) * (max(abs(pixel.x), abs(pixel.y)) + real(1));
    bool first = side >= 0 ? side == 0
                 : by_line ? dot(vec2(seam), pixel - vec2(seam.z, seam.w)) >= -on_line
                           : dot(vec3(plane), per_depth) >= real(0);
    node = int(first ? links.x : links.y);
    return 1;
  }
  if (exit != 1) return 0;
  real rate = dot(vec3(plane), per_depth);
  real raw = -graph_plane(plane, origin) / rate;
  real cross = raw > begin ? raw : begin;
  if (!(rate > real(0)) || !(cross < cam.right_far.w)) return 0;
  vec3 q = origin + cross * per_depth;
  vec3 d = q - vec3(cam.nodes[int(links.x)].eye_exit);
  real len = length(d);
  if (!(len > real(0)) || isinf(len)) return 0;
  per_depth = d / len;
  origin = q - cross * per_depth;
  begin = cross;
  node = int(links.x);
  return 2;
}

// Follows the pixel's polyline from the root pinhole's ray to the leg that holds `depth`.
bool cam_unproject(vec2 pixel, real depth, OUT(vec3) p) {
  p = vec3(0);
  if (!cam_in_depth_range(depth) || !graph_in_image(pixel, cam.counts.z)) return false;
  vec3 origin = vec3(cam.eye_near);
  vec3 per_depth = ppc_per_depth(pixel);  // not unproject minus the eye, which cancels far out
  real begin = cam.eye_near.w;
  int node = 0;
  for (int step = 0; step < 2 * kGraphMaxNodes; ++step) {
    int node_was = node;
    vec3 origin_was = origin, per_depth_was = per_depth;
    real begin_was = begin;
    int moved = graph_step(node, pixel, origin, per_depth, begin, -1);
    if (moved == 0) break;
    if (moved == 2 && depth <= begin) {  // depth lies on the leg before the crossing
      node = node_was;
      origin = origin_was;
      per_depth = per_depth_was;
      begin = begin_was;
      break;
    }
  }
  p = origin + depth * per_depth;
  return !any(isinf(p)) && !any(isnan(p));
}

// The quotient rule on u = h.x / h.z, v = h.y / h.z: one projective map per frustum.
bool cam_ray_speed(vec3 p, vec3 dir, OUT(real) speed) {
  speed = real(0);
  real len = length(dir);
  int i = graph_locate(p);
  real depth;
  if (i < 0 || !(len > real(0)) || isinf(len) || !graph_depth(i, p, depth) ||
      !cam_in_depth_range(depth))
    return false;
  vec3 h = graph_image_h(i, p);
  vec3 d = dir / len;
  vec3 dh = vec3(dot(vec3(cam.pieces[i].rows[0]), d), dot(vec3(cam.pieces[i].rows[1]), d),
                 dot(vec3(cam.pieces[i].rows[2]), d));
  speed = length((vec2(dh) * h.z - vec2(h) * dh.z) / (h.z * h.z));
  return !isinf(speed) && !isnan(speed);
}

real cam_depth(vec3 p) {
  vec2 pixel;
  real depth;
  return cam_project(p, pixel, depth) ? depth : cam.right_far.w;
}

bool cam_piece_depth(vec3 p, int piece, OUT(real) depth) {
  return graph_depth(piece, p, depth) && cam_in_depth_range(depth);
}

// The root frustum's depth is its z, a multiple of its w (Camera::depth_affine_in_w).
bool cam_depth_affine_in_w(int piece) { return int(cam.pieces[piece].counts.y) == 0; }

// Half-space k of a piece's bounds: its clips, then w > 0 and the guarded image rectangle.
vec4 graph_bound(int i, int k) {
  int clips = int(cam.pieces[i].counts.x);
  if (k < clips) return cam.pieces[i].clips[k];
  vec4 r0 = cam.pieces[i].rows[0], r1 = cam.pieces[i].rows[1], r2 = cam.pieces[i].rows[2];
  real band = cam.counts.z;
  k -= clips;
  if (k == 0) return r2;
  if (k == 1) return r0 + band * r2;
  if (k == 2) return (cam.image.x + band) * r2 - r0;
  if (k == 3) return r1 + band * r2;
  return (cam.image.y + band) * r2 - r1;
}
int graph_bound_count(int i) { return int(cam.pieces[i].counts.x) + 5; }

// The stretches of origin + t dir, t in [t0, t1], inside each frustum (Cyrus-Beck against its
// bounds), in order of t; frusta are convex and disjoint, so the ray meets each at most once.
int cam_projective_spans(vec3 origin, vec3 dir, real t0, real t1,
                         OUT_ARRAY(vec3, spans, CAM_MAX_SPANS)) {
  int count = 0;
  for (int i = 0; i < int(cam.counts.y); ++i) {
    vec2 span = vec2(t0, t1);
    for (int k = 0; k < graph_bound_count(i); ++k) {
      vec4 plane = graph_bound(i, k);
      real at0 = graph_plane(plane, origin), rate = dot(vec3(plane), dir);
      if (rate == real(0)) {
        if (at0 < real(0)) span.y = span.x;
        continue;
      }
      real cross = -at0 / rate;
      if (rate > real(0))
        span.x = max(span.x, cross);
      else
        span.y = min(span.y, cross);
    }
    if (!(span.y > span.x)) continue;
    // Insertion by start: frusta are disjoint, so spans never overlap.
    int j = count++;
    for (; j > 0 && spans[j - 1].x > span.x; --j) spans[j] = spans[j - 1];
    spans[j] = vec3(span, real(i));
  }
  return count;
}

bool cam_project_in_piece(vec3 x, int piece, OUT(vec2) pixel, OUT(real) w, OUT(real) depth) {
  vec3 h = graph_image_h(piece, x);
  pixel = vec2(0);
  w = h.z;
  depth = real(0);
  if (!(h.z > real(0)) || !graph_depth(piece, x, depth)) return false;
  pixel = vec2(h) / h.z;
  return !any(isinf(pixel)) && !any(isnan(pixel));
}

#ifndef __cplusplus
vec4 cam_piece_clip_position(vec3 p, int piece) {
  vec3 h = graph_image_h(piece, p);
  return vec4(2.0 * h.xy / cam.image.xy - h.z, 0.5 * h.z, h.z);
}

float cam_piece_clip_distance(vec3 p, int piece, int k) {
  return k < int(cam.pieces[piece].counts.x) ? graph_plane(cam.pieces[piece].clips[k], p) : 1.0;
}

vec4 cam_clip_position(vec3 p) { return cam_piece_clip_position(p, 0); }
#endif

#endif
