# SPDX-License-Identifier: MIT
"""`cmake --install --prefix P` puts the package under P/lib/python3/dist-packages, and it
imports from there alone."""

import os
import pathlib
import shutil
import subprocess
import sys


def test_install_prefix(scratch):
    build = os.environ.get("GS_BUILD_DIR")
    assert build, "GS_BUILD_DIR must name the build folder (ctest sets it)"
    prefix = scratch / "prefix"
    cmake = shutil.which("cmake")
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True, capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    pkg = site / "globalswarm"
    assert (pkg / "__init__.py").is_file() and (pkg / "__init__.pyi").is_file() and (pkg / "py.typed").is_file()
    assert list(pkg.glob("_core*.so")), list(pkg.iterdir())
    code = ("import globalswarm as gs, sys; w = gs.World('door'); w.step(u=(1.0, 0.0)); "
            "print(gs.__file__); print(w.step_index)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=scratch)
    assert p.returncode == 0, p.stderr
    file, steps = p.stdout.split()
    assert pathlib.Path(file).resolve().is_relative_to(prefix.resolve()) and steps == "1"
