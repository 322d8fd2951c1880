"""Noiseless tasks give the primitives they gave before per-rollout randomness existed.

The fingerprints below were computed with the code as it was before tasks could receive an
``rng`` (commit 74cceec), serially and with two workers alike; any change to how rollouts are
seeded, packed or executed that moves a noiseless run shows up here.
"""

from pathlib import Path

import pytest

from f3l_cli.runs.runner import fingerprints
from f3l_cli.runs.session import load_plan, start

ROOT = Path(__file__).resolve().parents[2]

# One set per platform the code was pinned on. The digests are of float arrays, and the same code
# and package versions round differently on different CPUs and BLAS builds (on AMD EPYC without
# AVX-512, numpy 2.4.6 with OpenBLAS 0.3.31, the first set is not reproduced by the very commit
# that recorded it); the second set was recorded there from commit c1e8897, which gave the first
# set on the machine it was recorded on. Any change that moves a noiseless run matches neither.
SMALL = [
    {
        "frontal": "212a1ebaf4971f9f3d363b7fa3e9eadbd2bcce96a3efc3c23ea37572bee09007",
        "lateral": "950d3ec4e9a7a32f895e779b90b7540910c88c87917bb5ea15969404c00cafe8",
        "omni2": "241820f24ad28ec6be4cb4269e314d6ceb96e1554b3dc96c414766bbafb61be2",
    },
    {
        "frontal": "58b216ec60378c97aeda52d9a3493782d3d31861f0dda864e0f0de2aa0fad7f8",
        "lateral": "d4ce03c03bc08f4c75522868d19c233d49833eb323136d822854e112d25aaa8c",
        "omni2": "0d1b23ca88011dd3ab7f546ed65ad42b3f7fb2407e31a084fea6fa4cc46450c3",
    },
]
SYNTHETIC_SHORT = [
    {
        "frontalA": "4079490cf84e4a77b5a1c291a7f523b3aef24476347343ed5577ac8ffa74b8bc",
        "frontalB": "76582c648e9d4f6e7ddfdfafd25125ff2ce741ffdd2a4df92d7b93f8329e8775",
        "lateralA": "fba2daf75965341571f4ff3d54f44e93f74ae2ab0aca397dbe7e6261055d453d",
        "lateralB": "ba1050e8d5c0be739586dc974a72fbc9c7435cc3d81e2d81c7080147b80e2b8f",
        "omniA": "a059979222670abc98ee10043403092a4273a414bc64b1069f50ac41c2ec77df",
        "omniB": "ef85ef2eae6dd7ce8ef21830f68489b8aa6cd02ed621b2ab06ab47c1bc309d3f",
        "omniC": "832bdd96a6629b29f9ea4bd532b4a4f842db62f53e3ba4b15c58ec968a372cb7",
        "omniD": "64ec801da151e223798f1c576cf5b3aefe38d73bc62247a2da8438f64871e925",
    },
    {
        "frontalA": "0d224f7ef18b467eb0de9ced2e065af7494c5df6a4d4e7938868c61f9bdb09f1",
        "frontalB": "6a15d26d4b4a0beb1a35681b5a7f09efa30b59b510c5fa1373e53797f8946fa8",
        "lateralA": "29754d90a1925074e59ed83f6f77eeddead374c5bd37e75994bdce2c5d0b16a8",
        "lateralB": "493722565d2a3666f336a9223bb2a876a4218c7666d49ef9c883badcbb84ee84",
        "omniA": "7b50b694af24e932d53b1df3efef755881c741a99ef4cb7efe95a1959715278c",
        "omniB": "34edf54d260301abe4800de5d0ae3f89222686142c4388a1584debeb94abc68c",
        "omniC": "3cf54dfccc78de67c4952b8de4ae6613d0a5825bb907a322c59fc63da25113ee",
        "omniD": "7d7d705937272ea9fe1a5311607244a1f3bd1f052e48468ce1633feca08c3b59",
    },
]


def _run(tmp_path, structure, overrides, workers=1):
    rd = start(structure, out=None, run_dir=tmp_path / "run", seed=None, workers=workers,
               overrides=overrides, argv=["test"], progress=False)
    return {name: p["sha256"] for name, p in fingerprints(load_plan(rd), rd).items()}


def test_small_structure_keeps_its_fingerprints(tmp_path):
    assert _run(tmp_path, ROOT / "tests" / "runs" / "structure_small.yaml", []) in SMALL


@pytest.mark.parametrize("workers", [1, 2])
def test_short_synthetic_robot_run_keeps_its_fingerprints(tmp_path, workers):
    got = _run(tmp_path, ROOT / "learning_structures" / "synthetic_robot.yaml",
               ["defaults.maxRollouts=120", "defaults.batchSize=4"], workers)
    assert got in SYNTHETIC_SHORT
