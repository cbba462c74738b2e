#include "cameras/graph/graph.h"

#include <algorithm>
#include <memory>

#include "cameras/graph/frustum_graph.h"
#include "cameras/std140.h"

namespace occam {

namespace {

// The default graph: the image split down the middle, each half bent behind a plane near the
// anchor toward an eye further back on the split plane, and the halves merged again beyond.
constexpr const char* kDefaultOps =
    "split root normal=[1, 0, 0] -> right left; "
    "bend right point=[0, 0, -0.3] normal=[0, 0, 1] eye=[0, 0, -6] -> right_behind; "
    "bend left point=[0, 0, 0.2] normal=[0, 0, 1] eye=[0, 0, -7] -> left_behind; "
    "merge right_behind left_behind point=[0, 0, 0.8] normal=[0, 0, 1] eye=[0, 0, -2] -> beyond";

}  // namespace

template <typename T>
std::vector<NamedParams> GraphCamera<T>::contract_parameter_sets() {
  // graph_occluder.toml's split graph.
  ParamSet split(SourceLocation{"graph contract set 'split_bend'"});
  split.set("ops", std::string("split root normal=[1, 0, 0] -> right left; "
                               "bend right point=[0, 0, -1] normal=[0, 0, 1] "
                               "eye=[-0.68, 0.52, -2.4] -> r2; "
                               "bend left point=[0, 0, -1] normal=[0, 0, 1] "
                               "eye=[-0.34, 0.26, -2.4] -> l2"));
  return {{"split_bend", split}};
}

namespace {

AnchorFrame anchor_frame(const PinholeCamera<double>& root, const ResolvedParams& p) {
  AnchorFrame f;
  f.origin = p.get_vec3("anchor");
  f.x = root.frame().right;
  f.y = -root.frame().down;
  f.z = root.frame().forward;
  f.unit = p.get_float("bounding_radius");
  return f;
}

}  // namespace

template <typename T>
const ParamTable& GraphCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = PinholeCamera<double>::parameters().specs();
    specs.push_back({"anchor", ParamType::kVec3, glm::dvec3(0, 0, 0),
                     "origin of the frame operations are written in (world): the object's centre"});
    specs.push_back({"bounding_radius", ParamType::kFloat, 1.0,
                     "unit length of that frame (world): the object's bounding radius", 0.0, 1e12,
                     true});
    specs.push_back({"ops", ParamType::kString, std::string(kDefaultOps),
                     "operations, one per line or ';'-separated: 'split NODE normal=[..] -> A B', "
                     "'bend NODE point=[..] normal=[..] eye=[..] -> NEW', 'merge A B point=[..] "
                     "normal=[..] eye=[..] -> NEW'; in the anchor frame (x right, y up, z "
                     "forward); A takes the side the split normal points to; a bend or merge "
                     "normal points the way the rays go; the root is 'root'"});
    return ParamTable(std::move(specs));
  }();
  return table;
}

template <typename T>
GraphCamera<T>::GraphCamera(const ResolvedParams& p) : FrameCamera<T>(p), root_(p) {
  const PinholeCamera<double> root(p);
  try {
    const FrustumGraph graph(root, parse_graph_ops(p.get_string("ops")), anchor_frame(root, p));
    frusta_ = graph.frusta.cast<T>();
  } catch (const Error& e) {
    p.fail("ops", e.what());
  }
}

template <typename T>
bool GraphCamera<T>::in_image(const Vec2<T>& pixel) const {
  const T g = frusta_.guard_px;
  return pixel.x >= -g && pixel.y >= -g && pixel.x <= T(this->width_) + g &&
         pixel.y <= T(this->height_) + g;  // false for NaN
}

template <typename T>
std::optional<std::pair<const GraphPiece<T>*, T>> GraphCamera<T>::locate(
    const Vec3<T>& world) const {
  if (!is_finite(world)) return std::nullopt;
  const int i = locate_piece(frusta_, world);
  if (i < 0) return std::nullopt;
  const GraphPiece<T>& piece = frusta_.pieces[size_t(i)];
  const auto depth = piece_depth(frusta_, piece, world);
  if (!depth || !this->in_depth_range(*depth)) return std::nullopt;
  return std::pair{&piece, *depth};
}

template <typename T>
std::optional<ImagePoint<T>> GraphCamera<T>::project(const Vec3<T>& world) const {
  const auto at = locate(world);
  if (!at) return std::nullopt;
  const Vec3<T> h = homogeneous_image(*at->first, world);
  const ImagePoint<T> ip{{h.x / h.z, h.y / h.z}, at->second};
  if (!is_finite(ip.pixel)) return std::nullopt;
  return ip;
}

template <typename T>
PixelRay<T> GraphCamera<T>::ray(const Vec2<T>& pixel) const {
  if (!in_image(pixel)) return PixelRay<T>::none(this->near_, this->far_);
  return walk_graph_ray(frusta_, root_.ray(pixel).segments[0]);
}

template <typename T>
std::optional<Vec3<T>> GraphCamera<T>::unproject(const Vec2<T>& pixel, T depth) const {
  if (!this->in_depth_range(depth)) return std::nullopt;
  const PixelRay<T> r = ray(pixel);
  for (int k = 0; k < r.segment_count; ++k) {
    const RaySegment<T>& s = r.segments[size_t(k)];
    if (depth > s.depth_end && k + 1 < r.segment_count) continue;
    const Vec3<T> x = s.at(depth);
    if (!is_finite(x)) return std::nullopt;
    return x;
  }
  return std::nullopt;
}

template <typename T>
std::optional<T> GraphCamera<T>::ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const {
  const T len = glm::length(direction);
  const auto at = locate(world);
  if (!at || !(len > T(0)) || !std::isfinite(len)) return std::nullopt;
  const GraphPiece<T>& piece = *at->first;
  const Vec3<T> h = homogeneous_image(piece, world);
  const Vec3<T> d = direction / len;
  const Vec3<T> dh{glm::dot(Vec3<T>(piece.rows[0]), d), glm::dot(Vec3<T>(piece.rows[1]), d),
                   glm::dot(Vec3<T>(piece.rows[2]), d)};
  // The quotient rule on u = h.x / h.z, v = h.y / h.z: one projective map per frustum.
  const Vec2<T> velocity{(dh.x * h.z - h.x * dh.z) / (h.z * h.z),
                         (dh.y * h.z - h.y * dh.z) / (h.z * h.z)};
  const T speed = glm::length(velocity);
  if (!std::isfinite(speed)) return std::nullopt;
  return speed;
}

template <typename T>
std::vector<uint32_t> GraphCamera<T>::shader_constants() const {
  // graph.glsl's loop bounds: frusta, and the most clip planes and chain nodes of any of them.
  uint32_t clips = 0, chain = 0;
  for (const GraphPiece<T>& p : frusta_.pieces) {
    clips = std::max(clips, uint32_t(p.clip_count));
    chain = std::max(chain, uint32_t(p.chain_count));
  }
  std::vector<uint32_t> constants(device::kGraphConstantCount);
  constants[device::kGraphPiecesConstant] = uint32_t(frusta_.pieces.size());
  constants[device::kGraphClipsConstant] = clips;
  constants[device::kGraphChainConstant] = chain;
  return constants;
}

template <typename T>
int GraphCamera<T>::projective_spans(
    const Vec3<T>& origin, const Vec3<T>& dir, T t0, T t1,
    std::array<ProjectiveSpan<T>, Camera<T>::kMaxProjectiveSpans>& out) const {
  // Frusta are convex and disjoint, so the ray meets each in at most one interval.
  int n = 0;
  for (size_t i = 0; i < frusta_.pieces.size() && n < int(out.size()); ++i) {
    const ProjectiveSpan<T> span = clip_to_piece(frusta_, int(i), origin, dir, t0, t1);
    if (span.t_end > span.t_begin) out[size_t(n++)] = span;
  }
  std::sort(out.begin(), out.begin() + n,
            [](const auto& a, const auto& b) { return a.t_begin < b.t_begin; });
  return n;
}

template <typename T>
std::optional<ProjectivePoint<T>> GraphCamera<T>::project_in_piece(const Vec3<T>& world,
                                                                   int piece) const {
  const GraphPiece<T>& p = frusta_.pieces[size_t(piece)];
  const Vec3<T> h = homogeneous_image(p, world);
  const auto depth = piece_depth(frusta_, p, world);
  if (!(h.z > T(0)) || !depth) return std::nullopt;
  const ProjectivePoint<T> q{{h.x / h.z, h.y / h.z}, h.z, *depth};
  if (!is_finite(q.pixel)) return std::nullopt;
  return q;
}

template <typename T>
std::vector<std::byte> GraphCamera<T>::pack_std140() const {
  // Unused node and piece slots stay zero.
  const auto plane = [](const Vec4<T>& v) { return block_vec4(v.x, v.y, v.z, v.w); };
  auto block = std::make_unique<device::GraphBlock>();
  root_.write_pinhole_members(*block);
  block->counts =
      block_vec4(double(frusta_.nodes.size()), double(frusta_.pieces.size()), frusta_.guard_px);
  for (size_t i = 0; i < frusta_.nodes.size(); ++i) {
    const GraphNode<T>& n = frusta_.nodes[i];
    device::GraphNodeBlock& b = block->nodes[i];
    b.eye_exit = block_vec3_w(n.eye, double(int(n.exit)));
    b.entry = plane(n.entry);
    b.exit_plane = plane(n.exit_plane);
    b.links = block_vec4(n.child[0], n.child[1], n.has_entry ? 1.0 : 0.0);
  }
  for (size_t i = 0; i < frusta_.pieces.size(); ++i) {
    const GraphPiece<T>& p = frusta_.pieces[i];
    device::GraphPieceBlock& b = block->pieces[i];
    for (size_t k = 0; k < p.rows.size(); ++k) b.rows[k] = plane(p.rows[k]);
    b.counts = block_vec4(p.clip_count, p.chain_count, p.node);
    for (size_t k = 0; k < p.clips.size(); ++k) b.clips[k] = plane(p.clips[k]);
    for (int k = 0; k < p.chain_count; ++k) b.chain[k / 4][k % 4] = float(p.chain[size_t(k)]);
  }
  return block_bytes(*block);
}

template class GraphCamera<float>;
template class GraphCamera<double>;

}  // namespace occam
