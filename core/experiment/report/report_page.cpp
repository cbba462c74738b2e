#include "experiment/report/report_page.h"

#include "io/atomic_file.h"
#include "io/markdown_html.h"

namespace occam {
namespace {

constexpr std::string_view kStyle = R"(<style>
body{font-family:sans-serif;margin:1em 2em;line-height:1.4}
table{border-collapse:collapse;margin:1em 0;font-size:0.85em;display:block;width:max-content;
max-width:100%;overflow:auto}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}
th{background:#f2f2f2;cursor:pointer}
th a{text-decoration-style:dotted}
button.sort{border:0;background:none;color:#777;cursor:pointer;padding:0 0 0 4px;font:inherit}
th[aria-sort] button.sort{color:#000}
img{max-width:100%}
td img{width:160px}
td img[src^="sequences/"]{width:auto}
code{background:#f2f2f2;padding:0 3px}
pre{background:#f2f2f2;padding:6px;overflow:auto}
</style>
)";

// Sorts a table's body rows by the column whose head is clicked (not on its link, which opens
// the column's definition); a second click reverses. A cell's leading number ("97.12% (2665/2741)"
// is 97.12) orders numerically; cells without one (n/a, empty) go last either way.
constexpr std::string_view kSortScript = R"(<script>
(function () {
  function leadingNumber(text) {
    const m = /^\s*([-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?)/i.exec(text);
    return m ? parseFloat(m[1]) : NaN;
  }
  function order(a, b, sign) {
    const x = leadingNumber(a), y = leadingNumber(b);
    if (isNaN(x) !== isNaN(y)) return isNaN(x) ? 1 : -1;
    if (!isNaN(x)) return sign * (x - y);
    if (a.trim() === '' || b.trim() === '') return (a.trim() === '') - (b.trim() === '');
    return sign * a.localeCompare(b);
  }
  for (const table of document.querySelectorAll('table')) {
    const body = table.tBodies[0];
    if (!table.tHead || !body) continue;
    const heads = Array.from(table.tHead.rows[0].cells);
    heads.forEach(function (head, column) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'sort';
      button.textContent = '\u21c5';
      button.title = 'sort by this column';
      head.appendChild(button);
      head.addEventListener('click', function (event) {
        if (event.target.closest('a')) return;
        const sign = head.getAttribute('aria-sort') === 'ascending' ? -1 : 1;
        for (const h of heads) h.removeAttribute('aria-sort');
        head.setAttribute('aria-sort', sign > 0 ? 'ascending' : 'descending');
        const rows = Array.from(body.rows);
        rows.sort(function (r, s) {
          return order(r.cells[column].textContent, s.cells[column].textContent, sign);
        });
        for (const r of rows) body.appendChild(r);
      });
    });
  }
})();
</script>
)";

std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string html_page(std::string_view title, std::string_view markdown,
                      const std::set<std::string>& html_twins) {
  std::string page = "<!doctype html>\n<html>\n<head>\n<meta charset=\"utf-8\">\n<title>";
  page += escaped(title);
  page += "</title>\n";
  page += kStyle;
  page += "</head>\n<body>\n";
  page += markdown_to_html(markdown, html_twins);
  page += kSortScript;
  page += "</body>\n</html>\n";
  return page;
}

void write_html_page(const std::filesystem::path& file, std::string_view title,
                     std::string_view markdown, const std::set<std::string>& html_twins) {
  write_text_atomically(file, html_page(title, markdown, html_twins));
}

}  // namespace occam
