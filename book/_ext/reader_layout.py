"""The page as a reader meets it, on a phone as on a desktop.

pydata-sphinx-theme 0.17 renders a header bar of its own, with a search field and a
hidden sidebar toggle, above sphinx-book-theme's article header, which has the toggles a
reader sees. The theme's script binds the navigation dialog to the first `.primary-toggle`
of the page, the hidden one, so on a phone the table of contents cannot be opened
(pydata-sphinx-theme issue #2451); the header's search field is also a second search
box beside the sidebar's. The header is rendered only when one of its item lists is
set, so leaving `navbar_persistent` empty (sphinx-book-theme leaves the others empty)
drops it: the visible toggles are then the first, and the theme's own handlers serve them.

`reader.css` (book/_static) makes source code wrap in its column, and lets what cannot
wrap (long equations, tables, signatures) scroll in its own box instead of the page.
"""
from pathlib import Path

STATIC = Path(__file__).resolve().parents[1] / "_static"


def _drop_header(app, config):
    config.html_theme_options["navbar_persistent"] = []
    config.html_static_path.append(str(STATIC))


def setup(app):
    app.connect("config-inited", _drop_header)
    app.add_css_file("reader.css")
    return {"parallel_read_safe": True, "parallel_write_safe": True}
