"""Scripts of an offline page: repeated entries dropped, widget assets found locally.

sphinx-thebe 0.3.1 registers its inline configuration (`const THEBE_JS_URL = ...`) each
time Sphinx reads documents; a page that carries it twice fails in the browser with
"Identifier 'THEBE_JS_URL' has already been declared", so repeats are dropped.

The ipywidgets HTML manager, served from `_static/html-manager` (its standalone
`embed.js`, which finds its fonts next to its own URL), typesets widget labels with the
MathJax 2 call `MathJax.Hub.Queue`, which MathJax 3 lacks; a small shim forwards it to
MathJax 3's `typesetPromise`.
"""

WIDGETS = """
document.addEventListener("DOMContentLoaded", function () {
  var mj = window.MathJax;
  if (mj && !mj.Hub && mj.startup) {
    mj.Hub = {Queue: function (command) {
      mj.startup.promise.then(function () { return mj.typesetPromise([command[2]]); });
    }};
  }
});
"""


def _unique(app, pagename, templatename, context, doctree):
    seen, kept = set(), []
    for script in context.get("script_files", []):
        # The repeats differ in filename (None or ""), so an inline script is known by its body.
        key = getattr(script, "attributes", {}).get("body") or str(script)
        if key not in seen:
            seen.add(key)
            kept.append(script)
    context["script_files"] = kept


def setup(app):
    app.add_js_file(None, body=WIDGETS, priority=100)
    app.connect("html-page-context", _unique)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
