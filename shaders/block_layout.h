#pragma once
// The C++ layout of a block the kernels read, as OCCAM_BLOCK (device_interface.h) records it
// from the block's one member list: tests/layout/device_layout_test.cpp compares it with each
// kernel's reflection, so no table of members is kept by hand.
#include <cstddef>
#include <string>
#include <vector>

namespace occam::device {

struct BlockLayout;

struct MemberLayout {
  std::string name;
  size_t offset, size;
  BlockLayout (*nested)() = nullptr;  // the member's own block, for a member of a block type
};

struct BlockLayout {
  std::string name;
  size_t size;
  std::vector<MemberLayout> members;
};

// One member's row: its block type's layout rides along, so blocks within blocks are compared.
template <typename Member>
MemberLayout member_layout(const char* name, size_t offset, size_t size) {
  MemberLayout m{name, offset, size};
  if constexpr (requires { Member::block_layout(); }) m.nested = &Member::block_layout;
  return m;
}

// A block and every block among its members, outermost first, each once.
inline std::vector<BlockLayout> with_nested(const BlockLayout& block) {
  std::vector<BlockLayout> out{block};
  for (size_t i = 0; i < out.size(); ++i)
    for (const MemberLayout& m : std::vector<MemberLayout>(out[i].members)) {
      if (!m.nested) continue;
      BlockLayout inner = m.nested();
      bool seen = false;
      for (const BlockLayout& b : out) seen = seen || b.name == inner.name;
      if (!seen) out.push_back(std::move(inner));
    }
  return out;
}

}  // namespace occam::device
