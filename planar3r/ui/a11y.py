"""What makes an explorer usable by keyboard, screen reader and projector (WCAG 2.1 AA), in the
browser, from the collection: a few attributes ipywidgets and ipympl do not set, and one small
script and style sheet that a page gets once with the first explorer it shows.

ipywidgets 8 gives a slider's handle (``role="slider"``) no accessible name: its label is a
separate element, not tied to it. ipympl 0.10's figure is a focusable ``<div>`` with
``<canvas>`` elements and no name, and its key handler keeps Tab inside the figure (a keyboard
trap). The page script (:data:`SCRIPT`), installed through an HTML widget
(:func:`page_helper`), watches the page and for every explorer (the class :data:`EXPLORER`):

- names every slider handle from the widget's tooltip, ``"<what it is>, <unit>"`` (e.g.
  ``"link 1 length, m"``, :func:`name_control`), and announces its value with the unit
  (``aria-valuetext="0.25 m"``); a dropdown's ``<select>`` gets the same name;
- makes the figure an image (``role="img"``) named and described by the explorer's text
  alternative (:func:`figure_text`, :func:`figure_text_html`), a polite ARIA live region;
- lets Tab and Shift-Tab leave the figure: the key never reaches ipympl's handler;
- draws a visible focus ring (:data:`FOCUS_COLOR`, 3 px) around whatever has the focus;
- (the style sheet, :data:`STYLE`) sets the figure's toolbar in the page's flow, a row below
  the figure, instead of over it: its buttons, named by their titles ("Reset original view",
  "Download plot", ...), come right after the figure in the Tab order.

Where the fix belongs upstream (see the README's accessibility section): slider labels in
ipywidgets, the figure's keyboard handling and name in ipympl.

>>> helper = page_helper()
>>> "__planar3rA11y" in helper.value and helper.layout.display == "none"
True
"""

from __future__ import annotations

import html

import ipywidgets as widgets

#: The class of an explorer's outermost box: the page script works inside these only.
EXPLORER = "p3r-explorer"
#: The class of a figure's text alternative (a live region once the page script ran).
FIGURE_TEXT = "p3r-figure-text"
#: The focus ring's colour: Okabe-Ito blue, 5.1:1 on white.
FOCUS_COLOR = "#0072B2"

STYLE = f"""
.{EXPLORER} :focus-visible, .{EXPLORER} .noUi-handle:focus,
.{EXPLORER} .jupyter-matplotlib-canvas-div:focus {{
  outline: 3px solid {FOCUS_COLOR} !important; outline-offset: 2px !important;
}}
.{EXPLORER} .jupyter-matplotlib-toolbar {{
  position: static !important; flex-direction: row !important; margin: 0 0 4px 0;
}}
.{EXPLORER} .{FIGURE_TEXT} {{ max-width: 60em; }}
.{EXPLORER} .{FIGURE_TEXT} p {{ margin: 0.2em 0; color: #222; }}
"""

SCRIPT = r"""
(function () {
  if (window.__planar3rA11y) { window.__planar3rA11y.scan(); return; }
  var A = window.__planar3rA11y = {}, count = 0, queued = false;
  function set(el, name, value) {
    if (value === null) { if (el.hasAttribute(name)) el.removeAttribute(name); }
    else if (el.getAttribute(name) !== value) el.setAttribute(name, value);
  }
  function named(el) {
    // ipywidgets 8 puts a control's tooltip on its label, or on the control itself
    var label = el.querySelector('.widget-label[title]');
    var title = el.getAttribute('title') || (label ? label.getAttribute('title') : '') || '';
    var k = title.lastIndexOf(', ');
    return {name: title, unit: k < 0 ? '' : title.slice(k + 2)};
  }
  function slider(el) {
    var n = named(el), readout = el.querySelector('.widget-readout');
    if (!n.name) return;
    el.querySelectorAll('[role=slider]').forEach(function (handle) {
      set(handle, 'aria-label', n.name);
      var value = readout ? readout.textContent.trim() : handle.getAttribute('aria-valuenow');
      set(handle, 'aria-valuetext', value + (n.unit ? ' ' + n.unit : ''));
    });
    if (readout) set(readout, 'aria-label', n.name + ' (type a value)');
  }
  function explorer(root) {
    root.querySelectorAll('.widget-slider').forEach(slider);
    root.querySelectorAll('.widget-dropdown').forEach(function (el) {
      var n = named(el), select = el.querySelector('select');
      if (n.name && select) set(select, 'aria-label', n.name);
    });
    var text = root.querySelector('.FIGURE_TEXT');
    if (text) {
      if (!text.id) text.id = 'p3r-figure-text-' + (++count);
      set(text, 'role', 'status'); set(text, 'aria-live', 'polite');
      set(text, 'aria-atomic', 'true');
    }
    root.querySelectorAll('.jupyter-matplotlib').forEach(function (figure) {
      var div = figure.querySelector('.jupyter-matplotlib-canvas-div');
      if (!div) return;
      set(div, 'role', 'img');
      var name = text && text.querySelector('[data-figure-name]');
      set(div, 'aria-label', name ? name.getAttribute('data-figure-name') : 'figure');
      set(div, 'aria-describedby', text ? text.id : null);
      set(div, 'tabindex', '0');
      div.querySelectorAll('canvas').forEach(function (c) { set(c, 'aria-hidden', 'true'); });
    });
  }
  // A wide formula scrolls sideways inside its cell: such a region is reached by keyboard too.
  function scrollable(el) {
    var style = getComputedStyle(el);
    var wide = el.scrollWidth > el.clientWidth + 1 && /auto|scroll/.test(style.overflowX);
    var tall = el.scrollHeight > el.clientHeight + 1 && /auto|scroll/.test(style.overflowY);
    if ((wide || tall) && !el.hasAttribute('tabindex')) {
      el.setAttribute('tabindex', '0'); el.setAttribute('role', 'region');
      el.setAttribute('aria-label', 'text that scrolls (arrow keys)');
    }
  }
  A.scan = function () {
    queued = false;
    document.querySelectorAll('.EXPLORER').forEach(explorer);
    document.querySelectorAll('.jp-RenderedHTMLCommon, .jp-RenderedMarkdown, '
                              + '.jp-RenderedLatex, .MathJax_Display, mjx-container')
      .forEach(scrollable);
  };
  function later() { if (!queued) { queued = true; requestAnimationFrame(A.scan); } }
  // A slider's handle is put right at once, in the observer's microtask, before anything is
  // painted or announced: the slider's own code sets its value text without the unit.
  function observed(records) {
    records.forEach(function (r) {
      var el = r.target.nodeType === 1 ? r.target : r.target.parentElement;
      var own = el && el.closest && el.closest('.EXPLORER .widget-slider');
      if (own) slider(own);
    });
    later();
  }
  new MutationObserver(observed).observe(document.body, {
    childList: true, subtree: true, characterData: true, attributes: true,
    attributeFilter: ['title', 'aria-valuenow', 'aria-valuetext', 'class']});
  // ipympl's keydown handler (on the figure) takes every key, Tab too: a keyboard trap. In the
  // capture phase, before it, Tab is kept from it; the browser then moves the focus as usual.
  document.addEventListener('keydown', function (event) {
    if (event.key === 'Tab' && event.target && event.target.closest
        && event.target.closest('.jupyter-matplotlib-canvas-div')) {
      event.stopPropagation();
    }
  }, true);
  A.scan();
})();
""".replace(".FIGURE_TEXT", f".{FIGURE_TEXT}").replace(".EXPLORER", f".{EXPLORER}")


def page_helper() -> widgets.HTML:
    """An invisible HTML widget that installs :data:`STYLE` and, once per page, :data:`SCRIPT`
    (and the live canvas's :data:`planar3r.ui.frames.FRAME_SCRIPT`).

    An HTML widget's ``<script>`` is not run (its content is set as ``innerHTML``); an image
    that fails to load runs its ``onerror`` handler, so the script rides on an empty one (with
    an empty ``alt``: it is not content).
    """
    from .frames import FRAME_SCRIPT

    script = html.escape(FRAME_SCRIPT + SCRIPT, quote=True)
    return widgets.HTML(
        f"<style>{STYLE}</style><img alt='' hidden src='data:,' onerror=\"{script}\">",
        layout=widgets.Layout(display="none"))


def name_control(control: widgets.DOMWidget, name: str, unit: str = "") -> widgets.DOMWidget:
    """Give ``control`` its accessible name, ``"<name>, <unit>"`` (also its tooltip), e.g.
    ``name_control(slider, "link 1 length", "m")``; a slider's value is announced with ``unit``
    (:data:`SCRIPT`).

    >>> name_control(widgets.FloatSlider(), "q2", "deg").tooltip
    'q2, deg'
    """
    control.tooltip = f"{name}, {unit}" if unit else name
    return control


def figure_text() -> widgets.HTML:
    """An explorer's text alternative of its figure: an HTML widget that the page script makes a
    polite live region (``role="status"``) describing the figure."""
    widget = widgets.HTML()
    widget.add_class(FIGURE_TEXT)
    return widget


def figure_text_html(name: str, lines) -> str:
    """The text alternative's HTML: a heading, the sentences ``lines`` as paragraphs, and the
    figure's accessible ``name`` (which the page script gives the figure).

    >>> figure_text_html("Figure: a line", ["It rises."])[-16:]
    '<p>It rises.</p>'
    """
    marker = f"<span hidden data-figure-name=\"{html.escape(name, quote=True)}\"></span>"
    return (f"{marker}<p><b>The figure in words</b> (updated as the sliders move):</p>"
            + paragraphs(lines))


def paragraphs(lines) -> str:
    """Sentences as HTML paragraphs (escaped), for :func:`figure_text`.

    >>> paragraphs(["H < 1", "Two arms."])
    '<p>H &lt; 1</p><p>Two arms.</p>'
    """
    return "".join(f"<p>{html.escape(line, quote=False)}</p>" for line in lines)


#: TeX commands of the figures' labels, as a person reads them.
_SYMBOLS = {
    "ell": "ℓ", "phi": "φ", "varphi": "φ", "Delta": "Δ", "delta": "δ", "sigma": "σ",
    "theta": "θ", "rho": "ρ", "pi": "π", "kappa": "κ", "omega": "ω", "alpha": "α", "mu": "μ",
    "cdot": "·", "times": "×", "pm": "±", "leq": "≤", "le": "≤", "geq": "≥", "ge": "≥",
    "infty": "∞", "to": "→", "approx": "≈", "ldots": "…", "dots": "…", "circ": "°", "|": "‖",
    "det": "det", "sin": "sin", "cos": "cos", "max": "max", "min": "min", "log": "log",
    "prime": "′", "degree": "°",
}
_SUPERSCRIPTS = str.maketrans("0123456789+-−=()nTi", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ⁿᵀⁱ")


def _tex_plain(tex: str) -> str:
    """One mathtext span (without its ``$``) in plain words and Unicode: ``\\ell_3`` is ``ℓ3``,
    ``V^2/A`` is ``V²/A``, ``\\ddot q_1`` is ``d²q1/dt²``, ``\\sqrt{\\det JJ^T}`` is
    ``√(det JJᵀ)``."""
    import re

    for wrapper in ("mathrm", "boldsymbol", "mathbf", "mathit", "text", "operatorname"):
        tex = re.sub(r"\\" + wrapper + r"\s*\{([^{}]*)\}", r"\1", tex)
    tex = re.sub(r"\\left|\\right|\\big|\\Big", "", tex)
    tex = re.sub(r"\\[,;:! ]|\\quad|~", " ", tex)
    # derivatives: \ddot q_1 -> d²q1/dt², \dot{q}_{2} -> dq2/dt
    def derivative(m):
        order, name, sub = m.group(1), m.group(2), m.group(3) or ""
        sub = sub.strip("_{}")
        return f"d²{name}{sub}/dt²" if order == "ddot" else f"d{name}{sub}/dt"
    tex = re.sub(r"\\(ddot|dot)(?![A-Za-z])\s*\{?\s*([A-Za-z])\s*\}?(_\{[^{}]*\}|_\w)?",
                 derivative, tex)
    while True:   # innermost groups first
        new = re.sub(r"\\sqrt\s*\{([^{}]*)\}", r"√(\1)", tex)
        new = re.sub(r"\\frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}", r"(\1)/(\2)", new)
        if new == tex:
            break
        tex = new
    tex = _symbols(tex)

    def superscript(m):
        body = m.group(1) if m.group(1) is not None else m.group(2)
        body = _symbols(body)
        if body in ("*", "′", "'", "″"):
            return body
        plain = body.translate(_SUPERSCRIPTS)
        return plain if all(c in "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿᵀⁱ" for c in plain) else f"^({body})"
    tex = re.sub(r"\^\{([^{}]*)\}|\^(\\\w+|.)", superscript, tex)
    tex = re.sub(r"_\{([^{}]*)\}|_(\\\w+|.)",
                 lambda m: m.group(1) if m.group(1) is not None else m.group(2), tex)
    tex = _symbols(tex)
    return tex.replace("{", "").replace("}", "").replace("\\", "")


def _symbols(tex: str) -> str:
    import re

    return re.sub(r"\\([A-Za-z]+|\|)", lambda m: _SYMBOLS.get(m.group(1), m.group(1)), tex)


def plain(text: str) -> str:
    r"""A figure's label in plain words: each mathtext span ``$...$`` read as a person would say
    it (Unicode symbols, super- and subscripts written out), spaces and line breaks collapsed.

    >>> plain(r"$\ell$ = (1, 0.5, 0.25) m, $V^2/A$ = 54°, towards $q_B''$")
    "ℓ = (1, 0.5, 0.25) m, V²/A = 54°, towards qB''"
    >>> plain(r"$\ddot q_1$ [deg/s$^2$], $\sqrt{\det JJ^T}$, $(q_2^*, q_3^*)$, $10^{-5}$")
    'd²q1/dt² [deg/s²], √(det JJᵀ), (q2*, q3*), 10⁻⁵'
    """
    import re

    text = re.sub(r"\$([^$]*)\$", lambda m: _tex_plain(m.group(1)), str(text))
    return "; ".join(" ".join(line.split()) for line in text.splitlines() if line.strip())


def _range(axis_label: str, limits) -> str:
    """``'x0 from -2 to 2 m'`` for the label ``'$x_0$ [m]'`` and the limits ``(-2, 2)``."""
    import re

    from ..core.formats import number

    label = plain(axis_label)
    found = re.fullmatch(r"(.*?)\s*\[([^\]]*)\]", label)
    name, unit = (found.group(1), " " + found.group(2)) if found else (label, "")
    lo, hi = sorted(float(v) for v in limits)
    return f"{name} from {number(lo, 2)} to {number(hi, 2)}{unit}"


def _panel(axes) -> str:
    """One panel in words: its title, its own legend's entries, the words written on it, and
    the range of each labelled axis."""
    parts = []
    titles = [plain(axes.get_title(loc)) for loc in ("left", "center", "right")]
    title = "; ".join(t for t in titles if t)
    legend = axes.get_legend()
    if legend is not None:
        entries = [plain(t.get_text()) for t in legend.get_texts() if t.get_text()]
        if entries:
            parts.append("shows " + "; ".join(entries))
    words = [plain(t.get_text()) for t in axes.texts if t.get_visible()
             and any(c.isalpha() for c in t.get_text())]   # not the joints' numbers
    if words and len(words) <= 12:
        parts.append("marked " + ", ".join(dict.fromkeys(words)))
    if axes.axison:
        ranges = []
        axis_names = [("horizontal", axes.get_xlabel, axes.get_xlim),
                      ("vertical", axes.get_ylabel, axes.get_ylim)]
        if hasattr(axes, "get_zlabel"):
            axis_names.append(("height", axes.get_zlabel, axes.get_zlim))
        for _, label, limits in axis_names:
            if label():
                ranges.append(_range(label(), limits()))
        if ranges:
            parts.append(", ".join(ranges))
    if axes.get_label() == "<colorbar>" and parts:
        return "colour scale: " + "; ".join(parts)
    if title:
        return f"{title}: " + "; ".join(parts) if parts else title
    return "; ".join(parts)


def figure_alt(figure, lead: str = "Figure, the steps above drawn") -> str:
    r"""A text alternative of a static figure for its ``<img>``, in plain words (no TeX): its
    title, then each panel -- its title, what its legend says is drawn, the words written on it
    and the range of each axis, all read from the objects drawn -- and the figure's own legend.

    >>> from matplotlib.figure import Figure
    >>> fig = Figure()
    >>> ax = fig.subplots()
    >>> _ = ax.plot([0, 1.75], [0, 0], label=r"stretched, $\ell_1 + \ell_2 + \ell_3$ = 1.75 m")
    >>> _ = ax.set(title="Primary workspace", xlabel="$x_0$ [m]", xlim=(-2, 2))
    >>> _ = ax.legend()
    >>> figure_alt(fig, "Figure")
    'Figure: Primary workspace: shows stretched, ℓ1 + ℓ2 + ℓ3 = 1.75 m; x0 from -2 to 2 m.'
    """
    parts = []
    suptitle = figure.get_suptitle() if hasattr(figure, "get_suptitle") else ""
    if suptitle:
        parts.append(plain(suptitle))
    panels = [p for p in (_panel(ax) for ax in figure.axes if ax.get_visible()) if p]
    if len(panels) == 1:
        parts.append(panels[0])
    else:
        parts += [f"panel {k}, {p}" for k, p in enumerate(panels, start=1)]
    entries = [plain(t.get_text()) for legend in figure.legends for t in legend.get_texts()
               if t.get_text()]
    if entries:
        parts.append("key: " + "; ".join(dict.fromkeys(entries)))
    return f"{lead}: " + (". ".join(parts) or "the arm") + "."
