"""Primitives as data: what a step produces, what a mix reads, what the run directory stores.

A primitive maps some of the structure's states to some of its parameters. Its learnable form
is the engine's :class:`~f3l_cli.crkr.Baseline` (a sum of kernel expansions, each with its own
kernel, plus the last round and pool a unit needs to continue). A merge through a user's
combining function, or a ⊕ over primitives that read different states, has no such form: it is
kept as its parts and can be evaluated and fixed, but not learned further.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass

import numpy as np

from f3l_cli.crkr import Baseline, Expansion, kernel_from_dict
from f3l_cli.errors import StoredFileError
from f3l_cli.storage import check_header, read_npz, write_npz

FORMAT = "f3l-primitive"
COLUMNS = "columns:"  # the stored ``combine`` of a branch of a composite: "columns:0,2"
VERSION = 1


@dataclass(frozen=True, eq=False)
class Primitive:
    """A named mapping from ``states`` to ``parameters`` (names, in the structure's order)."""

    name: str
    states: tuple[str, ...]
    parameters: tuple[str, ...]
    baseline: Baseline | None = None  # the learnable form
    parts: tuple["Primitive", ...] = ()  # a combination that is not a single kernel sum
    combine: str = "oplus"
    columns: tuple[int, ...] = ()  # a branch of a composite: these output columns of its one part

    @property
    def learnable(self) -> bool:
        return self.baseline is not None

    def __call__(self, states: np.ndarray, state_names: tuple[str, ...]) -> np.ndarray:
        """Outputs (q, len(parameters)) at full structure states (q, len(state_names))."""
        from f3l_cli.f3l.mix import combine_outputs  # mix depends on primitives, not the reverse
        states = np.atleast_2d(np.asarray(states, dtype=float))
        if self.baseline is not None:
            if not self.baseline.expansions:  # nothing learned (every rollout rejected): zero offsets
                return np.zeros((states.shape[0], len(self.parameters)))
            cols = [state_names.index(s) for s in self.states]
            return self.baseline.mean(states[:, cols])
        if self.columns:
            return self.parts[0](states, state_names)[:, list(self.columns)]
        return combine_outputs(self.combine, [p(states, state_names) for p in self.parts],
                               [p.parameters for p in self.parts], self.parameters)

    # -- stored form: arrays + JSON, never pickle ------------------------------------------
    def arrays(self) -> tuple[dict[str, np.ndarray], dict]:
        arrays: dict[str, np.ndarray] = {}
        meta: dict = {"format": FORMAT, "version": VERSION, "name": self.name, "states": list(self.states),
                      "parameters": list(self.parameters),
                      "combine": COLUMNS + ",".join(map(str, self.columns)) if self.columns else self.combine}
        if self.baseline is not None:
            b = self.baseline
            meta["kernels"] = [e.kernel.to_dict() for e in b.expansions]
            meta["n_samples"] = int(b.n_samples)
            for i, e in enumerate(b.expansions):
                arrays[f"expansion{i}_centres"] = np.asarray(e.centres, float)
                arrays[f"expansion{i}_weights"] = np.asarray(e.weights, float)
            for key in ("last_states", "last_costs", "pool_states", "pool_costs"):
                value = getattr(b, key)
                if value is not None:
                    arrays[key] = np.asarray(value, float)
        meta["parts"] = []
        for j, part in enumerate(self.parts):
            sub_arrays, sub_meta = part.arrays()
            meta["parts"].append(sub_meta)
            arrays.update({f"part{j}/{k}": v for k, v in sub_arrays.items()})
        return arrays, meta

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], meta: dict) -> "Primitive":
        what = f"primitive {meta.get('name', '?')}"
        check_header(meta, FORMAT, VERSION, what)
        missing = [k for k in ("name", "states", "parameters") if k not in meta]
        if missing:
            raise StoredFileError(f"{what}: damaged header (no {', '.join(missing)})")
        baseline = None
        if "kernels" in meta:
            d, g = len(meta["states"]), len(meta["parameters"])
            exps = tuple(_stored_expansion(arrays, i, kernel_from_dict(k), d, g, what)
                         for i, k in enumerate(meta["kernels"]))
            baseline = Baseline(exps, arrays.get("last_states"), arrays.get("last_costs"),
                                arrays.get("pool_states"), arrays.get("pool_costs"), int(meta["n_samples"]))
        parts = tuple(cls.from_arrays({k.split("/", 1)[1]: v for k, v in arrays.items() if k.startswith(f"part{j}/")}, m)
                      for j, m in enumerate(meta.get("parts", [])))
        combine = meta.get("combine", "oplus")
        columns = tuple(int(c) for c in combine[len(COLUMNS):].split(",")) if combine.startswith(COLUMNS) else ()
        return cls(meta["name"], tuple(meta["states"]), tuple(meta["parameters"]), baseline, parts,
                   "oplus" if columns else combine, columns)

    def fingerprint(self) -> str:
        """SHA-256 over the arrays (names, dtypes, shapes, bytes) and the kernels: equal iff bit-identical."""
        arrays, meta = self.arrays()
        h = hashlib.sha256()
        h.update(json.dumps({k: meta.get(k) for k in ("states", "parameters", "combine", "kernels", "n_samples")},
                            sort_keys=True).encode())
        for key in sorted(arrays):
            a = np.ascontiguousarray(arrays[key])
            h.update(f"{key}|{a.dtype.str}|{a.shape}".encode())
            h.update(a.tobytes())
        return h.hexdigest()

    def save(self, path: str | os.PathLike) -> None:
        arrays, meta = self.arrays()
        write_npz(path, arrays, meta)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Primitive":
        arrays, meta = read_npz(path)
        return cls.from_arrays(arrays, meta)


def _stored_expansion(arrays: dict[str, np.ndarray], i: int, kernel, d: int, g: int, what: str) -> Expansion:
    """Expansion i, checked: its centres (n, d) and weights (·, g) present, finite, and as many
    rows of weights as the kernel gives values over the centres (n for a kernel, fewer for a
    peer's feature map)."""
    out = []
    for key, width in ((f"expansion{i}_centres", d), (f"expansion{i}_weights", g)):
        if key not in arrays:
            raise StoredFileError(f"{what}: damaged (array {key} is missing)")
        a = arrays[key]
        if a.ndim != 2 or a.shape[1] != width:
            raise StoredFileError(f"{what}: damaged ({key} has shape {a.shape}; the primitive maps {d} "
                                  f"state(s) to {g} parameter(s), so it needs (n, {width}))")
        if not np.issubdtype(a.dtype, np.number) or not np.isfinite(a).all():
            raise StoredFileError(f"{what}: damaged ({key} holds NaN, infinite or non-numeric values)")
        out.append(a)
    centres, weights = out
    try:
        with np.errstate(all="ignore"):
            values = kernel.gram(np.zeros((1, d)), centres).shape[1]
    except (ValueError, IndexError):
        values = -1
    if values != weights.shape[0]:
        raise StoredFileError(f"{what}: damaged (expansion{i}'s {centres.shape[0]} centres give {max(values, 0)} "
                              f"kernel values but its weights have {weights.shape[0]} rows)")
    return Expansion(kernel, centres, weights)
