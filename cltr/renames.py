"""The names renamed for one naming scheme, kept as deprecated aliases for one release.

The scheme (issue 28): a discrete-time function is its continuous counterpart's name
with the prefix ``discrete_`` (``discrete_lqr``, ``discrete_lqg_ltr``,
``discrete_hinf_cltr``), and every result class of a design ends in ``Design``
(``HinfStateFeedbackDesign``, ``DiscreteLQGLTRDesign``). An old name still works, from
its module and from :mod:`cltr`, and issues a :class:`DeprecationWarning` naming the
new one; a save file that names an old class loads as the new one. CHANGELOG.md
records each rename.
"""

from __future__ import annotations

import importlib
import warnings

__all__ = ["RENAMED", "renamed_attribute"]

#: Each old name → (the module that defines the object, its new name).
RENAMED: dict[str, tuple[str, str]] = {
    "hinf_cltr_discrete": ("cltr.discrete", "discrete_hinf_cltr"),
    "hinf_state_feedback_discrete": ("cltr.discrete_state_feedback",
                                     "discrete_hinf_state_feedback"),
    "hinf_cltr_direct": ("cltr.discrete_recovery", "discrete_hinf_cltr_direct"),
    "HinfStateFeedback": ("cltr.state_feedback", "HinfStateFeedbackDesign"),
    "DiscreteLQGLTR": ("cltr.discrete", "DiscreteLQGLTRDesign"),
    "SimplifiedSISOLTR": ("cltr.discrete", "SimplifiedSISOLTRDesign"),
    "DiscreteHinfCLTR": ("cltr.discrete", "DiscreteHinfCLTRDesign"),
    "DirectDiscreteHinfCLTR": ("cltr.discrete_recovery", "DiscreteHinfCLTRDirectDesign"),
    "DiscreteHinfStateFeedback": ("cltr.discrete_state_feedback",
                                  "DiscreteHinfStateFeedbackDesign"),
    "DelayedLoopShaping": ("cltr.delayed_loop", "DelayedLoopShapingDesign"),
}


def renamed_attribute(module: str, name: str) -> object:
    """The object an old ``name`` of ``module`` (or of the package ``cltr``) now has.

    For a module's ``__getattr__``: issues a :class:`DeprecationWarning` naming the
    new name, and raises :class:`AttributeError` for a name that was never renamed.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     obj = renamed_attribute("cltr", "hinf_cltr_discrete")
    >>> obj.__name__, caught[0].category.__name__
    ('discrete_hinf_cltr', 'DeprecationWarning')
    """
    home, new = RENAMED.get(name, (None, None))
    if home is None or module not in (home, "cltr"):
        raise AttributeError(f"module {module!r} has no attribute {name!r}")
    warnings.warn(f"{module}.{name} is renamed {new} (see CHANGELOG.md); the old name will be "
                  "removed in the next release", DeprecationWarning, stacklevel=3)
    return getattr(importlib.import_module(home), new)
