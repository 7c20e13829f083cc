"""Paper-ready plots: formats, dpi, thesis labels, conventions under overlays, no pyplot."""

from __future__ import annotations

import contextlib
import glob
import io
import json
import os
import subprocess
import sys

import pytest

from kverify.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX = os.path.join(ROOT, "examples", "thesis")


def _plot(argv):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["plot"] + argv + ["--json"])
    assert code == 0
    return json.loads(out.getvalue())


@pytest.mark.parametrize("ext,magic", [("png", b"\x89PNG"), ("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_format_by_extension(tmp_path, ext, magic):
    out = str(tmp_path / f"f.{ext}")
    d = _plot([os.path.join(EX, "fig3.15A.json"), "-o", out])
    assert d["format"] == ext
    assert open(out, "rb").read(5).startswith(magic)
    assert oct(os.stat(out).st_mode & 0o777) == "0o644"


def test_dpi_changes_the_size(tmp_path):
    from PIL import Image

    sizes = []
    for dpi in (60, 120):
        out = str(tmp_path / f"d{dpi}.png")
        _plot([os.path.join(EX, "class-I1.json"), "-o", out, "--dpi", str(dpi)])
        with Image.open(out) as im:
            sizes.append(im.size[0])
    assert 1.8 < sizes[1] / sizes[0] < 2.2


def test_bad_extension_and_dpi(tmp_path, capsys):
    cfg = os.path.join(EX, "class-I1.json")
    assert main(["plot", cfg, "-o", str(tmp_path / "x.jpg")]) == 2
    assert main(["plot", cfg, "-o", str(tmp_path / "x.png"), "--dpi", "0"]) == 2
    err = capsys.readouterr().err
    assert "--dpi" in err and ".pdf" in err


def test_no_axis_model_draws_the_no_axis_rho(tmp_path):
    from kverify.fileformat import load
    from kverify.geometry.radii import rho_no_axis, rho_one_axis
    from kverify.numbers import to_str

    cfg = os.path.join(EX, "fig3.15B.json")
    fixed = list(load(cfg).fixed)
    d = _plot([cfg, "-o", str(tmp_path / "n.png"), "--model", "no-axis"])
    assert d["radius"] == "no-axis" and d["rho"] == to_str(rho_no_axis(fixed))
    d = _plot([cfg, "-o", str(tmp_path / "o.png")])
    assert d["radius"] == "one-axis" and d["rho"] == to_str(rho_one_axis(fixed))
    assert rho_no_axis(fixed) != rho_one_axis(fixed)


def _drawn(config_path, **ov):
    from kverify.fileformat import load
    from kverify.plot import Overlay, draw_configuration
    from kverify.symmetry import configuration_group, orbit_labels

    c = load(config_path)
    g = configuration_group(c)
    overlay = Overlay(axes=[(a.point, a.direction) for a in g.axes],
                      orbits=orbit_labels(c, g), **ov)
    return c, draw_configuration(c, overlay)


def test_conventions_kept_under_the_symmetry_overlay():
    c, ax = _drawn(os.path.join(EX, "fig3.16A.json"), labels="thesis")
    crosses = [ln for ln in ax.lines if ln.get_marker() == "x"]
    assert len(crosses) == c.m and all(ln.get_color() == "red" for ln in crosses)
    texts = [t.get_text() for t in ax.texts]
    assert {f"r_{i + 1}" for i in range(c.n)} <= set(texts)
    assert {f"f_{j + 1}" for j in range(c.m)} <= set(texts)
    assert "L1" in " ".join(texts)
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("fixed point" in t for t in legend)
    # the legend is outside the axes
    fig = ax.figure
    r = fig.canvas.get_renderer()
    assert ax.get_legend().get_window_extent(r).x0 >= ax.get_window_extent(r).x1


def test_labels_do_not_collide():
    _, ax = _drawn(os.path.join(EX, "fig3.17A.json"), labels="thesis")
    r = ax.figure.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in ax.texts]
    overlaps = sum(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    assert overlaps == 0


def test_fat_robots_are_disks():
    from matplotlib.patches import Circle

    _, ax = _drawn(os.path.join(EX, "fig6.3.json"), fat=True)
    disks = [p for p in ax.patches if isinstance(p, Circle) and p.get_radius() == 1.0]
    assert len(disks) >= 6


def test_no_backend_forced_on_the_caller(tmp_path):
    code = ("import matplotlib; b = matplotlib.get_backend(); "
            "from kverify.cli import main; "
            f"main(['plot', {os.path.join(EX, 'class-I2.json')!r}, '-o', "
            f"{str(tmp_path / 'x.png')!r}, '--symmetry']); "
            "import sys; assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported'; "
            "assert matplotlib.get_backend() == b")
    env = dict(os.environ, PYTHONPATH=ROOT, MPLBACKEND="svg")
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=900)  # a hang guard only, far above any load
    assert r.returncode == 0, r.stderr


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_gallery_is_built(tmp_path):
    sys.path.insert(0, os.path.join(ROOT, "docs", "figures"))
    try:
        import build_gallery
    finally:
        sys.path.pop(0)
    recs = build_gallery.build(str(tmp_path), dpi=40)
    names = {os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(EX,
                                                                                   "*.json"))}
    assert {r["name"] for r in recs} == names
    for r in recs:
        assert os.path.getsize(r["png"]) > 2000
    # the committed gallery has one picture per example
    committed = {os.path.splitext(os.path.basename(p))[0]
                 for p in glob.glob(os.path.join(ROOT, "docs", "figures", "*.png"))}
    assert committed == names
