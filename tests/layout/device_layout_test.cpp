// Holds the C++ side of every block the kernels read to the layout glslang gave it: each compiled
// kernel's reflection (spirv-cross --reflect) against offsetof and sizeof, as OCCAM_BLOCK records
// them from each block's one member list (shaders/device_interface.h; a camera's own block, in its
// shader text or there, through its registry entry). A member reordered, added, removed or
// retyped on one side, or a block declared without OCCAM_BLOCK, fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impostor/placement.h"
#include "shaders/camera_case.h"
#include "shaders/device_interface.h"
#include "support/test_cameras.h"
#include "util/process.h"

namespace occam::device {
namespace {

using nlohmann::json;

// The C++ side, by GLSL struct name: the shared blocks as device_interface.h and camera_case.h
// list them, and every suite camera's own as its registry entry gives them, so a new camera's
// block is compared with no edit here.
const std::map<std::string, BlockLayout>& cpp_layouts() {
  static const std::map<std::string, BlockLayout> table = [] {
    std::vector<BlockLayout> all = shared_block_layouts();
    for (BlockLayout& b : contract_block_layouts()) all.push_back(std::move(b));
    for (const CameraEntry& e : testing::suite_cameras())
      if (e.block_layouts)
        for (BlockLayout& b : e.block_layouts()) all.push_back(std::move(b));
    std::map<std::string, BlockLayout> by_name;
    for (BlockLayout& b : all) by_name.emplace(b.name, std::move(b));
    return by_name;
  }();
  return table;
}

std::vector<std::filesystem::path> spirv_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(OCCAM_SPIRV_DIR))
    if (e.path().extension() == ".spv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

json reflect(const std::filesystem::path& spv) {
  const ProcessResult r = run_process({OCCAM_SPIRV_CROSS, spv.string(), "--reflect"});
  if (!r.started || r.status != 0)
    throw std::runtime_error(spv.string() + ": spirv-cross --reflect failed: " + r.err);
  return json::parse(r.out);
}

size_t scalar_size(const std::string& type) {
  static const std::map<std::string, size_t> sizes = {
      {"float", 4},  {"int", 4},    {"uint", 4},   {"vec2", 8},   {"ivec2", 8},
      {"uvec2", 8},  {"vec3", 12},  {"ivec3", 12}, {"uvec3", 12}, {"vec4", 16},
      {"ivec4", 16}, {"uvec4", 16}, {"mat4", 64}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// One kernel's reflection: its struct types and the sizes the layout gave them.
class Reflection {
 public:
  explicit Reflection(const json& r) : types_(r.at("types")) {
    // A struct's size is the stride of an array of it, or the size of the block it fills.
    for (const auto& [id, type] : types_.items())
      for (const json& m : type.at("members"))
        if (m.contains("array_stride") && types_.contains(m.at("type").get<std::string>()))
          struct_size_[m.at("type").get<std::string>()] = m.at("array_stride").get<size_t>();
    for (const char* kind : {"ubos", "ssbos"})
      if (r.contains(kind))
        for (const json& block : r.at(kind)) {
          const json& members = types_.at(block.at("type").get<std::string>()).at("members");
          if (members.size() == 1 && !members[0].contains("array"))
            struct_size_[members[0].at("type").get<std::string>()] =
                block.at("block_size").get<size_t>();
        }
  }

  const json& types() const { return types_; }
  const json& type(const std::string& id) const { return types_.at(id); }
  bool is_struct(const std::string& type) const { return types_.contains(type); }
  std::string name(const std::string& id) const { return types_.at(id).at("name"); }
  size_t struct_size(const std::string& id) const {
    const auto it = struct_size_.find(id);
    return it == struct_size_.end() ? 0 : it->second;
  }
  size_t member_size(const json& m) const {
    const std::string type = m.at("type");
    size_t count = 1;
    if (m.contains("array")) {
      for (const json& n : m.at("array")) count *= n.get<size_t>();
      return count * m.at("array_stride").get<size_t>();
    }
    return is_struct(type) ? struct_size(type) : scalar_size(type);
  }

 private:
  json types_;
  std::map<std::string, size_t> struct_size_;
};

// Every difference between the GLSL struct `id` and the C++ struct of the same name.
std::vector<std::string> compare(const Reflection& r, const std::string& id,
                                 const BlockLayout& cpp) {
  std::vector<std::string> diffs;
  const std::string name = r.name(id);
  const json& members = r.type(id).at("members");
  const size_t glsl_size = r.struct_size(id);
  if (glsl_size != 0 && glsl_size != cpp.size)
    diffs.push_back(name + ": GLSL size " + std::to_string(glsl_size) + ", C++ sizeof " +
                    std::to_string(cpp.size));
  for (size_t i = 0; i < std::max(members.size(), cpp.members.size()); ++i) {
    if (i >= members.size()) {
      diffs.push_back(name + ": C++ member '" + cpp.members[i].name + "' is not in GLSL");
      continue;
    }
    const json& m = members[i];
    const std::string member = m.at("name");
    if (i >= cpp.members.size() || cpp.members[i].name != member) {
      diffs.push_back(name + ": GLSL member " + std::to_string(i) + " is '" + member +
                      "', C++ member " + std::to_string(i) + " is '" +
                      (i < cpp.members.size() ? cpp.members[i].name : std::string("(none)")) + "'");
      continue;
    }
    const size_t offset = m.at("offset"), size = r.member_size(m);
    if (offset != cpp.members[i].offset || size != cpp.members[i].size)
      diffs.push_back(name + "." + member + ": GLSL offset " + std::to_string(offset) + " size " +
                      std::to_string(size) + ", C++ offsetof " +
                      std::to_string(cpp.members[i].offset) + " sizeof " +
                      std::to_string(cpp.members[i].size));
  }
  return diffs;
}

TEST(DeviceLayout, EveryKernelBlockMatchesItsCppStruct) {
  const auto files = spirv_files();
  ASSERT_FALSE(files.empty()) << "no SPIR-V in " << OCCAM_SPIRV_DIR;
  size_t compared = 0;
  for (const auto& spv : files) {
    SCOPED_TRACE(spv.filename().string());
    const json j = reflect(spv);
    const Reflection r(j);
    for (const auto& [id, type] : r.types().items()) {
      const auto cpp = cpp_layouts().find(type.at("name").get<std::string>());
      const json& members = type.at("members");
      // Function-local copies of a struct carry no offsets; only laid-out ones are compared.
      if (cpp == cpp_layouts().end() || members.empty() || !members[0].contains("offset")) continue;
      for (const std::string& d : compare(r, id, cpp->second)) ADD_FAILURE() << d;
      ++compared;
    }
  }
  EXPECT_GT(compared, files.size()) << "too few blocks were found to compare";
}

TEST(DeviceLayout, EveryBlockComesFromTheSharedHeader) {
  // A uniform block is one member of an OCCAM_BLOCK struct; a storage buffer of structs holds
  // such structs; so no kernel declares a layout the C++ side does not see.
  for (const auto& spv : spirv_files()) {
    SCOPED_TRACE(spv.filename().string());
    const json j = reflect(spv);
    const Reflection r(j);
    for (const char* kind : {"ubos", "ssbos"}) {
      if (!j.contains(kind)) continue;
      for (const json& block : j.at(kind)) {
        const json& members = r.type(block.at("type")).at("members");
        for (const json& m : members) {
          const std::string type = m.at("type");
          const bool shared = r.is_struct(type) && cpp_layouts().contains(r.name(type));
          if (std::string(kind) == "ubos") {
            EXPECT_TRUE(members.size() == 1 && shared)
                << "uniform block " << block.at("name")
                << " is not one block of OCCAM_BLOCK (shared, or its camera's through the "
                   "registry)";
          } else if (r.is_struct(type)) {
            EXPECT_TRUE(shared) << "storage buffer " << block.at("name") << " holds struct "
                                << r.name(type) << ", not one of OCCAM_BLOCK";
          }
        }
      }
    }
  }
}

TEST(DeviceLayout, EveryCppStructIsUsedBySomeKernel) {
  // A struct no kernel lays out would go unchecked (renamed on the GLSL side, say).
  std::set<std::string> seen;
  for (const auto& spv : spirv_files()) {
    const json j = reflect(spv);
    for (const auto& [id, type] : j.at("types").items())
      if (!type.at("members").empty() && type.at("members")[0].contains("offset"))
        seen.insert(type.at("name").get<std::string>());
  }
  for (const auto& [name, layout] : cpp_layouts())
    EXPECT_TRUE(seen.contains(name)) << name << " is laid out by no kernel in " << OCCAM_SPIRV_DIR;
}

TEST(DeviceLayout, EveryCameraDeclaresItsBlockLayout) {
  // A camera entry without layouts would leave its block to the kernels alone; two blocks of one
  // name (a camera reusing another's struct name for other members) would compare only one.
  std::map<std::string, BlockLayout> seen;
  for (const CameraEntry& e : testing::suite_cameras()) {
    ASSERT_TRUE(e.block_layouts) << e.name << " declares no block layout (TextCamera)";
    for (const BlockLayout& b : e.block_layouts()) {
      const auto [it, added] = seen.emplace(b.name, b);
      if (added) continue;
      EXPECT_EQ(it->second.size, b.size) << e.name << ": " << b.name << " has two layouts";
      ASSERT_EQ(it->second.members.size(), b.members.size()) << e.name << ": " << b.name;
      for (size_t i = 0; i < b.members.size(); ++i)
        EXPECT_TRUE(it->second.members[i].name == b.members[i].name &&
                    it->second.members[i].offset == b.members[i].offset)
            << e.name << ": " << b.name << " has two layouts";
    }
  }
}

TEST(DeviceLayout, EveryCameraWritesTheBlockItsKernelsRead) {
  // The shared structs match; this holds each camera to the one its GLSL declares, by size (a
  // camera that packed another camera's struct, or bytes of its own, fails).
  const BoundingSphere unit{{0, 0, 0}, 1.0};
  for (const CameraEntry& e : testing::suite_cameras()) {
    const auto camera = make_camera<float>(e, place_camera(e, unit, {0.3, 0.35, 1.0}, 64));
    const std::filesystem::path spv = std::filesystem::path(OCCAM_SPIRV_DIR) /
                                      ("camera_contract.comp." + std::string(e.name) + ".spv");
    const json j = reflect(spv);
    size_t block_size = 0;
    for (const json& ubo : j.at("ubos"))
      if (ubo.at("set") == 0 && ubo.at("binding") == 0) block_size = ubo.at("block_size");
    EXPECT_EQ(camera->pack_std140().size(), block_size) << e.name << " against " << spv;
  }
}

}  // namespace
}  // namespace occam::device
