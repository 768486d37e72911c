"""make_report.py writes one self-contained page; missing inputs become notes, not crashes."""
import base64
import re

import make_report
from conftest import FIX, ZH


def test_full_report(tmp_path):
    page, sections = make_report.build(FIX / "out", FIX / "validation" / "out", tmp_path / "rep",
                                       history=None, zick_homsy=ZH,
                                       openfoam=FIX / "openfoam/poiseuille/profile.csv", yade=None)
    text = page.read_text()
    imgs = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    pngs = sorted((tmp_path / "rep").glob("*.png"))
    assert len(imgs) == len(pngs) >= 9  # 3 paper figures, 5 validation, 1 trade-off
    assert all(base64.b64decode(i)[:4] == b"\x89PNG" for i in imgs)
    assert not re.search(r'(src|href)="(?!data:|#)', text)  # nothing outside the file
    for want in ("quick_demo", "Units (lattice to SI)", "kinematic_viscosity", "critical_gradient",
                 "Zick", "Pareto front", "no history database"):
        assert want in text, want
    flags = [f for s in make_report.walk(sections) for f in s.flags]
    assert not [f for f in flags if "failed" in f], flags


def test_empty_inputs_do_not_crash(tmp_path):
    page, sections = make_report.build(tmp_path / "none", tmp_path / "none", tmp_path / "rep",
                                       history=tmp_path / "none.sqlite", zick_homsy=tmp_path / "zh.csv",
                                       openfoam=tmp_path / "of.csv", yade=tmp_path / "yade")
    text = page.read_text()
    assert "no result.json" in text and "no validation summary" in text and "history skipped" in text
    assert not [f for s in make_report.walk(sections) for f in s.flags if "failed" in f]


def test_cli(tmp_path):
    assert make_report.main(["--runs", str(FIX / "out"), "--validation", str(FIX / "validation/out"),
                             "--out", str(tmp_path / "r")]) == 0
    assert (tmp_path / "r" / "index.html").is_file()
