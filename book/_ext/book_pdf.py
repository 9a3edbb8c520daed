"""The whole book as one PDF, printed offline by Chromium from the built HTML book.

    python book/_ext/book_pdf.py _build/html

`make book` runs this after the HTML build. The article of every page of `_toc.yml` is
put, in reading order, into one HTML page (`_print.html`, with the book's own styles and
MathJax), links between pages become links inside the document, dropdowns (the
solutions) are opened, and interactive widgets are replaced by a line saying where to
use them. Debian's Chromium, driven by Playwright and served from localhost only, waits
for MathJax and prints the page to `prr-book.pdf` (A4, page numbers, an outline of the
headings), written atomically. The pages link to it from their download menu.

It is not a Sphinx extension (it runs after Sphinx); it sits with them as book tooling.
"""
import functools
import http.server
import os
import posixpath
import shutil
import sys
import tempfile
import threading
import urllib.parse
from pathlib import Path

import yaml
from bs4 import BeautifulSoup

PDF_NAME = "prr-book.pdf"
PRINT_PAGE = "_print.html"
ROOT = Path(__file__).resolve().parents[2]

PRINT_CSS = """
@page { size: A4; margin: 16mm 14mm 18mm 14mm; }
html, body { background: white; }
body { max-width: none; margin: 0; padding: 0; }
section.book-page { break-before: page; }
section.book-page:first-of-type { break-before: auto; }
.headerlink, .copybtn, .toggle-button, .dropdown-download-buttons, button { display: none !important; }
details > summary { list-style: none; }
div.highlight pre { white-space: pre-wrap; overflow-wrap: anywhere; }
.book-title { text-align: center; margin-top: 35%; }
.book-widget-note { font-style: italic; border-left: 3px solid #999; padding-left: 0.6em; }
"""


def toc_pages(root=ROOT):
    toc = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))
    return [toc["root"]] + [c["file"] for part in toc.get("parts", []) for c in part["chapters"]]


def _anchor(page):
    return "page-" + page.replace("/", "-")


def _rebase(url, page, pages):
    """A URL of `page` made relative to the book's root, or an in-document anchor."""
    if not url or url.startswith(("#", "data:", "mailto:")) or urllib.parse.urlparse(url).scheme:
        return url
    target = posixpath.normpath(posixpath.join(posixpath.dirname(page), url))
    path, _, fragment = target.partition("#")
    if path.endswith(".html") and path[:-len(".html")] in pages:
        return "#" + (fragment or _anchor(path[:-len(".html")]))
    return target


def assemble(html_dir, pages, title):
    """The print page: every page's article in reading order, as one HTML document."""
    first = BeautifulSoup((html_dir / f"{pages[0]}.html").read_text(encoding="utf-8"), "html.parser")
    head = first.head
    for tag in head.find_all(["link", "script"]):
        for attr in ("href", "src"):
            if tag.get(attr):
                tag[attr] = _rebase(tag[attr], pages[0], pages)
    for tag in head.find_all("script"):
        # The widget manager and page-only helpers are not wanted on paper.
        if any(s in (tag.get("src") or "") for s in ("require", "html-manager", "embed-amd", "thebe")):
            tag.decompose()
    for tag in head.find_all("script", string=True):
        if "require" in (tag.string or "") or "THEBE" in (tag.string or ""):
            tag.decompose()
    style = first.new_tag("style")
    style.string = PRINT_CSS
    head.append(style)
    out = BeautifulSoup("<!DOCTYPE html><html lang='en'></html>", "html.parser")
    out.html.append(head)
    body = out.new_tag("body")
    out.html.append(body)
    cover = BeautifulSoup(f"<section class='book-page book-title'><h1>{title}</h1>"
                          "<p>The executable book and the prr package, version "
                          f"{_version()}.</p><p>Text CC BY 4.0, code BSD-3-Clause.</p></section>",
                          "html.parser")
    body.append(cover)
    for page in pages:
        soup = BeautifulSoup((html_dir / f"{page}.html").read_text(encoding="utf-8"), "html.parser")
        article = soup.find("article", class_="bd-article") or soup.find(attrs={"role": "main"})
        for tag in article.find_all(True):
            for attr in ("href", "src"):
                if tag.get(attr):
                    tag[attr] = _rebase(tag[attr], page, pages)
        for details in article.find_all("details"):
            details["open"] = ""
        for widget in article.find_all("script", type="application/vnd.jupyter.widget-view+json"):
            note = soup.new_tag("p", attrs={"class": "book-widget-note"})
            note.string = "An interactive widget: use it in the HTML book or in Jupyter."
            widget.replace_with(note)
        for script in article.find_all("script"):
            if script.get("type") not in ("math/tex", "text/x-mathjax-config"):
                script.decompose()
        section = out.new_tag("section", attrs={"class": "book-page", "id": _anchor(page)})
        section.extend(list(article.children))
        body.append(section)
    return str(out)


def _version():
    import importlib.metadata

    return importlib.metadata.version("prr")


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def print_pdf(html_dir, target, chromium):
    """Print the print page of `html_dir` to `target` with Chromium (served from localhost)."""
    import playwright.sync_api

    handler = functools.partial(_Quiet, directory=str(html_dir))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    try:
        with playwright.sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox", "--disable-gpu"])
            page = browser.new_page()
            # Nothing but the book itself is loaded.
            page.route("**/*", lambda route: route.continue_() if route.request.url.startswith((base, "data:"))
                       else route.abort())
            page.goto(f"{base}/{PRINT_PAGE}", wait_until="networkidle", timeout=120000)
            page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
            page.wait_for_timeout(500)
            page.emulate_media(media="print")
            fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
            os.close(fd)
            try:
                page.pdf(path=tmp, format="A4", print_background=True, outline=True, tagged=True,
                         display_header_footer=True, header_template="<span></span>",
                         footer_template="<div style='font-size:8px;width:100%;text-align:center'>"
                                         "<span class='pageNumber'></span> / <span class='totalPages'></span></div>",
                         margin={"top": "16mm", "bottom": "18mm", "left": "14mm", "right": "14mm"})
                os.chmod(tmp, 0o644)
                os.replace(tmp, target)
            except BaseException:
                os.unlink(tmp)
                raise
            browser.close()
    finally:
        server.shutdown()
        server.server_close()


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    html_dir = Path(argv[0] if argv else ROOT / "_build" / "html").resolve()
    chromium = shutil.which("chromium")
    if chromium is None:
        print("book_pdf: 'chromium' is missing: install Debian's 'chromium' package", file=sys.stderr)
        return 1
    pages = toc_pages()
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    text = assemble(html_dir, pages, config.get("title", "The book"))
    fd, tmp = tempfile.mkstemp(dir=html_dir, prefix=f".{PRINT_PAGE}.", suffix=".tmp")
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        handle.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, html_dir / PRINT_PAGE)
    print_pdf(html_dir, html_dir / PDF_NAME, chromium)
    print(f"The whole book as PDF: {html_dir / PDF_NAME}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
