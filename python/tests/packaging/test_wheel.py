# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""`python3 -m build --no-isolation --wheel` gives a wheel with the extension, the stubs and
py.typed, of the project's version. Run after the pip test, it reuses that test's build."""

import email.parser
import subprocess
import sys
import zipfile


def test_wheel_builds(source_dir, project_version, clean_env, tmp_path):
    subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir", str(tmp_path),
                    str(source_dir)], check=True, env=clean_env)
    wheels = list(tmp_path.glob("*.whl"))
    assert len(wheels) == 1
    assert wheels[0].name.startswith("cgal_nonlocal_smoothing-" + project_version + "-cp3")
    with zipfile.ZipFile(wheels[0]) as wheel:
        names = set(wheel.namelist())
        package = {n.split("/", 1)[1] for n in names if n.startswith("cgal_nonlocal_smoothing/")}
        assert {"__init__.py", "__main__.py", "_core.pyi", "py.typed", "tiled.py"} <= package
        assert any(n.startswith("_core.") and n.endswith(".so") for n in package), package
        metadata_name = "cgal_nonlocal_smoothing-%s.dist-info/METADATA" % project_version
        metadata = email.parser.Parser().parsestr(wheel.read(metadata_name).decode())
    assert metadata["Name"] == "cgal-nonlocal-smoothing"
    assert metadata["Version"] == project_version
    assert "numpy" in metadata.get_all("Requires-Dist")
