"""The report page: sections of figures (embedded as base64 PNG so the one file reads offline),
tables, preformatted text and notes on what was skipped."""
import base64
import datetime
import html
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Section:
    title: str
    intro: str = ""
    figures: list = field(default_factory=list)   # (png path, caption)
    tables: list = field(default_factory=list)    # (title, header list, rows of cells)
    pre: list = field(default_factory=list)       # (title, text)
    notes: list = field(default_factory=list)     # str: skipped inputs, warnings
    flags: list = field(default_factory=list)     # str: regressions / failures, shown in red
    children: list = field(default_factory=list)  # nested Sections

    def print_outputs(self):
        """A figure script's command-line output: its notes and flags, then the PNGs it wrote."""
        for n in self.notes + self.flags:
            print("note:", n)
        for png, _ in self.figures:
            print(png)


def fmt(v, digits=4):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if v == 0:
            return "0"
        return f"{v:.{digits}g}" if 1e-3 <= abs(v) < 1e5 else f"{v:.{digits - 1}e}"
    if v is None:
        return "–"
    return str(v)


CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:1100px;margin:2em auto;
padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em}h2{border-bottom:2px solid #0072B2;padding-bottom:.2em;margin-top:2em}
h3{margin-top:1.6em}figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.9em;color:#444}table{border-collapse:collapse;margin:.6em 0;font-size:.88em}
th,td{border:1px solid #ccc;padding:.25em .55em;text-align:left;vertical-align:top}
th{background:#f0f4f8}td.num{text-align:right;font-variant-numeric:tabular-nums}
.note{color:#6b5000;background:#fff8e1;padding:.3em .6em;margin:.3em 0;border-left:3px solid #E69F00}
.flag{color:#8b0000;background:#fdecea;padding:.3em .6em;margin:.3em 0;border-left:3px solid #D00000}
.fail{background:#fdecea}.pass{background:#eaf7ee}pre{background:#f6f6f6;padding:.6em;overflow:auto;
font-size:.82em}nav a{margin-right:1em}
"""


def _img(path):
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f'<img alt="{html.escape(Path(path).name)}" src="data:image/png;base64,{data}">'


def _cell(v):
    if isinstance(v, tuple) and len(v) == 2 and isinstance(v[1], str) and v[1] in ("pass", "fail"):
        return f'<td class="{v[1]}">{html.escape(fmt(v[0]))}</td>'
    cls = ' class="num"' if isinstance(v, (int, float)) and not isinstance(v, bool) else ""
    return f"<td{cls}>{html.escape(fmt(v))}</td>"


def _section(s, level, anchor):
    out = [f'<h{level} id="{anchor}">{html.escape(s.title)}</h{level}>']
    if s.intro:
        out.append(f"<p>{html.escape(s.intro)}</p>")
    out += [f'<div class="flag">{html.escape(f)}</div>' for f in s.flags]
    out += [f'<div class="note">{html.escape(n)}</div>' for n in s.notes]
    for title, header, rows in s.tables:
        out.append(f"<p><b>{html.escape(title)}</b></p><table><tr>"
                   + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
        out += ["<tr>" + "".join(_cell(c) for c in r) + "</tr>" for r in rows]
        out.append("</table>")
    for path, caption in s.figures:
        out.append(f"<figure>{_img(path)}<figcaption>{html.escape(Path(path).name)}: "
                   f"{html.escape(caption)}</figcaption></figure>")
    for title, text in s.pre:
        out.append(f"<p><b>{html.escape(title)}</b></p><pre>{html.escape(text)}</pre>")
    for k, c in enumerate(s.children):
        out.append(_section(c, min(level + 1, 4), f"{anchor}-{k}"))
    return "\n".join(out)


def render(sections, title="quicksand report", preamble=""):
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    nav = " ".join(f'<a href="#s{k}">{html.escape(s.title)}</a>' for k, s in enumerate(sections))
    body = "\n".join(_section(s, 2, f"s{k}") for k, s in enumerate(sections))
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}'
            f"</title><style>{CSS}</style></head><body><h1>{html.escape(title)}</h1>"
            f"<p>Generated {stamp}. {html.escape(preamble)}</p><nav>{nav}</nav>\n{body}\n</body></html>\n")
