"""A report document rendered as markdown and as html."""

import html

class Doc:
    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def img(self, file, caption):
        self.blocks.append(("img", file, caption))

    def table(self, header, rows):
        self.blocks.append(("table", header, rows))

    def ul(self, items):
        self.blocks.append(("ul", items))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2] + "\n")
            elif b[0] == "p":
                out.append(b[1] + "\n")
            elif b[0] == "img":
                out.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*\n")
            elif b[0] == "table":
                esc = [lambda c: str(c).replace("|", "\\|")]
                out.append("| " + " | ".join(esc[0](c) for c in b[1]) + " |")
                out.append("|" + "|".join("---" for _ in b[1]) + "|")
                for r in b[2]:
                    out.append("| " + " | ".join(esc[0](c) for c in r) + " |")
                out.append("")
            elif b[0] == "ul":
                out.extend(f"- {i}" for i in b[1])
                out.append("")
        return "\n".join(out) + "\n"

    def html(self, title):
        e = html.escape
        css = ("body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222}"
               "table{border-collapse:collapse;margin:1em 0;font-size:13px}"
               "td,th{border:1px solid #bbb;padding:3px 7px;text-align:left}"
               "th{background:#eee}tr:nth-child(even){background:#f8f8f8}"
               "figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
               "figcaption{font-style:italic;color:#444}"
               ".supported{color:#080;font-weight:bold}.not-supported{color:#b00;font-weight:bold}"
               ".partly{color:#b60;font-weight:bold}")
        out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
               f"<style>{css}</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{e(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{e(b[1])}</p>")
            elif b[0] == "img":
                out.append(f"<figure><img src='{e(b[1])}' alt='{e(b[2])}'><figcaption>{e(b[2])}"
                           f"</figcaption></figure>")
            elif b[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{e(str(c))}</th>" for c in b[1]) + "</tr>")
                for r in b[2]:
                    cells = []
                    for c in r:
                        c = str(c)
                        cls = {"supported": "supported", "not supported": "not-supported",
                               "partly": "partly"}.get(c)
                        cells.append(f"<td class='{cls}'>{e(c)}</td>" if cls else f"<td>{e(c)}</td>")
                    out.append("<tr>" + "".join(cells) + "</tr>")
                out.append("</table>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{e(i)}</li>" for i in b[1]) + "</ul>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"
