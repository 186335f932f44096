"""The report page as blocks, written as report.md (figures linked) and as one self-contained
report.html (figures embedded as base64 PNG, tables sortable by a few lines of inline script, no
network access of any kind).

Blocks: ("h1" | "h2" | "p", text), ("table", header, rows), ("fig", stem, caption).
"""
import base64
import html
import os

SORT_JS = """
document.querySelectorAll("table.sortable th").forEach(function (th) {
  th.addEventListener("click", function () {
    var col = th.cellIndex, body = th.closest("table").tBodies[0], rows = Array.from(body.rows);
    var dir = th.dataset.dir === "asc" ? -1 : 1;
    th.closest("tr").querySelectorAll("th").forEach(function (h) { delete h.dataset.dir; });
    th.dataset.dir = dir > 0 ? "asc" : "desc";
    var key = function (r) { var t = r.cells[col].textContent.trim(), v = parseFloat(t);
                             return isNaN(v) ? t : v; };
    rows.sort(function (a, b) { var x = key(a), y = key(b);
      if (typeof x === typeof y) return x < y ? -dir : x > y ? dir : 0;
      return typeof x === "number" ? -1 : 1; });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
"""

CSS = """
body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; color: #222; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; }
th { background: #eee; cursor: pointer; user-select: none; }
th[data-dir="asc"]::after { content: " \\25B2"; } th[data-dir="desc"]::after { content: " \\25BC"; }
figure { margin: 0.5em 0 1.5em; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
"""


def _md_cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def to_markdown(blocks):
    out = []
    for b in blocks:
        if b[0] == "h1":
            out += ["# " + b[1], ""]
        elif b[0] == "h2":
            out += ["## " + b[1], ""]
        elif b[0] == "p":
            out += [b[1], ""]
        elif b[0] == "table":
            header, rows = b[1], b[2]
            out.append("| " + " | ".join(_md_cell(h) for h in header) + " |")
            out.append("|---" * len(header) + "|")
            out += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in rows]
            out.append("")
        elif b[0] == "fig":
            out += ["![%s](figures/%s.png)" % (b[1], b[1]), "", "*%s*" % b[2] if b[2] else "", ""]
    return "\n".join(out)


def to_html(blocks, figdir):
    title = next((b[1] for b in blocks if b[0] == "h1"), "winta report")
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           "<title>%s</title>" % html.escape(title), "<style>%s</style></head><body>" % CSS]
    for b in blocks:
        if b[0] in ("h1", "h2"):
            out.append("<%s>%s</%s>" % (b[0], html.escape(b[1]), b[0]))
        elif b[0] == "p":
            out.append("<p>%s</p>" % html.escape(b[1]))
        elif b[0] == "table":
            out.append('<div class="scroll"><table class="sortable"><thead><tr>' +
                       "".join("<th>%s</th>" % html.escape(str(h)) for h in b[1]) + "</tr></thead><tbody>")
            out += ["<tr>" + "".join("<td>%s</td>" % html.escape(str(c)) for c in r) + "</tr>" for r in b[2]]
            out.append("</tbody></table></div>")
        elif b[0] == "fig":
            with open(os.path.join(figdir, b[1] + ".png"), "rb") as f:
                data = base64.b64encode(f.read()).decode("ascii")
            out.append('<figure id="%s"><img alt="%s" src="data:image/png;base64,%s"><figcaption>%s</figcaption>'
                       "</figure>" % (html.escape(b[1]), html.escape(b[1]), data, html.escape(b[2] or "")))
    out += ["<script>%s</script>" % SORT_JS, "</body></html>", ""]
    return "\n".join(out)
