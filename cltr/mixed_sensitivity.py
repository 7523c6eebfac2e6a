"""Mixed sensitivity in one call: from a plant and its weights to a controller.

In the spirit of python-control's ``mixsyn`` (MATLAB's ``mixsyn``): the weights
W_S on S, W_KS on KS and W_T on T (the thesis's W₁ and W₂ are ``ws`` and ``wt``)
build the plant of :func:`cltr.generalized.augment`, and one synthesis designs
the controller:

- ``method="cltr"`` (default): H∞/CLTR, one Riccati equation per γ
  (:func:`cltr.recovery.hinf_cltr`); needs no control weight;
- ``method="dgkf"``: the two-Riccati central controller
  (:func:`cltr.hinf.hinf_dgkf`); needs D₁₂ of full column rank, i.e. a ``wks``
  with a nonzero feedthrough (or a biproper plant).

A discrete plant is designed through the w-plane (:func:`cltr.discrete.discrete_hinf_cltr`,
method ``"cltr"`` only), with w-plane weights.

The controller returned is used as u = K e, e = r − y: its inputs are named
``e[i]`` and its outputs ``u[i]``.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import replace
from typing import Literal

from cltr.discrete import DiscreteHinfCLTRDesign, discrete_hinf_cltr
from cltr.errors import ParameterError, PlantAssumptionError
from cltr.generalized import augment
from cltr.hinf import HinfDesign, hinf_dgkf
from cltr.lti import named_controller
from cltr.recovery import HinfCLTRDesign, hinf_cltr
from cltr.validation import SystemLike, as_statespace, domain_of

__all__ = ["mixed_sensitivity"]

Method = Literal["cltr", "dgkf"]


def _options_of(synthesis: Callable[..., object], passed: tuple[str, ...]) -> tuple[str, ...]:
    """The keyword options of ``synthesis`` that ``mixed_sensitivity`` does not set itself."""
    return tuple(name for name, parameter in inspect.signature(synthesis).parameters.items()
                 if parameter.kind is parameter.KEYWORD_ONLY and name not in passed)


def mixed_sensitivity(G: SystemLike, ws: object, wks: object = None, wt: object = None, *,
                      method: Method = "cltr", gamma: float | None = None, tol: float = 1e-4,
                      balance: bool = True, display: bool = False, **options: float | str
                      ) -> HinfCLTRDesign | HinfDesign | DiscreteHinfCLTRDesign:
    """Design a mixed-sensitivity H∞ controller for ``G``: min ‖[W_S S; W_KS KS; W_T T]‖∞.

    Parameters
    ----------
    G
        The plant: continuous, or discrete (then the w-plane route of section 3.6.2).
    ws, wks, wt
        The weights on S, KS and T, in the order of MATLAB's and python-control's
        ``mixsyn`` (W1, W2, W3), positional or by name: numbers, ``(num, den)``,
        SISO or square systems (see :func:`cltr.generalized.augment`). For a
        discrete plant they are w-plane (continuous) weights, or discrete ones of
        the plant's sampling period, as :func:`cltr.discrete.discrete_hinf_cltr`
        takes them; ``wt`` may then be left out too.
    method
        ``"cltr"`` (H∞/CLTR) or ``"dgkf"`` (two Riccati equations; continuous only).
    gamma
        The level γ (the state-feedback level for ``"cltr"``); ``None`` searches
        the optimum to ``tol``.
    tol
        Relative tolerance of the γ search.
    balance
        Solve in balanced units (default), as the synthesis does.
    display
        Print each γ tested, as it is tested.
    **options
        Passed to the synthesis: ``origin_shift``, ``observer_margin`` and
        ``eps_choice`` for ``"cltr"``, ``alpha`` for a discrete plant.

    Returns
    -------
    HinfCLTRDesign, HinfDesign or DiscreteHinfCLTRDesign
        The design; its ``controller`` has inputs ``e[i]`` and outputs ``u[i]``,
        ``closed_loop`` is [W_S S; W_KS KS; W_T T] and ``closed_loop_norm`` the
        level it reaches.

    Raises
    ------
    ParameterError
        If ``method`` is unknown, or ``"dgkf"`` is asked for a discrete plant.
    PlantAssumptionError
        If ``"dgkf"`` is asked without a control weight of full rank (D₁₂ = 0).

    Examples
    --------
    >>> import control as ct
    >>> G = ct.tf([1.0], [1.0, -1.0])                     # unstable
    >>> design = mixed_sensitivity(G, ws=ct.tf([1.0], [1.0, 0.01]), wks=0.1, method="dgkf")
    >>> design.controller.input_labels, bool(design.closed_loop_norm < design.gamma)
    (['e[0]'], True)
    """
    if method not in ("cltr", "dgkf"):
        raise ParameterError(f"method must be 'cltr' or 'dgkf', got {method!r}")
    plant = as_statespace(G, name="G")
    accepted = (_options_of(discrete_hinf_cltr, ("ws", "wks", "wt", "gamma", "tol", "balance",
                                                 "display"))
                if domain_of(plant) == "discrete"
                else _options_of(hinf_cltr, ("tol", "balance", "display")) if method == "cltr"
                else ())
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise ParameterError(
            f"mixed_sensitivity(method={method!r}) on a {domain_of(plant)} plant takes no "
            f"option {', '.join(map(repr, unknown))}; its options are "
            f"{', '.join(map(repr, accepted)) if accepted else 'none'}")
    if domain_of(plant) == "discrete":
        if method != "cltr":
            raise ParameterError(
                "a discrete plant is designed through the w-plane with method='cltr'; the "
                "DGKF synthesis here is continuous (map the plant with cltr.z_to_w first)")
        design = discrete_hinf_cltr(plant, ws=ws, wks=wks, wt=wt, gamma=gamma, tol=tol,
                                    balance=balance, display=display, **options)
    else:
        P = augment(plant, ws=ws, wks=wks, wt=wt)
        if method == "dgkf":
            if P.D12.size == 0 or not P.D12.any():
                raise PlantAssumptionError(
                    "method='dgkf' needs D12 of full column rank: give a control weight wks "
                    "with a nonzero feedthrough (mixsyn's W2), or use method='cltr', which "
                    "needs none")
            design = hinf_dgkf(P, gamma, tol=tol, balance=balance, display=display)
        else:
            design = hinf_cltr(P, gamma, tol=tol, balance=balance, display=display, **options)
    return replace(design, controller=named_controller(design.controller, "e"))
