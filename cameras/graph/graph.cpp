#include "cameras/graph/graph.h"

#include <algorithm>

#include "cameras/graph/frustum_graph.h"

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
    std::vector<ParamSpec> specs = PinholeCamera<double>::reference_specs();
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

namespace {

// The parameters with the root eye moved to the origin: the graph is built there, where its
// planes' offsets are lengths in the scene rather than its distance from the world origin.
// Built in world coordinates, the plane-to-plane projections multiply those distances, and 1e4
// from the origin rounding alone made the split's two sides overlap.
ResolvedParams around_root_eye(const ResolvedParams& p, const glm::dvec3& eye) {
  ParamSet moved(SourceLocation{"the graph camera around its root eye"});
  for (const auto& [key, v] : p.values()) moved.set(key, v.value, v.where);
  for (const char* key : {"position", "look_at", "anchor"})
    moved.set(key, p.get_vec3(key) - eye, p.where(key));
  return resolve(GraphCamera<double>::parameters(), moved, "camera 'graph'");
}

}  // namespace

template <typename T>
GraphCamera<T>::GraphCamera(const ResolvedParams& p)
    : TextCamera<T, device_math::GraphMath>(p), root_(p) {
  const glm::dvec3 eye = PinholeCamera<double>(p).frame().eye;
  const ResolvedParams local = around_root_eye(p, eye);
  const PinholeCamera<double> root(local);
  try {
    const FrustumGraph graph(root, parse_graph_ops(p.get_string("ops")), anchor_frame(root, local));
    frusta_ = graph.frusta.moved(eye).template cast<T>();
  } catch (const Error& e) {
    p.fail("ops", e.what());
  }
  math_ = make_graph_math(frusta_, root_);
}

template <typename T>
PixelRay<T> GraphCamera<T>::ray(const Vec2<T>& pixel) const {
  const T g = frusta_.guard_px;
  if (!(pixel.x >= -g && pixel.y >= -g && pixel.x <= T(this->width_) + g &&
        pixel.y <= T(this->height_) + g))  // false for NaN
    return PixelRay<T>::none(this->near_, this->far_);
  return walk_graph_ray(math_, pixel, root_.ray(pixel).segments[0]);
}

template <typename T>
std::vector<Vec4<T>> GraphCamera<T>::capture_piece_bounds(int piece) const {
  std::vector<Vec4<T>> planes;
  for (int k = 0; k < math_.graph_bound_count(piece); ++k)
    planes.push_back(math_.graph_bound(piece, k));
  return planes;
}

template <typename T>
std::vector<uint32_t> GraphCamera<T>::shader_constants() const {
  // graph.glsl's loop bounds: frusta, and the most clip planes and chain nodes of any of them.
  std::vector<uint32_t> constants(device::kGraphConstantCount);
  constants[device::kGraphPiecesConstant] = uint32_t(math_.kGraphPieces);
  constants[device::kGraphClipsConstant] = uint32_t(math_.kGraphClips);
  constants[device::kGraphChainConstant] = uint32_t(math_.kGraphChain);
  return constants;
}

template class GraphCamera<float>;
template class GraphCamera<double>;

}  // namespace occam
