#include "io/npy.h"

#include <bit>
#include <cstring>

#include "io/atomic_file.h"
#include "util/error.h"

namespace occam {

void write_npy_records(const std::filesystem::path& path, const std::vector<NpyColumn>& columns) {
  static_assert(std::endian::native == std::endian::little, "'<f8' fields are little-endian");
  const size_t rows = columns.empty() ? 0 : columns[0].values.size();
  std::string header = "{'descr': [";
  for (const NpyColumn& c : columns) {
    if (c.values.size() != rows)
      throw Error(SourceLocation{path.string()}, "npy column '" + c.name + "' has another length");
    header += "('" + c.name + "', '<f8'), ";
  }
  header += "], 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
  // Magic, version, length, then the header padded with spaces and a newline to 64 bytes.
  const size_t preamble = 10;
  header.append((64 - (preamble + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string file = "\x93NUMPY";
  file += char(1);
  file += char(0);
  file += char(header.size() & 0xff);
  file += char(header.size() >> 8);
  file += header;
  const size_t start = file.size();
  file.resize(start + rows * columns.size() * sizeof(double));
  char* out = file.data() + start;
  for (size_t r = 0; r < rows; ++r)
    for (const NpyColumn& c : columns) {
      std::memcpy(out, &c.values[r], sizeof(double));
      out += sizeof(double);
    }
  write_text_atomically(path, file);
}

}  // namespace occam
