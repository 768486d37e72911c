"""Puts reports/ on sys.path (scripts and qsreport import each other by name) and offers the
hand-made fixtures (tests/fixtures/, written by make_fixtures.py; not solver output)."""
import sys
from pathlib import Path

import pytest

REPORTS = Path(__file__).resolve().parents[1]
FIX = Path(__file__).resolve().parent / "fixtures"
sys.path.insert(0, str(REPORTS))

from qsreport import load  # noqa: E402

ZH = load.literature_dir() / "zick-homsy-1982-simple-cubic.csv"


@pytest.fixture
def quick_run():
    d = FIX / "out" / "quick_demo"
    return d, load.read_json(d / "result.json")
