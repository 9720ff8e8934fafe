"""The README's Python example runs as printed, and prints what its comments say."""
import contextlib
import io
import os
import re

import smap
from helpers import ROOT


def readme_example() -> str:
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        text = f.read()
    section = text[text.index("## The Python package"):]
    return re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)


def test_the_readme_example_prints_what_its_comments_say(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    os.symlink(os.path.join(ROOT, "data"), tmp_path / "data")  # its paths are the checkout's
    output = io.StringIO()
    with contextlib.redirect_stdout(output):
        exec(compile(readme_example(), "README.md", "exec"), {})
    lines = output.getvalue().splitlines()
    assert lines[:5] == ["1", "1 True", "1", "4", "sphere 1"]
    assert lines[5].startswith("the source has genus 0 and the target genus 1")
    with smap.Mesh.load(tmp_path / "textured.glb") as textured:
        assert textured.texture is not None and textured.uvs is not None


def test_the_package_comes_from_where_the_run_says():
    if os.environ.get("SMAP_TEST_INSTALLED") == "1":
        prefix = os.path.realpath(os.environ["SMAP_TEST_PREFIX"])
        assert os.path.realpath(smap.__file__).startswith(prefix + os.sep)
        assert os.path.realpath(smap.library_path()).startswith(prefix + os.sep)
    else:
        assert os.path.realpath(smap.__file__).startswith(os.path.join(ROOT, "python") + os.sep)
