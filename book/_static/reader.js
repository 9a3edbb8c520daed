/* Widgets for assistive technology (the ipywidgets HTML manager leaves these out):
   - a slider's handle is named by its label and its value ("ν natural frequency [rad/s]: 50"),
     and announces the value, not its position index (aria-valuetext);
   - a widget image takes as alt text the description its dashboard wrote, hidden, in the
     line beside it (.prr-figure-alt);
   - no element keeps the title "null" of a widget without a tooltip.
   Widgets render after the page loads and change as sliders move, so this runs on every
   change of the page's widget area. */
(function () {
  function readout(box) {
    var r = box.querySelector(".widget-readout");
    if (!r) return "";
    return (r.tagName === "INPUT" ? r.value : r.textContent).trim();
  }
  function label() {
    document.querySelectorAll(".widget-slider").forEach(function (box) {
      var handle = box.querySelector(".noUi-handle");
      if (!handle) return;
      var text = box.querySelector(".widget-label");
      var value = readout(box);
      var name = (text ? text.textContent.trim() : "slider") + ": " + value;
      if (handle.getAttribute("aria-label") !== name) handle.setAttribute("aria-label", name);
      if (handle.getAttribute("aria-valuetext") !== value) handle.setAttribute("aria-valuetext", value);
    });
    document.querySelectorAll(".widget-image").forEach(function (img) {
      // The description the dashboard wrote, hidden, in the line of the same widget box.
      var box = img.parentElement, alt = null;
      for (; box && !alt; box = box.parentElement) alt = box.querySelector(".prr-figure-alt");
      var text = alt ? alt.textContent.trim() : "";
      if (text && img.getAttribute("alt") !== text) img.setAttribute("alt", text);
    });
    document.querySelectorAll('[title="null"]').forEach(function (el) { el.removeAttribute("title"); });
    // The module index's collapse toggles say what they do, not "-".
    document.querySelectorAll("img.toggler").forEach(function (img) {
      var alt = /minus/.test(img.src) ? "Collapse" : "Expand";
      if (img.alt !== alt) img.alt = alt;
    });
  }
  var pending = false;
  function schedule() {
    if (pending) return;
    pending = true;
    window.requestAnimationFrame(function () { pending = false; label(); });
  }
  document.addEventListener("DOMContentLoaded", function () {
    label();
    new MutationObserver(schedule).observe(document.body, {
      subtree: true, childList: true, characterData: true,
      attributes: true, attributeFilter: ["aria-valuenow", "title", "class", "src"]
    });
  });
})();

/* Search results show a snippet of each page's text: Sphinx takes it from the page's HTML,
   where the math is still TeX ("\(\sigma_1^*\)"). Before the text is taken, each formula
   becomes readable text (Greek letters as letters, commands and braces dropped). */
(function () {
  var GREEK = {alpha: "α", beta: "β", gamma: "γ", delta: "δ", Delta: "Δ", epsilon: "ε", zeta: "ζ",
    eta: "η", theta: "θ", kappa: "κ", lambda: "λ", mu: "μ", nu: "ν", xi: "ξ", pi: "π", rho: "ρ",
    sigma: "σ", tau: "τ", phi: "φ", varphi: "φ", chi: "χ", psi: "ψ", omega: "ω", Omega: "Ω",
    infty: "∞", le: "≤", leq: "≤", ge: "≥", geq: "≥", approx: "≈", cdot: "·", times: "×", pm: "±"};
  function plain(tex) {
    return tex.replace(/^\\[\(\[]|\\[\)\]]$/g, "")
      .replace(/\\([A-Za-z]+)/g, function (m, name) { return GREEK[name] || " "; })
      .replace(/[{}]|\\.|&/g, "").replace(/\s+/g, " ").trim();
  }
  document.addEventListener("DOMContentLoaded", function () {
    if (typeof Search === "undefined" || !Search.htmlToText) return;
    var original = Search.htmlToText;
    Search.htmlToText = function (html, anchor) {
      var doc = new DOMParser().parseFromString(html, "text/html");
      doc.querySelectorAll(".math").forEach(function (el) {
        el.textContent = el.tagName === "DIV" ? " [equation] " : plain(el.textContent);
      });
      return original(doc.documentElement.outerHTML, anchor);
    };
  });
})();

/* The download menu saves files (a chapter's .md, its notebooks) instead of opening them as
   text in a new tab; a notebook edition is saved as chapter-student.ipynb, chapter-instructor.ipynb. */
document.addEventListener("DOMContentLoaded", function () {
  document.querySelectorAll(".dropdown-download-buttons a.dropdown-item").forEach(function (a) {
    var path = a.getAttribute("href") || "";
    var name = path.split("/").pop();
    var edition = path.match(/_editions\/(student|instructor)\//);
    if (edition) name = name.replace(/\.ipynb$/, "-" + edition[1] + ".ipynb");
    a.setAttribute("download", name);
    a.removeAttribute("target");
  });
});
