"""The explorers' sliders, which take only valid values, and the checks of an explorer's
keywords.

**Sliders take only valid values**: lengths and bounds have positive minimums, angles are in
degrees (as a person reads them) and wrapped to (-180, 180]; an initial value outside a slider's
range widens the range, and a value that no slider may hold (zero, negative, not finite) is
refused with a ``ValueError`` naming it. A value set later outside a slider's range --
``explorer.set(l1=5)`` or ``explorer.controls["l1"].value = 5`` -- is refused too (a
:class:`SliderRangeError`, a ``ValueError``, naming the slider and its range), not clamped as
ipywidgets would; widen the slider first (``controls["l1"].max = 5``). An explorer makes its
sliders refuse so (:func:`refuse_outside_range`) when it is built.

An explorer's initial lengths, bounds or angles are three numbers (:func:`triple`); a keyword
of the first releases (:data:`RENAMED`) still works until planar3r 0.2.0, as the one that
replaced it, with a ``DeprecationWarning`` naming it (:func:`accepts_renamed`), and any other
keyword is refused (:func:`refuse_renamed`).

>>> slider = length_slider("l1", 1.0)
>>> refuse_outside_range("l1", slider)
>>> try:
...     slider.value = 5.0
... except SliderRangeError as error:
...     print(str(error).split(" (")[0])
l1 must be within its slider's range [0.05, 2], got 5.0
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

import ipywidgets as widgets
from traitlets import TraitError

from ..core import angles
from ..core.deprecation import warn_renamed
from ..core.validation import positive_scalar
from . import a11y

_STYLE = {"description_width": "initial"}


def _range(name: str, value: float, low: float, high: float, step: float,
           unit: str) -> tuple[float, float, float]:
    """The slider's ``(low, high, step)``, widened to hold ``value``."""
    low, high, step = (positive_scalar(f"{name}'s {what}", v, unit)
                       for what, v in (("minimum", low), ("maximum", high), ("step", step)))
    return min(low, value), max(high, value), step


def spoken_name(name: str) -> str:
    """What a slider named ``name`` is, in words, for its accessible name (without the unit):
    ``l1`` is "link 1 length", ``V2`` "joint 2 velocity bound V2", ``A3`` "joint 3
    acceleration bound A3"; any other name is itself.

    >>> spoken_name("l1"), spoken_name("A3"), spoken_name("q2")
    ('link 1 length', 'joint 3 acceleration bound A3', 'q2')
    """
    import re

    found = re.fullmatch(r"([lVA])(\d)", name)
    if found is None:
        return name
    kind, joint = found.groups()
    if kind == "l":
        return f"link {joint} length"
    return f"joint {joint} {'velocity' if kind == 'V' else 'acceleration'} bound {name}"


def length_slider(name: str, value: float, low: float = 0.05, high: float = 2.0,
                  step: float = 0.05, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a link length in m: positive minimum, widened to hold ``value``; its
    accessible name is ``label`` (default :func:`spoken_name`) and the unit.

    >>> length_slider("l1", 3.0).max, length_slider("l1", 0.01).min
    (3.0, 0.01)
    >>> length_slider("l1", 1.0).tooltip
    'link 1 length, m'
    """
    value = positive_scalar(name, value, "m")
    low, high, step = _range(name, value, low, high, step, "m")
    slider = widgets.FloatSlider(value=value, min=low, max=high, step=step,
                                 description=f"{name} [m]", readout_format=".2f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), "m")


def length_sliders(lengths) -> dict[str, widgets.FloatSlider]:
    """The three link-length sliders ``l1, l2, l3`` (m) at ``lengths``, by name.

    >>> sorted(length_sliders((1, 0.5, 0.25)))
    ['l1', 'l2', 'l3']
    """
    return {f"l{i + 1}": length_slider(f"l{i + 1}", v) for i, v in enumerate(lengths)}


def wrap_degrees(value: float) -> float:
    """An angle in deg wrapped to (-180, 180], reduced exactly: see
    :func:`planar3r.core.angles.wrap_degrees`.

    >>> wrap_degrees(400), wrap_degrees(-180), wrap_degrees(180)
    (40.0, 180.0, 180.0)
    """
    return angles.wrap_degrees(value)


def angle_slider(name: str, value_deg: float, low: float = -180.0, high: float = 180.0,
                 step: float = 1.0, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a joint angle, in degrees (the explorer converts to rad); the value is
    wrapped to (-180, 180]. Its accessible name is ``label`` (default ``name``) and the unit.

    >>> angle_slider("q1", 400).value, angle_slider("q2", 0).tooltip
    (40.0, 'q2, deg')
    """
    try:
        value = wrap_degrees(value_deg)
    except ValueError:
        raise ValueError(f"{name} must be a finite angle in deg, got {value_deg!r}") from None
    step = positive_scalar(f"{name}'s step", step, "deg")
    slider = widgets.FloatSlider(value=value, min=min(low, value), max=max(high, value),
                                 step=step, description=f"{name} [deg]", readout_format=".0f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), "deg")


def bound_slider(name: str, value: float, unit: str, low: float = 10.0, high: float = 360.0,
                 step: float = 5.0, label: str | None = None) -> widgets.FloatSlider:
    """A slider for a velocity or acceleration bound in degree units: positive minimum, widened
    to hold ``value``; a bound that is not positive is refused.

    >>> bound_slider("V1", 720, "deg/s").max
    720.0
    """
    value = positive_scalar(name, value, unit)
    low, high, step = _range(name, value, low, high, step, unit)
    slider = widgets.FloatSlider(value=value, min=low, max=high, step=step,
                                 description=f"{name} [{unit}]", readout_format=".0f",
                                 continuous_update=True, style=_STYLE)
    return a11y.name_control(slider, label or spoken_name(name), unit)


def triple(name: str, values, unit: str) -> tuple[float, float, float]:
    """Three numbers (an explorer's initial lengths, bounds or angles), or a ``ValueError``
    naming ``name``.

    >>> triple("V_deg_s", (90, 120, 60), "deg/s")
    (90.0, 120.0, 60.0)
    """
    try:
        a, b, c = (float(v) for v in values)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be 3 numbers in {unit}, got {values!r}") from None
    return (a, b, c)


def positive_keyword(name: str, value, unit: str) -> float:
    """An explorer's keyword that is one positive finite number in ``unit``, as a float, or a
    ``ValueError`` naming it and what it may be.

    >>> positive_keyword("ellipse_scale", 0.3, "m per m/s")
    0.3
    >>> try:
    ...     positive_keyword("ellipse_scale", float("nan"), "m per m/s")
    ... except ValueError as error:
    ...     print(error)
    ellipse_scale must be a positive finite number in m per m/s, got nan
    """
    return positive_scalar(name, value, unit)


def whole_keyword(name: str, value, low: int, high: int, what: str = "") -> int:
    """An explorer's keyword that is a whole number from ``low`` to ``high`` (a count of
    samples, grid nodes, levels: bounded, so that no value takes more memory than a figure
    needs), or a ``ValueError`` naming it and its range, before anything is computed.

    >>> whole_keyword("levels", 30.0, 1, 1000)
    30
    >>> try:
    ...     whole_keyword("samples", 10**9, 2, 100_000, "sample times per profile")
    ... except ValueError as error:
    ...     print(error)
    samples (sample times per profile) must be a whole number from 2 to 100000, got 1000000000
    """
    try:
        number = float(value)
        whole = number.is_integer() and not isinstance(value, bool)
    except (TypeError, ValueError, OverflowError):
        whole = False
    if not whole or not low <= number <= high:
        what = f" ({what})" if what else ""
        raise ValueError(f"{name}{what} must be a whole number from {low} to {high}, got "
                         f"{value!r}")
    return int(number)


#: The keywords of the first releases, each with the one that replaced it and what it holds
#: (``V`` was in deg/s, where the core's ``V`` is in rad/s: the unit is now in the name).
RENAMED = {"answers": ("show_answers", "whether the answers are shown at first"),
           "V": ("V_deg_s", "the velocity bounds, deg/s"),
           "A": ("A_deg_s2", "the acceleration bounds, deg/s²"),
           "q": ("q_deg", "the joint angles, deg")}


class RenamedKeywordError(TypeError):
    """An explorer was given a keyword of the first releases (:data:`RENAMED`) together with the
    one that replaced it."""


_Init = TypeVar("_Init", bound=Callable[..., None])


def accepts_renamed(init: _Init) -> _Init:
    """``init`` (an explorer's ``__init__``) taking the keywords of the first releases too, each
    as the one that replaced it (:data:`RENAMED`) if ``init`` has that one, with a
    ``DeprecationWarning`` that names it; both at once are a :class:`RenamedKeywordError`.
    :class:`planar3r.ui.live.Explorer` wraps its own and every subclass's ``__init__`` so.

    >>> import warnings
    >>> class Motion:
    ...     @accepts_renamed
    ...     def __init__(self, V_deg_s=(90, 120, 60)):
    ...         self.V_deg_s = V_deg_s
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     Motion(V=(10, 20, 30)).V_deg_s
    (10, 20, 30)
    >>> print(caught[0].message)  # doctest: +NORMALIZE_WHITESPACE
    the keyword Motion(V=) is deprecated and goes in planar3r 0.2.0: use Motion(V_deg_s=)
    (the velocity bounds, deg/s)
    """
    parameters = inspect.signature(init).parameters

    @functools.wraps(init)
    def taking_renamed(self: Any, *args: Any, **kwargs: Any) -> None:
        owner = type(self).__name__
        for old in [name for name in kwargs if name in RENAMED]:
            new, what = RENAMED[old]
            if new not in parameters:
                continue  # not a keyword of this explorer: refused as any other
            if new in kwargs:
                raise RenamedKeywordError(f"{owner}: {old}= is the old name of {new}= ({what}): "
                                          f"give {new}= alone")
            warn_renamed(f"{owner}({old}=)", f"{owner}({new}=) ({what})", what="keyword",
                         skip=(__file__,))
            kwargs[new] = kwargs.pop(old)
        init(self, *args, **kwargs)

    return taking_renamed  # type: ignore[return-value]


def refuse_renamed(owner: str, given: Mapping[str, object]) -> None:
    """Refuse keywords beyond ``owner``'s own with Python's usual ``TypeError`` (those of the
    first releases have become their new names already, :func:`accepts_renamed`). Nothing
    happens when ``given`` is empty.

    >>> try:
    ...     refuse_renamed("TrajectoryExplorer", {"speed": (90, 120, 60)})
    ... except TypeError as error:
    ...     print(error)
    TrajectoryExplorer() got an unexpected keyword argument 'speed'
    """
    for name in given:
        raise TypeError(f"{owner}() got an unexpected keyword argument {name!r}")


class SliderRangeError(TraitError, ValueError):
    """A value set outside a slider's range: refused (ipywidgets itself would clamp it)."""


def check_in_range(name: str, control: widgets.ValueWidget, value) -> None:
    """Refuse, with :class:`SliderRangeError` naming the slider and its range, a ``value``
    outside a bounded slider's ``[min, max]`` (NaN too); a control without bounds takes any.

    >>> check_in_range("l1", length_slider("l1", 1.0), 1.5)
    >>> try:
    ...     check_in_range("l1", length_slider("l1", 1.0), float("nan"))
    ... except SliderRangeError as error:
    ...     print(str(error).split(" (")[0])
    l1 must be within its slider's range [0.05, 2], got nan
    """
    low, high = getattr(control, "min", None), getattr(control, "max", None)
    if low is None or high is None or isinstance(control, widgets.FloatLogSlider):
        return
    if not low <= value <= high:  # NaN is refused too
        raise SliderRangeError(
            f"{name} must be within its slider's range [{low:g}, {high:g}], got {value!r} "
            f"(set controls[{name!r}].min or .max first to widen it)")


def refuse_outside_range(name: str, control: widgets.ValueWidget) -> None:
    """Make a bounded slider refuse, with :class:`SliderRangeError` naming it and its range, a
    ``value`` set from Python outside ``[min, max]`` instead of silently clamping it (its range
    still moves the value along, as ipywidgets does, when ``min`` or ``max`` is set past it, and
    a value the page sends -- which its slider keeps in range -- is clamped as before)."""
    if isinstance(control, widgets.FloatLogSlider) or not all(
            hasattr(control, bound) for bound in ("min", "max")):
        return

    def refuse(owner, proposal):
        value = proposal["value"]
        if not owner.min <= value <= owner.max:  # NaN is refused too
            if "value" in getattr(owner, "_property_lock", {}):  # sent by the page: clamped,
                return min(max(value, owner.min), owner.max)    # as ipywidgets does
            check_in_range(name, owner, value)
        return value

    control._register_validator(refuse, ("value",))
