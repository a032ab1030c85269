"""The derivations of chapters 3 and 4 as checkable claims (:class:`auvlib.lyapunov.LyapunovStep`).

They sit above :mod:`auvlib.control`: a law does not need its proof to run, and the control
layer does not import the verifier. :mod:`auvlib.derivations.path_following` holds sec. 3.6's
steps V1 -> V4, :mod:`auvlib.derivations.formation` sec. 4.4's V_1F -> V_4F.
:func:`check` is what the chapters' verification cells call: it checks one step and fails,
loudly, when the outcome is not the one the book reports.
"""

from __future__ import annotations

from dataclasses import dataclass

from .._lazy import lazy_submodules
from ..lyapunov import LyapunovStep, RateCheck, verify

__all__ = ["OutcomeChanged", "StepReport", "check", "path_following", "proof_closure", "formation"]
_SUBMODULES = ("path_following", "proof_closure", "formation")


class OutcomeChanged(AssertionError):
    """A derivation step no longer passes (or fails) as the book says it does."""


@dataclass(frozen=True)
class StepReport:
    """One checked step.

    Parameters
    ----------
    step : LyapunovStep
        The claim.
    result : RateCheck
        What :func:`auvlib.lyapunov.verify` found.
    """

    step: LyapunovStep
    result: RateCheck

    @property
    def text(self) -> str:
        """Two or three lines: the step, the numbers, the verdict against the expectation."""
        s, r = self.step, self.result
        verdict = "PASS" if r.passed else "FAIL"
        expected = "PASS" if s.expect_pass else "FAIL"
        return (
            f"{s.name}   [{s.equation}]  {s.note}\n"
            f"  {r.n} states compared ({r.n_masked} outside the claim's domain); max relative "
            f"error {r.max_rel_error:.2e}, max abs error {r.max_abs_error:.3g}; claimed sign "
            f"'{r.sign}' holds on {100 * r.sign_fraction:.2f} %\n"
            f"  -> {verdict} (expected {expected})"
        )


def check(step: LyapunovStep, n: int, seed: int = 3, min_fraction: float = 0.005) -> StepReport:
    """Verify a step on n sampled states and insist on the recorded outcome.

    Parameters
    ----------
    step : LyapunovStep
        The claim, with its ``expect_pass``.
    n : int
        Number of states sampled in the step's box.
    seed : int
        Seed of the sample.
    min_fraction : float
        Smallest fraction of the n states that must lie inside the claim's domain (its mask)
        for the check to decide anything.

    Returns
    -------
    StepReport

    Raises
    ------
    OutcomeChanged
        If the step passes where it is recorded to fail or the reverse, if a recorded failure
        is only a tolerance effect (relative error below 100 times the tolerance with the sign
        holding), or if too few states were compared.
    """
    rep = verify(step, n=n, seed=seed)
    out = StepReport(step, rep)
    if rep.n < min_fraction * n:
        raise OutcomeChanged(f"{step.name}: only {rep.n} of {n} states in the claim's domain")
    if rep.passed != step.expect_pass:
        raise OutcomeChanged(f"{step.name}: outcome changed, the library regressed\n{out.text}")
    if not step.expect_pass and not (rep.max_rel_error > 1e2 * rep.rtol or rep.sign_fraction < 1):
        raise OutcomeChanged(f"{step.name}: the recorded failure is only marginal\n{out.text}")
    return out


# The submodules load on first access (PEP 562), keeping the package import cheap.
__getattr__ = lazy_submodules(__name__, _SUBMODULES)
