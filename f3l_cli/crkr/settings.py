"""The settings of one CrKR++ unit, under the thesis' names (section 3.3.2, Appendix B).

Python attributes are snake_case; the camelCase names (``lambda`` too) are the aliases that
YAML files and ``UnitSettings(**{...})`` use. Every field says its meaning and default.
"""

from __future__ import annotations

import math
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator
from pydantic_core import ErrorDetails, PydanticCustomError

from f3l_cli.errors import SettingsError

#: the largest round r: its Cholesky factor alone holds r(r+1)/2 floats (0.4 GB at 10 000, 4 TB at
#: 1e6), and an exact CrKR unit of n rollouts holds as much
MAX_ROLLOUTS_PER_RUN = 10_000
#: the smallest σ_k whose square (the kernel divides by it) is a normal float, not an underflow to 0
MIN_KERNEL_STD_DEV = math.sqrt(2.0 * 2.0 ** -1022)


#: what a key that is no setting is told; a caller that knows more (the compiler) says more
UNKNOWN_SETTING = "unknown setting (check the spelling against the thesis' names)"
#: what a value of the wrong type should have been, by pydantic's error type
_WANTED = {"bool_type": "true or false", "int_type": "an integer", "float_type": "a number"}


def settings_error(exc: ValidationError, *, say_types: bool = False) -> SettingsError:
    """pydantic's errors as one SettingsError, a problem per error at its setting's key. Its
    message says them all as users have always read it ("key: message; ..."; pydantic's "Value
    error, " before a model-wide problem); the problems go without that prefix. With
    ``say_types``, a wrong type says what was given."""
    problems, lines = [], []
    for err in exc.errors():
        key = ".".join(str(p) for p in err["loc"]) or None
        message = _in_words(err, say_types)
        problems.append((key, message))
        shown = err["msg"] if err["type"] == "value_error" else message
        lines.append(f"{key}: {shown}" if key else shown)
    return SettingsError("; ".join(lines), tuple(problems))


def _in_words(err: ErrorDetails, say_types: bool) -> str:
    """One of pydantic's errors in the settings' words."""
    if err["type"] == "extra_forbidden":
        return UNKNOWN_SETTING
    if err["type"] == "value_error":
        return str(err["ctx"]["error"])
    wanted = _WANTED.get(err["type"]) if say_types else None
    if wanted:
        return f"must be {wanted}" + (boolean_note(err["input"]) or f", got {err['input']!r}")
    return err["msg"]


def boolean_note(value: Any) -> str:
    """What to say when a number was expected and YAML gave a boolean (``no``, ``off``, ``yes``)."""
    if isinstance(value, bool):
        return (f", got {str(value).lower()}: YAML reads yes/no/on/off/true/false as booleans; "
                "write a number")
    return ""


class UnitSettings(BaseModel):
    """Fixed strategy parameters of a CrKR++ unit; the evolving state lives on the unit.

    Built from the thesis' camelCase names (``lambda`` too), read back as snake_case attributes;
    every field not given keeps its documented default:

    >>> from f3l_cli.crkr import UnitSettings
    >>> s = UnitSettings(numberStateVariables=2, **{"lambda": 0.7}, kernelStdDev=0.35)
    >>> s.number_state_variables, s.lambda_, s.kernel_std_dev, s.rollouts_per_run
    (2, 0.7, 0.35, 300)
    >>> UnitSettings(kernelStd=0.3)
    Traceback (most recent call last):
    ...
    f3l_cli.errors.SettingsError: kernelStd: unknown setting (check the spelling against the thesis' names)
    """

    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)

    number_state_variables: int = Field(1, alias="numberStateVariables", ge=1,
                                        description="d, the dimension of the state.")
    number_meta_parameters: int = Field(1, alias="numberMetaParameters", ge=1,
                                        description="g, the number of parameters the unit maps to.")
    lambda_: float = Field(1.0, alias="lambda", gt=0, allow_inf_nan=False,
                           description="λ: cost regularisation; larger means slower, steadier learning. "
                                       "Choose it on the scale of the task's costs.")
    lambda_for_standardized_costs: float = Field(
        25.0, alias="lambdaForStandardizedCosts", gt=0, allow_inf_nan=False,
        description="λ_std: replaces λ once the standardization pool is full (λ·c_mean = λ_std·č).")
    variance_multiplier: float = Field(1.0, alias="varianceMultiplier", ge=0, allow_inf_nan=False,
                                       description="V: scales the exploration variance; 0 makes the unit deterministic.")
    minimum_variance: float = Field(0.0, alias="minimumVariance", ge=0, allow_inf_nan=False,
                                    description="Floor of σ² so that exploration never stops (0: no floor).")
    kernel_std_dev: float = Field(1.0, alias="kernelStdDev", gt=0, allow_inf_nan=False,
                                  description="σ_k of the Gaussian kernel, in state units.")
    kernel_multiplier: float = Field(1.0, alias="kernelMultiplier", gt=0, allow_inf_nan=False,
                                     description="M of the Gaussian kernel; k(s, s) = M.")
    aging_factor: float = Field(0.0, alias="agingFactor", ge=0, allow_inf_nan=False,
                                description="a: deepens the variance valleys as samples accumulate "
                                            "(σ² ← σ*² exp(-a n (k(s,s) - σ*²))); 0: off.")
    rollouts_per_run: int = Field(300, alias="rolloutsPerRun", ge=1,
                                  description="r: samples per round; a round's regression is folded into the "
                                              "accumulated mean when it fills (a split). At most "
                                              f"{MAX_ROLLOUTS_PER_RUN} (memory).")
    maximum_cost: float = Field(math.inf, alias="maximumCost", gt=0,
                                description="Trials costing more are rejected: counted, never learned from.")
    maximum_cost_standardized: float = Field(math.inf, alias="maximumCostStandardized", gt=0,
                                             description="Trials whose standardized cost č is higher are rejected.")
    standardize_pool_size: int = Field(0, alias="standardizePoolSize", ge=0,
                                       description="o: state-cost pairs kept for standardization; 0 turns it off.")
    number_tryouts_considered_when_standardizing: int = Field(
        9, alias="numberTryoutsConsideredWhenStandardizing", ge=2,
        description="m: nearest pool entries whose costs standardize a new cost.")
    max_admissible_distance_to_use_standardize_pool: float = Field(
        math.inf, alias="maxAdmissibleDistanceToUseStandardizePool", gt=0,
        description="Standardize only if all m neighbours are within this Euclidean distance.")
    hints_in_standardize_pool: bool = Field(
        True, alias="hintsInStandardizePool", strict=True,
        description="Whether hints join the standardization pool, as the thesis' samples do. Their "
                    "small artificial costs then make every rollout near them look bad (a large č), so "
                    "a step with hints refuses its rollouts there; false keeps hints out of the pool.")
    number_samples_before: int = Field(0, alias="numberSamplesBefore", ge=0,
                                       description="Samples learned in earlier sessions, counted by the aging term.")
    min_state_values: tuple[float, ...] | None = Field(
        None, alias="minStateValues", strict=False,
        description="Lower corner of the active-learning box (d values).")
    max_state_values: tuple[float, ...] | None = Field(
        None, alias="maxStateValues", strict=False,
        description="Upper corner of the active-learning box (d values).")

    def __init__(self, **data: Any) -> None:
        try:
            super().__init__(**data)
        except ValidationError as exc:
            raise settings_error(exc, say_types=True) from None

    @classmethod
    def typed(cls, **data: Any) -> UnitSettings:
        """Settings whose values must already have their types, as a structure file's do (YAML
        typed them): a string or a boolean is no number there, nor 3.0 an integer. The keyword
        constructor coerces those, for Python callers."""
        _TypedUnitSettings(**data)  # only checks: an instance of it would not equal the same settings read back
        return cls(**data)

    @field_validator("*", mode="before")
    @classmethod
    def _infinity_from_text(cls, value: Any) -> Any:
        """camel() stores infinity as "inf", and YAML reads a plain inf as that string."""
        if isinstance(value, str) and value.strip().lower() in {"inf", "+inf", "infinity"}:
            return math.inf
        return value

    @field_validator("rollouts_per_run")
    @classmethod
    def _round_fits_in_memory(cls, value: int) -> int:
        if value > MAX_ROLLOUTS_PER_RUN:
            raise PydanticCustomError(
                "rollouts_per_run_too_large",
                "{value} rollouts in one round do not fit in memory (its Cholesky factor alone holds "
                "r(r+1)/2 floats, {gib} GiB), give at most {most}",
                {"value": value, "gib": f"{value * (value + 1) / 2 * 8 / 2**30:.3g}", "most": MAX_ROLLOUTS_PER_RUN})
        return value

    @field_validator("kernel_std_dev")
    @classmethod
    def _kernel_std_dev_squares(cls, value: float) -> float:
        if value < MIN_KERNEL_STD_DEV:
            raise PydanticCustomError(
                "kernel_std_dev_underflow",
                "{value} is so small that its square underflows to 0 (the kernel divides by it), "
                "give at least {least} (in state units)", {"value": value, "least": f"{MIN_KERNEL_STD_DEV:.1e}"})
        return value

    @model_validator(mode="after")
    def _check_consistency(self) -> "UnitSettings":
        m, o = self.number_tryouts_considered_when_standardizing, self.standardize_pool_size
        if o and o < m:
            raise ValueError(f"standardizePoolSize ({o}) must be 0 or at least "
                             f"numberTryoutsConsideredWhenStandardizing ({m})")
        low, high = self.min_state_values, self.max_state_values
        if (low is None) != (high is None):
            raise ValueError("give both minStateValues and maxStateValues, or neither")
        if low is not None and high is not None:
            d = self.number_state_variables
            if len(low) != d or len(high) != d:
                raise ValueError(f"minStateValues and maxStateValues need {d} values each")
            if any(lo > hi or not (math.isfinite(lo) and math.isfinite(hi)) for lo, hi in zip(low, high)):
                raise ValueError("each minStateValues entry must be finite and <= its maxStateValues entry")
        return self

    @property
    def standardizing(self) -> bool:
        return self.standardize_pool_size > 0

    def camel(self) -> dict[str, Any]:
        """The settings under the thesis' names, JSON-safe (infinities as the string "inf")."""
        out = self.model_dump(by_alias=True)
        return {k: ("inf" if isinstance(v, float) and math.isinf(v) else v) for k, v in out.items()}


class _TypedUnitSettings(UnitSettings):
    """UnitSettings refusing what the keyword constructor coerces (UnitSettings.typed)."""

    model_config = ConfigDict(strict=True)
