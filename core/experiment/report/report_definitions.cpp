#include "experiment/report/report_definitions.h"

#include <map>

#include "experiment/report/report_page.h"
#include "io/atomic_file.h"
#include "io/text_file.h"
#include "util/error.h"
#include "util/runtime_files.h"

namespace occam {
namespace {

constexpr size_t kMaxPageBytes = size_t{1} << 20;

}  // namespace

CarriedDefinitions carry_definitions(const std::filesystem::path& dir) {
  std::map<std::string, std::string> texts;
  try {
    for (const char* page : kDefinitionPages)
      texts[page] = read_text_file(runtime_file(std::filesystem::path("docs") / page),
                                   kMaxPageBytes, "a page of occam's docs/");
  } catch (const Error& e) {
    return {{}, e.what()};
  }
  CarriedDefinitions carried;
  for (const auto& [page, text] : texts) carried.pages.insert(page);
  for (const auto& [page, text] : texts) {
    write_text_atomically(dir / page, text);
    write_html_page(std::filesystem::path(dir / page).replace_extension(".html"), page, text,
                    carried.pages);
  }
  return carried;
}

}  // namespace occam
