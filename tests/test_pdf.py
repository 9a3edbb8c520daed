"""The whole-book PDF that `make book` prints with Chromium (book/_ext/book_pdf.py)."""
import re
import zlib

import pytest

from conftest import HTML, toc_files


def pdf_strings(data):
    """Every PDF string of the file (literal or hex, UTF-16 or not), decoded, plus the
    strings inside compressed streams."""
    chunks = [data]
    for stream in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        try:
            chunks.append(zlib.decompress(stream.group(1)))
        except zlib.error:
            pass
    found = []
    for chunk in chunks:
        for hexa in re.findall(rb"<FEFF([0-9A-Fa-f]+)>", chunk):
            found.append(bytes.fromhex(hexa.decode()).decode("utf-16-be", "replace"))
        for literal in re.findall(rb"/Title\s*\(((?:\\.|[^\\)])*)\)", chunk):
            raw = re.sub(rb"\\([()\\])", rb"\1", literal)
            found.append(raw[2:].decode("utf-16-be", "replace") if raw.startswith(b"\xfe\xff")
                         else raw.decode("latin-1"))
    return found


def chapter_titles():
    titles = []
    for name in toc_files():
        page = (HTML / f"{name}.html").read_text()
        h1 = re.search(r"<h1[^>]*>(.*?)<", page, re.S).group(1)
        titles.append(" ".join(h1.split()).replace("&amp;", "&").replace("&#8217;", "’"))
    return titles


@pytest.mark.book
def test_the_whole_book_pdf_has_every_chapter(built):
    data = (HTML / "prr-book.pdf").read_bytes()
    assert data.startswith(b"%PDF-")
    pages = len(re.findall(rb"/Type\s*/Page(?!s)", data))
    strings = " ".join(" ".join(s.split()) for s in pdf_strings(data))
    # At least a page per chapter (and no runaway output: the book prints to about 470 pages),
    # and the chapters' titles in the outline.
    assert len(toc_files()) + 1 <= pages <= 600
    missing = [t for t in chapter_titles() if t not in strings]
    assert missing == []


@pytest.mark.book
def test_every_page_links_the_pdf(built):
    for name in toc_files():
        up = "../" * name.count("/")
        assert f'href="{up}prr-book.pdf"' in (HTML / f"{name}.html").read_text(), name
