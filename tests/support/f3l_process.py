"""The CLI run as a user runs it, in a subprocess, with one BLAS thread so that digests compare between runs."""

import os
import subprocess
import sys

F3L = [sys.executable, "-m", "f3l_cli"]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}


def f3l(*args, cwd=None, env=None, check=False, timeout=300) -> subprocess.CompletedProcess:
    done = subprocess.run([*F3L, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          env=ENV if env is None else env, timeout=timeout)
    if check and done.returncode != 0:
        raise AssertionError(f"f3l {' '.join(map(str, args))} exited {done.returncode}:\n{done.stderr}")
    return done
